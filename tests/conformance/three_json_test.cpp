// `kinema-cli export --format three-json` against three.js r187 itself: the file parses
// with THREE.AnimationClip.parse into clips that AnimationClip.toJSON writes back field
// for field, and three.js playing them through an AnimationMixer on the document's scene
// shows what Kinema shows, property tracks included, within 1e-5 plus the deviation the
// export reports for each track. The track names bind to the nodes of Kinema's glTF
// export of the same document.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "model/evaluate.h"
#include "random_inputs.h"
#include "run_json.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;

const std::string kAssets = std::string(KINEMA_SHARED_DIR) + "/assets/";
const std::string kDemo = std::string(KINEMA_SOURCE_DIR) + "/resources/demo.kinema";

std::string tempPath(const std::string& name)
{
    return ::testing::TempDir() + "/three-json-" + std::to_string(::getpid()) + "-" + name;
}

std::string writeFile(const std::string& name, const std::string& text)
{
    const std::string path = tempPath(name);
    std::ofstream(path) << text;
    return path;
}

std::string exact(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

// ---- generated documents ----------------------------------------------------------

const char* const kTangents[] = {"auto", "auto-clamped", "flat", "linear", "free", "broken"};
const char* const kInterpolations[] = {"constant", "linear", "cubic"};

// Random keys in [t0, duration], every interpolation and tangent mode; `lo`..`hi` values.
json randomCurve(Rng& rng, double duration, double lo, double hi, int count, bool stepsAndLinesOnly = false)
{
    json keys = json::array();
    double t = uniform(rng, 0, 0.2 * duration);
    for (int k = 0; k < count && t <= duration; ++k) {
        json key = {{"time", t}, {"value", uniform(rng, lo, hi)}};
        key["interpolation"] = stepsAndLinesOnly ? kInterpolations[rng() % 2] : kInterpolations[rng() % 3];
        const char* mode = kTangents[rng() % 6];
        key["tangent"] = mode;
        if (std::string(mode) == "free") key["in"] = key["out"] = uniform(rng, -3, 3);
        if (std::string(mode) == "broken") {
            key["in"] = uniform(rng, -3, 3);
            key["out"] = uniform(rng, -3, 3);
        }
        keys.push_back(key);
        t += uniform(rng, 0.05, 1.6 * duration / count);
    }
    return {{"keys", keys}};
}

json curveTrack(int node, const char* kind, std::vector<json> curves)
{
    return {{"node", node}, {"kind", kind}, {"curves", curves}};
}

json quatTrack(Rng& rng, int node, const char* interpolation, double duration, int count)
{
    json keys = json::array();
    double t = uniform(rng, 0, 0.1 * duration);
    for (int k = 0; k < count && t <= duration; ++k) {
        Quat q = randomUnitQuat(rng);
        if (coin(rng)) q = -q;  // sign flips between keys
        json key = {{"time", t}, {"value", {q.x, q.y, q.z, q.w}}};
        if (std::string(interpolation) == "cubic") {
            key["in"] = {normal(rng), normal(rng), normal(rng), normal(rng)};
            key["out"] = {normal(rng), normal(rng), normal(rng), normal(rng)};
        }
        keys.push_back(key);
        t += uniform(rng, 0.1, 2.0 * duration / count);
    }
    return {{"node", node}, {"kind", "rotation"}, {"interpolation", interpolation}, {"keys", keys}};
}

json node(int id, const std::string& name, json parent, Rng& rng)
{
    const Quat r = randomUnitQuat(rng);
    return {{"id", id}, {"name", name}, {"parent", parent},
            {"translation", {uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)}},
            {"rotation", {r.x, r.y, r.z, r.w}}, {"scale", {uniform(rng, 0.5, 2), uniform(rng, 0.5, 2), uniform(rng, 0.5, 2)}}};
}

// Nested nodes with names three.js would mangle or confuse ("arm", "arm", "arm_1", "my
// node", "x.y", ""), morph weights, property tracks, Euler tracks in all six orders with
// steps over 180 degrees, quaternion tracks of every interpolation with sign flips, a
// clip of steps and lines only (exact in linear mode) and an empty clip.
std::string generatedDocument(std::uint64_t seed)
{
    Rng rng(seed);
    json nodes = json::array({node(1, "root", nullptr, rng), node(2, "arm", 1, rng), node(3, "arm", 2, rng), node(4, "arm_1", 3, rng),
                              node(5, "my node", 1, rng), node(6, "x.y", 5, rng), node(7, "face", nullptr, rng), node(8, "lamp", 1, rng),
                              node(9, "", 8, rng)});
    nodes[6]["weights"] = {0.1, 0.2, 0.3};
    const char* const orders[] = {"XYZ", "YZX", "ZXY", "XZY", "YXZ", "ZYX"};
    json wave = json::array();
    const double d1 = 2;
    wave.push_back(curveTrack(2, "translation", {randomCurve(rng, d1, -2, 2, 6), randomCurve(rng, d1, -2, 2, 4), json{{"keys", json::array()}}}));
    for (int i = 0; i < 6; ++i) {
        json track = curveTrack(i < 5 ? 3 + i : 1, "euler", {randomCurve(rng, d1, -4, 4, 5), randomCurve(rng, d1, -4, 4, 4), randomCurve(rng, d1, -4, 4, 3)});
        track["order"] = orders[i];
        wave.push_back(track);
    }
    wave.push_back(curveTrack(7, "weights", {randomCurve(rng, d1, 0, 1, 5), randomCurve(rng, d1, 0, 1, 3), randomCurve(rng, d1, -0.5, 1.5, 4)}));
    json opacity = curveTrack(8, "property", {randomCurve(rng, d1, 0, 1, 7)});
    opacity["property"] = ".material.opacity";
    wave.push_back(opacity);
    wave.push_back(curveTrack(9, "scale", {randomCurve(rng, d1, 0.5, 2, 5), randomCurve(rng, d1, 0.5, 2, 5), randomCurve(rng, d1, 0.5, 2, 2)}));

    json spin = json::array();
    const double d2 = 1.5;
    spin.push_back(quatTrack(rng, 1, "linear", d2, 8));
    spin.push_back(quatTrack(rng, 2, "cubic", d2, 6));
    spin.push_back(quatTrack(rng, 9, "constant", d2, 5));
    json intensity = curveTrack(8, "property", {randomCurve(rng, d2, -1, 3, 6)});
    intensity["property"] = ".intensity";
    spin.push_back(intensity);

    json steps = json::array();
    const double d3 = 1;
    steps.push_back(curveTrack(4, "translation", {randomCurve(rng, d3, -1, 1, 6, true), randomCurve(rng, d3, -1, 1, 5, true), randomCurve(rng, d3, -1, 1, 4, true)}));
    json emissive = curveTrack(8, "property", {randomCurve(rng, d3, 0, 5, 6, true)});
    emissive["property"] = ".material.emissiveIntensity";
    steps.push_back(emissive);
    steps.push_back(quatTrack(rng, 5, "constant", d3, 4));
    steps.push_back(quatTrack(rng, 6, "linear", d3, 4));
    json euler = curveTrack(3, "euler", {randomCurve(rng, d3, -4, 4, 4, true), randomCurve(rng, d3, -4, 4, 3, true), randomCurve(rng, d3, -4, 4, 2, true)});
    for (auto& c : euler["curves"])
        for (auto& k : c["keys"]) k["interpolation"] = "constant";  // linear Euler is not linear in quaternions
    steps.push_back(euler);
    steps.push_back(curveTrack(7, "weights", {randomCurve(rng, d3, 0, 1, 4, true), randomCurve(rng, d3, 0, 1, 4, true), randomCurve(rng, d3, 0, 1, 4, true)}));

    const json doc = {{"format", "kinema"}, {"version", 2}, {"scene", {{"nodes", nodes}}},
                      {"clips", {{{"name", "wave"}, {"duration", d1}, {"tracks", wave}},
                                 {{"name", "spin"}, {"duration", d2}, {"tracks", spin}},
                                 {{"name", "steps"}, {"duration", d3}, {"tracks", steps}},
                                 {{"name", "empty"}, {"duration", 0.5}, {"tracks", json::array()}}}}};
    return doc.dump(1);
}

struct Case {
    std::string name;
    std::string file;
};

std::vector<Case> cases()
{
    std::vector<Case> out = {{"demo", kDemo}};
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const std::string name = "generated" + std::to_string(seed);
        out.push_back({name, writeFile(name + ".kinema", generatedDocument(seed))});
    }
    out.push_back({"AnimatedMorphCube", kAssets + "khronos-samples/AnimatedMorphCube.glb"});
    out.push_back({"BoxAnimated", kAssets + "khronos-samples/BoxAnimated.glb"});
    out.push_back({"all_animations", kAssets + "blender-io-roundtrip/03_all_animations/03_all_animations.gltf"});
    return out;
}

const std::vector<Case>& allCases()
{
    static const std::vector<Case> c = cases();
    return c;
}

Document load(const std::string& file)
{
    return isGltfPath(file) ? importGltf(file).doc : loadKinema(file);
}

// 241 times over the longest clip, both ends, before and after it, every key time and
// 0.1 ms before each (where a step's left value shows).
std::string sampleTimes(const Document& doc)
{
    std::set<double> times{-0.25};
    double longest = 0;
    for (const auto& clip : doc.clips) {
        longest = std::max(longest, clip->duration);
        for (const auto& track : clip->tracks) {
            std::vector<double> keys;
            for (const auto& c : track->curves)
                for (const Key& k : c->keys) keys.push_back(k.time);
            for (const QuatKey& k : track->rotation->keys) keys.push_back(k.time);
            for (double t : keys)
                if (t >= 0 && t <= clip->duration) {
                    times.insert(t);
                    times.insert(t - 1e-4);
                }
        }
    }
    for (int i = 0; i <= 240; ++i) times.insert(longest * i / 240);
    times.insert(longest + 0.5);
    std::string text;
    for (double t : times) text += (text.empty() ? "" : ",") + exact(t);
    return text;
}

double angleDegrees(const json& a, const json& b)
{
    double d = 0, na = 0, nb = 0;
    for (int i = 0; i < 4; ++i) {
        d += a[i].get<double>() * b[i].get<double>();
        na += a[i].get<double>() * a[i].get<double>();
        nb += b[i].get<double>() * b[i].get<double>();
    }
    double chord = 0;
    for (int i = 0; i < 4; ++i) {
        const double x = a[i].get<double>() / std::sqrt(na) - (d < 0 ? -1 : 1) * b[i].get<double>() / std::sqrt(nb);
        chord += x * x;
    }
    return 4 * std::asin(std::min(1.0, std::sqrt(chord) / 2)) * 180 / 3.14159265358979323846;
}

struct Worst {
    double units = 0, degrees = 0, property = 0, excessUnits = 0, excessDegrees = 0;
    std::size_t compared = 0;
    std::vector<std::string> failures;
    void fail(const std::string& f)
    {
        if (failures.size() < 10) failures.push_back(f);
    }
};

constexpr double kUnits = 1e-5;    // translation, scale, weights, properties
constexpr double kDegrees = 1e-4;  // rotations: float32 quaternions are good to ~1e-5 degrees

// Per clip, node and property, three.js against Kinema within the base tolerance plus the
// deviation the report gives that very track (a property no track animates must be exact).
void compareTracks(const json& kinema, const json& three, const std::map<std::string, json>& properties, const json& report, Worst& w)
{
    std::map<std::string, double> deviation;  // "clip/node/property"
    for (const auto& t : report["tracks"])
        if (!t["skipped"].get<bool>()) {
            const std::string key = t["clip"].get<std::string>() + "/" + std::to_string(t["node"].get<int>()) + "/" + t["property"].get<std::string>();
            deviation[key] = std::max(deviation[key], t["deviation"].get<double>());
        }
    auto tolerance = [&](const std::string& clip, int node, const std::string& property, double base) {
        auto it = deviation.find(clip + "/" + std::to_string(node) + "/" + property);
        return base + (it == deviation.end() ? 0.0 : 1.01 * it->second);
    };
    std::map<std::string, const json*> threeClips;
    for (const auto& c : three["clips"]) threeClips[c["name"].get<std::string>()] = &c;
    for (const auto& kc : kinema["clips"]) {
        const std::string clip = kc["name"].get<std::string>();
        if (!threeClips.count(clip)) {
            w.fail("clip " + clip + " missing in three.js");
            continue;
        }
        const json& tc = *threeClips[clip];
        if (tc["duration"] != kc["duration"])
            w.fail("clip " + clip + ": three.js's duration " + tc["duration"].dump() + ", the document's " + kc["duration"].dump());
        std::map<int, const json*> threeNodes;
        for (const auto& n : tc["nodes"]) threeNodes[n["index"].get<int>()] = &n;
        if (tc["nodes"].size() != kc["nodes"].size()) w.fail("clip " + clip + ": node count differs");
        for (const auto& kn : kc["nodes"]) {
            const int index = kn["index"].get<int>();
            if (!threeNodes.count(index)) {
                w.fail("clip " + clip + ": node " + std::to_string(index) + " missing in three.js");
                continue;
            }
            const json& tn = *threeNodes[index];
            const auto& times = kc["times"];
            for (std::size_t i = 0; i < times.size(); ++i) {
                const std::string at = "clip " + clip + ", node " + std::to_string(index) + ", t=" + exact(times[i].get<double>());
                auto unitsCheck = [&](const std::string& property, double k, double t) {
                    const double d = std::abs(k - t), tol = tolerance(clip, index, property, kUnits);
                    w.units = std::max(w.units, d);
                    w.excessUnits = std::max(w.excessUnits, d - (tol - kUnits));
                    ++w.compared;
                    if (!(d <= tol)) w.fail(at + ": " + property + " Kinema " + exact(k) + ", three.js " + exact(t) + " (tolerance " + exact(tol) + ")");
                };
                for (const char* key : {"translation", "scale"})
                    for (int c = 0; c < 3; ++c) unitsCheck(key, kn[key][i][c].get<double>(), tn[key][i][c].get<double>());
                const double a = angleDegrees(kn["rotation"][i], tn["rotation"][i]), tol = tolerance(clip, index, "rotation", kDegrees);
                w.degrees = std::max(w.degrees, a);
                w.excessDegrees = std::max(w.excessDegrees, a - (tol - kDegrees));
                ++w.compared;
                if (!(a <= tol)) w.fail(at + ": rotation " + kn["rotation"][i].dump() + " vs " + tn["rotation"][i].dump() + " (" + exact(a) + " deg)");
                if (kn.contains("weights") != tn.contains("weights")) {
                    w.fail(at + ": weights on one side only");
                } else if (kn.contains("weights")) {
                    if (kn["weights"][i].size() != tn["weights"][i].size()) w.fail(at + ": weight counts differ");
                    for (std::size_t k = 0; k < std::min(kn["weights"][i].size(), tn["weights"][i].size()); ++k)
                        unitsCheck("weights", kn["weights"][i][k].get<double>(), tn["weights"][i][k].get<double>());
                }
            }
            // Properties: Kinema's values come from the model (`kinema-cli sample` prints none).
            const auto kp = properties.find(clip + "/" + std::to_string(index));
            const bool threeHas = tn.contains("properties");
            if ((kp != properties.end()) != threeHas) {
                w.fail("clip " + clip + ", node " + std::to_string(index) + ": property tracks on one side only");
                continue;
            }
            if (!threeHas) continue;
            for (const auto& [path, values] : kp->second.items()) {
                if (!tn["properties"].contains(path)) {
                    w.fail("clip " + clip + ": no " + path + " in three.js");
                    continue;
                }
                for (std::size_t i = 0; i < times.size(); ++i) {
                    const double k = values[i].get<double>(), t = tn["properties"][path][i].get<double>();
                    const double d = std::abs(k - t), tol = tolerance(clip, index, path, kUnits);
                    w.property = std::max(w.property, d);
                    w.excessUnits = std::max(w.excessUnits, d - (tol - kUnits));
                    ++w.compared;
                    if (!(d <= tol))
                        w.fail("clip " + clip + ", node " + std::to_string(index) + ", t=" + exact(times[i].get<double>()) + ": " + path + " Kinema " +
                               exact(k) + ", three.js " + exact(t));
                }
            }
        }
    }
}

// Kinema's value of every property track at every time: "clip/node" -> {path: [v...]}.
std::map<std::string, json> kinemaProperties(const Document& doc, const json& kinemaSample)
{
    std::map<std::string, json> out;
    for (const auto& clipPtr : doc.clips) {
        const Clip& clip = *clipPtr;
        const ClipBinding binding = bindClip(*doc.scene, clip);
        json times;
        for (const auto& c : kinemaSample["clips"])
            if (c["name"] == clip.name) times = c["times"];
        for (const double t : times.get<std::vector<double>>()) {
            Pose pose = restPose(*doc.scene);
            applyClip(clip, binding, t, pose);
            for (std::size_t n = 0; n < pose.nodes.size(); ++n)
                for (const auto& [path, value] : pose.nodes[n].properties) out[clip.name + "/" + std::to_string(n)][path].push_back(value);
        }
    }
    return out;
}

std::string summary(const Worst& w)
{
    std::string s = "max " + exact(w.units) + " units, " + exact(w.degrees) + " deg, " + exact(w.property) + " in properties over " +
                    std::to_string(w.compared) + " values";
    for (const auto& f : w.failures) s += "\n  " + f;
    return s;
}

class ThreeJsonPlayback : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ThreeJsonPlayback, ThreeJsPlaysTheClipsAsKinemaShowsThem)
{
    const Case& c = allCases()[GetParam()];
    const Document doc = load(c.file);
    const std::string times = sampleTimes(doc);
    const json kinema = runJson(kinemaCli("sample " + shellQuote(c.file) + " --times " + times + " --json"));
    const std::map<std::string, json> properties = kinemaProperties(doc, kinema);
    const std::string info = writeFile(c.name + "-info.json", runJson(kinemaCli("info " + shellQuote(c.file) + " --json")).dump());
    const std::vector<std::string> modes = {"linear", "step", "linear --fps 12"};
    for (std::size_t m = 0; m < modes.size(); ++m) {
        const std::string& mode = modes[m];
        SCOPED_TRACE(mode);
        const std::string out = tempPath(c.name + "-mode" + std::to_string(m) + ".json");
        const json report = runJson(kinemaCli("export " + shellQuote(c.file) + " -o " + shellQuote(out) + " --format three-json --mode " + mode + " --json"));
        const std::string reportFile = writeFile(c.name + "-report.json", report.dump());
        const json three = runJson(nodeScript("sample_three_json.mjs", shellQuote(out) + " --scene " + shellQuote(info) + " --report " + shellQuote(reportFile) +
                                                                           " --times " + times));
        EXPECT_EQ(three["formatProblems"], json::array()) << "the file is not what AnimationClip.toJSON writes";

        // As `kinema-cli sample` shows the document, within the largest reported deviation...
        SampleTolerance global;
        global.units = kUnits + 1.01 * report["maxDeviation"].get<double>();
        global.degrees = kDegrees + 1.01 * report["maxDeviationDegrees"].get<double>();
        const SampleDiff d = compareSamples(kinema, three, global);
        EXPECT_GT(d.compared, 0u);
        EXPECT_TRUE(d.failures.empty()) << d.failures.front();
        // ...and track by track within the deviation reported for that track.
        Worst w;
        compareTracks(kinema, three, properties, report, w);
        EXPECT_GT(w.compared, 0u);
        EXPECT_TRUE(w.failures.empty()) << summary(w);
        std::printf("[ three-json ] %s --mode %s: three.js vs Kinema: %s; beyond the reported deviation: %.3g units, %.3g deg\n", c.name.c_str(),
                    mode.c_str(), summary(w).c_str(), w.excessUnits, w.excessDegrees);

        // In linear mode a step is two keys at one time: no ramps left, and a track of
        // steps and straight lines only is exact.
        if (mode == "linear")
            for (const auto& t : report["tracks"]) {
                for (const auto& note : t["notes"]) EXPECT_EQ(note.get<std::string>().find("ramp"), std::string::npos) << t.dump();
                if (t["clip"] == "steps" || (c.name == "demo" && t["property"] == "scale")) {
                    EXPECT_LE(t["deviation"].get<double>(), t["unit"] == "deg" ? 1e-4 : 1e-6) << t.dump();
                }
            }
    }
}

INSTANTIATE_TEST_SUITE_P(Documents, ThreeJsonPlayback, ::testing::Range<std::size_t>(0, 7),
                         [](const auto& param) { return allCases()[param.param].name; });

// The file itself: one clip object per document clip, in order, with the document's names
// and durations, distinct UUIDs and the track names and types the format needs.
TEST(ThreeJsonFile, DemoClipsTracksAndTypes)
{
    const std::string out = tempPath("demo-file.json");
    const json report = runJson(kinemaCli("export " + shellQuote(kDemo) + " -o " + shellQuote(out) + " --json"));
    EXPECT_EQ(report["format"], "three-json");  // chosen by the .json name
    std::ifstream in(out);
    const json clips = json::parse(in);
    ASSERT_TRUE(clips.is_array());
    ASSERT_EQ(clips.size(), 3u);
    const std::vector<std::pair<std::string, double>> expected = {{"nod", 2.0}, {"look_around", 3.0}, {"switch_on", 1.5}};
    std::set<std::string> uuids;
    std::map<std::string, std::string> types;
    for (std::size_t i = 0; i < clips.size(); ++i) {
        EXPECT_EQ(clips[i]["name"], expected[i].first);
        EXPECT_EQ(clips[i]["duration"].get<double>(), expected[i].second);
        EXPECT_EQ(clips[i]["blendMode"], 2500);
        EXPECT_EQ(clips[i]["userData"], "{}");
        uuids.insert(clips[i]["uuid"].get<std::string>());
        for (const auto& t : clips[i]["tracks"]) {
            types[t["name"].get<std::string>()] = t["type"].get<std::string>();
            EXPECT_FALSE(t.contains("interpolation")) << t["name"] << ": linear is toJSON's default and not written";
        }
    }
    EXPECT_EQ(uuids.size(), 3u);
    EXPECT_EQ(types["bulb.material.emissiveIntensity"], "number");
    EXPECT_EQ(types["bulb.scale"], "vector");
    EXPECT_EQ(types["lamp_base.position"], "vector");
    EXPECT_EQ(types["lower_arm.quaternion"], "quaternion");  // an Euler track
    EXPECT_EQ(types.count("lower_arm.rotation"), 0u);

    // Step mode: every track InterpolateDiscrete; the same clip exports to the same UUID.
    const std::string step = tempPath("demo-step.json");
    runJson(kinemaCli("export " + shellQuote(kDemo) + " -o " + shellQuote(step) + " --mode step --json"));
    std::ifstream stepIn(step);
    const json stepClips = json::parse(stepIn);
    for (const auto& clip : stepClips)
        for (const auto& t : clip["tracks"]) EXPECT_EQ(t["interpolation"], 2300) << t["name"];
    const std::string again = tempPath("demo-again.json");
    runJson(kinemaCli("export " + shellQuote(kDemo) + " -o " + shellQuote(again) + " --json"));
    std::ifstream againIn(again);
    EXPECT_EQ(json::parse(againIn), clips);
}

// Names: the generated document's nodes ("arm", "arm", "arm_1", "my node", "x.y", "")
// come out unique and sanitised, as the glTF export writes them.
TEST(ThreeJsonFile, NodeNamesAreTheGltfExportsNames)
{
    const std::string doc = writeFile("names.kinema", generatedDocument(1));
    const json report = runJson(kinemaCli("export " + shellQuote(doc) + " -o " + shellQuote(tempPath("names.json")) + " --json"));
    std::map<int, std::string> names;
    for (const auto& t : report["tracks"])
        if (!t["skipped"].get<bool>()) {
            const std::string track = t["trackName"].get<std::string>();
            names[t["node"].get<int>()] = track.substr(0, track.find('.'));
        }
    const std::map<int, std::string> expected = {{0, "root"}, {1, "arm"}, {2, "arm_2"}, {3, "arm_1"}, {4, "my_node"},
                                                 {5, "xy"},   {6, "face"}, {7, "lamp"}, {8, "node_1"}};
    EXPECT_EQ(names, expected);
}

class ThreeJsonBinding : public ::testing::TestWithParam<std::size_t> {};

// Every track finds, by name, the node it animates in the scene GLTFLoader loads from
// Kinema's glTF export of the same document.
TEST_P(ThreeJsonBinding, TracksBindToTheGltfExportsNodes)
{
    const Case& c = allCases()[GetParam()];
    const std::string glb = tempPath(c.name + "-bind.glb"), clips = tempPath(c.name + "-bind.json");
    runJson(kinemaCli("export " + shellQuote(c.file) + " -o " + shellQuote(glb) + " --json"));
    const json report = runJson(kinemaCli("export " + shellQuote(c.file) + " -o " + shellQuote(clips) + " --json"));
    const std::string reportFile = writeFile(c.name + "-bind-report.json", report.dump());
    const json bound = runJson(nodeScript("sample_three_json.mjs", shellQuote(clips) + " --gltf " + shellQuote(glb) + " --report " + shellQuote(reportFile)));
    EXPECT_GT(bound["checked"].get<int>(), 0);
    EXPECT_EQ(bound["mismatches"], json::array());
}

INSTANTIATE_TEST_SUITE_P(Documents, ThreeJsonBinding, ::testing::Range<std::size_t>(0, 7),
                         [](const auto& param) { return allCases()[param.param].name; });

}  // namespace
}  // namespace kinema::conformance
