// `kinema-cli import` of three.js JSON against three.js r187 itself: clips that three.js
// wrote (AnimationClip.toJSON of generated clips: every interpolation, Smooth with every
// ending mode, bone and morph tracks, material and boolean properties, a step) and an
// ObjectLoader scene (object.toJSON), imported by Kinema, sample as three.js's
// AnimationMixer plays the same JSON, within 1e-5 (1e-4 degrees); track names parse as
// PropertyBinding.parseTrackName parses them; and the imported document exported as glTF
// plays in three.js (GLTFLoader) as the JSON did.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "io/detail/three_track_name.h"
#include "io/kinema_file.h"
#include "model/evaluate.h"
#include "run_json.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;

std::string dir()
{
    static const std::string d = [] {
        const std::string path = ::testing::TempDir() + "/three-json-import-" + std::to_string(::getpid());
        const CommandResult r = runCommand(nodeScript("three_json_import.mjs", "generate " + shellQuote(path)));
        if (r.status != 0) throw std::runtime_error("generate: " + r.err);
        return path;
    }();
    return d;
}

std::string exact(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

// Every key time of the file, 0.1 ms before each, and 200 times over the clip `only` (or
// the longest clip). For the LoopRepeat modes only times in [0, duration) of that clip,
// where the round is the one meant.
std::string sampleTimes(const json& file, bool repeat, const std::string& only = "")
{
    const json clips = file.is_array() ? file : file.contains("animations") ? file["animations"] : json::array({file});
    std::set<double> times;
    double longest = 0;
    for (const auto& c : clips) {
        if (!only.empty() && c["name"] != only) continue;
        double last = 0;
        for (const auto& t : c["tracks"])
            for (const auto& k : t["times"]) last = std::max(last, k.get<double>());
        const double d = c["duration"].get<double>() < 0 ? last : c["duration"].get<double>();
        longest = std::max(longest, d);
    }
    for (const auto& c : clips)
        for (const auto& t : c["tracks"])
            for (const auto& k : t["times"]) {
                times.insert(k.get<double>());
                times.insert(k.get<double>() - 1e-4);
            }
    for (int i = 0; i <= 200; ++i) times.insert(longest * i / 200);
    if (!repeat) times.insert(longest + 0.5);
    std::string text;
    for (double t : times) {
        if (t < 0 || (repeat && t >= longest - 1e-9)) continue;
        text += (text.empty() ? "" : ",") + exact(t);
    }
    return text;
}

std::vector<std::string> split(const std::string& list)
{
    std::vector<std::string> out;
    std::stringstream s(list);
    for (std::string item; std::getline(s, item, ',');) out.push_back(item);
    return out;
}

json readFile(const std::string& path)
{
    std::ifstream in(path);
    return json::parse(in);
}

struct Mode {
    const char* loop;
    const char* start;
    const char* end;
};
const Mode kModes[] = {{"once", "zero-slope", "zero-slope"},
                       {"once-curvature", "zero-curvature", "zero-curvature"},
                       {"repeat-first", "zero-slope", "wrap-around"},
                       {"repeat-middle", "wrap-around", "wrap-around"}};

// Kinema's property values (the model's evaluation of the imported document) against
// three.js's, per clip, node and path.
void compareProperties(const Document& doc, const json& three, double& worst)
{
    for (const auto& tc : three["clips"]) {
        const int ci = doc.clipIndex(tc["name"].get<std::string>());
        ASSERT_GE(ci, 0) << tc["name"];
        const Clip& clip = *doc.clips[static_cast<std::size_t>(ci)];
        for (const auto& tn : tc["nodes"]) {
            if (!tn.contains("properties")) continue;
            const auto node = tn["index"].get<std::size_t>();
            for (const auto& [path, values] : tn["properties"].items())
                for (std::size_t i = 0; i < values.size(); ++i) {
                    const double t = tc["times"][i].get<double>();
                    const Pose pose = sampleClip(*doc.scene, clip, t);
                    double k = std::nan("");
                    for (const auto& [p, v] : pose.nodes[node].properties)
                        if (p == path) k = v;
                    const double d = std::abs(k - values[i].get<double>());
                    worst = std::max(worst, std::isnan(d) ? 1e9 : d);
                    EXPECT_LE(d, 1e-5) << clip.name << " node " << node << " " << path << " t=" << t << ": Kinema " << k << ", three.js " << values[i];
                }
        }
    }
}

class PlaysAsThreeJs : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(PlaysAsThreeJs, WithinTolerance)
{
    const auto& [name, m] = GetParam();
    const Mode& mode = kModes[m];
    const std::string in = dir() + "/" + name + ".json";
    const std::string out = dir() + "/" + name + "-" + mode.loop + ".kinema";
    const json report = runJson(kinemaCli("import " + shellQuote(in) + " -o " + shellQuote(out) + " --smooth-start " + mode.start +
                                          " --smooth-end " + mode.end + " --json"));
    // The tracks three.js does not play either: "nobody" is no object; a .rotation vector
    // track sets the Euler from the wrong part of the mixer's buffer (three_clip.cpp).
    const json expectedUnbound = name == "scene"  ? json::array({"nobody.position"})
                                 : name == "clips" ? json::array({"euler0.rotation", "euler1.rotation", "euler2.rotation"})
                                                   : json::array();
    EXPECT_EQ(report["unbound"], expectedUnbound) << report.dump(1);
    const std::string info = dir() + "/" + name + "-" + mode.loop + "-info.json";
    std::ofstream(info) << runJson(kinemaCli("info " + shellQuote(out) + " --json")).dump();
    const bool repeat = std::string(mode.loop).rfind("repeat", 0) == 0;
    // LoopRepeat wraps each clip at its own duration: one run per clip.
    const json file = readFile(in);
    const json clips = file.is_array() ? file : file.contains("animations") ? file["animations"] : json::array({file});
    SampleDiff diff;
    json three = {{"clips", json::array()}};
    for (const auto& c : clips) {
        const std::string clip = c["name"].get<std::string>();
        const std::string times = sampleTimes(file, repeat, clip);
        const json k = runJson(kinemaCli("sample " + shellQuote(out) + " --clip " + shellQuote(clip) + " --times " + times + " --json"));
        const json t = runJson(nodeScript("three_json_import.mjs", "sample " + shellQuote(in) + " --info " + shellQuote(info) + " --times " + times +
                                                                     " --loop " + mode.loop + " --clip " + shellQuote(clip)));
        const SampleDiff d = compareSamples(k, t, {1e-5, 1e-4});
        for (const auto& f : d.failures) ADD_FAILURE() << f;
        diff.compared += d.compared;
        diff.units = std::max(diff.units, d.units);
        diff.degrees = std::max(diff.degrees, d.degrees);
        for (const auto& tc : t["clips"]) three["clips"].push_back(tc);
    }
    EXPECT_GT(diff.compared, 1000u);
    double property = 0;
    compareProperties(loadKinema(out), three, property);
    std::printf("%s %s: %zu samples, largest difference %.3g units, %.3g degrees, %.3g in properties\n", name.c_str(), mode.loop,
                diff.compared, diff.units, diff.degrees, property);
}

INSTANTIATE_TEST_SUITE_P(Files, PlaysAsThreeJs,
                         ::testing::Combine(::testing::Values("clips", "single", "scene"), ::testing::Values(0, 1, 2, 3)),
                         [](const auto& param) {
                             std::string loop = kModes[std::get<1>(param.param)].loop;
                             for (char& ch : loop)
                                 if (ch == '-') ch = '_';
                             return std::get<0>(param.param) + "_" + loop;
                         });

// Import, then export glTF (cubic: exact for Kinema's curves; Euler tracks within the
// export's bound): GLTFLoader + AnimationMixer play the export as three.js plays the JSON.
TEST(ThreeJsonImportRoundTrip, GltfExportPlaysAsTheJson)
{
    for (const std::string name : {"clips", "scene"}) {
        const std::string in = dir() + "/" + name + ".json";
        const std::string doc = dir() + "/" + name + "-rt.kinema", glb = dir() + "/" + name + "-rt.glb";
        runJson(kinemaCli("import " + shellQuote(in) + " -o " + shellQuote(doc) + " --json"));
        const json report = runJson(kinemaCli("export " + shellQuote(doc) + " -o " + shellQuote(glb) + " --mode cubic --tolerance 0.001 --json"));
        // Without the millisecond before the generated step at 0.5 s, where glTF (whose
        // times must increase) ramps it (docs/EXPORT.md; the report counts that ramp).
        std::string times;
        for (const std::string& t : split(sampleTimes(readFile(in), false)))
            if (!(std::stod(t) > 0.499 && std::stod(t) < 0.5)) times += (times.empty() ? "" : ",") + t;
        const std::string info = dir() + "/" + name + "-rt-info.json";
        std::ofstream(info) << runJson(kinemaCli("info " + shellQuote(doc) + " --json")).dump();
        const json fromJson = runJson(nodeScript("three_json_import.mjs", "sample " + shellQuote(in) + " --info " + shellQuote(info) + " --times " + times));
        const json fromGltf = runJson(nodeScript("sample_gltf.mjs", shellQuote(glb) + " --times " + times));
        const SampleDiff diff = compareSamples(fromGltf, fromJson, {1e-5, 1e-4 + report["maxDeviationDegrees"].get<double>()});
        for (const auto& f : diff.failures) ADD_FAILURE() << name << ": " << f;
        EXPECT_GT(diff.compared, 1000u);
        std::printf("%s via glTF: %zu samples, largest difference %.3g units, %.3g degrees (export reports %.3g, %.3g)\n", name.c_str(), diff.compared, diff.units,
                    diff.degrees, report["maxDeviation"].get<double>(), report["maxDeviationDegrees"].get<double>());
    }
}

// Import, then export as three.js JSON (linear: Smooth curves sampled at 30 fps and every
// key): three.js plays the export as it plays the original, within the deviation the export
// reports plus 1e-5.
TEST(ThreeJsonImportRoundTrip, ThreeJsonExportPlaysAsTheJson)
{
    for (const std::string name : {"clips", "scene"}) {
        const std::string in = dir() + "/" + name + ".json";
        const std::string doc = dir() + "/" + name + "-rt3.kinema", out = dir() + "/" + name + "-rt3.json";
        runJson(kinemaCli("import " + shellQuote(in) + " -o " + shellQuote(doc) + " --json"));
        const json report = runJson(kinemaCli("export " + shellQuote(doc) + " -o " + shellQuote(out) + " --json"));
        const std::string times = sampleTimes(readFile(in), false);
        const std::string info = dir() + "/" + name + "-rt3-info.json";
        std::ofstream(info) << runJson(kinemaCli("info " + shellQuote(doc) + " --json")).dump();
        const json original = runJson(nodeScript("three_json_import.mjs", "sample " + shellQuote(in) + " --info " + shellQuote(info) + " --times " + times));
        const std::string reportFile = dir() + "/" + name + "-rt3-report.json";
        std::ofstream(reportFile) << report.dump();
        const json again = runJson(nodeScript("three_json_import.mjs", "sample " + shellQuote(out) + " --info " + shellQuote(info) + " --times " + times +
                                                                         " --report " + shellQuote(reportFile)));
        const double units = 1e-5 + report["maxDeviation"].get<double>(), degrees = 1e-4 + report["maxDeviationDegrees"].get<double>();
        const SampleDiff diff = compareSamples(again, original, {units, degrees});
        for (const auto& f : diff.failures) ADD_FAILURE() << name << ": " << f;
        EXPECT_GT(diff.compared, 1000u);
        std::printf("%s via three-json: %zu samples, largest difference %.3g units, %.3g degrees (export reports %.3g, %.3g)\n", name.c_str(), diff.compared,
                    diff.units, diff.degrees, report["maxDeviation"].get<double>(), report["maxDeviationDegrees"].get<double>());
    }
}

// --scene: Kinema's own three-json export of a glTF model, imported back onto that model,
// binds every track (names as GLTFLoader gives them) and plays as the model's clips do,
// within the deviation the export reports.
TEST(ThreeJsonImportScene, BindsToAGltfModel)
{
    for (const std::string model : {"khronos-samples/BoxAnimated.glb", "khronos-samples/AnimatedMorphCube.glb"}) {
        const std::string glb = std::string(KINEMA_SHARED_DIR) + "/assets/" + model;
        const std::string clips = dir() + "/scene-export.json", doc = dir() + "/scene-import.kinema";
        const json exported = runJson(kinemaCli("export " + shellQuote(glb) + " -o " + shellQuote(clips) + " --json"));
        const json imported = runJson(kinemaCli("import " + shellQuote(clips) + " --scene " + shellQuote(glb) + " -o " + shellQuote(doc) + " --json"));
        EXPECT_EQ(imported["unbound"], json::array()) << model;
        const json info = runJson(kinemaCli("info " + shellQuote(glb) + " --json"));
        const json after = runJson(kinemaCli("info " + shellQuote(doc) + " --json"));
        ASSERT_EQ(after["clips"].size(), 2 * info["clips"].size()) << model;
        for (std::size_t i = 0; i < info["clips"].size(); ++i) {
            const std::string original = info["clips"][i]["name"].get<std::string>();
            const std::string again = after["clips"][info["clips"].size() + i]["name"].get<std::string>();
            EXPECT_EQ(again, original + "_1");
            json a = runJson(kinemaCli("sample " + shellQuote(doc) + " --clip " + shellQuote(original) + " --n 301 --json"));
            const json b = runJson(kinemaCli("sample " + shellQuote(doc) + " --clip " + shellQuote(again) + " --n 301 --json"));
            a["clips"][0]["name"] = again;
            const SampleDiff diff = compareSamples(b, a, {1e-5 + exported["maxDeviation"].get<double>(), 1e-4 + exported["maxDeviationDegrees"].get<double>()});
            for (const auto& f : diff.failures) ADD_FAILURE() << model << ": " << f;
            EXPECT_GT(diff.compared, 100u);
            std::printf("%s %s back on its model: %zu samples, %.3g units, %.3g degrees (export reports %.3g, %.3g)\n", model.c_str(), original.c_str(),
                        diff.compared, diff.units, diff.degrees, exported["maxDeviation"].get<double>(), exported["maxDeviationDegrees"].get<double>());
        }
    }
}

// Track names: Kinema's parse against PropertyBinding.parseTrackName's, field for field.
TEST(ThreeTrackName, ParsesAsPropertyBinding)
{
    const std::vector<std::string> names = {
        "arm.position", "my.node.quaternion", ".bones[hip].quaternion", "mesh.bones[Armature.DEF_cog].position",
        "face.morphTargetInfluences[3]", "face.morphTargetInfluences[smile]", "lamp.material.opacity", "lamp.materials[2].opacity",
        "lamp.material.color[r]", "scene:helium:balloon.position", "parent/child.scale", ".position", "x.y.map.offset",
        "a.b.c.d", "bad", "bad[", "a..b", "", "node.", "9f2c-uuid-like-0001.position", "a.bones.position", "a[1].b",
        "with space.visible", "a.material[0].b[1]"};
    const std::string file = dir() + "/names.json";
    std::ofstream(file) << json(names).dump();
    const json three = runJson(nodeScript("three_json_import.mjs", "parse-names " + shellQuote(file)));
    ASSERT_EQ(three.size(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
        const auto k = detail::parseThreeTrackName(names[i]);
        if (three[i].is_null()) {
            EXPECT_FALSE(k.has_value()) << names[i];
            continue;
        }
        ASSERT_TRUE(k.has_value()) << names[i];
        auto field = [](const std::optional<std::string>& v) { return v ? json(*v) : json(nullptr); };
        EXPECT_EQ(field(k->nodeName), three[i]["nodeName"]) << names[i];
        EXPECT_EQ(field(k->objectName), three[i]["objectName"]) << names[i];
        EXPECT_EQ(field(k->objectIndex), three[i]["objectIndex"]) << names[i];
        EXPECT_EQ(json(k->propertyName), three[i]["propertyName"]) << names[i];
        EXPECT_EQ(field(k->propertyIndex), three[i]["propertyIndex"]) << names[i];
    }
}

}  // namespace
}  // namespace kinema::conformance
