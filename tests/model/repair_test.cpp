// Rotation repairs (model/repair.h, model/repair_plan.h) on synthetic tracks whose right
// answers are known by hand; every repair that claims to keep the motion is sampled
// before and after.
#include "model/repair.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/evaluate.h"
#include "model/history.h"
#include "model/repair_plan.h"
#include "repair_docs.h"

namespace kinema {
namespace {

using namespace test;

const Track& only(const Document& doc) { return *doc.clips[0]->tracks[0]; }

// Largest angle (degrees) between what two tracks play, at 2001 times over [t0, t1].
double playedDifference(const Track& a, const Track& b, double t0, double t1)
{
    double worst = 0;
    for (int i = 0; i <= 2000; ++i) {
        const double t = t0 + (t1 - t0) * i / 2000;
        worst = std::max(worst, angle(rotationAt(a, t, {}), rotationAt(b, t, {})));
    }
    return worst / kDeg;
}

// --- hemisphere ---

TEST(Hemisphere, NegatesLinearKeysAcrossANegativeDotAndKeepsTheMotion)
{
    const Quat q90 = aboutZ(kPi / 2);
    const Document doc = docWith({quatTrack(Interpolation::Linear, {qkey(0, {}), qkey(1, -q90), qkey(2, aboutZ(kPi))})});
    const RepairResult r = hemisphereContinuity(doc);
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].keys, std::vector<std::size_t>({1}));
    const auto& keys = only(r.doc).rotation->keys;
    EXPECT_EQ(keys[1].value, q90);
    // Key 2 (180 degrees, w = 0) had dot -0.707 with -q90 and +0.707 with q90: now it keeps.
    EXPECT_EQ(keys[2].value, aboutZ(kPi));
    EXPECT_LT(playedDifference(only(doc), only(r.doc), -0.5, 2.5), 1e-9);
    EXPECT_LT(r.changes[0].maxDeviation, 1e-9);
}

// A smooth turn about Z of pi per second, keyed every half second with exact tangents
// q'(t) = pi/2 (0, 0, cos(theta/2), -sin(theta/2)); the end tangents that are never
// played are zero.
std::vector<QuatKey> smoothTurn()
{
    std::vector<QuatKey> keys;
    for (int i = 0; i <= 4; ++i) {
        const double t = 0.5 * i, th = kPi * t;
        const Quat d{0, 0, kPi / 2 * std::cos(th / 2), -kPi / 2 * std::sin(th / 2)};
        keys.push_back(qkey(t, aboutZ(th), d, d));
    }
    keys.front().inTangent = keys.back().outTangent = {0, 0, 0, 0};  // never played
    return keys;
}

TEST(Hemisphere, KeysSignCanonicalisedWithoutTheirTangentsGetThemBack)
{
    // Blender-style: keys with w < 0 negated (t = 1.5: 270 degrees, t = 2: 360), tangents left.
    std::vector<QuatKey> broken = smoothTurn();
    for (QuatKey& k : broken)
        if (k.value.w < 0) k.value = -k.value;
    ASSERT_LT(dot(broken[2].value, broken[3].value), 0);
    const Document doc = docWith({quatTrack(Interpolation::Cubic, broken)});
    const RepairResult r = hemisphereContinuity(doc);
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].keys, std::vector<std::size_t>({3, 4}));
    // The original keys and tangents, exactly.
    EXPECT_EQ(only(r.doc).rotation->keys, smoothTurn());
}

TEST(Hemisphere, KeysNegatedWithTheirTangentsAreNegatedBackWithThem)
{
    std::vector<QuatKey> flipped = smoothTurn();
    for (QuatKey& k : flipped)
        if (k.value.w < 0) k = qkey(k.time, -k.value, -k.inTangent, -k.outTangent);
    const RepairResult r = hemisphereContinuity(docWith({quatTrack(Interpolation::Cubic, flipped)}));
    EXPECT_EQ(only(r.doc).rotation->keys, smoothTurn());
}

TEST(Hemisphere, RefusesAnEulerTrackByNameAndSkipsItOtherwise)
{
    const Document doc = docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0)}, {key(0, 0)}, {key(0, 0)})});
    RepairOptions o;
    o.tracks = {{0, 0}};
    EXPECT_THROW(hemisphereContinuity(doc, o), EditError);
    EXPECT_TRUE(hemisphereContinuity(doc).changes.empty());
}

// --- normalize ---

TEST(Normalize, ScalesKeysAndTheirTangentsToUnitLength)
{
    const Document doc = docWith({quatTrack(Interpolation::Cubic, {qkey(0, {0, 0, 0, 2}, {0, 0, 0, 0}, {0, 0, 4, 0}),
                                                                   qkey(1, {0, 0, 0.0001, 1.0000001}), qkey(2, {0, 0, 0, 0})})});
    const RepairResult r = normalizeQuaternions(doc);
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].keys, std::vector<std::size_t>({0, 2}));
    const auto& keys = only(r.doc).rotation->keys;
    EXPECT_EQ(keys[0].value, (Quat{0, 0, 0, 1}));
    EXPECT_EQ(keys[0].outTangent, (Quat{0, 0, 2, 0}));
    EXPECT_EQ(keys[1].value, (Quat{0, 0, 0.0001, 1.0000001}));  // within 1e-3 of unit: kept
    EXPECT_EQ(keys[2].value, (Quat{0, 0, 0, 1}));               // zero: the identity
}

TEST(Normalize, KeepsTheKeysRotationsAndMakesSlerpTrueBetweenThem)
{
    // slerpFlat takes acos of the raw dot product, so non-unit keys bend the path between
    // them; at the keys the rotation is the same, and between them it becomes true slerp:
    // about Z by 0.2 + 0.9 t on [0, 1] and 1.1 + 0.4 (t - 1) on [1, 2].
    const Document doc = docWith({quatTrack(Interpolation::Linear, {qkey(0, aboutZ(0.2) * 1.3), qkey(1, aboutZ(1.1) * 0.8), qkey(2, aboutZ(1.5))})});
    const RepairResult r = normalizeQuaternions(doc);
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].keys, std::vector<std::size_t>({0, 1}));
    for (const QuatKey& k : only(r.doc).rotation->keys) EXPECT_NEAR(norm(k.value), 1, 1e-15);
    for (double t : {0.0, 1.0, 2.0}) EXPECT_LT(angle(rotationAt(only(doc), t, {}), rotationAt(only(r.doc), t, {})), 1e-12);
    for (int i = 0; i <= 200; ++i) {
        const double t = i / 100.0;
        EXPECT_LT(angle(rotationAt(only(r.doc), t, {}), aboutZ(t <= 1 ? 0.2 + 0.9 * t : 1.1 + 0.4 * (t - 1))), 1e-9) << t;
    }
    // The report says how far the path moved (here several degrees: the input's path was bent).
    EXPECT_NEAR(r.changes[0].maxDeviation, playedDifference(only(doc), only(r.doc), 0, 2), 0.05);
}

// --- Euler filter ---

TEST(EulerFilter, PicksTheFlippedTripleInTheTracksOwnOrder)
{
    // ZXY: first angle z, middle x, last y. (x, y, z) = (pi - 0.2, pi, pi) is the rotation
    // (0.2, 0, 0): z + pi, pi - x, y + pi = (2 pi, 0.2, 2 pi), unwrapped to 0.
    const Document doc = docWith({eulerTrack(EulerOrder::ZXY, {key(0, 0), key(1, kPi - 0.2)}, {key(0, 0), key(1, kPi)},
                                             {key(0, 0), key(1, kPi)})});
    const RepairResult r = eulerFilter(doc);
    ASSERT_EQ(r.changes.size(), 1u);
    const Track& t = only(r.doc);
    EXPECT_NEAR(t.curves[0]->keys[1].value, 0.2, 1e-12);
    EXPECT_NEAR(t.curves[1]->keys[1].value, 0, 1e-12);
    EXPECT_NEAR(t.curves[2]->keys[1].value, 0, 1e-12);
    // Same rotation at the key, in three.js's formula for ZXY.
    EXPECT_LT(angle(quatFromEuler({kPi - 0.2, kPi, kPi}, EulerOrder::ZXY), quatFromEuler({0.2, 0, 0}, EulerOrder::ZXY)), 1e-12);
}

TEST(EulerFilter, UnwrapsWholeTurnsAndTheXyzFamily)
{
    // XYZ key 2: (pi, pi - 0.3, pi) is (0, 0.3, 0); key 1: 2 pi + 0.1 about X is 0.1.
    const Document doc = docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0), key(1, 2 * kPi + 0.1), key(2, kPi)},
                                             {key(0, 0), key(1, 0), key(2, kPi - 0.3)}, {key(0, 0), key(1, 0), key(2, kPi)})});
    const RepairResult result = eulerFilter(doc);
    const Track& t = only(result.doc);
    EXPECT_NEAR(t.curves[0]->keys[1].value, 0.1, 1e-12);
    EXPECT_NEAR(t.curves[0]->keys[2].value, 0, 1e-12);
    EXPECT_NEAR(t.curves[1]->keys[2].value, 0.3, 1e-12);
    EXPECT_NEAR(t.curves[2]->keys[2].value, 0, 1e-12);
}

TEST(EulerFilter, CurvesWithDifferentKeyTimesUnwrapEachCurve)
{
    const Document doc = docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0), key(1, 5)}, {key(0.5, 1)}, {})});
    const RepairResult result = eulerFilter(doc);
    const Track& t = only(result.doc);
    EXPECT_NEAR(t.curves[0]->keys[1].value, 5 - 2 * kPi, 1e-12);
}

// --- densify ---

TEST(Densify, LinearEulerSpinOf720DegreesGetsAKeyEvery90)
{
    const Document doc = docWith({eulerTrack(EulerOrder::XYZ, {}, {}, {key(0, 0, Interpolation::Linear, TangentMode::Linear), key(2, 4 * kPi)})});
    const RepairResult r = densifyRotations(doc);
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].keysAdded, 7u);
    const auto& keys = only(r.doc).curves[2]->keys;
    ASSERT_EQ(keys.size(), 9u);
    for (std::size_t k = 0; k < keys.size(); ++k) {
        EXPECT_DOUBLE_EQ(keys[k].time, 0.25 * static_cast<double>(k));
        EXPECT_NEAR(keys[k].value, kPi / 2 * static_cast<double>(k), 1e-12);
    }
    EXPECT_LT(playedDifference(only(doc), only(r.doc), -0.5, 2.5), 1e-9);
}

TEST(Densify, CubicEulerSpinKeepsItsShapeAndStepsStayWithin90Degrees)
{
    // Flat ends: z(t) = 4 pi (3 s^2 - 2 s^3), s = t / 2.
    const Document doc = docWith({eulerTrack(EulerOrder::YXZ, {}, {}, {key(0, 0), key(2, 4 * kPi)})});
    const RepairResult r = densifyRotations(doc);
    const Curve& z = *only(r.doc).curves[2];
    ASSERT_GT(z.keys.size(), 8u);
    for (std::size_t k = 1; k < z.keys.size(); ++k) EXPECT_LE(z.keys[k].value - z.keys[k - 1].value, kPi / 2 + 1e-12);
    for (int i = 0; i <= 400; ++i) {
        const double t = 2.0 * i / 400, s = t / 2;
        EXPECT_NEAR(evaluate(z, t), 4 * kPi * (3 * s * s - 2 * s * s * s), 1e-9) << t;
    }
}

TEST(Densify, LinearQuaternionsGetSlerpMidpoints)
{
    const Document doc = docWith({quatTrack(Interpolation::Linear, {qkey(0, {}), qkey(1, aboutZ(170 * kDeg))})});
    const RepairResult r = densifyRotations(doc);
    const auto& keys = only(r.doc).rotation->keys;
    ASSERT_EQ(keys.size(), 3u);
    EXPECT_DOUBLE_EQ(keys[1].time, 0.5);
    EXPECT_LT(angle(keys[1].value, aboutZ(85 * kDeg)), 1e-12);
    EXPECT_LT(playedDifference(only(doc), only(r.doc), 0, 1), 1e-9);
    // Within the angle given: no keys.
    RepairOptions o;
    o.maxStepDegrees = 175;
    EXPECT_TRUE(densifyRotations(doc, o).changes.empty());
}

TEST(Densify, CubicQuaternionsFollowTheCubicWithinTolerance)
{
    // 180 degrees about Z in one second, exact tangents (pi/2)(0, 0, cos, -sin) of half angles.
    const Quat d0{0, 0, kPi / 2, 0}, d1{0, 0, 0, -kPi / 2};
    const Document doc = docWith({quatTrack(Interpolation::Cubic, {qkey(0, {}, d0, d0), qkey(1, aboutZ(kPi), d1, d1)})});
    const RepairResult r = densifyRotations(doc);
    const auto& keys = only(r.doc).rotation->keys;
    ASSERT_GE(keys.size(), 3u);
    for (std::size_t k = 1; k < keys.size(); ++k) EXPECT_LE(angle(keys[k - 1].value, keys[k].value), kPi / 2 + 1e-12);
    EXPECT_LT(playedDifference(only(doc), only(r.doc), 0, 1), 0.01);
    EXPECT_LT(r.changes[0].maxDeviation, 0.01);
}

// --- conversions ---

TEST(EulerToQuaternion, FollowsTheEulerMotionWithinTheBoundInEveryOrder)
{
    for (EulerOrder order : kAllEulerOrders) {
        const Document doc = docWith({eulerTrack(order, {key(0, 0.3), key(1, -1.2), key(2, 2.5)}, {key(0, -0.4), key(1, 0.9), key(2, 0.2)},
                                                 {key(0, 1.0), key(1, 4.0), key(2, -0.5)})});
        const RepairResult r = eulerToQuaternion(doc);
        ASSERT_EQ(r.changes.size(), 1u);
        const Track& q = only(r.doc);
        EXPECT_EQ(q.kind, TrackKind::QuatRotation);
        EXPECT_EQ(q.rotation->interpolation, Interpolation::Cubic);
        // Against three.js's setFromEuler of the Euler curves (model/rotation.h).
        double worst = 0;
        for (int i = 0; i <= 2000; ++i) {
            const double t = 2.0 * i / 2000;
            const glm::dvec3 e(evaluate(*only(doc).curves[0], t), evaluate(*only(doc).curves[1], t), evaluate(*only(doc).curves[2], t));
            worst = std::max(worst, angle(quatFromEuler(e, order), evaluate(*q.rotation, t)));
        }
        EXPECT_LT(worst / kDeg, 0.01) << toString(order);
        EXPECT_LE(worst / kDeg, r.changes[0].maxDeviation * 1.01 + 1e-9) << "the reported bound covers what was measured";
    }
}

TEST(EulerToQuaternion, StepKeysBecomeStepQuaternions)
{
    const Document doc = docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0, Interpolation::Constant), key(1, kPi / 2, Interpolation::Constant)}, {}, {})});
    const RepairResult result = eulerToQuaternion(doc);
    const Track& q = only(result.doc);
    EXPECT_EQ(q.rotation->interpolation, Interpolation::Constant);
    ASSERT_EQ(q.rotation->keys.size(), 2u);
    EXPECT_LT(angle(q.rotation->keys[1].value, aboutAxis(0, kPi / 2)), 1e-12);
}

TEST(QuaternionToEuler, ThreeTurnsAboutZBecomeAnUnwrappedCurve)
{
    std::vector<QuatKey> keys;
    for (int i = 0; i <= 18; ++i) keys.push_back(qkey(i / 6.0, aboutZ(i * 60 * kDeg)));
    const Document doc = docWith({quatTrack(Interpolation::Linear, keys)});
    const RepairResult r = quaternionToEuler(doc, EulerOrder::XYZ);
    const Track& e = only(r.doc);
    EXPECT_EQ(e.kind, TrackKind::EulerRotation);
    EXPECT_EQ(e.order, EulerOrder::XYZ);
    EXPECT_NEAR(e.curves[2]->keys.back().value, 6 * kPi, 1e-6);  // three whole turns
    EXPECT_NEAR(e.curves[0]->keys.back().value, 0, 1e-6);
    EXPECT_LT(playedDifference(only(doc), e, 0, 3), 0.011);
}

TEST(QuaternionToEuler, EveryOrderIsContinuousAndWithinTheBound)
{
    const Document doc = docWith({quatTrack(Interpolation::Linear, {qkey(0, quatFromEuler({0.3, -0.5, 1.0}, EulerOrder::XYZ)),
                                                                    qkey(1, quatFromEuler({1.1, 0.4, 2.0}, EulerOrder::XYZ)),
                                                                    qkey(2, quatFromEuler({-0.6, 1.0, 2.9}, EulerOrder::XYZ))})});
    for (EulerOrder order : kAllEulerOrders) {
        const RepairResult r = quaternionToEuler(doc, order);
        const Track& e = only(r.doc);
        EXPECT_EQ(e.order, order);
        EXPECT_LT(playedDifference(only(doc), e, 0, 2), 0.011) << toString(order);
        // Continuous: no angle jumps between samples 1 ms apart.
        for (int i = 1; i <= 2000; ++i)
            for (int c = 0; c < 3; ++c)
                ASSERT_LT(std::abs(evaluate(*e.curves[c], i * 1e-3) - evaluate(*e.curves[c], (i - 1) * 1e-3)), 0.05) << toString(order);
    }
}

TEST(ChangeEulerOrder, KeepsTheMotionAndReinterpretKeepsTheNumbers)
{
    const Document doc = docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0.2), key(1, 1.4)}, {key(0, 0.1), key(1, -0.8)}, {key(0, 0), key(1, 2.2)})});
    const RepairResult changed = changeEulerOrder(doc, EulerOrder::ZYX);
    EXPECT_EQ(only(changed.doc).order, EulerOrder::ZYX);
    EXPECT_LT(playedDifference(only(doc), only(changed.doc), 0, 1), 0.011);

    const RepairResult re = reinterpretEulerOrder(doc, EulerOrder::ZYX);
    EXPECT_EQ(only(re.doc).order, EulerOrder::ZYX);
    EXPECT_EQ(only(re.doc).curves, only(doc).curves);
    // The motion changes as the order says: at t = 1, three.js's ZYX of the same angles.
    EXPECT_LT(angle(rotationAt(only(re.doc), 1, {}), quatFromEuler({1.4, -0.8, 2.2}, EulerOrder::ZYX)), 1e-12);
    EXPECT_GT(re.changes[0].maxDeviation, 1);
}

// --- degrees, tangents ---

TEST(DegreesToRadians, ConvertsFlaggedTracksOnly)
{
    const Document doc = docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0), key(1, 90, Interpolation::Cubic, TangentMode::Broken, 30, 30), key(2, -45)}, {}, {}),
                                  eulerTrack(EulerOrder::XYZ, {key(0, 0), key(1, 1.5)}, {}, {})});
    const RepairResult r = degreesToRadians(doc);
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].track.track, 0u);
    const auto& keys = r.doc.clips[0]->tracks[0]->curves[0]->keys;
    EXPECT_NEAR(keys[1].value, kPi / 2, 1e-15);
    EXPECT_NEAR(keys[1].outSlope, kPi / 6, 1e-15);
    EXPECT_NEAR(keys[2].value, -kPi / 4, 1e-15);
    EXPECT_EQ(*r.doc.clips[0]->tracks[1], *doc.clips[0]->tracks[1]);
}

TEST(ZeroEndTangents, ClearsUnplayedSlopesOfBrokenKeysWithoutChangingTheMotion)
{
    const Document doc = docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0, Interpolation::Cubic, TangentMode::Broken, 3, 1), key(1, 1, Interpolation::Cubic, TangentMode::Broken, 1, -2)},
                                             {key(0, 0, Interpolation::Cubic, TangentMode::Auto), key(1, 1, Interpolation::Cubic, TangentMode::Auto)}, {})});
    const RepairResult r = zeroEndTangents(doc);
    const Track& t = only(r.doc);
    EXPECT_EQ(t.curves[0]->keys[0].inSlope, 0);
    EXPECT_EQ(t.curves[0]->keys[0].outSlope, 1);
    EXPECT_EQ(t.curves[0]->keys[1].outSlope, 0);
    EXPECT_EQ(t.curves[1], only(doc).curves[1]);  // auto slopes are the mode's
    EXPECT_EQ(playedDifference(only(doc), t, -1, 2), 0);
}

TEST(FlattenConstant, ZeroesTheSlopesThatMadeAStillChannelRock)
{
    const Document doc = docWith({eulerTrack(EulerOrder::XYZ, {key(0, 0.5, Interpolation::Cubic, TangentMode::Broken, 0, 2), key(1, 0.5, Interpolation::Cubic, TangentMode::Broken, -1, 0)}, {}, {}),
                                  quatTrack(Interpolation::Cubic, {qkey(0, aboutZ(0.3), {}, {0, 0, 1, 0}), qkey(1, aboutZ(0.3))})});
    const RepairResult r = flattenConstantChannels(doc);
    EXPECT_EQ(r.changes.size(), 2u);
    for (int i = 0; i <= 100; ++i) {
        EXPECT_EQ(evaluate(*r.doc.clips[0]->tracks[0]->curves[0], i / 100.0), 0.5);
        EXPECT_LT(angle(evaluate(*r.doc.clips[0]->tracks[1]->rotation, i / 100.0), aboutZ(0.3)), 1e-12);
    }
}

// --- the plan ---

TEST(RepairPlan, ACleanDocumentComesBackUnchanged)
{
    const Document doc = docWith({eulerTrack(EulerOrder::ZXY, {key(0, 0.1), key(1, 0.7)}, {key(0, 0), key(1, -0.4)}, {key(0, 1), key(1, 2)}),
                                  quatTrack(Interpolation::Cubic, smoothTurn(), 2)});
    const RepairPlanResult r = repairDocument(doc);
    EXPECT_TRUE(r.before.empty());
    EXPECT_TRUE(r.changes.empty());
    EXPECT_EQ(r.doc, doc);
}

TEST(RepairPlan, FixesWhatDiagnoseSuggestsAndIsOneUndoStep)
{
    std::vector<QuatKey> broken = smoothTurn();
    for (QuatKey& k : broken)
        if (k.value.w < 0) k.value = -k.value;
    broken[1] = qkey(broken[1].time, broken[1].value * 1.01, broken[1].inTangent * 1.01, broken[1].outTangent * 1.01);
    const Document doc = docWith({quatTrack(Interpolation::Cubic, broken)});
    History history(doc);
    const RepairPlanResult r = repairDocument(doc);
    EXPECT_FALSE(r.before.empty());
    EXPECT_TRUE(r.after.empty());
    history.push(r.doc, "Fix rotations");
    EXPECT_LT(playedDifference(quatTrack(Interpolation::Cubic, smoothTurn()), only(history.current()), 0, 2), 1e-6);
    history.undo();
    EXPECT_EQ(history.current(), doc);
}

TEST(RepairPlan, OnlyRunsWhatItIsAskedAndRefusesUnknownNames)
{
    const Document doc = docWith({quatTrack(Interpolation::Linear, {qkey(0, {}), qkey(1, -aboutZ(170 * kDeg))})});
    RepairPlanOptions o;
    o.only = {"quaternion-sign-flip"};
    const RepairPlanResult r = repairDocument(doc, o);
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].operation, "hemisphere");
    o.only = {"no-such-thing"};
    EXPECT_THROW(repairDocument(doc, o), EditError);
    o.only = {"to-euler"};
    EXPECT_THROW(repairDocument(doc, o), EditError);  // needs an order
}

}  // namespace
}  // namespace kinema
