// kinema-cli import of three.js JSON and BVH: bad input exits 2 with the line or JSON path
// on stderr and writes nothing; good input writes a document that opens.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/cli/cli_run.h"

namespace kinema::clitest {
namespace {

using conformance::shellQuote;

const char* kBvh = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1 2 3\n4 5 6\n";

struct Case {
    const char* name;
    std::string text;
    std::string message;  // stderr must contain this
};

TEST(ImportCli, BadInputExits2AndWritesNothing)
{
    const std::string bvh = kBvh;
    const std::vector<Case> cases = {
        {"truncated.bvh", bvh.substr(0, bvh.rfind("4 5 6")), "truncated.bvh: line 10: MOTION ends after 1 frames; Frames: says 2"},
        {"short.bvh", bvh.substr(0, bvh.rfind("4 5 6")) + "4 5\n", "short.bvh: line 11: frame 1 has 2 numbers; the hierarchy has 3 channels"},
        {"channel.bvh", std::string(kBvh).replace(bvh.find("Xrotation"), 9, "Qrotation"), "channel.bvh: line 5: unknown channel \"Qrotation\""},
        {"mismatch.json", R"([{"name":"c","tracks":[{"name":"a.position","type":"vector","times":[0,1,2],"values":[1,2,3,4,5,6,7]}]}])",
         "mismatch.json: $[0].tracks[0] (\"a.position\"): 7 values for 3 times"},
        {"deep.json", std::string(300, '[') + std::string(300, ']'), "JSON nested deeper than 256 levels"},
    };
    for (const Case& c : cases) {
        const std::string in = temp("import", c.name), out = temp("import", std::string(c.name) + ".kinema");
        std::ofstream(in) << c.text;
        const Result r = cli("import " + shellQuote(in) + " -o " + shellQuote(out));
        EXPECT_EQ(r.status, 2) << c.name << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
        EXPECT_FALSE(std::filesystem::exists(out)) << c.name;
    }
}

TEST(ImportCli, GoodInputWritesADocument)
{
    const std::string in = temp("import", "ok.bvh"), out = temp("import", "ok.kinema");
    std::ofstream(in) << kBvh;
    const Result r = cli("import " + shellQuote(in) + " -o " + shellQuote(out) + " --fps 20 --scale 0.01");
    ASSERT_EQ(r.status, 0) << r.err;
    const Result info = cli("info " + shellQuote(out) + " --json");
    ASSERT_EQ(info.status, 0) << info.err;
    EXPECT_NE(info.out.find("\"Hips\""), std::string::npos);
    // Options that belong to the other format are usage errors.
    EXPECT_EQ(cli("import " + shellQuote(in) + " -o " + shellQuote(out) + " --scene x.glb").status, 2);
    EXPECT_EQ(cli("import " + shellQuote(in) + " -o " + shellQuote(out) + " --rotations spline").status, 2);
}

}  // namespace
}  // namespace kinema::clitest
