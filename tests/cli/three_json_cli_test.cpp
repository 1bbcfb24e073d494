// kinema-cli export --format three-json: its arguments, exit codes, messages and report.
// (three.js playing the files is tests/conformance/three_json_test.cpp.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "cli_run.h"

namespace {

using kinema::clitest::cli;
using kinema::clitest::Result;
using kinema::clitest::slurp;

std::string temp(const std::string& name) { return kinema::clitest::temp("three-json-cli", name); }

bool exists(const std::string& path) { return std::ifstream(path).good(); }

const std::string kDemo = std::string(KINEMA_SOURCE_DIR) + "/resources/demo.kinema";

TEST(ThreeJsonCli, UnknownFormatIsRefused)
{
    const std::string out = temp("bogus.json");
    const Result r = cli("export " + kDemo + " -o " + out + " --format bogus");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--format: \"bogus\" is not gltf, three-json or three-recipe"), std::string::npos) << r.err;
    EXPECT_FALSE(exists(out));
}

TEST(ThreeJsonCli, CubicModeIsRefusedWithTheReasonAndTheAlternatives)
{
    const std::string out = temp("cubic.json");
    const Result r = cli("export " + kDemo + " -o " + out + " --format three-json --mode cubic");
    EXPECT_EQ(r.status, 2);
    for (const char* part : {"--mode cubic", "InterpolateSmooth", "--mode linear", "--mode step", "glTF"})
        EXPECT_NE(r.err.find(part), std::string::npos) << part << " in: " << r.err;
    EXPECT_FALSE(exists(out));
    // Refused before the input is read: a missing input gives the same message.
    const Result missing = cli("export /nonexistent.kinema -o " + out + " --format three-json --mode cubic");
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("--mode cubic"), std::string::npos) << missing.err;
}

TEST(ThreeJsonCli, OtherBadArgumentsExitWithTwo)
{
    const std::string out = temp("bad.json");
    struct Case {
        std::string args, message;
    };
    const std::vector<Case> cases = {
        {"--format three-json --mode smooth", "--mode: \"smooth\" is not cubic, linear or step"},
        {"--format three-json --fps 0", "--fps must be between 0 and 1000"},
        {"--format three-json --fps 5000", "--fps must be between 0 and 1000"},
        {"--format three-json --fps x", "--fps: \"x\" is not a number"},
        {"--format three-json --tolerance 0.1", "--tolerance"},
        {"--format three-json --clip nope", "no clip named \"nope\""},
    };
    for (const Case& c : cases) {
        const Result r = cli("export " + kDemo + " -o " + out + " " + c.args);
        EXPECT_EQ(r.status, 2) << c.args;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
        EXPECT_FALSE(exists(out)) << c.args;
    }
    const std::string glb = temp("wrong.glb");
    const Result r = cli("export " + kDemo + " -o " + glb + " --format three-json");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(glb + ": three.js clip JSON is written to a .json file"), std::string::npos) << r.err;
    EXPECT_FALSE(exists(glb));
}

TEST(ThreeJsonCli, JsonOutputChoosesThreeJsonAndGltfStaysTheDefault)
{
    const std::string out = temp("clips.json");
    const Result r = cli("export " + kDemo + " -o " + out + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto report = nlohmann::json::parse(r.out);
    EXPECT_EQ(report["format"], "three-json");
    const auto clips = nlohmann::json::parse(slurp(out));
    ASSERT_TRUE(clips.is_array());
    EXPECT_EQ(clips.size(), 3u);
    // --format gltf with a .json name is the glTF exporter's error, not a silent switch.
    const Result gltf = cli("export " + kDemo + " -o " + temp("x.json") + " --format gltf");
    EXPECT_EQ(gltf.status, 2);
    EXPECT_NE(gltf.err.find(".glb or .gltf"), std::string::npos) << gltf.err;
    const std::string glb = temp("x.glb");
    const Result plain = cli("export " + kDemo + " -o " + glb + " --json");
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("format"));
}

TEST(ThreeJsonCli, ReportHasEveryTrackWithItsThreeJsName)
{
    const std::string out = temp("report.json");
    const Result r = cli("export " + kDemo + " -o " + out + " --format three-json --clip switch_on --fps 24 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto report = nlohmann::json::parse(r.out);
    ASSERT_EQ(report["tracks"].size(), 4u);
    const auto& emissive = report["tracks"][2];
    EXPECT_EQ(emissive["trackName"], "bulb.material.emissiveIntensity");
    EXPECT_EQ(emissive["property"], ".material.emissiveIntensity");
    EXPECT_EQ(emissive["interpolation"], "InterpolateLinear");
    EXPECT_FALSE(emissive["skipped"].get<bool>());
    // 24 fps over its keys from 0 to 1.5 s (37 times), its keys at 0.6 and 0.7 s that are
    // off that grid, and a left key for each of its two steps (at 0.5 and 0.6 s).
    EXPECT_EQ(emissive["keys"], 37 + 2 + 2);
    double worst = 0;
    for (const auto& t : report["tracks"])
        if (t["unit"] == "") worst = std::max(worst, t["deviation"].get<double>());
    EXPECT_EQ(report["maxDeviation"].get<double>(), worst);

    const Result text = cli("export " + kDemo + " -o " + out + " --format three-json --clip switch_on");
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_NE(text.out.find("wrote " + out), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("\"bulb\" .material.emissiveIntensity: "), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("InterpolateLinear, deviation"), std::string::npos) << text.out;
}

TEST(ThreeJsonCli, HelpMentionsThreeJson)
{
    const Result r = cli("export --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("--format three-json"), std::string::npos) << r.out;
}

}  // namespace
