// Kinema's rotation math against three.js r187 itself (run in Node): Euler <-> quaternion
// for all six orders, including the gimbal band of Euler.setFromRotationMatrix, and
// quaternion <-> rotation matrix. Golden values come from three.js, never from Kinema.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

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
// Euler.setFromRotationMatrix takes the gimbal branch when |middle element| >= this.
constexpr double kGimbalThreshold = 0.9999999;
// Inputs whose middle element lies this close to the threshold are left out: there a
// 1-ulp difference in the matrix may pick the other branch, which is not a disagreement.
constexpr double kThresholdGuard = 1e-12;

struct EulerCase {
    glm::dvec3 angles;
    EulerOrder order;
};

// The angle three returns in [-pi/2, pi/2] (the order's middle letter): 0 = x, 1 = y, 2 = z.
int middleAxis(EulerOrder order)
{
    switch (order) {
    case EulerOrder::ZXY:
    case EulerOrder::YXZ: return 0;
    case EulerOrder::XYZ:
    case EulerOrder::ZYX: return 1;
    case EulerOrder::YZX:
    case EulerOrder::XZY: return 2;
    }
    return 1;
}

// The matrix element Euler.setFromRotationMatrix compares with its threshold: row-major
// (row, col) of m13, m23, m32, m31, m21 or m12 (threejs-semantics.md §7).
double middleElement(const Mat3& m, EulerOrder order)
{
    switch (order) {
    case EulerOrder::XYZ: return m.m[0][2];
    case EulerOrder::YXZ: return m.m[1][2];
    case EulerOrder::ZXY: return m.m[2][1];
    case EulerOrder::ZYX: return m.m[2][0];
    case EulerOrder::YZX: return m.m[1][0];
    case EulerOrder::XZY: return m.m[0][1];
    }
    return 0;
}

// Per order: 1,000 generic triples (a fifth of them beyond (-pi, pi]) and 400 with the
// middle angle near +-90 degrees, half inside three's gimbal band (within acos(0.9999999)
// ~ 4.47e-4 rad of +-pi/2), half just outside it, plus exactly +-pi/2.
std::vector<EulerCase> eulerCases()
{
    Rng rng(0x6b696e656d61'01);
    const double bandEdge = std::acos(kGimbalThreshold);
    std::vector<EulerCase> cases;
    for (EulerOrder order : kAllEulerOrders) {
        for (int i = 0; i < 1000; ++i) {
            const double range = i % 5 == 0 ? 3 * kPi : kPi;
            cases.push_back(
                    {{uniform(rng, -range, range), uniform(rng, -range, range), uniform(rng, -range, range)}, order});
        }
        for (int i = 0; i < 400; ++i) {
            glm::dvec3 angles{uniform(rng, -kPi, kPi), uniform(rng, -kPi, kPi), uniform(rng, -kPi, kPi)};
            double offset = i < 20 ? 0.0
                    : i % 2 == 0   ? logUniform(rng, -10, std::log10(bandEdge))
                                   : logUniform(rng, std::log10(bandEdge), -2);
            if (coin(rng)) offset = -offset;  // below or beyond 90 degrees
            angles[middleAxis(order)] = (coin(rng) ? kPi / 2 : -kPi / 2) + offset;
            cases.push_back({angles, order});
        }
    }
    return cases;
}

TEST(RotationConformance, QuatFromEulerMatchesSetFromEuler)
{
    const std::vector<EulerCase> cases = eulerCases();
    json request = {{"eulerToQuat", json::array()}};
    for (const EulerCase& c : cases)
        request["eulerToQuat"].push_back({{"angles", toJson(c.angles)}, {"order", toString(c.order)}});
    const json answers = runThree("three_math.mjs", request).at("eulerToQuat");
    ASSERT_EQ(answers.size(), cases.size());

    DiffTracker diff("quatFromEuler vs Quaternion.setFromEuler", kTolerance);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Quat q = quatFromEuler(cases[i].angles, cases[i].order);
        const double mine[4] = {q.x, q.y, q.z, q.w};
        for (int k = 0; k < 4; ++k)
            diff.add(mine[k], answers[i][k].get<double>(), [&] {
                return std::string(toString(cases[i].order)) + " angles " + text(cases[i].angles) + " component " +
                        std::to_string(k);
            });
    }
    EXPECT_TRUE(diff.verdict());
}

TEST(RotationConformance, EulerFromQuatMatchesSetFromQuaternion)
{
    // Quaternions from the Euler cases (half of them rounded to float32, as keyframes
    // are, so slightly off unit length), plus uniformly random rotations of either sign.
    Rng rng(0x6b696e656d61'02);
    struct Case {
        Quat q;
        EulerOrder order;
    };
    std::vector<Case> cases;
    int inBand[6] = {}, justOutside[6] = {};
    auto consider = [&](const Quat& q, EulerOrder order) {
        const double middle = std::abs(middleElement(matrixFromQuat(q), order));
        if (std::abs(middle - kGimbalThreshold) < kThresholdGuard) return;
        const auto o = static_cast<std::size_t>(order);
        if (middle >= kGimbalThreshold)
            ++inBand[o];
        else if (middle > kGimbalThreshold - 1e-5)
            ++justOutside[o];
        cases.push_back({q, order});
    };
    int n = 0;
    for (const EulerCase& c : eulerCases()) {
        const Quat q = quatFromEuler(c.angles, c.order);
        consider(n++ % 2 == 0 ? q : f32(q), c.order);
    }
    for (EulerOrder order : kAllEulerOrders)
        for (int i = 0; i < 500; ++i) consider(randomUnitQuat(rng), order);
    // The inputs must really exercise both branches near the threshold.
    for (EulerOrder order : kAllEulerOrders) {
        const auto o = static_cast<std::size_t>(order);
        EXPECT_GE(inBand[o], 100) << toString(order);
        EXPECT_GE(justOutside[o], 50) << toString(order);
    }

    json request = {{"quatToEuler", json::array()}};
    for (const Case& c : cases) request["quatToEuler"].push_back({{"q", toJson(c.q)}, {"order", toString(c.order)}});
    const json answers = runThree("three_math.mjs", request).at("quatToEuler");
    ASSERT_EQ(answers.size(), cases.size());

    DiffTracker diff("eulerFromQuat vs Euler.setFromQuaternion (angles mod 2pi)", kTolerance);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const glm::dvec3 e = eulerFromQuat(cases[i].q, cases[i].order);
        for (int k = 0; k < 3; ++k)
            diff.addAngle(e[k], answers[i][k].get<double>(), [&] {
                return std::string(toString(cases[i].order)) + " q " + text(cases[i].q) + " angle " + std::to_string(k);
            });
    }
    EXPECT_TRUE(diff.verdict());
}

TEST(RotationConformance, MatrixFromQuatMatchesMakeRotationFromQuaternion)
{
    Rng rng(0x6b696e656d61'03);
    std::vector<Quat> cases = {{0, 0, 0, 1}, {1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, -1}};
    for (int i = 0; i < 2000; ++i) cases.push_back(i % 2 == 0 ? randomUnitQuat(rng) : f32(randomUnitQuat(rng)));

    json request = {{"quatToMatrix", json::array()}};
    for (const Quat& q : cases) request["quatToMatrix"].push_back(toJson(q));
    const json answers = runThree("three_math.mjs", request).at("quatToMatrix");
    ASSERT_EQ(answers.size(), cases.size());

    DiffTracker diff("matrixFromQuat vs Matrix4.makeRotationFromQuaternion", kTolerance);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Mat3 m = matrixFromQuat(cases[i]);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                diff.add(m.m[r][c], answers[i][3 * r + c].get<double>(),
                        [&] { return "q " + text(cases[i]) + " m" + std::to_string(r + 1) + std::to_string(c + 1); });
    }
    EXPECT_TRUE(diff.verdict());
}

// Rotation matrix of `angle` about the unit axis (Rodrigues), built independently of
// Kinema's matrixFromQuat.
Mat3 axisAngleMatrix(double x, double y, double z, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
    Mat3 m;
    m.m[0][0] = t * x * x + c, m.m[0][1] = t * x * y - s * z, m.m[0][2] = t * x * z + s * y;
    m.m[1][0] = t * x * y + s * z, m.m[1][1] = t * y * y + c, m.m[1][2] = t * y * z - s * x;
    m.m[2][0] = t * x * z - s * y, m.m[2][1] = t * y * z + s * x, m.m[2][2] = t * z * z + c;
    return m;
}

TEST(RotationConformance, QuatFromMatrixMatchesSetFromRotationMatrix)
{
    Rng rng(0x6b696e656d61'04);
    std::vector<Mat3> cases = {Mat3{}, axisAngleMatrix(1, 0, 0, kPi), axisAngleMatrix(0, 1, 0, kPi),
            axisAngleMatrix(0, 0, 1, kPi), axisAngleMatrix(0, 0, 1, kPi / 2)};
    for (int i = 0; i < 2000; ++i) {
        double x = normal(rng), y = normal(rng), z = normal(rng);
        const double n = std::sqrt(x * x + y * y + z * z);
        cases.push_back(axisAngleMatrix(x / n, y / n, z / n, uniform(rng, -kPi, kPi)));
    }
    // setFromRotationMatrix has four branches (trace > 0, then the largest diagonal
    // element); make sure the random matrices reach all of them.
    int branch[4] = {};
    for (const Mat3& mat : cases) {
        const auto& m = mat.m;
        const int b = m[0][0] + m[1][1] + m[2][2] > 0      ? 0
                : (m[0][0] > m[1][1] && m[0][0] > m[2][2]) ? 1
                : m[1][1] > m[2][2]                        ? 2
                                                           : 3;
        ++branch[b];
    }
    for (int b = 0; b < 4; ++b) EXPECT_GE(branch[b], 100) << "branch " << b;

    json request = {{"matrixToQuat", json::array()}};
    for (const Mat3& m : cases) {
        json flat = json::array();
        for (const auto& row : m.m)
            for (double v : row) flat.push_back(v);
        request["matrixToQuat"].push_back(flat);
    }
    const json answers = runThree("three_math.mjs", request).at("matrixToQuat");
    ASSERT_EQ(answers.size(), cases.size());

    DiffTracker diff("quatFromMatrix vs Quaternion.setFromRotationMatrix", kTolerance);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Quat q = quatFromMatrix(cases[i]);
        const double mine[4] = {q.x, q.y, q.z, q.w};
        for (int k = 0; k < 4; ++k)
            diff.add(mine[k], answers[i][k].get<double>(), [&] {
                std::string rows;
                for (const auto& row : cases[i].m)
                    rows += " [" + text(row[0]) + ", " + text(row[1]) + ", " + text(row[2]) + "]";
                return "matrix" + rows + " component " + std::to_string(k);
            });
    }
    EXPECT_TRUE(diff.verdict());
}

}  // namespace
}  // namespace kinema::conformance
