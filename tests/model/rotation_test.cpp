// Rotation math (model/rotation.h) checked by identities that hold whatever the formulas'
// operation order: round trips, single-axis quaternions and the intrinsic product.
#include "model/rotation.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <utility>

namespace kinema {
namespace {

constexpr double kPi = std::numbers::pi;

Quat axisAngle(int axis, double angle)
{
    Quat q{0, 0, 0, std::cos(angle / 2)};
    (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = std::sin(angle / 2);
    return q;
}

// The axes of an order, first to last: XYZ -> {0, 1, 2}, ZXY -> {2, 0, 1}.
std::array<int, 3> axesOf(EulerOrder order)
{
    const std::string_view name = toString(order);
    return {name[0] - 'X', name[1] - 'X', name[2] - 'X'};
}

double angleOf(const glm::dvec3& e, int axis) { return axis == 0 ? e.x : axis == 1 ? e.y : e.z; }

std::string nameOf(EulerOrder order) { return std::string(toString(order)); }

void expectQuatNear(const Quat& a, const Quat& b, double tol, const std::string& what)
{
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
    EXPECT_NEAR(a.w, b.w, tol) << what;
}

TEST(Rotation, OrderNamesRoundTrip)
{
    for (EulerOrder order : kAllEulerOrders) EXPECT_EQ(eulerOrderFromString(toString(order)), order);
    EXPECT_EQ(toString(EulerOrder::XYZ), "XYZ");
    EXPECT_EQ(toString(EulerOrder::ZXY), "ZXY");
    EXPECT_EQ(eulerOrderFromString("XYX"), std::nullopt);
    EXPECT_EQ(eulerOrderFromString("xyz"), std::nullopt);
    EXPECT_EQ(eulerOrderFromString(""), std::nullopt);
}

TEST(Rotation, SingleAxisEulerIsTheAxisAngleQuaternion)
{
    for (EulerOrder order : kAllEulerOrders)
        for (double a : {-3.0, -1.0, 0.25, 1.5707963267948966, 2.9}) {
            expectQuatNear(quatFromEuler({a, 0, 0}, order), axisAngle(0, a), 1e-15, nameOf(order) + " x");
            expectQuatNear(quatFromEuler({0, a, 0}, order), axisAngle(1, a), 1e-15, nameOf(order) + " y");
            expectQuatNear(quatFromEuler({0, 0, a}, order), axisAngle(2, a), 1e-15, nameOf(order) + " z");
        }
}

TEST(Rotation, EulerIsTheIntrinsicProductInOrder)
{
    // Order "ABC" means q = qA * qB * qC (three.js Quaternion.setFromEuler).
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-kPi, kPi);
    for (EulerOrder order : kAllEulerOrders) {
        const auto axes = axesOf(order);
        for (int i = 0; i < 200; ++i) {
            const glm::dvec3 e(u(rng), u(rng), u(rng));
            const Quat expected = multiply(multiply(axisAngle(axes[0], angleOf(e, axes[0])),
                                                    axisAngle(axes[1], angleOf(e, axes[1]))),
                                           axisAngle(axes[2], angleOf(e, axes[2])));
            expectQuatNear(quatFromEuler(e, order), expected, 1e-14, nameOf(order));
        }
    }
}

TEST(Rotation, OrderMatters)
{
    const glm::dvec3 e(0.3, -0.7, 1.1);
    const Quat xyz = quatFromEuler(e, EulerOrder::XYZ), zyx = quatFromEuler(e, EulerOrder::ZYX);
    EXPECT_GT(angleBetween(xyz, zyx), 0.1);
    // Every pair of orders differs for generic angles.
    for (EulerOrder a : kAllEulerOrders)
        for (EulerOrder b : kAllEulerOrders) {
            if (a == b) continue;
            EXPECT_GT(angleBetween(quatFromEuler(e, a), quatFromEuler(e, b)), 1e-3) << nameOf(a) << nameOf(b);
        }
    // ZYX is the reverse product: qZ * qY * qX.
    const Quat expected = multiply(multiply(axisAngle(2, e.z), axisAngle(1, e.y)), axisAngle(0, e.x));
    expectQuatNear(zyx, expected, 1e-15, "ZYX");
}

TEST(Rotation, EulerRoundTripReproducesTheRotation)
{
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> wide(-2 * kPi, 2 * kPi);
    for (EulerOrder order : kAllEulerOrders)
        for (int i = 0; i < 2000; ++i) {
            const glm::dvec3 e(wide(rng), wide(rng), wide(rng));
            const Quat q = quatFromEuler(e, order);
            const glm::dvec3 angles = eulerFromQuat(q, order);
            const Quat back = quatFromEuler(angles, order);
            // Within three.js's gimbal threshold (|middle matrix element| >= 0.9999999, the
            // middle angle within ~4.5e-4 of +-90 degrees) one outer angle is dropped, which
            // costs up to about that much; elsewhere the round trip is exact to rounding.
            const bool nearGimbal = std::abs(angleOf(angles, axesOf(order)[1])) > kPi / 2 - 1e-3;
            ASSERT_NEAR(angleBetween(q, back), 0, nearGimbal ? 2e-3 : 1e-6)
                << nameOf(order) << " " << e.x << " " << e.y << " " << e.z;
        }
}

TEST(Rotation, EulerRoundTripReproducesCanonicalAngles)
{
    // Outer angles in (-pi, pi), the middle one in (-pi/2, pi/2) away from the gimbal: the
    // angles come back themselves.
    std::mt19937 rng(777);
    std::uniform_real_distribution<double> outer(-3.1, 3.1), middle(-1.5, 1.5);
    for (EulerOrder order : kAllEulerOrders) {
        const auto axes = axesOf(order);
        for (int i = 0; i < 2000; ++i) {
            glm::dvec3 e(0.0);
            e[axes[0]] = outer(rng);
            e[axes[1]] = middle(rng);
            e[axes[2]] = outer(rng);
            const glm::dvec3 back = eulerFromQuat(quatFromEuler(e, order), order);
            ASSERT_NEAR(back.x, e.x, 1e-9) << nameOf(order);
            ASSERT_NEAR(back.y, e.y, 1e-9) << nameOf(order);
            ASSERT_NEAR(back.z, e.z, 1e-9) << nameOf(order);
        }
    }
}

TEST(Rotation, GimbalLockStillReproducesTheRotation)
{
    // Middle angle +-90 degrees: three.js sets one outer angle to zero and folds the other
    // rotation into the remaining one; the rotation itself is unchanged.
    for (EulerOrder order : kAllEulerOrders) {
        const auto axes = axesOf(order);
        for (double middle : {kPi / 2, -kPi / 2, kPi / 2 - 1e-9})
            for (double a : {-2.0, 0.3, 1.0}) {
                glm::dvec3 e(0.0);
                e[axes[0]] = a;
                e[axes[1]] = middle;
                e[axes[2]] = 0.7;
                const Quat q = quatFromEuler(e, order);
                const glm::dvec3 back = eulerFromQuat(q, order);
                EXPECT_NEAR(angleBetween(quatFromEuler(back, order), q), 0, 1e-6) << nameOf(order) << " " << middle;
                EXPECT_NEAR(std::abs(angleOf(back, axes[1])), kPi / 2, 1e-3) << nameOf(order);
            }
    }
}

TEST(Rotation, AngleBetween)
{
    const Quat q{0.5, 0.5, 0.5, 0.5};
    EXPECT_EQ(angleBetween(q, q), 0.0);
    EXPECT_EQ(angleBetween(q, -q), 0.0);  // q and -q are the same rotation
    EXPECT_NEAR(angleBetween(Quat{}, axisAngle(0, kPi / 2)), kPi / 2, 1e-12);
    EXPECT_NEAR(angleBetween(axisAngle(1, 0.2), axisAngle(1, -0.5)), 0.7, 1e-12);
    EXPECT_NEAR(angleBetween(Quat{}, axisAngle(2, kPi)), kPi, 1e-12);
    // 350 degrees is 10 degrees the other way.
    EXPECT_NEAR(angleBetween(Quat{}, axisAngle(2, 350 * kPi / 180)), 10 * kPi / 180, 1e-12);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 100; ++i) {
        const Quat r = normalize(Quat{u(rng), u(rng), u(rng), u(rng)});
        EXPECT_NEAR(angleBetween(r, -r), 0, 1e-7);
        // Symmetric, and invariant under a common rotation.
        const Quat s = normalize(Quat{u(rng), u(rng), u(rng), u(rng)});
        EXPECT_NEAR(angleBetween(r, s), angleBetween(s, r), 1e-15);
        const Quat c = normalize(Quat{u(rng), u(rng), u(rng), u(rng)});
        EXPECT_NEAR(angleBetween(multiply(c, r), multiply(c, s)), angleBetween(r, s), 1e-7);
    }
}

// Rotates v by m (m[row][col] times column vector v).
glm::dvec3 apply(const Mat3& m, const glm::dvec3& v)
{
    return {m.m[0][0] * v.x + m.m[0][1] * v.y + m.m[0][2] * v.z, m.m[1][0] * v.x + m.m[1][1] * v.y + m.m[1][2] * v.z,
            m.m[2][0] * v.x + m.m[2][1] * v.y + m.m[2][2] * v.z};
}

// q v q*, with v as a pure quaternion.
glm::dvec3 rotate(const Quat& q, const glm::dvec3& v)
{
    const Quat r = multiply(multiply(q, Quat{v.x, v.y, v.z, 0}), conjugate(q));
    return {r.x, r.y, r.z};
}

TEST(Rotation, MatrixFromQuatIsRightHanded)
{
    // 90 degrees about Z takes +X to +Y and +Y to -X.
    const Mat3 m = matrixFromQuat(axisAngle(2, kPi / 2));
    const glm::dvec3 x = apply(m, {1, 0, 0}), y = apply(m, {0, 1, 0});
    EXPECT_NEAR(x.x, 0, 1e-15);
    EXPECT_NEAR(x.y, 1, 1e-15);
    EXPECT_NEAR(y.x, -1, 1e-15);
    EXPECT_NEAR(y.y, 0, 1e-15);
    // 90 degrees about X takes +Y to +Z.
    const glm::dvec3 z = apply(matrixFromQuat(axisAngle(0, kPi / 2)), {0, 1, 0});
    EXPECT_NEAR(z.z, 1, 1e-15);
}

TEST(Rotation, MatrixFromQuatRotatesLikeTheQuaternion)
{
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 200; ++i) {
        const Quat q = normalize(Quat{u(rng), u(rng), u(rng), u(rng)});
        const glm::dvec3 v(u(rng), u(rng), u(rng));
        const glm::dvec3 a = apply(matrixFromQuat(q), v), b = rotate(q, v);
        EXPECT_NEAR(a.x, b.x, 1e-14);
        EXPECT_NEAR(a.y, b.y, 1e-14);
        EXPECT_NEAR(a.z, b.z, 1e-14);
    }
}

TEST(Rotation, QuatFromMatrixRoundTripsInEveryBranch)
{
    // Near 180 degrees about X, Y and Z the trace is negative and the largest diagonal
    // element picks the branch; a small rotation has a positive trace.
    std::vector<Quat> qs = {axisAngle(0, 3.0), axisAngle(1, 3.0), axisAngle(2, 3.0), axisAngle(0, 0.1),
                            axisAngle(1, -3.1), Quat{}, axisAngle(2, kPi)};
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 200; ++i) qs.push_back(normalize(Quat{u(rng), u(rng), u(rng), u(rng)}));
    for (const Quat& q : qs) {
        const Quat back = quatFromMatrix(matrixFromQuat(q));
        EXPECT_NEAR(norm(back), 1, 1e-12);
        EXPECT_NEAR(angleBetween(back, q), 0, 1e-7);
        EXPECT_NEAR(std::abs(dot(back, q)), 1, 1e-12);
    }
}

TEST(Rotation, SlerpFlatEndsAndConstantSpeed)
{
    const Quat a = axisAngle(0, 0.4), b = axisAngle(1, 1.3);
    expectQuatNear(slerpFlat(a, b, 0), a, 1e-15, "t = 0");
    expectQuatNear(slerpFlat(a, b, 1), b, 1e-15, "t = 1");
    const double total = angleBetween(a, b);
    for (int i = 0; i <= 10; ++i) {
        const double t = i / 10.0;
        EXPECT_NEAR(angleBetween(a, slerpFlat(a, b, t)), t * total, 1e-7);
    }
    EXPECT_EQ(slerpFlat(a, a, 0.3), a);
}

// Quaternion.slerpFlat as three.js r187 writes it (src/math/Quaternion.js), step by step,
// with no shortcut for the ends.
Quat threeSlerpFlat(Quat a, Quat b, double t)
{
    if (a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z) return a;
    double d = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
    if (d < 0) {
        b = {-b.x, -b.y, -b.z, -b.w};
        d = -d;
    }
    double s = 1 - t;
    if (d < 0.9995) {
        const double theta = std::acos(d), sine = std::sin(theta);
        s = std::sin(s * theta) / sine;
        t = std::sin(t * theta) / sine;
        return {a.x * s + b.x * t, a.y * s + b.y * t, a.z * s + b.z * t, a.w * s + b.w * t};
    }
    Quat r{a.x * s + b.x * t, a.y * s + b.y * t, a.z * s + b.z * t, a.w * s + b.w * t};
    const double f = 1 / std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w);
    return {r.x * f, r.y * f, r.z * f, r.w * f};
}

TEST(Rotation, SlerpFlatAtItsEndsIsThreeJsBitForBit)
{
    // slerpFlat skips the trigonometry at t = 0 and t = 1 (an additive layer applies
    // base * add with a slerpFlat at 1 on every node); the result must stay the one
    // three.js computes, to the last bit, in both branches, with non-unit keys and a
    // negative dot.
    const Quat far1{0.1, 0.7, -0.2, 0.68}, far2{-0.5, 0.1, 0.3, -0.79};
    const Quat near1{0.001, 0.002, 0.003, 1.01}, near2{-0.0012, -0.0021, -0.0029, -0.999};
    for (const auto& [a, b] : {std::pair{far1, far2}, std::pair{far2, far1}, std::pair{near1, near2}, std::pair{near2, near1}})
        for (const double t : {0.0, 1.0}) {
            const Quat mine = slerpFlat(a, b, t), three = threeSlerpFlat(a, b, t);
            EXPECT_EQ(mine.x, three.x) << t;
            EXPECT_EQ(mine.y, three.y) << t;
            EXPECT_EQ(mine.z, three.z) << t;
            EXPECT_EQ(mine.w, three.w) << t;
        }
}

TEST(Rotation, SlerpFlatTakesTheShortestPathForNegativeDot)
{
    // -q90z is the same rotation as q90z with a negative dot against the identity: the
    // result must go 45 degrees the short way, not through the long arc.
    const Quat b = -axisAngle(2, kPi / 2);
    ASSERT_LT(dot(Quat{}, b), 0);
    const Quat half = slerpFlat(Quat{}, b, 0.5);
    EXPECT_NEAR(angleBetween(half, axisAngle(2, kPi / 4)), 0, 1e-7);
    EXPECT_NEAR(norm(half), 1, 1e-12);
    // q to -q: the same rotation all the way.
    const Quat q = axisAngle(1, 0.8);
    for (double t : {0.25, 0.5, 0.75}) EXPECT_NEAR(angleBetween(slerpFlat(q, -q, t), q), 0, 1e-7);
}

TEST(Rotation, SlerpFlatNearParallelLerpsAndNormalises)
{
    // dot >= 0.9995 takes the lerp branch; the result is still unit and between the two.
    const Quat a = axisAngle(2, 0.01), b = axisAngle(2, 0.03);
    ASSERT_GE(dot(a, b), 0.9995);
    const Quat half = slerpFlat(a, b, 0.5);
    EXPECT_NEAR(norm(half), 1, 1e-15);
    EXPECT_NEAR(angleBetween(half, axisAngle(2, 0.02)), 0, 1e-7);
    // Negative dot in the lerp branch as well.
    const Quat halfNeg = slerpFlat(a, -b, 0.5);
    EXPECT_NEAR(angleBetween(halfNeg, axisAngle(2, 0.02)), 0, 1e-7);
}

}  // namespace
}  // namespace kinema
