// kinema::slerpFlat against three.js r187's Quaternion.slerpFlat on Float64Array buffers,
// over all its paths: different quaternions on the slerp branch, shortest path through a
// negative dot, the lerp-and-normalise branch (dot >= 0.9995), identical inputs (returned
// unchanged), and the end points t = 0 and t = 1; and the mixer's own slerp (graph/mix_slerp.h)
// on the same paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "graph/mix_slerp.h"
#include "model/rotation.h"
#include "tests/conformance/diff_tracker.h"
#include "tests/conformance/json_io.h"
#include "tests/conformance/node_runner.h"
#include "tests/conformance/random_inputs.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;
constexpr double kPi = std::numbers::pi;
constexpr double kTolerance = 1e-12;
constexpr double kLerpThreshold = 0.9995;  // slerpFlat lerps when |dot| >= this

struct SlerpCase {
    Quat a, b;
    double t;
};

std::vector<SlerpCase> slerpCases()
{
    Rng rng(0x6b696e656d61'10);
    std::vector<SlerpCase> cases;
    auto t01 = [&] { return uniform(rng, 0, 1); };
    // Generic pairs: either sign of dot, half of them rounded to float32 like keyframes.
    for (int i = 0; i < 400; ++i) {
        const Quat a = randomUnitQuat(rng), b = randomUnitQuat(rng);
        cases.push_back(i % 2 == 0 ? SlerpCase{a, b, t01()} : SlerpCase{f32(a), f32(b), t01()});
    }
    // Negative dot: b is a rotation of up to 170 degrees away from a, stored negated, so
    // only the shortest path (negate b) gives the right answer.
    for (int i = 0; i < 200; ++i) {
        const Quat a = randomUnitQuat(rng);
        const Quat b = -multiply(a, randomRotationBy(rng, uniform(rng, 0.01, 170.0 * kPi / 180)));
        cases.push_back({a, b, t01()});
    }
    // Near-parallel (|dot| >= 0.9995, the lerp branch): angles between the quaternions of
    // 1e-9 .. ~0.06 rad, i.e. up to just past cos(angle/2) = 0.9995 (angle 0.0632).
    for (int i = 0; i < 250; ++i) {
        const Quat a = randomUnitQuat(rng);
        Quat b = multiply(a, randomRotationBy(rng, logUniform(rng, -9, std::log10(0.07))));
        if (coin(rng)) b = -b;
        cases.push_back(i % 3 == 0 ? SlerpCase{f32(a), f32(b), t01()} : SlerpCase{a, b, t01()});
    }
    // Identical quaternions (returned unchanged) and exact opposites (same rotation).
    for (int i = 0; i < 100; ++i) {
        const Quat a = i % 2 == 0 ? randomUnitQuat(rng) : f32(randomUnitQuat(rng));
        cases.push_back({a, a, t01()});
        cases.push_back({a, -a, t01()});
    }
    // The end points, on both branches.
    for (int i = 0; i < 150; ++i) {
        const Quat a = randomUnitQuat(rng);
        const Quat b = i % 3 == 0 ? multiply(a, randomRotationBy(rng, 0.01)) : randomUnitQuat(rng);
        cases.push_back({a, b, 0.0});
        cases.push_back({a, b, 1.0});
    }
    // A little extrapolation, as a mixer never asks but an editor might.
    for (int i = 0; i < 50; ++i) cases.push_back({randomUnitQuat(rng), randomUnitQuat(rng), uniform(rng, -0.5, 1.5)});

    // Leave out dots within 1e-12 of the branch threshold, where a 1-ulp difference in the
    // dot product may pick the other branch.
    std::erase_if(cases, [](const SlerpCase& c) { return std::abs(std::abs(dot(c.a, c.b)) - kLerpThreshold) < 1e-12; });
    return cases;
}

// Compares slerp(a, b, t) with three.js's Quaternion.slerpFlat on every case.
void expectThreeJs(const char* what, const std::vector<SlerpCase>& cases, Quat (*slerp)(const Quat&, const Quat&, double))
{
    json request = {{"slerpFlat", json::array()}};
    for (const SlerpCase& c : cases)
        request["slerpFlat"].push_back({{"a", toJson(c.a)}, {"b", toJson(c.b)}, {"t", c.t}});
    const json answers = runThree("three_math.mjs", request).at("slerpFlat");
    ASSERT_EQ(answers.size(), cases.size());

    DiffTracker diff(what, kTolerance);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const SlerpCase& c = cases[i];
        const Quat q = slerp(c.a, c.b, c.t);
        const double mine[4] = {q.x, q.y, q.z, q.w};
        for (int k = 0; k < 4; ++k)
            diff.add(mine[k], answers[i][k].get<double>(), [&] {
                return "a " + text(c.a) + " b " + text(c.b) + " t " + text(c.t) + " component " + std::to_string(k);
            });
    }
    EXPECT_TRUE(diff.verdict());
}

TEST(SlerpConformance, SlerpFlatMatchesQuaternionSlerpFlat)
{
    const std::vector<SlerpCase> cases = slerpCases();
    int negative = 0, lerp = 0, identical = 0, ends = 0;
    for (const SlerpCase& c : cases) {
        negative += dot(c.a, c.b) < 0;
        lerp += std::abs(dot(c.a, c.b)) >= kLerpThreshold && !(c.a == c.b);
        identical += c.a == c.b;
        ends += c.t == 0 || c.t == 1;
    }
    ASSERT_GE(cases.size(), 1000u);
    EXPECT_GE(negative, 300);
    EXPECT_GE(lerp, 200);
    EXPECT_GE(identical, 100);  // plus float32-rounded near-parallel pairs that became equal
    EXPECT_EQ(ends, 300);

    expectThreeJs("slerpFlat vs Quaternion.slerpFlat", cases, slerpFlat);
}

// The mixer's slerp (graph/mix_slerp.h: three.js's branches, its own acos and sines) on
// the same cases plus a sweep of the slerp branch: quaternion dots from 0 (half a turn)
// to just below 0.9995, either sign, t over (0, 1) with values near both ends.
TEST(SlerpConformance, MixSlerpMatchesQuaternionSlerpFlat)
{
    std::vector<SlerpCase> cases = slerpCases();
    Rng rng(0x6b696e656d61'11);
    std::vector<double> dots = {0.0, 1e-300, 1e-17, 1e-9, 0.9995 - 1e-9, 0.9995 - 1e-6};
    for (int i = 0; i < 150; ++i) dots.push_back(uniform(rng, 0, 0.9995));
    for (int i = 0; i < 50; ++i) dots.push_back(std::cos(kPi / 2 * uniform(rng, 0, 1)));
    const std::vector<double> ts = {1e-15, 1e-9, 1e-4, 0.1, 0.25, 0.5, 0.7, 0.9, 1 - 1e-9, 1 - 1e-15};
    for (const double c : dots) {
        if (!(c < kLerpThreshold - 1e-12)) continue;
        const Quat a = randomUnitQuat(rng);
        Quat p = randomUnitQuat(rng);
        p = normalize(p + a * -dot(p, a));
        const Quat b = a * c + p * std::sqrt((1 - c) * (1 + c));
        for (const double t : ts) cases.push_back({a, coin(rng) ? -b : b, t});
        cases.push_back({a, b, uniform(rng, 0, 1)});
    }
    ASSERT_GE(cases.size(), 3000u);
    expectThreeJs("mixSlerp vs Quaternion.slerpFlat", cases, mixSlerp);
}

}  // namespace
}  // namespace kinema::conformance
