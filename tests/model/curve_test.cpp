// Curve evaluation (model/curve.h) against hand calculations and against the glTF 2.0
// Appendix C Hermite formula written out here independently of model/curve.h.
#include "model/curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace kinema {
namespace {

Key key(double time, double value, Interpolation interpolation = Interpolation::Cubic, double inSlope = 0,
        double outSlope = 0)
{
    Key k;
    k.time = time;
    k.value = value;
    k.inSlope = inSlope;
    k.outSlope = outSlope;
    k.interpolation = interpolation;
    k.tangentMode = TangentMode::Broken;
    return k;
}

// glTF 2.0 Appendix C, with b_k the out-tangent of key k and a_k+1 the in-tangent of key
// k+1, both in units per second, scaled by t_d:
//   v(t) = (2s^3-3s^2+1)v_k + t_d(s^3-2s^2+s)b_k + (-2s^3+3s^2)v_k+1 + t_d(s^3-s^2)a_k+1
double gltfCubic(double tk, double vk, double bk, double tk1, double vk1, double ak1, double t)
{
    const double td = tk1 - tk;
    const double s = (t - tk) / td;
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * vk + td * (s3 - 2 * s2 + s) * bk + (-2 * s3 + 3 * s2) * vk1 +
           td * (s3 - s2) * ak1;
}

// Cubic [0, 2] (v 1 -> 5, out-slope 2, in-slope -1), linear [2, 3] (5 -> 7),
// constant [3, 6] (7), last key at 6 with value -2.
Curve mixedCurve()
{
    Curve c;
    c.keys = {key(0, 1, Interpolation::Cubic, 0, 2), key(2, 5, Interpolation::Linear, -1, 9),
              key(3, 7, Interpolation::Constant, 4, 4), key(6, -2, Interpolation::Cubic, 3, 3)};
    return c;
}

TEST(CurveEvaluate, CubicSegmentMatchesHandCalculation)
{
    const Curve c = mixedCurve();
    // t = 1: s = 1/2, td = 2. h00 = 1/2, h10 = 1/8, h01 = 1/2, h11 = -1/8.
    // 0.5*1 + 0.125*(2*2) + 0.5*5 + (-0.125)*(2*-1) = 0.5 + 0.5 + 2.5 + 0.25 = 3.75
    EXPECT_NEAR(evaluate(c, 1.0), 3.75, 1e-12);
    // t = 0.5: s = 1/4. h00 = 27/32, h10 = 9/64, h01 = 5/32, h11 = -3/64.
    // 27/32 + 9/64*4 + 5/32*5 + 3/64*2 = 0.84375 + 0.5625 + 0.78125 + 0.09375 = 2.28125
    EXPECT_NEAR(evaluate(c, 0.5), 2.28125, 1e-12);
    // t = 1.5: s = 3/4. h00 = 5/32, h10 = 3/64, h01 = 27/32, h11 = -9/64.
    // 5/32 + 3/64*4 + 27/32*5 + 9/64*2 = 0.15625 + 0.1875 + 4.21875 + 0.28125 = 4.84375
    EXPECT_NEAR(evaluate(c, 1.5), 4.84375, 1e-12);
}

TEST(CurveEvaluate, LinearSegmentMatchesHandCalculation)
{
    const Curve c = mixedCurve();
    EXPECT_NEAR(evaluate(c, 2.25), 5.5, 1e-12);
    EXPECT_NEAR(evaluate(c, 2.5), 6.0, 1e-12);
    EXPECT_NEAR(evaluate(c, 2.9), 6.8, 1e-12);
}

TEST(CurveEvaluate, LinearSegmentIgnoresSlopes)
{
    // The slopes of keys around a linear segment (9 and 4 above) must not bend it.
    Curve c = mixedCurve();
    c.keys[1].outSlope = -100;
    c.keys[2].inSlope = 100;
    EXPECT_NEAR(evaluate(c, 2.5), 6.0, 1e-12);
}

TEST(CurveEvaluate, ConstantSegmentHoldsItsStartKey)
{
    const Curve c = mixedCurve();
    EXPECT_EQ(evaluate(c, 3.0), 7.0);
    EXPECT_EQ(evaluate(c, 4.5), 7.0);
    EXPECT_EQ(evaluate(c, 5.999999), 7.0);
    EXPECT_EQ(evaluate(c, 6.0), -2.0);  // the next key takes over exactly at its time
}

TEST(CurveEvaluate, BeforeAndAfterTheKeysHoldsTheEndValues)
{
    const Curve c = mixedCurve();
    EXPECT_EQ(evaluate(c, -1.0), 1.0);
    EXPECT_EQ(evaluate(c, -1e9), 1.0);
    EXPECT_EQ(evaluate(c, 6.5), -2.0);
    EXPECT_EQ(evaluate(c, 1e9), -2.0);
    EXPECT_EQ(evaluate(c, std::numeric_limits<double>::infinity()), -2.0);
    EXPECT_EQ(evaluate(c, -std::numeric_limits<double>::infinity()), 1.0);
}

TEST(CurveEvaluate, ExactlyAtKeysGivesTheKeyValue)
{
    const Curve c = mixedCurve();
    EXPECT_EQ(evaluate(c, 0.0), 1.0);
    EXPECT_EQ(evaluate(c, 2.0), 5.0);
    EXPECT_EQ(evaluate(c, 3.0), 7.0);
    EXPECT_EQ(evaluate(c, 6.0), -2.0);
}

TEST(CurveEvaluate, AtAnInteriorKeyTheSegmentStartingThereIsUsed)
{
    // Constant segments make the two sides of key 1 differ: the left limit is 0, the key
    // itself (and the segment it starts) is 10.
    Curve c;
    c.keys = {key(0, 0, Interpolation::Constant), key(1, 10, Interpolation::Constant),
              key(2, 20, Interpolation::Constant)};
    EXPECT_EQ(evaluate(c, 1.0), 10.0);
    EXPECT_EQ(evaluate(c, std::nextafter(1.0, 0.0)), 0.0);
    EXPECT_EQ(evaluate(c, 2.0), 20.0);
    EXPECT_EQ(evaluate(c, std::nextafter(2.0, 0.0)), 10.0);
    EXPECT_EQ(segmentAt(c.keys, 1.0), 1u);
    EXPECT_EQ(segmentAt(c.keys, std::nextafter(1.0, 0.0)), 0u);
    EXPECT_EQ(segmentAt(c.keys, 0.0), 0u);
    EXPECT_EQ(segmentAt(c.keys, 1.5), 1u);
}

TEST(CurveEvaluate, SegmentAtOnManyKeys)
{
    std::vector<Key> keys;
    for (int i = 0; i < 50; ++i) keys.push_back(key(0.5 * i * i, i));
    for (int i = 0; i + 1 < 50; ++i) {
        const double t0 = keys[i].time, t1 = keys[i + 1].time;
        EXPECT_EQ(segmentAt(keys, t0), static_cast<std::size_t>(i));
        EXPECT_EQ(segmentAt(keys, 0.5 * (t0 + t1)), static_cast<std::size_t>(i));
        EXPECT_EQ(segmentAt(keys, std::nextafter(t1, t0)), static_cast<std::size_t>(i));
    }
}

TEST(CurveEvaluate, CubicMatchesGltfFormulaWithNonUniformIntervals)
{
    Curve c;
    c.keys = {key(-0.25, 0.3, Interpolation::Cubic, 7, -1.5), key(0.05, 2.0, Interpolation::Cubic, 4, 0.25),
              key(1.7, -1.0, Interpolation::Cubic, -3, 8), key(4.0, 0.5, Interpolation::Cubic, 2, -2),
              key(4.01, 0.6, Interpolation::Cubic, 50, 1)};
    int checked = 0;
    for (std::size_t k = 0; k + 1 < c.keys.size(); ++k) {
        const Key& a = c.keys[k];
        const Key& b = c.keys[k + 1];
        for (int i = 0; i < 400; ++i) {
            const double t = a.time + (b.time - a.time) * i / 400.0;
            const double expected = gltfCubic(a.time, a.value, a.outSlope, b.time, b.value, b.inSlope, t);
            ASSERT_NEAR(evaluate(c, t), expected, 1e-12) << "segment " << k << ", t = " << t;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 1600);
}

TEST(CurveEvaluate, CubicTangentsAreScaledByTheInterval)
{
    // The same slopes on a 1 s and a 4 s segment: with t_d scaling the midpoint moves by
    // t_d/8 * (b - a) = t_d/8 * 2. Forgetting t_d would give the same value on both.
    Curve shortSeg, longSeg;
    shortSeg.keys = {key(0, 0, Interpolation::Cubic, 0, 1), key(1, 0, Interpolation::Cubic, -1, 0)};
    longSeg.keys = {key(0, 0, Interpolation::Cubic, 0, 1), key(4, 0, Interpolation::Cubic, -1, 0)};
    // v(1/2) = h10*td*1 + h11*td*(-1) = td/8 + td/8 = td/4
    EXPECT_NEAR(evaluate(shortSeg, 0.5), 0.25, 1e-12);
    EXPECT_NEAR(evaluate(longSeg, 2.0), 1.0, 1e-12);
}

TEST(CurveEvaluate, HermiteHelperEndpointsAndSymmetry)
{
    EXPECT_EQ(hermite(3, 5, -2, 7, 1.5, 0), 3.0);
    EXPECT_NEAR(hermite(3, 5, -2, 7, 1.5, 1), -2.0, 1e-15);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-5, 5);
    for (int i = 0; i < 200; ++i) {
        const double v0 = u(rng), m0 = u(rng), v1 = u(rng), m1 = u(rng), td = 0.1 + std::abs(u(rng));
        const double s = (u(rng) + 5) / 10;
        EXPECT_NEAR(hermite(v0, m0, v1, m1, td, s), gltfCubic(0, v0, m0, td, v1, m1, s * td), 1e-12);
    }
}

TEST(CurveEvaluate, OneKeyCurveIsConstant)
{
    Curve c;
    c.keys = {key(2, 4.5, Interpolation::Cubic, 10, -10)};
    for (double t : {-100.0, 0.0, 1.999, 2.0, 2.001, 100.0}) EXPECT_EQ(evaluate(c, t), 4.5) << t;
    for (double t : {-1.0, 2.0, 3.0}) EXPECT_EQ(slopeAt(c, t), 0.0) << t;
}

TEST(CurveEvaluate, EmptyCurveGivesTheFallback)
{
    const Curve c;
    EXPECT_EQ(evaluate(c, 0.0), 0.0);
    EXPECT_EQ(evaluate(c, 3.0, 1.25), 1.25);
    EXPECT_EQ(evaluate(c, -3.0, -7.0), -7.0);
    EXPECT_EQ(slopeAt(c, 1.0), 0.0);
}

TEST(CurveEvaluate, FallbackIsUnusedWhenThereAreKeys)
{
    Curve c;
    c.keys = {key(0, 2)};
    EXPECT_EQ(evaluate(c, 1.0, 99.0), 2.0);
}

TEST(CurveSlope, MatchesFiniteDifferenceOnCubicSegments)
{
    Curve c;
    c.keys = {key(0, 1, Interpolation::Cubic, 0, 3), key(0.7, -2, Interpolation::Cubic, 1, -4),
              key(2.5, 4, Interpolation::Cubic, 0.5, 2), key(3, 0, Interpolation::Cubic, -6, 0)};
    const double h = 1e-6;
    for (std::size_t k = 0; k + 1 < c.keys.size(); ++k) {
        const double t0 = c.keys[k].time, t1 = c.keys[k + 1].time;
        for (int i = 1; i < 100; ++i) {
            const double t = t0 + (t1 - t0) * i / 100.0;
            const double fd = (evaluate(c, t + h) - evaluate(c, t - h)) / (2 * h);
            ASSERT_NEAR(slopeAt(c, t), fd, 1e-5 * (1 + std::abs(fd))) << "t = " << t;
        }
    }
}

TEST(CurveSlope, AtKeysOfACubicSegmentEqualsTheStoredSlopes)
{
    Curve c;
    c.keys = {key(0, 1, Interpolation::Cubic, 0, 3), key(0.7, -2, Interpolation::Cubic, 1, -4),
              key(2.5, 4, Interpolation::Cubic, 0.5, 2)};
    EXPECT_NEAR(slopeAt(c, 0.0), 3.0, 1e-12);
    EXPECT_NEAR(slopeAt(c, 0.7), -4.0, 1e-12);  // out-slope: the segment starting at the key
    EXPECT_NEAR(slopeAt(c, std::nextafter(0.7, 0.0)), 1.0, 1e-6);  // in-slope from the left
}

TEST(CurveSlope, LinearConstantAndOutside)
{
    const Curve c = mixedCurve();
    EXPECT_NEAR(slopeAt(c, 2.5), 2.0, 1e-12);  // (7 - 5) / 1
    EXPECT_NEAR(slopeAt(c, 2.0), 2.0, 1e-12);
    EXPECT_EQ(slopeAt(c, 4.0), 0.0);
    EXPECT_EQ(slopeAt(c, 3.0), 0.0);
    EXPECT_EQ(slopeAt(c, -0.5), 0.0);
    EXPECT_EQ(slopeAt(c, 6.0), 0.0);
    EXPECT_EQ(slopeAt(c, 7.0), 0.0);
}

}  // namespace
}  // namespace kinema
