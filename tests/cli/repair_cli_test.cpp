// kinema-cli diagnose and fix end to end on the real files in ../shared/assets (README
// there): AnimatedTriangle and blender-io-roundtrip/03_animated_cube hold consecutive
// quaternion keys of opposite sign, BoxAnimated two keys exactly 180 degrees apart.
// What the files hold is checked through Kinema's importer, independently of diagnose.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/gltf_import.h"
#include "model/document.h"
#include "model/rotation.h"

#include "cli_run.h"

namespace {

using nlohmann::json;

using kinema::clitest::cli;
using kinema::clitest::Result;
using kinema::clitest::slurp;

std::string temp(const std::string& name) { return kinema::clitest::temp("repair", name); }

json cliJson(const std::string& args)
{
    const Result r = cli(args);
    EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
    return r.status == 0 ? json::parse(r.out) : json();
}

const std::string kAssets = std::string(KINEMA_SHARED_DIR) + "/assets/";
const std::string kTriangle = kAssets + "khronos-samples/AnimatedTriangle.gltf";
const std::string kCube = kAssets + "blender-io-roundtrip/03_animated_cube/03_animated_cube.gltf";
const std::string kBox = kAssets + "khronos-samples/BoxAnimated.glb";
const std::string kMorph = kAssets + "khronos-samples/AnimatedMorphCube.glb";

std::vector<json> findingsOf(const json& j, const std::string& kind)
{
    std::vector<json> out;
    for (const auto& f : j["findings"])
        if (f["kind"] == kind) out.push_back(f);
    return out;
}

// Indices k of the first rotation track's keys whose dot with key k - 1 is negative.
std::vector<std::size_t> negativeDots(const std::string& path)
{
    const kinema::Document doc = kinema::importGltf(path).doc;
    for (const auto& track : doc.clips[0]->tracks) {
        if (track->kind != kinema::TrackKind::QuatRotation) continue;
        std::vector<std::size_t> out;
        const auto& keys = track->rotation->keys;
        for (std::size_t k = 1; k < keys.size(); ++k)
            if (kinema::dot(keys[k - 1].value, keys[k].value) < 0) out.push_back(k);
        return out;
    }
    return {};
}

TEST(RepairCli, DiagnoseFindsTheSignFlipsInAnimatedTriangleAndTheBlenderCube)
{
    for (const std::string& file : {kTriangle, kCube}) {
        const std::vector<std::size_t> expected = negativeDots(file);
        ASSERT_FALSE(expected.empty()) << file;
        const json j = cliJson("diagnose " + file + " --json");
        const auto flips = findingsOf(j, "quaternion-sign-flip");
        ASSERT_EQ(flips.size(), 1u) << j.dump(1);
        EXPECT_EQ(flips[0]["keys"].get<std::vector<std::size_t>>(), expected) << file;
        EXPECT_EQ(flips[0]["severity"], "info");  // LINEAR: three.js's slerp takes the short way anyway
        EXPECT_EQ(flips[0]["fix"], "hemisphere");
        EXPECT_EQ(flips[0]["times"].size(), expected.size());
        EXPECT_TRUE(flips[0].contains("clip") && flips[0].contains("node") && flips[0].contains("track") && flips[0].contains("message"));
    }
}

TEST(RepairCli, DiagnoseFindsBoxAnimatedsHalfTurnBetweenKeys)
{
    const kinema::Document doc = kinema::importGltf(kBox).doc;
    const auto& keys = doc.clips[0]->tracks[0]->rotation->keys;
    ASSERT_EQ(doc.clips[0]->tracks[0]->kind, kinema::TrackKind::QuatRotation);
    EXPECT_NEAR(kinema::angleBetween(keys[0].value, keys[1].value) * 180 / M_PI, 180, 1e-3);
    const json j = cliJson("diagnose " + kBox + " --json");
    const auto gaps = findingsOf(j, "rotation-gap");
    ASSERT_EQ(gaps.size(), 1u) << j.dump(1);
    EXPECT_EQ(gaps[0]["keys"], json({1}));
    EXPECT_EQ(gaps[0]["node"], doc.scene->indexOf(doc.clips[0]->tracks[0]->node));
    EXPECT_EQ(gaps[0]["fix"], "densify");
}

TEST(RepairCli, FixLeavesNoFindingsAndKeepsTheLinearMotion)
{
    for (const std::string& file : {kTriangle, kCube, kBox}) {
        const std::string out = temp("fixed.kinema");
        const json j = cliJson("fix " + file + " -o " + out + " --json");
        EXPECT_TRUE(j["findingsAfter"].empty()) << j.dump(1);
        EXPECT_FALSE(j["changes"].empty());
        for (const auto& c : j["changes"]) EXPECT_LT(c["maxDeviation"].get<double>(), 1e-6) << c.dump();
        EXPECT_TRUE(cliJson("diagnose " + out + " --json")["findings"].empty());
        // Kinema's evaluation of both at 201 times: the same rotations (LINEAR slerp is
        // sign-blind and densify adds slerp points).
        const json a = cliJson("sample " + file + " --n 201 --json"), b = cliJson("sample " + out + " --n 201 --json");
        for (std::size_t c = 0; c < a["clips"].size(); ++c)
            for (std::size_t n = 0; n < a["clips"][c]["nodes"].size(); ++n) {
                const auto& ra = a["clips"][c]["nodes"][n]["rotation"];
                const auto& rb = b["clips"][c]["nodes"][n]["rotation"];
                for (std::size_t i = 0; i < ra.size(); ++i) {
                    // The files' keys are not all of unit length (0.707, 0.707): compare directions.
                    double d = 0, na = 0, nb = 0;
                    for (int k = 0; k < 4; ++k) {
                        d += ra[i][k].get<double>() * rb[i][k].get<double>();
                        na += ra[i][k].get<double>() * ra[i][k].get<double>();
                        nb += rb[i][k].get<double>() * rb[i][k].get<double>();
                    }
                    EXPECT_GT(std::abs(d) / std::sqrt(na * nb), 1 - 1e-12) << file << " at sample " << i;
                }
            }
    }
}

TEST(RepairCli, FixOfACleanFileChangesNothing)
{
    ASSERT_TRUE(cliJson("diagnose " + kMorph + " --json")["findings"].empty());
    const std::string out = temp("clean.kinema");
    const json j = cliJson("fix " + kMorph + " -o " + out + " --json");
    EXPECT_TRUE(j["changes"].empty());
    EXPECT_EQ(cliJson("sample " + kMorph + " --n 101 --json"), cliJson("sample " + out + " --n 101 --json"));
}

TEST(RepairCli, FixOnlyRunsTheNamedRepairs)
{
    const std::string out = temp("only.kinema");
    const json j = cliJson("fix " + kBox + " -o " + out + " --only quaternion-sign-flip --json");
    ASSERT_EQ(j["changes"].size(), 1u);
    EXPECT_EQ(j["changes"][0]["operation"], "hemisphere");
    std::size_t gapsLeft = 0;
    for (const auto& f : j["findingsAfter"]) gapsLeft += f["kind"] == "rotation-gap";
    EXPECT_EQ(gapsLeft, 1u);
}

TEST(RepairCli, FixConvertsToEulerInAnOrderWithinTheBound)
{
    const std::string out = temp("euler.kinema");
    const json j = cliJson("fix " + kTriangle + " -o " + out + " --only to-euler --order ZXY --json");
    ASSERT_EQ(j["changes"].size(), 1u);
    EXPECT_LE(j["changes"][0]["maxDeviation"].get<double>(), 0.011);
    const json info = cliJson("info " + out + " --json");
    EXPECT_NE(info.dump().find("ZXY"), std::string::npos);
}

// A .kinema file made to hold degrees stored as radians (node 1's XYZ track rocks 0, 30,
// -30, 0 "radians") and a constant translation channel with slopes (node 2 rocks).
const char* kDegreesAndRocking = R"({"format": "kinema", "version": 2,
  "scene": {"nodes": [{"id": 1, "name": "door"}, {"id": 2, "name": "lamp"}]},
  "clips": [{"name": "swing", "duration": 3, "tracks": [
    {"node": 1, "kind": "euler", "order": "XYZ", "curves": [{"keys": []}, {"keys": [
      {"time": 0, "value": 0, "interpolation": "linear"}, {"time": 1, "value": 30, "interpolation": "linear"},
      {"time": 2, "value": -30, "interpolation": "linear"}, {"time": 3, "value": 0}]}, {"keys": []}]},
    {"node": 2, "kind": "translation", "curves": [{"keys": [
      {"time": 0, "value": 1, "in": 0, "out": 0.5, "tangent": "broken"}, {"time": 3, "value": 1, "in": -0.5, "out": 0, "tangent": "broken"}]},
      {"keys": []}, {"keys": []}]}]}]})";

TEST(RepairCli, FixConvertsDegreesAndFlattensARockingChannelInAKinemaFile)
{
    const std::string in = temp("degrees.kinema"), out = temp("degrees-fixed.kinema");
    std::ofstream(in) << kDegreesAndRocking;
    const json d = cliJson("diagnose " + in + " --json");
    std::set<std::string> kinds;
    for (const auto& f : d["findings"]) kinds.insert(f["kind"]);
    // 30 "radians" between keys is also a gap, which converting to radians removes first.
    EXPECT_EQ(kinds, (std::set<std::string>{"degrees-as-radians", "constant-with-tangents", "rotation-gap"})) << d.dump(1);
    const json j = cliJson("fix " + in + " -o " + out + " --json");
    EXPECT_TRUE(j["findingsAfter"].empty()) << j.dump(1);
    std::set<std::string> operations;
    for (const auto& c : j["changes"]) operations.insert(c["operation"]);
    EXPECT_EQ(operations, (std::set<std::string>{"degrees-to-radians", "flatten-constant"}));
    // At t = 1 the door is at 30 degrees about Y, and the lamp stays at x = 1 throughout.
    const json s = cliJson("sample " + out + " --times 0.5,1,1.5,2.5 --json");
    const auto& nodes = s["clips"][0]["nodes"];
    ASSERT_EQ(nodes.size(), 2u);
    const auto& q = nodes[0]["rotation"][1];
    EXPECT_NEAR(q[1].get<double>(), std::sin(15 * M_PI / 180), 1e-12);
    EXPECT_NEAR(q[3].get<double>(), std::cos(15 * M_PI / 180), 1e-12);
    for (const auto& t : nodes[1]["translation"]) EXPECT_EQ(t[0].get<double>(), 1.0);
}

TEST(RepairCli, BadArgumentsExitWithStatus2AndSayWhy)
{
    Result r = cli("fix " + kBox + " -o " + temp("x.kinema") + " --only no-such-kind");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("no-such-kind"), std::string::npos) << r.err;
    r = cli("fix " + kBox + " -o " + temp("x.txt"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(".kinema, .glb or .gltf"), std::string::npos) << r.err;
    r = cli("fix " + kBox + " -o " + temp("x.kinema") + " --only change-order");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("order"), std::string::npos) << r.err;
    r = cli("diagnose /no/such/file.glb");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("/no/such/file.glb"), std::string::npos) << r.err;
    r = cli("fix " + kBox + " -o " + temp("x.kinema") + " --order QQQ --only to-euler");
    EXPECT_EQ(r.status, 2);
}

// The output's extension is read in any case, as .gltf/.glb are (cli/args.h endsWith):
// fix refused "X.KINEMA" before, reduce took it; both write a document info can read.
TEST(RepairCli, TheKinemaExtensionIsReadInAnyCase)
{
    for (const std::string command : {"fix", "reduce"}) {
        const std::string out = temp(command + "-upper.KINEMA");
        const Result r = cli(command + " " + kTriangle + " -o " + out);
        EXPECT_EQ(r.status, 0) << command << ": " << r.err;
        EXPECT_EQ(cli("info " + out).status, 0) << command;
        EXPECT_EQ(cli(command + " " + kTriangle + " -o " + temp(command + ".txt")).status, 2) << command;
    }
}

}  // namespace
