// Cubic export never changes the motion unasked (issue 14): a CUBICSPLINE file whose
// consecutive quaternion keys lie on opposite hemispheres is played by three.js r187
// (GLTFLoader + AnimationMixer, sample_gltf.mjs) the same from the export as from the
// source, and as Kinema evaluates the source. The export warns, naming the repair, and
// `export --repair` plays the repaired motion.
//
// shared/assets holds no CUBICSPLINE file with a sign flip between keys (every Blender
// CUBICSPLINE rotation there has non-negative dot products; the flips are all LINEAR), so
// the inputs are made from one: the keys of Blender 3.4's export of 01_cs_rotate
// (blender-io-scenes/01_cs_rotate__nosampling.glb, read through Kinema's importer) with
// the middle key stored negated, as an exporter that canonicalises signs per key writes it;
// and a Blender-style turn of pi per second whose keys with w < 0 were negated without
// their tangents.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cmath>
#include <fstream>

#include "io/gltf_import.h"
#include "model/quat_curve.h"
#include "cubic_rotation_gltf.h"
#include "run_command.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
const std::string kAssets = std::string(KINEMA_SHARED_DIR) + "/assets/";

std::string temp(const std::string& name) { return testTemp("cubic-exact", name); }

void writeCubicRotation(const QuatCurve& curve, const std::string& path) { writeCubicRotationGltf(curve, path, {"Cube", "CubeAction", ""}); }

// Blender 3.4's 01_cs_rotate keys (identity, 90 degrees about X, identity; zero tangents),
// the middle one negated.
QuatCurve blenderRotateWithFlip()
{
    const GltfImport real = importGltf(kAssets + "blender-io-scenes/01_cs_rotate__nosampling.glb");
    QuatCurve curve = *real.doc.clips.at(0)->tracks.at(0)->rotation;
    EXPECT_EQ(curve.interpolation, Interpolation::Cubic);
    EXPECT_EQ(curve.keys.size(), 3u);
    QuatKey& middle = curve.keys.at(1);
    EXPECT_GT(dot(curve.keys[0].value, middle.value), 0.5);  // as Blender wrote it: no flip
    middle.value = -middle.value;
    middle.inTangent = -middle.inTangent;
    middle.outTangent = -middle.outTangent;
    return curve;
}

// A turn about Z of pi per second over 2 s, keyed every half second with the exact
// tangents; with `canonicalise`, the keys with w < 0 (270 and 360 degrees) negated, their
// tangents left.
QuatCurve turn(bool canonicalise)
{
    QuatCurve c;
    c.interpolation = Interpolation::Cubic;
    for (int i = 0; i <= 4; ++i) {
        const double t = 0.5 * i, th = kPi * t;
        const Quat d{0, 0, kPi / 2 * std::cos(th / 2), -kPi / 2 * std::sin(th / 2)};
        Quat q{0, 0, std::sin(th / 2), std::cos(th / 2)};
        if (canonicalise && q.w < 0) q = -q;
        c.keys.push_back({t, q, i == 0 ? Quat{0, 0, 0, 0} : d, i == 4 ? Quat{0, 0, 0, 0} : d});
    }
    return c;
}

struct Exactness {
    SampleDiff exportVsSource;  // three.js playing the export vs three.js playing the source
    SampleDiff exportVsKinema;  // three.js playing the export vs Kinema's evaluation of the source
    json report;
};

Exactness exportAndPlay(const std::string& source, const std::string& extra, double t1)
{
    const std::string out = temp("export.glb");
    Exactness e;
    e.report = runJson(kinemaCli("export " + shellQuote(source) + " -o " + shellQuote(out) + " --mode cubic --json" + extra));
    const std::string timing = "--times " + timesList(0, t1, 401);
    const json threeSource = runJson(nodeScript("sample_gltf.mjs", shellQuote(source) + " " + timing));
    const json threeExport = runJson(nodeScript("sample_gltf.mjs", shellQuote(out) + " " + timing));
    const json kinemaSource = runJson(kinemaCli("sample " + shellQuote(source) + " " + timing + " --json"));
    SampleTolerance tol;
    tol.degrees = 1e-3;
    e.exportVsSource = compareSamples(threeSource, threeExport, tol);
    e.exportVsKinema = compareSamples(kinemaSource, threeExport, tol);
    return e;
}

void expectExact(const Exactness& e, const std::string& what)
{
    std::printf("[ cubic exact ] %s: three.js export vs source %.3g deg, vs Kinema %.3g deg (%zu values)\n", what.c_str(),
                e.exportVsSource.degrees, e.exportVsKinema.degrees, e.exportVsSource.compared);
    EXPECT_GT(e.exportVsSource.compared, 400u);
    EXPECT_TRUE(e.exportVsSource.failures.empty()) << what << ": " << e.exportVsSource.failures.at(0);
    EXPECT_TRUE(e.exportVsKinema.failures.empty()) << what << ": " << e.exportVsKinema.failures.at(0);
    ASSERT_EQ(e.report["tracks"].size(), 1u);
    const json& track = e.report["tracks"][0];
    EXPECT_EQ(track["interpolation"], "CUBICSPLINE");
    EXPECT_LE(track["deviation"].get<double>(), 1e-4) << track.dump();
    for (const auto& note : track["notes"]) EXPECT_EQ(note.get<std::string>().find("negated"), std::string::npos) << note;
}

bool anyWarningHas(const json& report, const std::string& text)
{
    for (const auto& w : report["warnings"])
        if (w.get<std::string>().find(text) != std::string::npos) return true;
    return false;
}

TEST(CubicExport, BlenderCubicKeysWithASignFlipPlayInThreeJsExactlyAsTheSource)
{
    const std::string source = temp("cs_rotate_flipped.gltf");
    writeCubicRotation(blenderRotateWithFlip(), source);
    const Exactness e = exportAndPlay(source, "", 2);
    expectExact(e, "01_cs_rotate, middle key negated");
    EXPECT_TRUE(anyWarningHas(e.report, "clip \"CubeAction\", node 0 \"Cube\", track 0 (rotation): quaternion-sign-flip at keys 1, 2 (1 s, 2 s)"))
        << e.report["warnings"].dump(1);
    EXPECT_TRUE(anyWarningHas(e.report, "repair: kinema-cli fix --only hemisphere (or kinema-cli export --repair)")) << e.report["warnings"].dump(1);
}

TEST(CubicExport, SignCanonicalisedTurnPlaysInThreeJsExactlyAsTheSourceAndRepairOnlyWhenAsked)
{
    const std::string source = temp("canonical.gltf");
    writeCubicRotation(turn(true), source);
    const Exactness e = exportAndPlay(source, "", 2);
    expectExact(e, "canonicalised turn");
    EXPECT_TRUE(anyWarningHas(e.report, "quaternion-sign-flip at key 3 (1.5 s)")) << e.report["warnings"].dump(1);
    EXPECT_TRUE(anyWarningHas(e.report, "cubic-norm-dip")) << e.report["warnings"].dump(1);

    // --repair: the hemisphere repair runs first, is reported, and three.js then plays the
    // intended turn (pi per second about Z), not the source's swing.
    const std::string out = temp("repaired.glb");
    const json repaired = runJson(kinemaCli("export " + shellQuote(source) + " -o " + shellQuote(out) + " --repair --json"));
    ASSERT_EQ(repaired["repair"]["changes"].size(), 1u) << repaired.dump(1);
    EXPECT_EQ(repaired["repair"]["changes"][0]["operation"], "hemisphere");
    EXPECT_TRUE(repaired["repair"]["findingsAfter"].empty());
    EXPECT_TRUE(repaired["warnings"].empty()) << repaired["warnings"].dump(1);
    // The turn before its keys were canonicalised, played by three.js from a file of its own.
    const std::string intended = temp("intended.gltf");
    writeCubicRotation(turn(false), intended);
    const std::string timing = "--times " + timesList(0, 2, 401);
    SampleTolerance tol;
    tol.degrees = 1e-3;
    const SampleDiff d = compareSamples(runJson(nodeScript("sample_gltf.mjs", shellQuote(intended) + " " + timing)),
                                        runJson(nodeScript("sample_gltf.mjs", shellQuote(out) + " " + timing)), tol);
    std::printf("[ cubic exact ] --repair: %.3g deg from the intended turn (%zu values)\n", d.degrees, d.compared);
    EXPECT_GT(d.compared, 400u);
    EXPECT_TRUE(d.failures.empty()) << d.failures.at(0);
}

}  // namespace
}  // namespace kinema::conformance
