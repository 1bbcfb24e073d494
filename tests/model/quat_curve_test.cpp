// Quaternion curves (model/quat_curve.h): STEP, LINEAR (slerpFlat) and CUBICSPLINE
// (componentwise Hermite, then normalised), with hand-checkable rotations.
#include "model/quat_curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "model/rotation.h"

namespace kinema {
namespace {

constexpr double kPi = std::numbers::pi;

Quat aboutZ(double angle) { return {0, 0, std::sin(angle / 2), std::cos(angle / 2)}; }
Quat aboutAxis(double x, double y, double z, double angle)
{
    const double n = std::sqrt(x * x + y * y + z * z), s = std::sin(angle / 2) / n;
    return {x * s, y * s, z * s, std::cos(angle / 2)};
}

QuatKey qkey(double time, Quat value, Quat in = {0, 0, 0, 0}, Quat out = {0, 0, 0, 0})
{
    return {time, value, in, out};
}

QuatCurve curve(Interpolation interpolation, std::vector<QuatKey> keys)
{
    QuatCurve c;
    c.interpolation = interpolation;
    c.keys = std::move(keys);
    return c;
}

void expectQuatNear(const Quat& a, const Quat& b, double tol)
{
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
    EXPECT_NEAR(a.w, b.w, tol);
}

TEST(QuatCurve, LinearHalfwayThrough90DegreesAboutZIs45Degrees)
{
    const QuatCurve c = curve(Interpolation::Linear, {qkey(0, Quat{}), qkey(2, aboutZ(kPi / 2))});
    expectQuatNear(evaluate(c, 1.0), aboutZ(kPi / 4), 1e-12);
    expectQuatNear(evaluate(c, 0.5), aboutZ(kPi / 8), 1e-12);
    // Slerp has constant angular speed.
    for (int i = 0; i <= 20; ++i) {
        const double t = 2.0 * i / 20;
        EXPECT_NEAR(angleBetween(evaluate(c, t), Quat{}), kPi / 2 * t / 2, 1e-7) << t;
    }
}

TEST(QuatCurve, LinearTakesTheShortestPath)
{
    // 270 degrees about +Z is -90 degrees the short way: halfway is -45 degrees, not +135.
    const Quat q1{0, 0, std::sin(3 * kPi / 4), std::cos(3 * kPi / 4)};
    const QuatCurve c = curve(Interpolation::Linear, {qkey(0, Quat{}), qkey(1, q1)});
    EXPECT_NEAR(angleBetween(evaluate(c, 0.5), aboutZ(-kPi / 4)), 0, 1e-7);
    EXPECT_NEAR(angleBetween(evaluate(c, 0.25), aboutZ(-kPi / 8)), 0, 1e-7);
    // The key itself is returned as stored at its time (not negated).
    EXPECT_EQ(evaluate(c, 1.0), q1);
}

TEST(QuatCurve, LinearWithNonUniformIntervals)
{
    const QuatCurve c = curve(Interpolation::Linear,
                              {qkey(0, Quat{}), qkey(0.5, aboutZ(kPi / 3)), qkey(3.5, aboutZ(-kPi / 3))});
    // [0.5, 3.5]: 60 -> -60 degrees over 3 s; at t = 1.25 a quarter of the way: 30 degrees.
    EXPECT_NEAR(angleBetween(evaluate(c, 1.25), aboutZ(kPi / 6)), 0, 1e-7);
    EXPECT_NEAR(angleBetween(evaluate(c, 2.0), Quat{}), 0, 1e-7);
}

TEST(QuatCurve, StepHoldsTheKeyAtTheSegmentStart)
{
    const Quat a = aboutZ(0.3), b = aboutZ(1.2), c3 = aboutAxis(1, 1, 0, 2.0);
    const QuatCurve c = curve(Interpolation::Constant, {qkey(0, a), qkey(1, b), qkey(3, c3)});
    EXPECT_EQ(evaluate(c, 0.0), a);
    EXPECT_EQ(evaluate(c, 0.999), a);
    EXPECT_EQ(evaluate(c, 1.0), b);  // the segment starting at key 1
    EXPECT_EQ(evaluate(c, 2.5), b);
    EXPECT_EQ(evaluate(c, 3.0), c3);
    EXPECT_EQ(evaluate(c, 10.0), c3);
}

TEST(QuatCurve, OutsideTheRangeHoldsTheRawKeys)
{
    // Keys of length 2 are not renormalised before t_0 and from t_n on (three.js
    // copySampleValue_).
    const Quat big0{0, 0, 0, 2}, big1{0, 0, 2 * std::sin(0.5), 2 * std::cos(0.5)};
    for (Interpolation i : {Interpolation::Constant, Interpolation::Linear, Interpolation::Cubic}) {
        const QuatCurve c = curve(i, {qkey(1, big0), qkey(2, big1)});
        EXPECT_EQ(evaluate(c, 0.0), big0);
        EXPECT_EQ(evaluate(c, std::nextafter(1.0, 0.0)), big0);
        EXPECT_EQ(evaluate(c, 2.0), big1);
        EXPECT_EQ(evaluate(c, 5.0), big1);
    }
}

TEST(QuatCurve, ExactlyAtTheFirstKeyIsTheFirstSegmentAtZero)
{
    // At t_0 three.js's Interpolant takes segment 0 with s = 0: STEP gives the raw key,
    // LINEAR (slerpFlat's lerp-and-normalise branch here, dot = 2 * 2cos(1/2) > 0.9995) and
    // CUBICSPLINE give the key normalised.
    const Quat big0{0, 0, 0, 2}, big1{0, 0, 2 * std::sin(0.5), 2 * std::cos(0.5)};
    EXPECT_EQ(evaluate(curve(Interpolation::Constant, {qkey(1, big0), qkey(2, big1)}), 1.0), big0);
    expectQuatNear(evaluate(curve(Interpolation::Linear, {qkey(1, big0), qkey(2, big1)}), 1.0), Quat{}, 1e-15);
    expectQuatNear(evaluate(curve(Interpolation::Cubic, {qkey(1, big0), qkey(2, big1)}), 1.0), Quat{}, 1e-15);
}

TEST(QuatCurve, EmptyAndOneKey)
{
    const Quat fallback = aboutZ(0.7);
    EXPECT_EQ(evaluate(QuatCurve{}, 1.0), Quat{});
    EXPECT_EQ(evaluate(QuatCurve{}, 1.0, fallback), fallback);
    const Quat only = aboutAxis(1, 2, 3, 0.4);
    for (Interpolation i : {Interpolation::Constant, Interpolation::Linear, Interpolation::Cubic}) {
        const QuatCurve c = curve(i, {qkey(1, only)});
        for (double t : {-1.0, 1.0, 3.0}) EXPECT_EQ(evaluate(c, t, fallback), only);
    }
}

TEST(QuatCurve, CubicWithZeroTangentsIsTheNormalisedBlend)
{
    // Componentwise Hermite with zero tangents at s is (1 - h)q0 + h q1 with
    // h = 3s^2 - 2s^3; normalised. Halfway (h = 1/2) between identity and 90 degrees about
    // Z: (0, 0, sin45/2, (1 + cos45)/2) points along 45 degrees about Z (tan of the half angle).
    const QuatCurve c = curve(Interpolation::Cubic, {qkey(0, Quat{}), qkey(4, aboutZ(kPi / 2))});
    expectQuatNear(evaluate(c, 2.0), aboutZ(kPi / 4), 1e-12);
    // s = 1/4: h = 5/32.
    const double h = 5.0 / 32, sz = std::sin(kPi / 4), cz = std::cos(kPi / 4);
    const double z = h * sz, w = (1 - h) + h * cz, n = std::sqrt(z * z + w * w);
    expectQuatNear(evaluate(c, 1.0), Quat{0, 0, z / n, w / n}, 1e-12);
}

TEST(QuatCurve, CubicHasNoShortestPathHandling)
{
    // Identity to 270 degrees about +Z with zero tangents goes the long way, as three.js's
    // GLTFCubicSplineQuaternionInterpolant does: halfway is +135 degrees.
    const Quat q1{0, 0, std::sin(3 * kPi / 4), std::cos(3 * kPi / 4)};
    const QuatCurve c = curve(Interpolation::Cubic, {qkey(0, Quat{}), qkey(1, q1)});
    EXPECT_NEAR(angleBetween(evaluate(c, 0.5), aboutZ(3 * kPi / 4)), 0, 1e-7);
}

TEST(QuatCurve, CubicUsesTangentsScaledByTheInterval)
{
    // Tangents (per second) on the z and w components; the expected value is the glTF
    // formula per component, then normalised.
    const Quat q0 = aboutZ(0.2), q1 = aboutZ(1.4);
    const Quat out0{0, 0, 0.3, -0.1}, in1{0, 0, 0.25, -0.2};
    const double t0 = 0.5, t1 = 3.0, td = t1 - t0;
    const QuatCurve c = curve(Interpolation::Cubic, {qkey(t0, q0, {}, out0), qkey(t1, q1, in1, {})});
    for (double t : {0.6, 1.0, 1.75, 2.9}) {
        const double s = (t - t0) / td, s2 = s * s, s3 = s2 * s;
        auto comp = [&](double v0, double b0, double v1, double a1) {
            return (2 * s3 - 3 * s2 + 1) * v0 + td * (s3 - 2 * s2 + s) * b0 + (-2 * s3 + 3 * s2) * v1 +
                   td * (s3 - s2) * a1;
        };
        const double z = comp(q0.z, out0.z, q1.z, in1.z), w = comp(q0.w, out0.w, q1.w, in1.w);
        const double n = std::sqrt(z * z + w * w);
        expectQuatNear(evaluate(c, t), Quat{0, 0, z / n, w / n}, 1e-12);
    }
}

TEST(QuatCurve, CubicIsUnitLengthInsideTheRange)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    auto randomUnit = [&] { return normalize(Quat{u(rng), u(rng), u(rng), u(rng)}); };
    auto randomTangent = [&] { return Quat{u(rng), u(rng), u(rng), u(rng)}; };
    QuatCurve c;
    c.interpolation = Interpolation::Cubic;
    double t = 0;
    for (int i = 0; i < 6; ++i) {
        c.keys.push_back(qkey(t, randomUnit(), randomTangent(), randomTangent()));
        t += 0.2 + std::abs(u(rng));
    }
    const double end = c.keys.back().time;
    for (int i = 0; i < 1000; ++i) {
        const Quat q = evaluate(c, end * i / 1000.0);
        EXPECT_NEAR(norm(q), 1.0, 1e-12);
    }
}

TEST(QuatCurve, LinearIsUnitLengthAndStaysOnTheArc)
{
    const Quat a = aboutAxis(1, 0, 0, 0.1), b = aboutAxis(0, 1, 1, 2.5);
    const QuatCurve c = curve(Interpolation::Linear, {qkey(0, a), qkey(1, b)});
    const double total = angleBetween(a, b);
    for (int i = 0; i <= 100; ++i) {
        const double s = i / 100.0;
        const Quat q = evaluate(c, s);
        EXPECT_NEAR(norm(q), 1.0, 1e-12);
        // On the great arc: angle(a, q) + angle(q, b) == angle(a, b).
        EXPECT_NEAR(angleBetween(a, q) + angleBetween(q, b), total, 1e-7);
        EXPECT_NEAR(angleBetween(a, q), s * total, 1e-7);
    }
}

}  // namespace
}  // namespace kinema
