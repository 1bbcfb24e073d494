// Particular export cases checked against three.js itself: node names that three.js's
// GLTFLoader would rename and rebind, and the bundled demo document.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "run_command.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

nlohmann::json runJson(const std::string& command)
{
    const CommandResult r = runCommand(command);
    if (r.status != 0) throw std::runtime_error(command + "\nexit " + std::to_string(r.status) + ": " + r.err);
    return nlohmann::json::parse(r.out);
}

std::string temp(const std::string& name) { return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "-" + name; }

const char* kTimes = "0,0.1,0.25,0.5,0.75,0.9,1,1.5";

TEST(ExportCases, NodeNamesThatThreeJsWouldRebindAreMadeUnique)
{
    // Nodes "a", "a", "a_1": loaded as written, three.js names them a, a_1, a_1 and the
    // third node's track moves the second node. Each node moves along its own axis.
    const std::string doc = temp("names.kinema");
    std::ofstream(doc) << R"({"format": "kinema", "version": 2,
      "scene": {"nodes": [{"id": 1, "name": "a"}, {"id": 2, "name": "a"}, {"id": 3, "name": "a_1"}, {"id": 4, "name": "my node.x"}]},
      "clips": [{"name": "move", "duration": 1, "tracks": [
        {"node": 1, "kind": "translation", "curves": [{"keys": [{"time": 0, "value": 0, "interpolation": "linear"}, {"time": 1, "value": 1}]}, {"keys": []}, {"keys": []}]},
        {"node": 2, "kind": "translation", "curves": [{"keys": []}, {"keys": [{"time": 0, "value": 0, "interpolation": "linear"}, {"time": 1, "value": 2}]}, {"keys": []}]},
        {"node": 3, "kind": "translation", "curves": [{"keys": []}, {"keys": []}, {"keys": [{"time": 0, "value": 0, "interpolation": "linear"}, {"time": 1, "value": 3}]}]},
        {"node": 4, "kind": "scale", "curves": [{"keys": [{"time": 0, "value": 1, "interpolation": "linear"}, {"time": 1, "value": 4}]}, {"keys": []}, {"keys": []}]}]}]})";
    const std::string out = temp("names.glb");
    const auto report = runJson(kinemaCli("export " + shellQuote(doc) + " -o " + shellQuote(out) + " --json"));
    bool warned = false;
    for (const auto& w : report["warnings"]) warned |= w.get<std::string>().find("\"a\" written as") != std::string::npos;
    EXPECT_TRUE(warned) << report.dump(1);
    const auto kinema = runJson(kinemaCli("sample " + shellQuote(doc) + " --times " + kTimes + " --json"));
    const auto three = runJson(nodeScript("sample_gltf.mjs", shellQuote(out) + " --times " + kTimes));
    const SampleDiff d = compareSamples(kinema, three, {});
    EXPECT_GT(d.compared, 0u);
    EXPECT_TRUE(d.failures.empty()) << d.failures.front();
}

TEST(ExportCases, TheDemoPlaysInThreeJsAsKinemaShowsIt)
{
    const std::string demo = std::string(KINEMA_SOURCE_DIR) + "/resources/demo.kinema";
    std::string times;
    for (int i = 0; i <= 300; ++i) times += (i ? "," : "") + std::to_string(i * 0.01);
    for (const char* mode : {"cubic", "linear"}) {
        SCOPED_TRACE(mode);
        const std::string out = temp(std::string("demo-") + mode + ".glb");
        const auto report = runJson(kinemaCli("export " + shellQuote(demo) + " -o " + shellQuote(out) + " --mode " + mode + " --json"));
        // Euler tracks within the default 0.01 degree; in cubic mode only the bulb's
        // stepped scale deviates (it ramps), and the property track is skipped.
        for (const auto& t : report["tracks"]) {
            if (t["skipped"].get<bool>()) {
                EXPECT_EQ(t["property"], ".material.emissiveIntensity");
                continue;
            }
            if (t["unit"] == "deg") {
                EXPECT_LE(t["deviation"].get<double>(), std::string(mode) == "cubic" ? 0.01 : 1.0) << t.dump();
            }
        }
        const auto kinema = runJson(kinemaCli("sample " + shellQuote(demo) + " --times " + times + " --json"));
        const auto three = runJson(nodeScript("sample_gltf.mjs", shellQuote(out) + " --times " + times));
        SampleTolerance tol;
        tol.units += 1.01 * report["maxDeviation"].get<double>();
        tol.degrees += 1.01 * report["maxDeviationDegrees"].get<double>();
        const SampleDiff d = compareSamples(kinema, three, tol);
        EXPECT_GT(d.compared, 0u);
        EXPECT_TRUE(d.failures.empty()) << d.failures.front();
        const auto validation = runJson(nodeScript("validate.mjs", shellQuote(out)));
        EXPECT_EQ(validation["numErrors"], 0);
        EXPECT_EQ(validation["numWarnings"], 0) << validation.dump(1);
    }
}

}  // namespace
}  // namespace kinema::conformance
