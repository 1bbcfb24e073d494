// mixSlerp (graph/mix_slerp.h), the mixer's slerp with its own acos and sines, against
// hand-computed slerps and against slerpFlat with libm (model/rotation.h, itself checked
// against three.js in tests/conformance/slerp_test.cpp, which also checks mixSlerp).
// The sweep: the quaternion dot from 0 (rotations half a turn apart) to just below the
// lerp threshold 0.9995, spaced in the dot and in the angle, both signs, with t over
// [0, 1] including its ends and values within 1e-15 of them.
#include "graph/mix_slerp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <utility>
#include <vector>

namespace kinema {
namespace {

constexpr double kPi = std::numbers::pi;
// Measured worst case 5.6e-16 (a few ulps of each side's rounding); the conformance test
// against three.js holds the mixer's 1e-12.
constexpr double kTolerance = 2e-15;

bool sameBits(const Quat& a, const Quat& b) { return std::memcmp(&a, &b, sizeof(Quat)) == 0; }

double maxDiff(const Quat& a, const Quat& b)
{
    return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z), std::abs(a.w - b.w)});
}

// A unit quaternion `a` and one at quaternion angle acos(c) from it, in a fixed but
// generic orientation (every component non-zero).
struct Pair {
    Quat a, b;
};
Pair pairAtDot(double c, std::uint32_t salt)
{
    const double phase = 0.37 + 0.001 * (salt % 997);
    const Quat a = normalize(Quat{std::cos(phase), 0.4, -0.7 * std::sin(phase), 0.55});
    Quat p = normalize(Quat{0.3, -std::sin(2 * phase), 0.8, 0.1 * phase});
    p = normalize(p + a * -dot(p, a));  // orthogonal to a
    const double s = std::sqrt((1 - c) * (1 + c));
    return {a, a * c + p * s};
}

TEST(MixSlerp, HandComputedQuarterTurns)
{
    // Identity to 90 degrees about z: quaternion angle pi/4, so at t the rotation is 90t
    // degrees about z, (0, 0, sin(pi t / 4), cos(pi t / 4)).
    const Quat i{}, z90{0, 0, std::sin(kPi / 4), std::cos(kPi / 4)};
    for (double t : {0.1, 0.25, 0.5, 0.75, 0.9}) {
        const Quat q = mixSlerp(i, z90, t);
        EXPECT_NEAR(q.x, 0, 1e-16);
        EXPECT_NEAR(q.y, 0, 1e-16);
        EXPECT_NEAR(q.z, std::sin(kPi * t / 4), 1e-15) << t;
        EXPECT_NEAR(q.w, std::cos(kPi * t / 4), 1e-15) << t;
    }
    // Half a turn apart (dot 0): identity to 180 degrees about x, halfway is 90 about x.
    const Quat h = mixSlerp(i, Quat{1, 0, 0, 0}, 0.5);
    EXPECT_NEAR(h.x, std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(h.w, std::sqrt(0.5), 1e-15);
    // The shortest path: b stored negated gives the same result.
    const Quat n = mixSlerp(i, -z90, 0.5);
    EXPECT_NEAR(n.z, std::sin(kPi / 8), 1e-15);
    EXPECT_NEAR(n.w, std::cos(kPi / 8), 1e-15);
}

TEST(MixSlerp, MatchesLibmSlerpFlatOverADenseSweep)
{
    std::vector<double> dots;
    for (int i = 0; i <= 2000; ++i) dots.push_back(0.9995 * i / 2000);                // even in the dot
    for (int i = 0; i <= 2000; ++i) dots.push_back(std::cos(kPi / 2 * i / 2000));     // even in the angle
    for (int e = 1; e <= 300; e += 3) dots.push_back(std::pow(10.0, -e));             // dot near 0
    for (int e = 4; e <= 15; ++e) dots.push_back(0.9995 - std::pow(10.0, -e));       // just below the lerp
    std::vector<double> ts;
    for (int i = 0; i <= 200; ++i) ts.push_back(i / 200.0);
    for (int e = 1; e <= 15; ++e) {
        ts.push_back(std::pow(10.0, -e));
        ts.push_back(1 - std::pow(10.0, -e));
    }
    double worst = 0;
    std::size_t count = 0;
    std::uint32_t salt = 0;
    for (const double c : dots) {
        if (!(c < 0.9995)) continue;
        const Pair pr = pairAtDot(c, salt++);
        for (const Quat& b : {pr.b, -pr.b}) {
            for (const double t : ts) {
                const Quat want = slerpFlat(pr.a, b, t), got = mixSlerp(pr.a, b, t);
                const double d = maxDiff(want, got);
                worst = std::max(worst, d);
                ++count;
                if (d > kTolerance) {
                    ADD_FAILURE() << "dot " << c << " t " << t << ": differs by " << d;
                    return;
                }
            }
        }
    }
    EXPECT_GT(count, 1'000'000u);
    char text[32];
    std::snprintf(text, sizeof text, "%.3e", worst);  // std::to_string prints 0.000000
    RecordProperty("worst", text);
}

TEST(MixSlerp, KeepsSlerpFlatsOtherBranchesBitForBit)
{
    const Pair far = pairAtDot(0.3, 1), near = pairAtDot(0.9999, 2);
    // Identical inputs: a itself. The ends: exactly the end on the slerp branch (b flipped
    // to the shortest path), normalised on the lerp branch.
    EXPECT_TRUE(sameBits(mixSlerp(far.a, far.a, 0.3), far.a));
    for (int k = 0; k < 2; ++k) {
        const Pair& p = k == 0 ? far : near;
        for (const Quat& b : {p.b, -p.b})
            for (const double t : {0.0, 1.0, 0.3, -0.25, 1.5}) {
                // Lerp branch, ends and t outside (0, 1): the same operations as slerpFlat.
                if (k == 0 && t > 0 && t < 1) continue;
                EXPECT_TRUE(sameBits(mixSlerp(p.a, b, t), slerpFlat(p.a, b, t))) << k << " t " << t;
            }
    }
    // The lerp branch in the middle, bit for bit too.
    EXPECT_TRUE(sameBits(mixSlerp(near.a, near.b, 0.4), slerpFlat(near.a, near.b, 0.4)));
}

// The additive layer's two forms: from the identity (its first contribution) and at t = 1
// (base * add). Compared with mixSlerp itself: equal values (== takes -0 for 0, the one
// difference the identity's left-out zero products can make) and the same bits at t = 1.
TEST(MixSlerp, FromIdentityAndToEndAreMixSlerp)
{
    const Quat i{};
    std::size_t count = 0;
    for (int k = 0; k <= 400; ++k) {
        // Rotations from the identity by 0 to 360 degrees (quaternion w from 1 to -1)
        // about a fixed generic axis, so both signs of w and the lerp branch near w = +-1.
        const double half = std::numbers::pi * k / 400;
        const double sn = std::sin(half);
        for (const Quat& q : {Quat{0.48 * sn, -0.6 * sn, 0.64 * sn, std::cos(half)}, Quat{0, 0, sn, std::cos(half)}})
            for (const double t : {0.0, 1e-12, 0.2, 0.5, 0.77, 1 - 1e-12, 1.0, 1.25}) {
                const Quat want = mixSlerp(i, q, t), got = mixSlerpFromIdentity(q, t);
                EXPECT_TRUE(want == got) << "angle " << 2 * half << " t " << t;
                EXPECT_TRUE(sameBits(mixSlerpToEnd(q, i), mixSlerp(q, i, 1.0)));
                EXPECT_TRUE(sameBits(mixSlerpToEnd(i, q), mixSlerp(i, q, 1.0)));
                ++count;
            }
    }
    EXPECT_TRUE(mixSlerpFromIdentity(i, 0.5) == i);
    EXPECT_EQ(count, 401u * 2 * 8);
}

// The pairs (two nodes' slerps in one pass) against two single calls, to the bit, with
// every mix of branches between the two: slerp, lerp, ends, equal inputs, t outside (0, 1).
TEST(MixSlerp, PairsAreTwoSingleCallsBitForBit)
{
    const Pair p[] = {pairAtDot(0.2, 1), pairAtDot(0.97, 2), pairAtDot(0.9999, 3), pairAtDot(1e-9, 4)};
    std::vector<std::pair<Quat, Quat>> ends;
    for (const Pair& x : p) {
        ends.push_back({x.a, x.b});
        ends.push_back({x.a, -x.b});
    }
    ends.push_back({p[0].a, p[0].a});
    ends.push_back({Quat{}, Quat{}});  // from the identity to itself
    const double ts[] = {0.0, 1e-9, 0.35, 0.5, 1 - 1e-9, 1.0, -0.2, 1.3};
    for (const auto& [a0, b0] : ends)
        for (const auto& [a1, b1] : ends)
            for (const double t0 : ts)
                for (const double t1 : ts) {
                    Quat r0, r1;
                    mixSlerp2(a0, b0, t0, a1, b1, t1, r0, r1);
                    ASSERT_TRUE(sameBits(r0, mixSlerp(a0, b0, t0)) && sameBits(r1, mixSlerp(a1, b1, t1))) << t0 << " " << t1;
                    mixSlerpFromIdentity2(b0, b1, t0, r0, r1);
                    ASSERT_TRUE(sameBits(r0, mixSlerpFromIdentity(b0, t0)) && sameBits(r1, mixSlerpFromIdentity(b1, t0))) << t0;
                }
}

}  // namespace
}  // namespace kinema
