// Rotation repair against three.js r187 (GLTFLoader + AnimationMixer, sample_gltf.mjs):
// after `kinema-cli fix`, three.js plays the exported file as intended. The intended
// motion comes from a formula written here (a 720-degree spin), from the curve before it
// was broken (a Blender-style sign-canonicalised CUBICSPLINE file), or from three.js
// playing the input (clean files and harmless LINEAR sign flips).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "io/kinema_file.h"
#include "model/quat_curve.h"
#include "model/rotation.h"
#include "model/tangents.h"
#include "model/track.h"
#include "cubic_rotation_gltf.h"
#include "run_command.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
const std::string kAssets = std::string(KINEMA_SHARED_DIR) + "/assets/";

std::string temp(const std::string& name) { return testTemp("repair-conf", name); }

json three(const std::string& file, const std::string& timing) { return runJson(nodeScript("sample_gltf.mjs", shellQuote(file) + " " + timing)); }

Quat quatOf(const json& q) { return {q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>()}; }

// Angle in degrees between two rotations, from the chord (q and -q agree).
double degreesBetween(const Quat& a, const Quat& b)
{
    const Quat na = normalize(a), nb = normalize(b);
    const Quat d = dot(na, nb) < 0 ? na + nb : na + -nb;
    return 4 * std::asin(std::min(1.0, norm(d) / 2)) * 180 / kPi;
}

Quat aboutZ(double angle) { return {0, 0, std::sin(angle / 2), std::cos(angle / 2)}; }

Document oneNode(Track track)
{
    Document doc;
    Scene scene;
    Node node;
    node.id = 1;
    node.name = "spinner";
    scene.nodes.push_back(node);
    doc.scene = std::move(scene);
    Clip clip;
    clip.name = "spin";
    clip.tracks.push_back(std::move(track));
    clip.duration = lastKeyTime(clip);
    doc.clips.push_back(std::move(clip));
    return doc;
}

TEST(RepairConformance, Euler720DegreeSpinInTwoCubicKeysPlaysAsTwoTurnsAfterFix)
{
    // z(t) = 4 pi (3 s^2 - 2 s^3), s = t / 2: auto-clamped end keys are flat.
    Track track = makeTrack(1, TrackKind::EulerRotation);
    Curve z;
    Key a, b;
    a.time = 0;
    a.value = 0;
    b.time = 2;
    b.value = 4 * kPi;
    z.keys = {a, b};
    updateTangents(z);
    track.curves[2] = std::move(z);
    const std::string source = temp("spin.kinema"), fixed = temp("spin-fixed.kinema"), out = temp("spin-fixed.glb");
    saveKinema(oneNode(std::move(track)), source);

    const json before = runJson(kinemaCli("diagnose " + shellQuote(source) + " --json"));
    ASSERT_EQ(before["findings"].size(), 1u) << before.dump(1);
    EXPECT_EQ(before["findings"][0]["kind"], "rotation-gap");
    const json report = runJson(kinemaCli("fix " + shellQuote(source) + " -o " + shellQuote(fixed) + " --json"));
    ASSERT_EQ(report["changes"].size(), 1u);
    EXPECT_EQ(report["changes"][0]["operation"], "densify");
    EXPECT_TRUE(report["findingsAfter"].empty()) << report.dump(1);
    runJson(kinemaCli("export " + shellQuote(fixed) + " -o " + shellQuote(out) + " --json"));

    const int n = 241;
    const json played = three(out, "--times " + timesList(0, 2, n));
    ASSERT_EQ(played["clips"].size(), 1u);
    const auto& rotations = played["clips"][0]["nodes"][0]["rotation"];
    ASSERT_EQ(rotations.size(), static_cast<std::size_t>(n));
    double worst = 0, turned = 0, previous = 0;
    for (int i = 0; i < n; ++i) {
        const double t = 2.0 * i / (n - 1), s = t / 2;
        const Quat q = quatOf(rotations[static_cast<std::size_t>(i)]);
        worst = std::max(worst, degreesBetween(q, aboutZ(4 * kPi * (3 * s * s - 2 * s * s * s))));
        // Unwrapped angle about Z: each step is the short way between samples (< 10 degrees here).
        const double angle = 2 * std::atan2(q.z, q.w);
        if (i > 0) turned += std::remainder(angle - previous, 2 * kPi);
        previous = angle;
    }
    std::printf("[ spin ] three.js vs 4 pi (3 s^2 - 2 s^3) at %d times: %.3g deg; turned %.6f deg\n", n, worst, turned * 180 / kPi);
    EXPECT_LT(worst, 0.01);
    EXPECT_NEAR(turned * 180 / kPi, 720, 0.01);
}

// --- a Blender-style CUBICSPLINE file whose keys were sign-canonicalised (w >= 0) ---

// A turn about Z of pi per second over 2 s, keyed every half second with the exact
// tangents q'(t) = pi/2 (0, 0, cos(theta/2), -sin(theta/2)); unplayed end tangents zero.
QuatCurve intendedTurn()
{
    QuatCurve c;
    c.interpolation = Interpolation::Cubic;
    for (int i = 0; i <= 4; ++i) {
        const double t = 0.5 * i, th = kPi * t;
        const Quat d{0, 0, kPi / 2 * std::cos(th / 2), -kPi / 2 * std::sin(th / 2)};
        c.keys.push_back({t, aboutZ(th), i == 0 ? Quat{0, 0, 0, 0} : d, i == 4 ? Quat{0, 0, 0, 0} : d});
    }
    return c;
}

const CubicRotationNames kSpinner{"spinner", "spin", "Blender-style test file (keys sign-canonicalised without their tangents)"};

struct Playback {
    double worstDegrees = 0;  // against the intended curve
    double fastest = 0;       // largest angular speed between samples, rad/s
};

Playback judge(const json& played, const QuatCurve& intended, double t0, double t1, int n)
{
    Playback p;
    const auto& rotations = played["clips"][0]["nodes"][0]["rotation"];
    Quat previous;
    for (int i = 0; i < n; ++i) {
        const double t = t0 + (t1 - t0) * i / (n - 1);
        const Quat q = quatOf(rotations[static_cast<std::size_t>(i)]);
        p.worstDegrees = std::max(p.worstDegrees, degreesBetween(q, evaluate(intended, t)));
        if (i > 0) p.fastest = std::max(p.fastest, degreesBetween(previous, q) * kPi / 180 / ((t1 - t0) / (n - 1)));
        previous = q;
    }
    return p;
}

TEST(RepairConformance, SignCanonicalisedCubicFilePlaysSmoothlyAfterFix)
{
    const QuatCurve intended = intendedTurn();
    QuatCurve broken = intended;
    for (QuatKey& k : broken.keys)
        if (k.value.w < 0) k.value = -k.value;  // 270 and 360 degrees; tangents left as they were
    const std::string source = temp("canonical.gltf"), out = temp("canonical-fixed.glb");
    writeCubicRotationGltf(broken, source, kSpinner);
    const int n = 401;
    const std::string timing = "--times " + timesList(0, 2, n);

    // three.js plays the broken file through a swing (this is what the fix is for).
    const Playback bad = judge(three(source, timing), intended, 0, 2, n);
    std::printf("[ canonicalised ] before fix: %.3g deg from the intended turn, fastest %.3g rad/s\n", bad.worstDegrees, bad.fastest);
    EXPECT_GT(bad.worstDegrees, 10);

    const json diagnosed = runJson(kinemaCli("diagnose " + shellQuote(source) + " --json"));
    std::set<std::string> kinds;
    for (const auto& f : diagnosed["findings"]) kinds.insert(f["kind"]);
    EXPECT_TRUE(kinds.count("quaternion-sign-flip") && kinds.count("cubic-norm-dip")) << diagnosed.dump(1);

    const json report = runJson(kinemaCli("fix " + shellQuote(source) + " -o " + shellQuote(out) + " --json"));
    EXPECT_TRUE(report["findingsAfter"].empty()) << report.dump(1);
    EXPECT_TRUE(runJson(kinemaCli("diagnose " + shellQuote(out) + " --json"))["findings"].empty());  // no norm dip left
    const Playback good = judge(three(out, timing), intended, 0, 2, n);
    std::printf("[ canonicalised ] after fix: %.3g deg from the intended turn, fastest %.4g rad/s (intended pi)\n", good.worstDegrees,
                good.fastest);
    // The intended curve (Kinema's evaluation of it is three.js's, conformance_gltf_interpolant_test),
    // through float32 keys.
    EXPECT_LT(good.worstDegrees, 1e-3);
    EXPECT_LT(good.fastest, 1.1 * kPi);
}

// --- files fix must not change (or changes harmlessly): three.js plays output as input ---

void expectSamePlayback(const std::string& input, const std::string& args, double degrees)
{
    const std::string out = temp("fixed.glb");
    runJson(kinemaCli("fix " + shellQuote(input) + " -o " + shellQuote(out) + args + " --json"));
    const json a = three(input, "--n 301"), b = three(out, "--n 301");
    SampleTolerance tol;
    tol.units = 0;
    tol.degrees = degrees;
    const SampleDiff d = compareSamples(a, b, tol);
    EXPECT_GT(d.compared, 0u) << input;
    EXPECT_TRUE(d.failures.empty()) << input << ": " << (d.failures.empty() ? "" : d.failures[0]);
    std::printf("[ same playback ] %s: %zu compared, %.3g units, %.3g deg\n", input.c_str(), d.compared, d.units, d.degrees);
}

TEST(RepairConformance, CleanFilesPlayExactlyAsBeforeAfterFix)
{
    for (const char* file : {"khronos-samples/AnimatedMorphCube.glb", "khronos-samples/rigged_figure.glb",
                             "blender-io-scenes/31_interpolation_sampled__nosampling.glb", "assimp/animation_interpolation_cubic.gltf"}) {
        ASSERT_TRUE(runJson(kinemaCli("diagnose " + shellQuote(kAssets + file) + " --json"))["findings"].empty()) << file;
        expectSamePlayback(kAssets + file, "", 0);
    }
}

TEST(RepairConformance, LinearSignFlipsAndHalfTurnsPlayAsBeforeAfterFix)
{
    // three.js's slerp is blind to the sign and densify adds slerp points: only float32
    // rounding of the added keys separates the two.
    for (const char* file : {"khronos-samples/AnimatedTriangle.gltf", "blender-io-roundtrip/03_animated_cube/03_animated_cube.gltf",
                             "khronos-samples/BoxAnimated.glb"})
        expectSamePlayback(kAssets + file, "", 1e-4);
}

}  // namespace
}  // namespace kinema::conformance
