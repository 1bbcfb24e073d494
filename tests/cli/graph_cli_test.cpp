// kinema-cli's blend-graph commands end to end on the demo document: info lists graphs,
// sample --graph has the clip shape, bake writes glTF with a deviation report, export
// --format three-recipe writes the recipe or explains why the graph needs baking.
#include <gtest/gtest.h>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.h"

namespace {

using kinema::clitest::cli;
using kinema::clitest::Result;
using kinema::clitest::slurp;

std::string temp(const std::string& name) { return kinema::clitest::temp("graphcli", name); }

const std::string kDemo = std::string(KINEMA_SOURCE_DIR) + "/resources/demo.kinema";

TEST(GraphCli, InfoListsGraphs)
{
    const Result r = cli("info " + kDemo + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["graphs"].size(), 2u);
    EXPECT_EQ(j["graphs"][0]["name"], "lamp_performance");
}

TEST(GraphCli, SampleGraphHasTheClipShape)
{
    const Result r = cli("sample " + kDemo + " --graph lamp_performance --times 0,1.5 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["clips"].size(), 1u);
    const auto& c = j["clips"][0];
    EXPECT_EQ(c["name"], "lamp_performance");
    EXPECT_EQ(c["times"], nlohmann::json::array({0, 1.5}));
    ASSERT_FALSE(c["nodes"].empty());
    EXPECT_EQ(c["nodes"][0]["rotation"].size(), 2u);
    const Result n = cli("sample " + kDemo + " --graph lamp_performance --n 5 --json");
    ASSERT_EQ(n.status, 0) << n.err;
    EXPECT_EQ(nlohmann::json::parse(n.out)["clips"][0]["times"].size(), 5u);
    const Result missing = cli("sample " + kDemo + " --graph nope --n 5 --json");
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("no graph named \"nope\""), std::string::npos) << missing.err;
}

TEST(GraphCli, BakeWritesGltfAndReportsTheDeviation)
{
    const std::string out = temp("baked.glb");
    const Result r = cli("bake " + kDemo + " --graph lamp_performance -o " + out + " --fps 24 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["mode"], "linear");
    EXPECT_EQ(j["keys"], 97);  // 4 s at 24 fps, both ends
    EXPECT_GE(j["maxDeviation"].get<double>(), 0);
    EXPECT_FALSE(slurp(out).empty());
    const Result both = cli("bake " + kDemo + " --graph lamp_performance -o " + out + " --fps 24 --tolerance 0.1");
    EXPECT_EQ(both.status, 2);
}

TEST(GraphCli, ExportThreeRecipeOrTheReasonsToBake)
{
    const std::string out = temp("recipe.json");
    const Result ok = cli("export " + kDemo + " --graph nod_look_recipe --format three-recipe -o " + out);
    ASSERT_EQ(ok.status, 0) << ok.err;
    const auto j = nlohmann::json::parse(slurp(out));
    EXPECT_EQ(j["format"], "kinema-three-recipe");
    ASSERT_EQ(j["actions"].size(), 3u);
    EXPECT_EQ(j["actions"][2]["blendMode"], "additive");
    EXPECT_EQ(j["crossFades"][0]["warp"], true);
    const Result no = cli("export " + kDemo + " --graph lamp_performance --format three-recipe -o " + temp("no.json"));
    EXPECT_EQ(no.status, 2);
    EXPECT_NE(no.err.find("node 7 \"arm only\" (mask)"), std::string::npos) << no.err;
}

}  // namespace
