// diagnose() (model/diagnose.h): each kind on a track made to contain it, with the keys
// it names, and nothing on clean tracks.
#include "model/diagnose.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "repair_docs.h"

namespace kinema {
namespace {

using namespace test;

std::vector<Finding> ofKind(const std::vector<Finding>& all, const std::string& kind)
{
    std::vector<Finding> out;
    std::copy_if(all.begin(), all.end(), std::back_inserter(out), [&](const Finding& f) { return f.kind == kind; });
    return out;
}

std::string kinds(const std::vector<Finding>& all)
{
    std::string s;
    for (const Finding& f : all) s += f.kind + " (" + f.message + "); ";
    return s;
}

TEST(Diagnose, SignFlipIsAnErrorForCubicAndInfoForLinear)
{
    for (Interpolation i : {Interpolation::Linear, Interpolation::Cubic}) {
        const auto f = ofKind(diagnose(docWith({quatTrack(i, {qkey(0, {}), qkey(1, aboutZ(0.5)), qkey(2, -aboutZ(1.0))})})), "quaternion-sign-flip");
        ASSERT_EQ(f.size(), 1u);
        EXPECT_EQ(f[0].keys, std::vector<std::size_t>({2}));
        EXPECT_EQ(f[0].times, std::vector<double>({2}));
        EXPECT_EQ(f[0].severity, i == Interpolation::Cubic ? Severity::Error : Severity::Info);
        EXPECT_EQ(f[0].fix, "hemisphere");
    }
}

TEST(Diagnose, CubicNormDipAcrossASignFlip)
{
    // identity to -(20 degrees about Z), zero tangents: halfway the Hermite is
    // (0, 0, -0.087, 0.008)/2-ish, far below 0.5 in norm.
    const auto all = diagnose(docWith({quatTrack(Interpolation::Cubic, {qkey(0, {}), qkey(1, -aboutZ(20 * kDeg))})}));
    const auto f = ofKind(all, "cubic-norm-dip");
    ASSERT_EQ(f.size(), 1u) << kinds(all);
    EXPECT_EQ(f[0].keys, std::vector<std::size_t>({0}));
    EXPECT_EQ(f[0].severity, Severity::Error);
    EXPECT_EQ(f[0].fix, "hemisphere");
    // The same keys on one hemisphere: no dip.
    EXPECT_TRUE(diagnose(docWith({quatTrack(Interpolation::Cubic, {qkey(0, {}), qkey(1, aboutZ(20 * kDeg))})})).empty());
}

TEST(Diagnose, RotationGaps)
{
    // Euler: exactly 180 degrees is a gap, 179 is not.
    const auto euler = ofKind(diagnose(docWith({eulerTrack(EulerOrder::XYZ, {}, {key(0, 0, Interpolation::Linear), key(1, kPi), key(2, kPi + 179 * kDeg)}, {})})), "rotation-gap");
    ASSERT_EQ(euler.size(), 1u);
    EXPECT_EQ(euler[0].keys, std::vector<std::size_t>({1}));
    EXPECT_EQ(euler[0].fix, "densify");
    // Quaternions: more than 90 degrees.
    const auto quat = ofKind(diagnose(docWith({quatTrack(Interpolation::Linear, {qkey(0, {}), qkey(1, aboutZ(kPi / 2)), qkey(2, aboutZ(kPi / 2 + 91 * kDeg))})})), "rotation-gap");
    ASSERT_EQ(quat.size(), 1u);
    EXPECT_EQ(quat[0].keys, std::vector<std::size_t>({2}));
    // A constant Euler segment jumps: nothing to lose.
    EXPECT_TRUE(ofKind(diagnose(docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0, Interpolation::Constant), key(1, 4)}, {}, {})})), "rotation-gap").empty());
}

TEST(Diagnose, NumbersNoRepairCanGuess)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto all = diagnose(docWith({quatTrack(Interpolation::Linear, {qkey(0, {}), qkey(1, {nan, 0, 0, 1})}),
                                       eulerTrack(EulerOrder::XYZ, {key(0, 0), key(0, 1)}, {}, {}),
                                       quatTrack(Interpolation::Linear, {qkey(0, {0, 0, 0, 1.01}), qkey(1, {0, 0, 0, 1.0005})})}));
    const auto nonFinite = ofKind(all, "non-finite"), times = ofKind(all, "non-increasing-times"), unit = ofKind(all, "non-unit-quaternion");
    ASSERT_EQ(nonFinite.size(), 1u);
    EXPECT_EQ(nonFinite[0].keys, std::vector<std::size_t>({1}));
    EXPECT_EQ(nonFinite[0].severity, Severity::Error);
    EXPECT_EQ(nonFinite[0].fix, "");
    ASSERT_EQ(times.size(), 1u);
    EXPECT_EQ(times[0].track.track, 1u);
    EXPECT_EQ(times[0].keys, std::vector<std::size_t>({1}));
    ASSERT_EQ(unit.size(), 1u);
    EXPECT_EQ(unit[0].keys, std::vector<std::size_t>({0}));  // 1.0005 is within 1e-3
    EXPECT_EQ(unit[0].fix, "normalize");
}

TEST(Diagnose, GimbalIsTheMiddleAngleOfTheTracksOrder)
{
    // XYZ's middle angle is Y; ZXY's is X.
    const auto xyz = ofKind(diagnose(docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0), key(1, 0)}, {key(0, 0), key(1, 89.5 * kDeg)}, {key(0, 0), key(1, 0)})})), "gimbal");
    ASSERT_EQ(xyz.size(), 1u);
    EXPECT_EQ(xyz[0].keys, std::vector<std::size_t>({1}));
    EXPECT_EQ(xyz[0].severity, Severity::Info);
    EXPECT_TRUE(ofKind(diagnose(docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0)}, {key(0, 88 * kDeg)}, {key(0, 0)})})), "gimbal").empty());
    EXPECT_TRUE(ofKind(diagnose(docWith({eulerTrack(EulerOrder::ZXY, {key(0, 0)}, {key(0, 89.5 * kDeg)}, {key(0, 0)})})), "gimbal").empty());
    EXPECT_EQ(ofKind(diagnose(docWith({eulerTrack(EulerOrder::ZXY, {key(0, -90.5 * kDeg)}, {key(0, 0)}, {key(0, 0)})})), "gimbal").size(), 1u);
}

TEST(Diagnose, ConstantWithTangentsAndEndTangents)
{
    const auto all = diagnose(docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0.5, Interpolation::Cubic, TangentMode::Broken, 0, 0.3), key(1, 0.5)}, {}, {}),
                                       quatTrack(Interpolation::Cubic, {qkey(0, {}, {0, 0, 1, 0}, {}), qkey(1, aboutZ(0.4))})}));
    const auto constant = ofKind(all, "constant-with-tangents"), ends = ofKind(all, "end-tangents");
    ASSERT_EQ(constant.size(), 1u) << kinds(all);
    EXPECT_EQ(constant[0].track.track, 0u);
    EXPECT_EQ(constant[0].fix, "flatten-constant");
    ASSERT_EQ(ends.size(), 1u) << kinds(all);
    EXPECT_EQ(ends[0].track.track, 1u);
    EXPECT_EQ(ends[0].keys, std::vector<std::size_t>({0}));
    EXPECT_EQ(ends[0].severity, Severity::Info);
}

TEST(Diagnose, DegreesStoredAsRadians)
{
    // A rocking 30 degrees stored as 30 "radians".
    const auto rocking = ofKind(diagnose(docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0), key(1, 30), key(2, -30), key(3, 0)}, {}, {})})), "degrees-as-radians");
    ASSERT_EQ(rocking.size(), 1u);
    EXPECT_EQ(rocking[0].fix, "degrees-to-radians");
    // Four slow turns in radians (one a second) are a spin, not degrees.
    EXPECT_TRUE(ofKind(diagnose(docWith({eulerTrack(EulerOrder::XYZ, {}, {}, {key(0, 0), key(4, 8 * kPi)})})), "degrees-as-radians").empty());
    // 90 "radians" in one second (14 turns a second) is degrees.
    EXPECT_EQ(ofKind(diagnose(docWith({eulerTrack(EulerOrder::XYZ, {}, {}, {key(0, 0), key(1, 90)})})), "degrees-as-radians").size(), 1u);
}

TEST(Diagnose, DuplicateTargetsInOneClip)
{
    const auto all = diagnose(docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0)}, {}, {}), quatTrack(Interpolation::Linear, {qkey(0, {})})}));
    const auto f = ofKind(all, "duplicate-target");
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].track.track, 1u);
    EXPECT_EQ(f[0].severity, Severity::Error);
}

TEST(Diagnose, CleanTracksHaveNoFindings)
{
    std::vector<QuatKey> keys;
    for (int i = 0; i <= 8; ++i) keys.push_back(qkey(i * 0.25, multiply(aboutAxis(i % 3, 0.3), aboutZ(0.4 * i))));
    const auto all = diagnose(docWith({eulerTrack(EulerOrder::YZX, {key(0, 0.1), key(1, 1.2), key(2, -0.3)}, {key(0, 0), key(2, 0.8)}, {}),
                                       quatTrack(Interpolation::Linear, keys, 2)}));
    EXPECT_TRUE(all.empty()) << kinds(all);
}

}  // namespace
}  // namespace kinema
