// Particular export cases checked against three.js itself: node names that three.js's
// GLTFLoader would rename and rebind, and the bundled demo document.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "run_json.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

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

// A glTF whose names three.js's GLTFLoader mixes up, as Blender and other tools write them:
// a mesh of two primitives named like its node (the loader names the primitives "Cube_1",
// "Cube_2", so a node named "Cube_1" is not the first "Cube_1" three.js finds), a camera
// and a light named like their own nodes (harmless: a node is named before what is
// attached to it), a node named like the scene, names three.js sanitises, an unnamed node
// and a duplicate. Every node moves along x by its own index.
const std::vector<std::string> kTrickyNames = {"Cube", "Cube_1", "Camera", "Light", "Scene", "Root.001", "", "Cube", "Cube_2"};

nlohmann::json trickyNamesGltf(const std::string& binName)
{
    using nlohmann::json;
    const std::vector<std::string>& names = kTrickyNames;
    json j = {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"extensionsUsed", {"KHR_lights_punctual"}}};
    json nodes = json::array(), roots = json::array(), accessors = json::array(), views = json::array();
    json samplers = json::array(), channels = json::array();
    std::string bin;
    auto addFloats = [&](const std::vector<float>& v, const char* type, bool bounds) {
        views.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", v.size() * 4}});
        bin.append(reinterpret_cast<const char*>(v.data()), v.size() * 4);
        json a = {{"bufferView", views.size() - 1}, {"componentType", 5126}, {"type", type},
                  {"count", v.size() / (std::string(type) == "SCALAR" ? 1 : 3)}};
        if (bounds) {
            a["min"] = json::array();
            a["max"] = json::array();
            const std::size_t n = std::string(type) == "SCALAR" ? 1 : 3;
            for (std::size_t c = 0; c < n; ++c) {
                float lo = v[c], hi = v[c];
                for (std::size_t i = c; i < v.size(); i += n) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
                a["min"].push_back(lo);
                a["max"].push_back(hi);
            }
        }
        accessors.push_back(a);
        return accessors.size() - 1;
    };
    const auto positions = addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
    const auto times = addFloats({0, 1}, "SCALAR", true);
    for (std::size_t i = 0; i < names.size(); ++i) {
        json node = json::object();
        if (!names[i].empty()) node["name"] = names[i];
        if (i == 0 || i == 7) node["mesh"] = 0;
        if (i == 2) node["camera"] = 0;
        if (i == 3) node["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
        nodes.push_back(node);
        roots.push_back(i);
        const auto out = addFloats({0, 0, 0, static_cast<float>(i + 1), 0, 0}, "VEC3", false);
        samplers.push_back({{"input", times}, {"output", out}, {"interpolation", "LINEAR"}});
        channels.push_back({{"sampler", i}, {"target", {{"node", i}, {"path", "translation"}}}});
    }
    const json primitive = {{"attributes", {{"POSITION", positions}}}};
    j["nodes"] = nodes;
    j["scenes"] = json::array({{{"name", "Scene"}, {"nodes", roots}}});
    j["meshes"] = json::array({{{"name", "Cube"}, {"primitives", {primitive, primitive}}}});
    const json perspective = {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}};
    json camera = perspective;
    camera["name"] = "Camera";
    j["cameras"] = json::array({camera});
    j["extensions"] = {{"KHR_lights_punctual", {{"lights", json::array({{{"name", "Light"}, {"type", "point"}}})}}}};
    j["animations"] = json::array({{{"name", "move"}, {"samplers", samplers}, {"channels", channels}}});
    j["accessors"] = accessors;
    j["bufferViews"] = views;
    j["buffers"] = json::array({{{"byteLength", bin.size()}, {"uri", std::to_string(::getpid()) + "-" + binName}}});
    std::ofstream(temp(binName), std::ios::binary) << bin;
    return j;
}

TEST(ExportCases, NamesThreeJsWouldMixUpInAnImportedFileAreChangedAndOnlyThose)
{
    const std::string in = temp("tricky.gltf");
    std::ofstream(in) << trickyNamesGltf("tricky.bin").dump();
    const std::string times = "0,0.25,0.5,1";
    const auto kinema = runJson(kinemaCli("sample " + shellQuote(in) + " --times " + times + " --json"));
    // The case is real: three.js plays the source file wrongly.
    const auto threeSource = runJson(nodeScript("sample_gltf.mjs", shellQuote(in) + " --times " + times));
    EXPECT_FALSE(compareSamples(kinema, threeSource, {}).failures.empty()) << "three.js binds every node of the source correctly";

    const std::string out = temp("tricky-out.gltf");
    const auto report = runJson(kinemaCli("export " + shellQuote(in) + " -o " + shellQuote(out) + " --json"));
    const auto three = runJson(nodeScript("sample_gltf.mjs", shellQuote(out) + " --times " + times));
    const SampleDiff d = compareSamples(kinema, three, {});
    EXPECT_GE(d.compared, 9u * 4u * 3u);  // 9 nodes x 4 times x 3 numbers at least
    EXPECT_TRUE(d.failures.empty()) << d.failures.front();

    std::ifstream written(out);
    const auto j = nlohmann::json::parse(written);
    auto nameOf = [&](int i) { return j["nodes"][i].value("name", std::string("(unnamed)")); };
    // Kept: names three.js loads as written (after sanitising, which the file need not do).
    EXPECT_EQ(nameOf(0), "Cube");
    EXPECT_EQ(nameOf(2), "Camera");
    EXPECT_EQ(nameOf(3), "Light");
    EXPECT_EQ(nameOf(5), "Root.001");
    // Changed: the four that three.js would rename or bind wrongly, and the unnamed
    // animated node (three.js JSON clips need a name to bind to).
    for (int i : {1, 4, 6, 7, 8}) EXPECT_NE(nameOf(i), i == 6 ? "(unnamed)" : kTrickyNames[static_cast<std::size_t>(i)]) << i;
    EXPECT_EQ(report["warnings"].size(), 5u) << report.dump(1);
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
