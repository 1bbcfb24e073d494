// A baked blend graph, exported by kinema-cli bake and played by three.js's GLTFLoader +
// AnimationMixer (sample_gltf.mjs), against Kinema's evaluation of the graph
// (kinema-cli sample --graph): within the deviation the bake reports, in both modes.
// The demo's lamp_performance graph has a warped timed crossfade, an additive layer and
// a mask, so it cannot be played from a recipe: baking is its way to three.js.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_json.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

std::string temp(const std::string& name) { return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "-" + name; }

TEST(GraphBakeConformance, BakedDemoGraphPlaysInThreeJsWithinTheReportedDeviation)
{
    const std::string demo = std::string(KINEMA_SOURCE_DIR) + "/resources/demo.kinema";
    std::string times;
    for (int i = 0; i <= 397; ++i) times += (i ? "," : "") + std::to_string(i * 0.01 + 0.003);
    for (const char* mode : {"--fps 60", "--tolerance 1e-4"}) {
        SCOPED_TRACE(mode);
        const std::string out = temp("bake.glb");
        const auto report = runJson(kinemaCli("bake " + shellQuote(demo) + " --graph lamp_performance -o " + shellQuote(out) + " " + mode + " --json"));
        const auto kinema = runJson(kinemaCli("sample " + shellQuote(demo) + " --graph lamp_performance --times " + times + " --json"));
        const auto three = runJson(nodeScript("sample_gltf.mjs", shellQuote(out) + " --times " + times));
        SampleTolerance tol;
        tol.units += report["maxDeviation"].get<double>();
        tol.degrees += report["maxDeviationDegrees"].get<double>();
        const SampleDiff d = compareSamples(kinema, three, tol);
        std::printf("[conformance] bake %s: max %.3g units, %.3g deg; reported %.3g units, %.3g deg\n", mode, d.units, d.degrees,
                    report["maxDeviation"].get<double>(), report["maxDeviationDegrees"].get<double>());
        EXPECT_GT(d.compared, 0u);
        EXPECT_TRUE(d.failures.empty()) << d.failures.front();
        const auto validation = runJson(nodeScript("validate.mjs", shellQuote(out)));
        EXPECT_EQ(validation["numErrors"], 0);
    }
}

}  // namespace
}  // namespace kinema::conformance
