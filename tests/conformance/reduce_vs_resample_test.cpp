// Issue 13's goal for keyframe reduction, against glTF-Transform's resample() (npm
// @gltf-transform/functions, pinned in package.json): on dense baked smooth motion,
// `kinema-cli reduce` keeps at most 1/5 of the keys resample() keeps at the same
// tolerance, and three.js (GLTFLoader + AnimationMixer) plays Kinema's file within that
// tolerance of the input, measured at every input key and 15 points inside each input
// interval (twice as densely as reduce measures itself). reduce_vs_resample.mjs runs
// resample() and does the measuring; the tolerance mapping is in docs/REDUCE.md.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "run_json.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;

const std::string kAssets = std::string(KINEMA_SHARED_DIR) + "/assets/";
// resample()'s default tolerance, a per-component bound on the values.
constexpr double kTolerance = 1e-4;
// Float32 storage in glTF and the mixer's float math, on top of the tolerance.
constexpr double kFloatUnits = 2e-6, kFloatDegrees = 2e-4;

std::string temp(const std::string& name)
{
    return ::testing::TempDir() + "/reduce-vs-resample-" + std::to_string(::getpid()) + "-" + name;
}

// The rotation whose quaternions are e apart: |q1 - q2| = 2 sin(angle / 4) for unit
// quaternions on one hemisphere, so an angle of 4 asin(e / 2) bounds every component
// difference by e, resample()'s own test.
double rotationToleranceDeg(double e)
{
    return 4 * std::asin(e / 2) * 180 / std::numbers::pi;
}

struct Compared {
    json kinema, resample, input;
};

Compared reduceBoth(const std::string& input, const std::string& name)
{
    const std::string reduced = temp(name + "-kinema.glb");
    char tolerances[200];
    std::snprintf(tolerances, sizeof tolerances, " --position-tolerance %.17g --scale-tolerance %.17g --weight-tolerance %.17g --rotation-tolerance-deg %.17g",
                  kTolerance, kTolerance, kTolerance, rotationToleranceDeg(kTolerance));
    runJson(kinemaCli("reduce " + shellQuote(input) + " -o " + shellQuote(reduced) + tolerances + " --json"));
    const json m = runJson(nodeScript("reduce_vs_resample.mjs",
                                      "compare " + shellQuote(input) + " --kinema " + shellQuote(reduced) + " --tolerance 1e-4 --inside 15"));
    return {m["kinema"], m["resample"], m["input"]};
}

void expectTheGoal(const Compared& c)
{
    const std::size_t kinema = c.kinema["keys"], resampled = c.resample["keys"], input = c.input["keys"];
    EXPECT_LT(resampled, input) << "resample() removed nothing: the comparison would say nothing";
    EXPECT_LE(kinema * 5, resampled) << "Kinema keeps " << kinema << " keys, resample() " << resampled << " of " << input;
    EXPECT_LE(c.kinema["position"].get<double>(), kTolerance + kFloatUnits) << c.kinema.dump();
    EXPECT_LE(c.kinema["scale"].get<double>(), kTolerance + kFloatUnits) << c.kinema.dump();
    EXPECT_LE(c.kinema["weights"].get<double>(), kTolerance + kFloatUnits) << c.kinema.dump();
    EXPECT_LE(c.kinema["rotationDeg"].get<double>(), rotationToleranceDeg(kTolerance) + kFloatDegrees) << c.kinema.dump();
    // resample()'s own measure, the largest quaternion component difference.
    EXPECT_LE(c.kinema["quatComponent"].get<double>(), kTolerance + kFloatUnits) << c.kinema.dump();
}

TEST(ReduceVsResample, MappedToleranceBoundsEveryQuaternionComponent)
{
    // A rotation of 4 asin(e / 2) about x: q = (sin(a/2), 0, 0, cos(a/2)) against identity,
    // |q - 1| = 2 sin(a/4) = e by the half-angle identity 2 - 2 cos(a/2) = 4 sin^2(a/4).
    const double a = rotationToleranceDeg(kTolerance) * std::numbers::pi / 180;
    const double dx = std::sin(a / 2), dw = 1 - std::cos(a / 2);
    EXPECT_NEAR(std::hypot(dx, dw), kTolerance, 1e-15);
    EXPECT_NEAR(rotationToleranceDeg(kTolerance), 0.0114591559, 1e-9);  // 2e-4 rad, by hand
}

TEST(ReduceVsResample, DenseSmoothMotionAtAFifthOfResampleKeysWithinTheTolerance)
{
    // Written by reduce_vs_resample.mjs from closed-form motion, not by Kinema.
    const std::string input = temp("dense60.glb");
    runJson(nodeScript("reduce_vs_resample.mjs", "generate " + shellQuote(input)));
    const Compared c = reduceBoth(input, "dense60");
    EXPECT_EQ(c.input["keys"], 12 * 361);
    expectTheGoal(c);
    // The measuring sees an overshoot where there is one: resample() checks each removed
    // key only against the line to the next input key, so its errors add up.
    EXPECT_GT(c.resample["position"].get<double>(), kTolerance * 2) << c.resample.dump();
}

TEST(ReduceVsResample, BlenderSampledRotationAtAFifthOfResampleKeysWithinTheTolerance)
{
    // Blender 3.4's sampled export (60 samples a second) of an eased rotation about x.
    const Compared c = reduceBoth(kAssets + "blender-io-scenes/01_cs_rotate__default.glb", "cs_rotate");
    expectTheGoal(c);
}

TEST(ReduceVsResample, KeyLowerBoundFindsACornerPastEightTolerances)
{
    // By hand: the measured times over a corner are its key, its neighbours and the two
    // midpoints, h = 0.125 s apart; the corner stands c = h |slope change| from the chord.
    // The fourth difference of the LINEAR playback there is 2h |slope change| = 2c, so its
    // fourth divided difference is 2c / (4! h^4) = c / (12 h^4), while e' times the sum of
    // the reciprocal weights is e' (1/24 + 1/6 + 1/4 + 1/6 + 1/24) / h^4 = (2/3) e' / h^4:
    // a key is needed where c > 8 e', with e' = 1e-4 + 2e-6 (the float32 slack). Two such
    // corners need two keys; below 8 e' one key may do.
    const double threshold = 8 * (kTolerance + kFloatUnits);
    for (const auto& [corner, keys] : std::vector<std::pair<double, int>>{{1.05 * threshold, 2}, {0.95 * threshold, 1}}) {
        const std::string file = temp("corners.glb");
        char c[40];
        std::snprintf(c, sizeof c, "%.17g", corner);
        runJson(nodeScript("reduce_vs_resample.mjs", "corners " + shellQuote(file) + " " + c));
        const json bound = runJson(nodeScript("reduce_vs_resample.mjs", "lower-bound " + shellQuote(file) + " --tolerance 1e-4 --inside 15"));
        EXPECT_EQ(bound["keyLowerBound"].get<int>(), keys) << "corner " << corner;
    }
}

TEST(ReduceVsResample, TheTwentyFourFpsBlenderBakesCannotBeReducedToAFifthOfResample)
{
    // Blender 3.4's sampled exports at 24 samples a second: eased moves of 1 to 4 units over
    // 10 frames, so the LINEAR playback has a corner at nearly every key. keyLowerBound
    // (lib/reduce_compare.mjs) proves how many keys ANY file that holds the tolerance at
    // the measured times must keep; it is more than 1/5 of what resample() keeps, so the
    // goal's 1/5 cannot be reached here by any reducer (docs/REDUCE.md). Kinema keeps at
    // most what resample() keeps, within the tolerance, and never fewer than the bound
    // (fewer would make the bound wrong).
    for (const char* name : {"00_looping_animation", "12_anim_range_not_sampled", "30_baking_animation", "31_interpolation_sampled"}) {
        SCOPED_TRACE(name);
        const Compared c = reduceBoth(kAssets + "blender-io-scenes/" + name + "__default.glb", name);
        const std::size_t bound = c.input["keyLowerBound"], kinema = c.kinema["keys"], resampled = c.resample["keys"];
        EXPECT_GT(bound * 5, resampled) << c.input.dump();
        EXPECT_GE(kinema, bound);
        if (c.resample["held"].get<bool>()) {
            EXPECT_GE(resampled, bound);
        }
        EXPECT_LE(kinema, resampled);
        EXPECT_LE(c.kinema["position"].get<double>(), kTolerance + kFloatUnits) << c.kinema.dump();
        EXPECT_LE(c.kinema["scale"].get<double>(), kTolerance + kFloatUnits) << c.kinema.dump();
        EXPECT_LE(c.kinema["weights"].get<double>(), kTolerance + kFloatUnits) << c.kinema.dump();
        EXPECT_LE(c.kinema["rotationDeg"].get<double>(), rotationToleranceDeg(kTolerance) + kFloatDegrees) << c.kinema.dump();
    }
}

}  // namespace
}  // namespace kinema::conformance
