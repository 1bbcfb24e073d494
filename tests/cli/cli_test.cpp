// kinema-cli end to end: the real binary on real files, its JSON, its exit codes and its
// messages.
#include <gtest/gtest.h>

#include <cmath>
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

std::string writeDoc(const std::string& name, const std::string& text)
{
    const std::string path = ::testing::TempDir() + "/" + name;
    std::ofstream(path) << text;
    return path;
}

const std::string kDemo = std::string(KINEMA_SOURCE_DIR) + "/resources/demo.kinema";

// Hand-checkable: "lift" moves node 2 ("arm") linearly in x from 0 to 2 over 2 s, and
// rotates node 1 ("root") by 90 degrees about Z over the same time (LINEAR = slerp).
const char* kLift = R"({"format": "kinema", "version": 2,
  "scene": {"nodes": [{"id": 1, "name": "root"}, {"id": 2, "name": "arm", "parent": 1, "translation": [0, 5, 0]},
                      {"id": 3, "name": "still"}]},
  "clips": [{"name": "lift", "duration": 2, "tracks": [
    {"node": 2, "kind": "translation", "curves": [
      {"keys": [{"time": 0, "value": 0, "interpolation": "linear"}, {"time": 2, "value": 2}]}, {"keys": []}, {"keys": []}]},
    {"node": 1, "kind": "rotation", "interpolation": "linear",
     "keys": [{"time": 0, "value": [0, 0, 0, 1]}, {"time": 2, "value": [0, 0, 0.7071067811865476, 0.7071067811865476]}]}]},
   {"name": "other", "duration": 1, "tracks": []}]})";

TEST(Cli, SampleWithNIncludesBothEnds)
{
    const std::string doc = writeDoc("lift.kinema", kLift);
    const Result r = cli("sample " + doc + " --clip lift --n 5 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["clips"].size(), 1u);
    const auto& clip = j["clips"][0];
    EXPECT_EQ(clip["name"], "lift");
    EXPECT_EQ(clip["times"], nlohmann::json({0.0, 0.5, 1.0, 1.5, 2.0}));
    // Nodes the clip animates, by scene index; "still" is not animated.
    ASSERT_EQ(clip["nodes"].size(), 2u);
    EXPECT_EQ(clip["nodes"][0]["index"], 0);
    EXPECT_EQ(clip["nodes"][0]["name"], "root");
    EXPECT_EQ(clip["nodes"][1]["index"], 1);
    const auto& arm = clip["nodes"][1];
    for (int i = 0; i < 5; ++i) {
        EXPECT_DOUBLE_EQ(arm["translation"][i][0].get<double>(), 0.5 * i);
        EXPECT_DOUBLE_EQ(arm["translation"][i][1].get<double>(), 5.0);  // rest value kept
        EXPECT_EQ(arm["scale"][i], nlohmann::json({1.0, 1.0, 1.0}));
    }
    // Slerp halfway through 90 degrees about Z is 45 degrees: (0, 0, sin 22.5, cos 22.5).
    const auto& q = clip["nodes"][0]["rotation"][2];
    EXPECT_NEAR(q[2].get<double>(), std::sin(M_PI / 8), 1e-15);
    EXPECT_NEAR(q[3].get<double>(), std::cos(M_PI / 8), 1e-15);
}

TEST(Cli, SampleTimesAndAllClips)
{
    const std::string doc = writeDoc("lift2.kinema", kLift);
    const Result r = cli("sample " + doc + " --times -1,0.25,3 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["clips"].size(), 2u);
    const auto& x = j["clips"][0]["nodes"][1]["translation"];
    EXPECT_DOUBLE_EQ(x[0][0].get<double>(), 0.0);   // before the first key: held
    EXPECT_DOUBLE_EQ(x[1][0].get<double>(), 0.25);
    EXPECT_DOUBLE_EQ(x[2][0].get<double>(), 2.0);   // after the last key: held
    EXPECT_EQ(j["clips"][1]["nodes"].size(), 0u);
}

TEST(Cli, InfoJsonListsClipsTracksAndGraphs)
{
    const Result r = cli("info " + kDemo + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["clips"].size(), 3u);
    EXPECT_EQ(j["clips"][0]["name"], "nod");
    EXPECT_TRUE(j["graphs"].is_array());
    const auto& track = j["clips"][0]["tracks"][0];
    EXPECT_EQ(track["nodeName"], "lower_arm");
    EXPECT_EQ(track["property"], "euler");
    EXPECT_EQ(track["order"], "XYZ");
    EXPECT_EQ(track["interpolations"], nlohmann::json({"cubic"}));
    EXPECT_EQ(track["curveKeys"], nlohmann::json({5, 2, 2}));
    EXPECT_EQ(track["keys"], 9);
}

TEST(Cli, InfoTextMentionsEveryClip)
{
    const Result r = cli("info " + kDemo);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* name : {"\"nod\"", "\"look_around\"", "\"switch_on\""})
        EXPECT_NE(r.out.find(name), std::string::npos) << name;
}

TEST(Cli, BadInputExitsWithTwoAndNamesTheFile)
{
    const std::string bad = writeDoc("broken.kinema", R"({"format": "kinema", "version": 2, "scene": {"nodes": []},
      "clips": [{"name": "x", "duration": "long", "tracks": []}]})");
    Result r = cli("info " + bad);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(bad + ": clips[0].duration: expected a number, got a string"), std::string::npos) << r.err;

    r = cli("sample /nonexistent.kinema --n 2 --json");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("/nonexistent.kinema: cannot open"), std::string::npos) << r.err;
}

TEST(Cli, BadArgumentsExitWithTwo)
{
    const std::string doc = writeDoc("lift3.kinema", kLift);
    for (const std::string& args : std::vector<std::string>{"sample " + doc + " --json", "sample " + doc + " --n 0 --json",
                                   "sample " + doc + " --times 0,x --json", "sample " + doc + " --n 2 --json --clip nope",
                                   "info", "info " + doc + " --bogus", "frobnicate"}) {
        const Result r = cli(args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_FALSE(r.err.empty()) << args;
    }
}

TEST(Cli, EverySubcommandHasHelp)
{
    for (const char* command : {"info", "sample"}) {
        const Result r = cli(std::string(command) + " --help");
        EXPECT_EQ(r.status, 0) << command;
        EXPECT_NE(r.out.find(std::string("usage: kinema-cli ") + command), std::string::npos) << r.out;
    }
}

}  // namespace
