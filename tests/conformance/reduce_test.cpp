// Keyframe reduction as three.js plays it (GLTFLoader + AnimationMixer, sample_gltf.mjs):
// `kinema-cli reduce` writes a glTF whose playback stays within the tolerance of the
// input's, sampled at 240 Hz (denser than any input's keys and than the fit's own
// measuring), on dense generated motion and on Blender's sampled exports.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cmath>
#include <string>

#include "io/kinema_file.h"
#include "model/rotation.h"
#include "model/track.h"
#include "run_json.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;

const std::string kAssets = std::string(KINEMA_SHARED_DIR) + "/assets/";
// Float32 storage in glTF and the mixer's float math, on top of the tolerance.
constexpr double kFloatUnits = 2e-6, kFloatDegrees = 2e-4;

std::string temp(const std::string& name)
{
    return ::testing::TempDir() + "/reduce-conf-" + std::to_string(::getpid()) + "-" + name;
}

std::string timesList(double t1, double rate)
{
    std::string s;
    const int n = static_cast<int>(t1 * rate);
    for (int i = 0; i <= n; ++i) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.17g", i / rate);
        s += (i ? "," : "") + std::string(buffer);
    }
    return s;
}

// 4 nodes, 6 s of smooth motion baked at 60 fps as LINEAR keys; scale never moves.
Document denseMotion()
{
    Document doc;
    Scene scene;
    for (NodeId n = 1; n <= 4; ++n) {
        Node node;
        node.id = n;
        node.name = "joint" + std::to_string(n);
        node.parent = n == 1 ? kNoNode : n - 1;
        scene.nodes.push_back(node);
    }
    doc.scene = std::move(scene);
    Clip clip;
    clip.name = "take";
    clip.duration = 6;
    for (NodeId n = 1; n <= 4; ++n) {
        const double f = 0.3 + 0.2 * n;
        Track move = makeTrack(n, TrackKind::Translation);
        Track turn = makeTrack(n, TrackKind::QuatRotation);
        Track size = makeTrack(n, TrackKind::Scale);
        QuatCurve q;
        q.interpolation = Interpolation::Linear;
        for (int i = 0; i <= 360; ++i) {
            const double t = i / 60.0;
            const double v[3] = {std::sin(f * t), 0.5 * std::cos(1.7 * f * t), 0.2 * t};
            for (int c = 0; c < 3; ++c) {
                Curve curve = *move.curves[static_cast<std::size_t>(c)];
                Key k;
                k.time = t;
                k.value = v[c];
                k.interpolation = Interpolation::Linear;
                curve.keys.push_back(k);
                move.curves[static_cast<std::size_t>(c)] = std::move(curve);
                Curve s = *size.curves[static_cast<std::size_t>(c)];
                k.value = 1;
                s.keys.push_back(k);
                size.curves[static_cast<std::size_t>(c)] = std::move(s);
            }
            q.keys.push_back({t, quatFromEuler({0.4 * std::sin(f * t), 0.8 * std::sin(0.5 * t), 0.1}, EulerOrder::XYZ), {0, 0, 0, 0}, {0, 0, 0, 0}});
        }
        turn.rotation = q;
        clip.tracks.emplace_back(move);
        clip.tracks.emplace_back(turn);
        clip.tracks.emplace_back(size);
    }
    doc.clips.emplace_back(std::move(clip));
    return doc;
}

void expectWithinTolerance(const json& before, const json& after, const json& report, const std::string& what)
{
    SampleTolerance tol;
    tol.units = 1e-4 + kFloatUnits;
    tol.degrees = 0.01 + kFloatDegrees;
    const SampleDiff d = compareSamples(before, after, tol);
    EXPECT_GT(d.compared, 0u);
    EXPECT_TRUE(d.failures.empty()) << what << ": three.js playing the reduced file departs by " << d.units << " units, " << d.degrees
                                    << " deg; first: " << (d.failures.empty() ? "" : d.failures[0]);
    for (const auto& t : report["tracks"]) EXPECT_LE(t["largestError"].get<double>(), t["tolerance"].get<double>()) << t.dump();
}

TEST(ReduceConformance, DenseSmoothMotionKeepsUnderAFifthOfItsKeysAsThreeJsPlaysIt)
{
    const std::string source = temp("dense.kinema"), out = temp("dense-reduced.glb");
    saveKinema(denseMotion(), source);
    const json report = runJson(kinemaCli("reduce " + shellQuote(source) + " -o " + shellQuote(out) + " --json"));
    const std::size_t before = report["keysBefore"], after = report["keysAfter"];
    EXPECT_EQ(before, 12u * 361u);
    EXPECT_LT(after * 5, before) << after << " of " << before;
    const std::string times = timesList(6, 240);
    const json kinema = runJson(kinemaCli("sample " + shellQuote(source) + " --times " + times + " --json"));
    const json three = runJson(nodeScript("sample_gltf.mjs", shellQuote(out) + " --times " + times));
    expectWithinTolerance(kinema, three, report, "dense motion");
    const json validation = runJson(nodeScript("validate.mjs", shellQuote(out)));
    EXPECT_EQ(validation["numErrors"], 0) << validation.dump(1);
}

class ReduceBlenderExport : public ::testing::TestWithParam<const char*> {};

TEST_P(ReduceBlenderExport, ThreeJsPlaysTheReducedFileWithinTheTolerance)
{
    const std::string file = kAssets + "blender-io-scenes/" + GetParam();
    for (const char* mode : {"cubic", "linear"}) {
        SCOPED_TRACE(mode);
        const std::string out = temp(std::string(mode) + "-" + GetParam());
        const json report = runJson(kinemaCli("reduce " + shellQuote(file) + " -o " + shellQuote(out) + " --mode " + mode + " --json"));
        EXPECT_LE(report["keysAfter"].get<std::size_t>(), report["keysBefore"].get<std::size_t>());
        const json info = runJson(kinemaCli("info " + shellQuote(file) + " --json"));
        double duration = 0;
        for (const auto& c : info["clips"]) duration = std::max(duration, c["duration"].get<double>());
        const std::string times = timesList(duration, 240);
        const json three = runJson(nodeScript("sample_gltf.mjs", shellQuote(file) + " --times " + times));
        const json reduced = runJson(nodeScript("sample_gltf.mjs", shellQuote(out) + " --times " + times));
        expectWithinTolerance(three, reduced, report, std::string(GetParam()) + " " + mode);
    }
}

INSTANTIATE_TEST_SUITE_P(SampledExports, ReduceBlenderExport,
                         ::testing::Values("00_looping_animation__default.glb", "01_cs_rotate__default.glb",
                                           "30_baking_animation__default.glb", "31_interpolation_sampled__default.glb"),
                         [](const auto& param) {
                             const std::string name = param.param;
                             return name.substr(3, name.find("__") - 3);  // "looping_animation"
                         });

}  // namespace
}  // namespace kinema::conformance
