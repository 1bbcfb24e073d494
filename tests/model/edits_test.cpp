// Edits (model/edits.h): each edit's effect, its invalid inputs (EditError, input
// unchanged) and structural sharing with the input document.
#include "model/edits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>

#include "model/tangents.h"
#include "model/validate.h"

namespace kinema {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Key key(double t, double v, Interpolation interpolation, TangentMode mode, double in = 0, double out = 0)
{
    Key k;
    k.time = t;
    k.value = v;
    k.inSlope = in;
    k.outSlope = out;
    k.interpolation = interpolation;
    k.tangentMode = mode;
    return k;
}

Quat aboutZ(double angle) { return {0, 0, std::sin(angle / 2), std::cos(angle / 2)}; }

QuatKey qkey(double t, Quat q) { return {t, q, {0, 0, 0, 0}, {0, 0, 0, 0}}; }

// Curve (0, 0, 0): cubic [0, 1], cubic [1, 2], linear [2, 3], constant [3, 4], cubic
// [4, 5], with every tangent mode.
Curve mainCurve()
{
    Curve c;
    c.keys = {key(0, 0, Interpolation::Cubic, TangentMode::AutoClamped),
              key(1, 2, Interpolation::Cubic, TangentMode::Auto),
              key(2, 1, Interpolation::Linear, TangentMode::Broken, 0.5, -1),
              key(3, 3, Interpolation::Constant, TangentMode::Free, 1, 1),
              key(4, 2, Interpolation::Cubic, TangentMode::Linear),
              key(5, 4, Interpolation::Cubic, TangentMode::Flat)};
    updateTangents(c);
    return c;
}

// Built afresh on every call, so a document compared with makeDoc() is compared by
// value, never by shared storage.
// Nodes 1 "root", 2 "arm" (parent 1), 3 "hand" (parent 2).
// Clip 0 "walk": track 0 translation of arm (curve 0 = mainCurve, curve 1 two keys,
//   curve 2 empty), track 1 quaternion rotation of hand, track 2 Euler ZYX of root.
// Clip 1 "run": track 0 scale of root.
Document makeDoc()
{
    Scene scene;
    Node root;
    root.id = 1;
    root.name = "root";
    Node arm;
    arm.id = 2;
    arm.name = "arm";
    arm.parent = 1;
    Node hand;
    hand.id = 3;
    hand.name = "hand";
    hand.parent = 2;
    scene.nodes = {root, arm, hand};

    Clip walk;
    walk.name = "walk";
    walk.duration = 5;
    Track t = makeTrack(2, TrackKind::Translation);
    t.curves[0] = mainCurve();
    Curve c1;
    c1.keys = {key(0, 1, Interpolation::Cubic, TangentMode::Free, 2, 2),
               key(2, 5, Interpolation::Cubic, TangentMode::Free, -1, -1)};
    t.curves[1] = c1;
    walk.tracks.emplace_back(t);
    Track q = makeTrack(3, TrackKind::QuatRotation);
    QuatCurve qc;
    qc.keys = {qkey(0, Quat{}), qkey(1, aboutZ(std::numbers::pi / 2)), qkey(2, aboutZ(std::numbers::pi))};
    q.rotation = qc;
    walk.tracks.emplace_back(q);
    Track e = makeTrack(1, TrackKind::EulerRotation);
    e.order = EulerOrder::ZYX;
    Curve ez;
    ez.keys = {key(0, 0, Interpolation::Linear, TangentMode::Linear),
               key(1, 1, Interpolation::Linear, TangentMode::Linear)};
    updateTangents(ez);
    e.curves[2] = ez;
    walk.tracks.emplace_back(e);

    Clip run;
    run.name = "run";
    run.duration = 1;
    Track s = makeTrack(1, TrackKind::Scale);
    Curve sx;
    sx.keys = {key(0, 1, Interpolation::Linear, TangentMode::Linear),
               key(1, 2, Interpolation::Linear, TangentMode::Linear)};
    s.curves[0] = sx;
    run.tracks.emplace_back(s);

    Document doc;
    doc.scene = scene;
    doc.clips = {walk, run};
    return doc;
}

const CurveRef kMain{0, 0, 0};
const CurveRef kTwoKeys{0, 0, 1};
const CurveRef kEmpty{0, 0, 2};
const TrackRef kQuat{0, 1};

std::vector<double> times(const Curve& c)
{
    std::vector<double> out;
    for (const Key& k : c.keys) out.push_back(k.time);
    return out;
}

std::vector<double> values(const Curve& c)
{
    std::vector<double> out;
    for (const Key& k : c.keys) out.push_back(k.value);
    return out;
}

// An edit with a bad argument throws EditError and the document given to it is unchanged.
void expectRejected(const std::function<void(const Document&)>& edit, const std::string& what)
{
    const Document doc = makeDoc();
    EXPECT_THROW(edit(doc), EditError) << what;
    EXPECT_EQ(doc, makeDoc()) << what;
    EXPECT_TRUE(validate(doc).empty()) << what;
}

TEST(Edits, FixtureIsValid) { EXPECT_EQ(validate(makeDoc()), std::vector<Problem>{}); }

TEST(Edits, Accessors)
{
    const Document doc = makeDoc();
    EXPECT_EQ(clipAt(doc, 1).name, "run");
    EXPECT_EQ(trackAt(doc, {0, 2}).kind, TrackKind::EulerRotation);
    EXPECT_EQ(curveAt(doc, kMain).keys.size(), 6u);
    EXPECT_THROW(clipAt(doc, 2), EditError);
    EXPECT_THROW(trackAt(doc, {0, 3}), EditError);
    EXPECT_THROW(trackAt(doc, {2, 0}), EditError);
    EXPECT_THROW(curveAt(doc, {0, 0, 3}), EditError);
    EXPECT_THROW(curveAt(doc, {0, 1, 0}), EditError);  // a quaternion track has no scalar curves
}

// --- insertKey ---

TEST(Edits, InsertKeyInTimeOrder)
{
    const Document doc = insertKey(makeDoc(), kMain, key(2.5, 7, Interpolation::Linear, TangentMode::Free, 3, 3));
    const Curve& c = curveAt(doc, kMain);
    EXPECT_EQ(times(c), (std::vector<double>{0, 1, 2, 2.5, 3, 4, 5}));
    EXPECT_EQ(c.keys[3].value, 7.0);
    EXPECT_EQ(c.keys[3].inSlope, 3.0);
    // Before the first and after the last key.
    const Document ends = insertKey(insertKey(makeDoc(), kMain, key(-1, 0, Interpolation::Cubic, TangentMode::Flat)),
                                    kMain, key(9, 0, Interpolation::Cubic, TangentMode::Flat));
    EXPECT_EQ(times(curveAt(ends, kMain)), (std::vector<double>{-1, 0, 1, 2, 3, 4, 5, 9}));
    // Into an empty curve.
    const Document empty = insertKey(makeDoc(), kEmpty, key(1, 4, Interpolation::Cubic, TangentMode::Auto, 8, 8));
    ASSERT_EQ(curveAt(empty, kEmpty).keys.size(), 1u);
    EXPECT_EQ(curveAt(empty, kEmpty).keys[0].value, 4.0);
    EXPECT_EQ(curveAt(empty, kEmpty).keys[0].inSlope, 0.0);  // one auto key: slopes 0
}

TEST(Edits, InsertKeyAtAnExistingTimeReplacesIt)
{
    const Document doc = insertKey(makeDoc(), kMain, key(3, -5, Interpolation::Cubic, TangentMode::Broken, 1, 2));
    const Curve& c = curveAt(doc, kMain);
    EXPECT_EQ(times(c), (std::vector<double>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(c.keys[3].value, -5.0);
    EXPECT_EQ(c.keys[3].interpolation, Interpolation::Cubic);
    EXPECT_EQ(c.keys[3].tangentMode, TangentMode::Broken);
}

TEST(Edits, InsertKeyRecomputesDerivedTangents)
{
    // Key 4 (Linear mode, (4, 2)) gets a new left neighbour (3.5, 0): in-slope 4.
    const Document doc = insertKey(makeDoc(), kMain, key(3.5, 0, Interpolation::Cubic, TangentMode::Free));
    const Key& k = curveAt(doc, kMain).keys[5];
    ASSERT_EQ(k.time, 4.0);
    EXPECT_NEAR(k.inSlope, 4.0, 1e-12);
    EXPECT_NEAR(k.outSlope, 2.0, 1e-12);
}

// --- insertKeyOnCurve ---

void expectSameValues(const Curve& before, const Curve& after, const std::string& what)
{
    for (int i = 0; i <= 9000; ++i) {
        const double t = -2.0 + i * 0.001;
        ASSERT_NEAR(evaluate(after, t), evaluate(before, t), 1e-9) << what << ", t = " << t;
    }
    for (const Key& k : before.keys) {
        ASSERT_NEAR(evaluate(after, k.time), evaluate(before, k.time), 1e-9) << what << " at key " << k.time;
        ASSERT_NEAR(evaluate(after, std::nextafter(k.time, -kInf)), evaluate(before, std::nextafter(k.time, -kInf)),
                    1e-9)
            << what << " just before key " << k.time;
    }
}

// Free means in == out (model/tangents.h); a key edit must never leave it otherwise.
void expectModesConsistent(const Curve& c, const std::string& what)
{
    for (std::size_t k = 0; k < c.keys.size(); ++k) {
        if (c.keys[k].tangentMode != TangentMode::Free) continue;
        EXPECT_EQ(c.keys[k].inSlope, c.keys[k].outSlope) << what << ": free key " << k;
    }
}

TEST(Edits, InsertKeyOnCurveKeepsTheValuesElsewhere)
{
    struct Case {
        CurveRef ref;
        double t;
        const char* what;
    };
    const Case cases[] = {
        {kMain, 0.5, "cubic segment, auto-clamped and auto neighbours"},
        {kMain, 1.3, "cubic segment before a linear one"},
        {kMain, 2.25, "linear segment"},
        {kMain, 3.7, "constant segment"},
        {kMain, 4.6, "cubic segment after a constant one"},
        {kMain, -1.0, "before the first key"},
        {kMain, 6.5, "after the last key"},
        {kTwoKeys, 0.7, "cubic with free keys"},
        {kTwoKeys, -0.5, "before free keys"},
        {kTwoKeys, 3.0, "after free keys"},
    };
    for (const Case& c : cases) {
        const Document before = makeDoc();
        const Document after = insertKeyOnCurve(before, c.ref, c.t);
        const Curve& a = curveAt(after, c.ref);
        const Curve& b = curveAt(before, c.ref);
        ASSERT_EQ(a.keys.size(), b.keys.size() + 1) << c.what;
        const auto it = std::find_if(a.keys.begin(), a.keys.end(), [&](const Key& k) { return k.time == c.t; });
        ASSERT_NE(it, a.keys.end()) << c.what;
        EXPECT_NEAR(it->value, evaluate(b, c.t), 1e-12) << c.what;
        expectSameValues(b, a, c.what);
        expectModesConsistent(a, c.what);
        EXPECT_TRUE(validate(after).empty()) << c.what;
        // The result keeps its shape when the derived tangents are recomputed again.
        Curve again = a;
        updateTangents(again);
        expectSameValues(b, again, std::string(c.what) + ", recomputed");
    }
}

TEST(Edits, KeysInsertedPastTheEndsStayFlatWhenTheirSegmentBecomesCubic)
{
    // The new segment between an inserted end key and the old end key is flat; made cubic
    // it must stay flat, so the old end key's slope on that side is 0.
    for (const CurveRef ref : {kMain, kTwoKeys}) {
        const Document before = makeDoc();
        Document doc = insertKeyOnCurve(before, ref, -1.0);
        doc = setInterpolation(doc, ref, 0, Interpolation::Cubic);
        expectSameValues(curveAt(before, ref), curveAt(doc, ref), "before the first key, made cubic");
        const std::size_t last = curveAt(before, ref).keys.size() - 1;
        doc = insertKeyOnCurve(before, ref, 7.0);
        doc = setInterpolation(doc, ref, last, Interpolation::Cubic);
        expectSameValues(curveAt(before, ref), curveAt(doc, ref), "after the last key, made cubic");
    }
}

TEST(Edits, InsertKeyOnCurveTakesTheSlopeThere)
{
    const Document before = makeDoc();
    const Document after = insertKeyOnCurve(before, kMain, 0.5);
    const Key& k = curveAt(after, kMain).keys[1];
    ASSERT_EQ(k.time, 0.5);
    EXPECT_NEAR(k.inSlope, slopeAt(curveAt(before, kMain), 0.5), 1e-12);
    EXPECT_EQ(k.inSlope, k.outSlope);
    EXPECT_EQ(k.interpolation, Interpolation::Cubic);
    // On a linear segment the new key is linear too; on a constant one, constant.
    EXPECT_EQ(curveAt(insertKeyOnCurve(before, kMain, 2.5), kMain).keys[3].interpolation, Interpolation::Linear);
    EXPECT_EQ(curveAt(insertKeyOnCurve(before, kMain, 3.5), kMain).keys[4].interpolation, Interpolation::Constant);
}

TEST(Edits, InsertKeyOnCurveOnEmptyAndOneKeyCurves)
{
    Document doc = insertKeyOnCurve(makeDoc(), kEmpty, 1.0);
    ASSERT_EQ(curveAt(doc, kEmpty).keys.size(), 1u);
    EXPECT_EQ(curveAt(doc, kEmpty).keys[0].value, 0.0);  // an empty curve's value is 0
    const Curve one = curveAt(doc, kEmpty);
    doc = insertKeyOnCurve(doc, kEmpty, 3.0);
    expectSameValues(one, curveAt(doc, kEmpty), "one key, after");
    doc = insertKeyOnCurve(doc, kEmpty, -1.0);
    expectSameValues(one, curveAt(doc, kEmpty), "one key, before");
    EXPECT_EQ(times(curveAt(doc, kEmpty)), (std::vector<double>{-1, 1, 3}));
}

TEST(Edits, InsertKeyOnCurveWhereAKeyExistsChangesNothing)
{
    const Document before = makeDoc();
    for (double t : {0.0, 2.0, 5.0}) {
        const Document after = insertKeyOnCurve(before, kMain, t);
        EXPECT_EQ(after, makeDoc()) << t;
        EXPECT_TRUE(after.clips[0].sharesWith(before.clips[0])) << t;
    }
}

// --- deleteKeys ---

TEST(Edits, DeleteKeys)
{
    Document doc = deleteKeys(makeDoc(), kMain, {4, 1});
    EXPECT_EQ(times(curveAt(doc, kMain)), (std::vector<double>{0, 2, 3, 5}));
    // Duplicates are the same key.
    doc = deleteKeys(makeDoc(), kMain, {0, 0, 5});
    EXPECT_EQ(times(curveAt(doc, kMain)), (std::vector<double>{1, 2, 3, 4}));
    doc = deleteKeys(makeDoc(), kMain, {0, 1, 2, 3, 4, 5});
    EXPECT_TRUE(curveAt(doc, kMain).keys.empty());
    EXPECT_EQ(deleteKeys(makeDoc(), kMain, {}), makeDoc());
}

TEST(Edits, DeleteKeysRecomputesNeighbours)
{
    // Without key 3 the Linear-mode key 4 ((4, 2)) has left neighbour (2, 1): in-slope 0.5.
    const Document doc = deleteKeys(makeDoc(), kMain, {3});
    const Key& k = curveAt(doc, kMain).keys[3];
    ASSERT_EQ(k.time, 4.0);
    EXPECT_NEAR(k.inSlope, 0.5, 1e-12);
}

// --- moveKeys ---

// Keys at 0..4 with values 10..14, all Free so slopes do not distract.
Document fiveKeys()
{
    Document doc = makeDoc();
    Curve c;
    for (int i = 0; i < 5; ++i) c.keys.push_back(key(i, 10 + i, Interpolation::Cubic, TangentMode::Free));
    doc.clips[0].edit().tracks[0].edit().curves[0] = c;
    return doc;
}

TEST(Edits, MoveKeyWithinItsNeighbours)
{
    const MoveResult r = moveKeys(fiveKeys(), kMain, {2}, 0.25, -1);
    EXPECT_EQ(r.indices, (std::vector<std::size_t>{2}));
    EXPECT_EQ(times(curveAt(r.doc, kMain)), (std::vector<double>{0, 1, 2.25, 3, 4}));
    EXPECT_EQ(values(curveAt(r.doc, kMain)), (std::vector<double>{10, 11, 11, 13, 14}));
}

TEST(Edits, MoveKeyPastItsNeighbourKeepsKeysSorted)
{
    const MoveResult r = moveKeys(fiveKeys(), kMain, {1}, 1.5, 0);
    EXPECT_EQ(times(curveAt(r.doc, kMain)), (std::vector<double>{0, 2, 2.5, 3, 4}));
    EXPECT_EQ(values(curveAt(r.doc, kMain)), (std::vector<double>{10, 12, 11, 13, 14}));
    EXPECT_EQ(r.indices, (std::vector<std::size_t>{2}));
    // All the way past the first key.
    const MoveResult first = moveKeys(fiveKeys(), kMain, {4}, -4.5, 0);
    EXPECT_EQ(times(curveAt(first.doc, kMain)), (std::vector<double>{-0.5, 0, 1, 2, 3}));
    EXPECT_EQ(first.indices, (std::vector<std::size_t>{0}));
    EXPECT_EQ(curveAt(first.doc, kMain).keys[0].value, 14.0);
}

TEST(Edits, MoveKeyOntoAnotherKeysTimeReplacesIt)
{
    const MoveResult r = moveKeys(fiveKeys(), kMain, {1}, 2, 0.5);
    EXPECT_EQ(times(curveAt(r.doc, kMain)), (std::vector<double>{0, 2, 3, 4}));
    EXPECT_EQ(values(curveAt(r.doc, kMain)), (std::vector<double>{10, 12, 11.5, 14}));
    EXPECT_EQ(r.indices, (std::vector<std::size_t>{2}));
}

TEST(Edits, MoveSeveralKeys)
{
    // Keys 0 and 3 by +1.5: 0 -> 1.5, 3 -> 4.5. Indices come back in the order given.
    const MoveResult r = moveKeys(fiveKeys(), kMain, {3, 0}, 1.5, 0);
    EXPECT_EQ(times(curveAt(r.doc, kMain)), (std::vector<double>{1, 1.5, 2, 4, 4.5}));
    EXPECT_EQ(values(curveAt(r.doc, kMain)), (std::vector<double>{11, 10, 12, 14, 13}));
    EXPECT_EQ(r.indices, (std::vector<std::size_t>{4, 1}));
    for (std::size_t i = 0; i < 2; ++i)
        EXPECT_EQ(curveAt(r.doc, kMain).keys[r.indices[i]].value, i == 0 ? 13.0 : 10.0);
}

TEST(Edits, MovingKeysOnlyReplaceKeysThatStay)
{
    // Keys 1 and 2 by +1: key 1 lands where key 2 was (key 2 moved away, so nothing is
    // lost there) and key 2 lands on key 3, which it replaces.
    const MoveResult r = moveKeys(fiveKeys(), kMain, {1, 2}, 1, 0);
    EXPECT_EQ(times(curveAt(r.doc, kMain)), (std::vector<double>{0, 2, 3, 4}));
    EXPECT_EQ(values(curveAt(r.doc, kMain)), (std::vector<double>{10, 11, 12, 14}));
    EXPECT_EQ(r.indices, (std::vector<std::size_t>{1, 2}));
}

// moveKeys sorts only the moved keys and merges them with the keys that stay; this
// checks it against the rule stated in edits.h, applied the slow way: all keys, moved ones
// last in the order given, stably sorted by time, and at an equal time the later key wins.
TEST(Edits, MoveKeysMatchesTheStableSortRule)
{
    std::mt19937 rng(5);
    for (int round = 0; round < 300; ++round) {
        Document doc = makeDoc();
        Curve c;
        const int n = 2 + static_cast<int>(rng() % 12);
        for (int i = 0; i < n; ++i) c.keys.push_back(key(i, 100 + i, Interpolation::Cubic, TangentMode::Free));
        doc.clips[0].edit().tracks[0].edit().curves[0] = c;
        std::vector<std::size_t> indices;
        for (int i = 0; i < n; ++i)
            if (rng() % 3 == 0) indices.push_back(static_cast<std::size_t>(i));
        std::shuffle(indices.begin(), indices.end(), rng);
        const double dt = static_cast<double>(static_cast<int>(rng() % 9) - 4) * 0.5;  // often lands on a key
        struct Ref {
            double time, value;
        };
        std::vector<Ref> all;
        for (int i = 0; i < n; ++i)
            if (std::find(indices.begin(), indices.end(), static_cast<std::size_t>(i)) == indices.end())
                all.push_back({static_cast<double>(i), 100.0 + i});
        for (std::size_t i : indices) all.push_back({static_cast<double>(i) + dt, 100.0 + static_cast<double>(i)});
        std::stable_sort(all.begin(), all.end(), [](const Ref& a, const Ref& b) { return a.time < b.time; });
        std::vector<double> expectTimes, expectValues;
        for (const Ref& r : all) {
            if (!expectTimes.empty() && expectTimes.back() == r.time) {
                expectValues.back() = r.value;
                continue;
            }
            expectTimes.push_back(r.time);
            expectValues.push_back(r.value);
        }
        const MoveResult r = moveKeys(doc, kMain, indices, dt, 0);
        ASSERT_EQ(times(curveAt(r.doc, kMain)), expectTimes) << "round " << round;
        ASSERT_EQ(values(curveAt(r.doc, kMain)), expectValues) << "round " << round;
    }
}

TEST(Edits, MoveNothingOrByZero)
{
    EXPECT_EQ(moveKeys(fiveKeys(), kMain, {}, 1, 1).doc, fiveKeys());
    const MoveResult r = moveKeys(fiveKeys(), kMain, {0, 1, 2, 3, 4}, 0, 0);
    EXPECT_EQ(r.doc, fiveKeys());
    EXPECT_EQ(r.indices, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(Edits, MoveAllKeysShiftsTheCurve)
{
    const Document before = makeDoc();
    const MoveResult r = moveKeys(before, kMain, {0, 1, 2, 3, 4, 5}, 0.75, 2);
    for (int i = 0; i <= 700; ++i) {
        const double t = -1 + i * 0.01 + 0.005;  // off the keys: the curve jumps at t = 4
        EXPECT_NEAR(evaluate(curveAt(r.doc, kMain), t + 0.75), evaluate(curveAt(before, kMain), t) + 2, 1e-12) << t;
    }
}

// --- setKey, setKeyValue, setKeySlopes, setTangentMode, setInterpolation ---

TEST(Edits, SetKeyReplacesAndResorts)
{
    Document doc = setKey(fiveKeys(), kMain, 1, key(3.5, -1, Interpolation::Linear, TangentMode::Free, 2, 2));
    EXPECT_EQ(times(curveAt(doc, kMain)), (std::vector<double>{0, 2, 3, 3.5, 4}));
    EXPECT_EQ(curveAt(doc, kMain).keys[3].value, -1.0);
    EXPECT_EQ(curveAt(doc, kMain).keys[3].interpolation, Interpolation::Linear);
    // Landing on another key's time replaces that key.
    doc = setKey(fiveKeys(), kMain, 0, key(4, 0, Interpolation::Cubic, TangentMode::Free));
    EXPECT_EQ(times(curveAt(doc, kMain)), (std::vector<double>{1, 2, 3, 4}));
    EXPECT_EQ(curveAt(doc, kMain).keys[3].value, 0.0);
    // A derived mode gets its slopes recomputed: (1, 11) to (2, 12) and (2, 12) to (3, 13).
    doc = setKey(fiveKeys(), kMain, 2, key(2, 12, Interpolation::Cubic, TangentMode::Auto, 50, 50));
    EXPECT_NEAR(curveAt(doc, kMain).keys[2].inSlope, 1.0, 1e-12);
}

TEST(Edits, SetKeyValue)
{
    const Document doc = setKeyValue(makeDoc(), kMain, 2, 1.5);
    EXPECT_EQ(curveAt(doc, kMain).keys[2].value, 1.5);
    EXPECT_EQ(curveAt(doc, kMain).keys[2].time, 2.0);
    // Auto key 1 between (0, 0) and (2, 1.5): secants 2 and -0.5, mean 0.75.
    EXPECT_NEAR(curveAt(doc, kMain).keys[1].outSlope, 0.75, 1e-12);
}

TEST(Edits, SetKeySlopesMakesTheKeyFreeOrBroken)
{
    Document doc = setKeySlopes(makeDoc(), kMain, 1, 3, 3);
    EXPECT_EQ(curveAt(doc, kMain).keys[1].tangentMode, TangentMode::Free);
    EXPECT_EQ(curveAt(doc, kMain).keys[1].inSlope, 3.0);
    doc = setKeySlopes(doc, kMain, 1, 3, -2);
    EXPECT_EQ(curveAt(doc, kMain).keys[1].tangentMode, TangentMode::Broken);
    EXPECT_EQ(curveAt(doc, kMain).keys[1].inSlope, 3.0);
    EXPECT_EQ(curveAt(doc, kMain).keys[1].outSlope, -2.0);
    // Later key edits leave the set slopes alone.
    doc = setKeyValue(doc, kMain, 0, -4);
    EXPECT_EQ(curveAt(doc, kMain).keys[1].inSlope, 3.0);
    EXPECT_EQ(curveAt(doc, kMain).keys[1].outSlope, -2.0);
}

TEST(Edits, SetTangentMode)
{
    const Document base = makeDoc();
    // Broken key 2 (in 0.5, out -1) to Free: in takes the out slope.
    Document doc = setTangentMode(base, kMain, 2, TangentMode::Free);
    EXPECT_EQ(curveAt(doc, kMain).keys[2].inSlope, -1.0);
    EXPECT_EQ(curveAt(doc, kMain).keys[2].outSlope, -1.0);
    // To Auto: recomputed from (1, 2) and (3, 3): secants -1 and 2, mean 0.5.
    doc = setTangentMode(base, kMain, 2, TangentMode::Auto);
    EXPECT_NEAR(curveAt(doc, kMain).keys[2].inSlope, 0.5, 1e-12);
    EXPECT_NEAR(curveAt(doc, kMain).keys[2].outSlope, 0.5, 1e-12);
    // To Flat and Linear.
    doc = setTangentMode(base, kMain, 2, TangentMode::Flat);
    EXPECT_EQ(curveAt(doc, kMain).keys[2].inSlope, 0.0);
    doc = setTangentMode(base, kMain, 2, TangentMode::Linear);
    EXPECT_NEAR(curveAt(doc, kMain).keys[2].inSlope, -1.0, 1e-12);
    EXPECT_NEAR(curveAt(doc, kMain).keys[2].outSlope, 2.0, 1e-12);
    // Auto key 1 to Broken keeps its current slopes.
    const Key before = curveAt(base, kMain).keys[1];
    doc = setTangentMode(base, kMain, 1, TangentMode::Broken);
    EXPECT_EQ(curveAt(doc, kMain).keys[1].tangentMode, TangentMode::Broken);
    EXPECT_EQ(curveAt(doc, kMain).keys[1].inSlope, before.inSlope);
    EXPECT_EQ(curveAt(doc, kMain).keys[1].outSlope, before.outSlope);
}

TEST(Edits, SetInterpolation)
{
    const Document doc = setInterpolation(makeDoc(), kMain, 3, Interpolation::Linear);
    EXPECT_EQ(curveAt(doc, kMain).keys[3].interpolation, Interpolation::Linear);
    EXPECT_NEAR(evaluate(curveAt(doc, kMain), 3.5), 2.5, 1e-12);  // 3 -> 2 over [3, 4]
    EXPECT_EQ(evaluate(curveAt(makeDoc(), kMain), 3.5), 3.0);    // was constant
}

// --- quaternion keys ---

TEST(Edits, QuaternionKeyEdits)
{
    const Quat q = aboutZ(0.3);
    Document doc = insertQuatKey(makeDoc(), kQuat, qkey(1.5, q));
    const auto& keys = trackAt(doc, kQuat).rotation->keys;
    ASSERT_EQ(keys.size(), 4u);
    EXPECT_EQ(keys[2].time, 1.5);
    EXPECT_EQ(keys[2].value, q);
    // At an existing time: replaced.
    doc = insertQuatKey(doc, kQuat, qkey(0, q));
    EXPECT_EQ(trackAt(doc, kQuat).rotation->keys.size(), 4u);
    EXPECT_EQ(trackAt(doc, kQuat).rotation->keys[0].value, q);
    // setQuatKey re-sorts.
    doc = setQuatKey(doc, kQuat, 0, qkey(1.75, Quat{}));
    std::vector<double> ts;
    for (const QuatKey& k : trackAt(doc, kQuat).rotation->keys) ts.push_back(k.time);
    EXPECT_EQ(ts, (std::vector<double>{1, 1.5, 1.75, 2}));
    doc = deleteQuatKeys(doc, kQuat, {1, 3});
    ts.clear();
    for (const QuatKey& k : trackAt(doc, kQuat).rotation->keys) ts.push_back(k.time);
    EXPECT_EQ(ts, (std::vector<double>{1, 1.75}));
    doc = setQuatInterpolation(doc, kQuat, Interpolation::Cubic);
    EXPECT_EQ(trackAt(doc, kQuat).rotation->interpolation, Interpolation::Cubic);
    EXPECT_TRUE(validate(doc).empty());
}

// --- tracks and clips ---

TEST(Edits, AddRemoveRenameTracks)
{
    Track w = makeTrack(3, TrackKind::Weights, 2);
    Document doc = addTrack(makeDoc(), 1, w);
    ASSERT_EQ(clipAt(doc, 1).tracks.size(), 2u);
    // The track as given, with an id of its own (model/ids.h).
    Track expected = w;
    expected.id = trackAt(doc, {1, 1}).id;
    EXPECT_NE(expected.id, 0u);
    EXPECT_EQ(trackAt(doc, {1, 1}), expected);
    doc = renameTrack(doc, {1, 1}, "blink");
    EXPECT_EQ(trackAt(doc, {1, 1}).name, "blink");
    doc = removeTrack(doc, {1, 0});
    ASSERT_EQ(clipAt(doc, 1).tracks.size(), 1u);
    EXPECT_EQ(trackAt(doc, {1, 0}).name, "blink");
    // Removing the middle track of clip 0 shifts the later ones down.
    doc = removeTrack(makeDoc(), {0, 1});
    EXPECT_EQ(trackAt(doc, {0, 1}).kind, TrackKind::EulerRotation);
    Track p = makeTrack(2, TrackKind::Property);
    p.property = ".material.opacity";
    doc = addTrack(doc, 0, p);
    EXPECT_EQ(trackAt(doc, {0, 2}).property, ".material.opacity");
    EXPECT_TRUE(validate(doc).empty());
}

TEST(Edits, AddRemoveRenameClips)
{
    Clip jump;
    jump.name = "jump";
    jump.duration = 2;
    jump.tracks.emplace_back(makeTrack(1, TrackKind::Translation));
    Document doc = addClip(makeDoc(), jump);
    ASSERT_EQ(doc.clips.size(), 3u);
    // The clip as given, with ids of its own for it and its track (model/ids.h).
    Clip expected = jump;
    expected.id = clipAt(doc, 2).id;
    expected.tracks[0].edit().id = 1;
    EXPECT_NE(expected.id, 0u);
    EXPECT_EQ(clipAt(doc, 2), expected);
    doc = renameClip(doc, 2, "leap");
    EXPECT_EQ(clipAt(doc, 2).name, "leap");
    EXPECT_EQ(doc.clipIndex("leap"), 2);
    EXPECT_EQ(doc.clipIndex("jump"), -1);
    doc = renameClip(doc, 2, "leap");  // its own name is fine
    EXPECT_EQ(clipAt(doc, 2).name, "leap");
    doc = removeClip(doc, 0);
    ASSERT_EQ(doc.clips.size(), 2u);
    EXPECT_EQ(clipAt(doc, 0).name, "run");
    EXPECT_EQ(clipAt(doc, 1).name, "leap");
    doc = setClipDuration(doc, 0, 2.5);
    EXPECT_EQ(clipAt(doc, 0).duration, 2.5);
    doc = setClipDuration(doc, 0, 0);
    EXPECT_EQ(clipAt(doc, 0).duration, 0.0);
    EXPECT_TRUE(validate(doc).empty());
}

// --- invalid inputs ---

TEST(Edits, BadAddressesThrowAndChangeNothing)
{
    const Key k = key(0.5, 1, Interpolation::Cubic, TangentMode::Free);
    for (const CurveRef ref : {CurveRef{2, 0, 0}, CurveRef{0, 3, 0}, CurveRef{0, 0, 3}, CurveRef{0, 1, 0}}) {
        const std::string at = "curve " + std::to_string(ref.clip) + "/" + std::to_string(ref.track) + "/" +
                               std::to_string(ref.curve);
        expectRejected([&](const Document& d) { insertKey(d, ref, k); }, "insertKey " + at);
        expectRejected([&](const Document& d) { insertKeyOnCurve(d, ref, 0.5); }, "insertKeyOnCurve " + at);
        expectRejected([&](const Document& d) { deleteKeys(d, ref, {0}); }, "deleteKeys " + at);
        expectRejected([&](const Document& d) { moveKeys(d, ref, {0}, 1, 0); }, "moveKeys " + at);
        expectRejected([&](const Document& d) { setKey(d, ref, 0, k); }, "setKey " + at);
        expectRejected([&](const Document& d) { setKeyValue(d, ref, 0, 1); }, "setKeyValue " + at);
        expectRejected([&](const Document& d) { setKeySlopes(d, ref, 0, 1, 1); }, "setKeySlopes " + at);
        expectRejected([&](const Document& d) { setTangentMode(d, ref, 0, TangentMode::Flat); },
                       "setTangentMode " + at);
        expectRejected([&](const Document& d) { setInterpolation(d, ref, 0, Interpolation::Linear); },
                       "setInterpolation " + at);
    }
    for (const TrackRef ref : {TrackRef{2, 0}, TrackRef{0, 3}}) {
        expectRejected([&](const Document& d) { insertQuatKey(d, ref, qkey(0.5, Quat{})); }, "insertQuatKey");
        expectRejected([&](const Document& d) { deleteQuatKeys(d, ref, {0}); }, "deleteQuatKeys");
        expectRejected([&](const Document& d) { setQuatKey(d, ref, 0, qkey(0.5, Quat{})); }, "setQuatKey");
        expectRejected([&](const Document& d) { setQuatInterpolation(d, ref, Interpolation::Cubic); },
                       "setQuatInterpolation");
        expectRejected([&](const Document& d) { removeTrack(d, ref); }, "removeTrack");
        expectRejected([&](const Document& d) { renameTrack(d, ref, "x"); }, "renameTrack");
    }
    expectRejected([](const Document& d) { addTrack(d, 2, makeTrack(1, TrackKind::Scale)); }, "addTrack clip 2");
    expectRejected([](const Document& d) { removeClip(d, 2); }, "removeClip 2");
    expectRejected([](const Document& d) { renameClip(d, 2, "new"); }, "renameClip 2");
    expectRejected([](const Document& d) { setClipDuration(d, 2, 1); }, "setClipDuration 2");
}

TEST(Edits, BadKeyIndicesThrowAndChangeNothing)
{
    const Key k = key(0.5, 1, Interpolation::Cubic, TangentMode::Free);
    expectRejected([](const Document& d) { deleteKeys(d, kMain, {1, 6}); }, "deleteKeys 6");
    expectRejected([](const Document& d) { deleteKeys(d, kEmpty, {0}); }, "deleteKeys on empty");
    expectRejected([](const Document& d) { moveKeys(d, kMain, {6}, 1, 0); }, "moveKeys 6");
    expectRejected([](const Document& d) { moveKeys(d, kMain, {1, 1}, 1, 0); }, "moveKeys given twice");
    expectRejected([&](const Document& d) { setKey(d, kMain, 6, k); }, "setKey 6");
    expectRejected([](const Document& d) { setKeyValue(d, kMain, 6, 1); }, "setKeyValue 6");
    expectRejected([](const Document& d) { setKeySlopes(d, kMain, 6, 1, 1); }, "setKeySlopes 6");
    expectRejected([](const Document& d) { setTangentMode(d, kMain, 6, TangentMode::Auto); }, "setTangentMode 6");
    expectRejected([](const Document& d) { setInterpolation(d, kMain, 6, Interpolation::Cubic); },
                   "setInterpolation 6");
    expectRejected([](const Document& d) { deleteQuatKeys(d, kQuat, {3}); }, "deleteQuatKeys 3");
    expectRejected([](const Document& d) { setQuatKey(d, kQuat, 3, qkey(5, Quat{})); }, "setQuatKey 3");
}

TEST(Edits, NonFiniteNumbersThrowAndChangeNothing)
{
    for (double bad : {kNaN, kInf, -kInf}) {
        const std::string b = std::to_string(bad);
        for (int field = 0; field < 4; ++field) {
            Key k = key(0.5, 1, Interpolation::Cubic, TangentMode::Free);
            (field == 0 ? k.time : field == 1 ? k.value : field == 2 ? k.inSlope : k.outSlope) = bad;
            expectRejected([&](const Document& d) { insertKey(d, kMain, k); }, "insertKey field " + b);
            expectRejected([&](const Document& d) { setKey(d, kMain, 1, k); }, "setKey field " + b);
        }
        expectRejected([&](const Document& d) { insertKeyOnCurve(d, kMain, bad); }, "insertKeyOnCurve " + b);
        expectRejected([&](const Document& d) { moveKeys(d, kMain, {1}, bad, 0); }, "moveKeys dt " + b);
        expectRejected([&](const Document& d) { moveKeys(d, kMain, {1}, 0, bad); }, "moveKeys dv " + b);
        expectRejected([&](const Document& d) { setKeyValue(d, kMain, 1, bad); }, "setKeyValue " + b);
        expectRejected([&](const Document& d) { setKeySlopes(d, kMain, 1, bad, 0); }, "setKeySlopes in " + b);
        expectRejected([&](const Document& d) { setKeySlopes(d, kMain, 1, 0, bad); }, "setKeySlopes out " + b);
        for (int field = 0; field < 4; ++field) {
            QuatKey q = qkey(0.5, Quat{});
            Quat* parts[] = {nullptr, &q.value, &q.inTangent, &q.outTangent};
            if (field == 0)
                q.time = bad;
            else
                parts[field]->y = bad;
            expectRejected([&](const Document& d) { insertQuatKey(d, kQuat, q); }, "insertQuatKey " + b);
            expectRejected([&](const Document& d) { setQuatKey(d, kQuat, 1, q); }, "setQuatKey " + b);
        }
        expectRejected([&](const Document& d) { setClipDuration(d, 0, bad); }, "setClipDuration " + b);
        Clip c;
        c.name = "new";
        c.duration = bad;
        expectRejected([&](const Document& d) { addClip(d, c); }, "addClip duration " + b);
    }
    // A move whose result overflows to infinity (the first move reaches the largest double).
    constexpr double kMax = std::numeric_limits<double>::max();
    expectRejected([](const Document& d) { moveKeys(moveKeys(d, kMain, {5}, 0, kMax).doc, kMain, {5}, 0, kMax); },
                   "moveKeys to infinity");
}

TEST(Edits, QuaternionKeysMustBeRotations)
{
    expectRejected([](const Document& d) { insertQuatKey(d, kQuat, qkey(0.5, Quat{0, 0, 0, 0})); }, "zero quaternion");
    expectRejected([](const Document& d) { setQuatKey(d, kQuat, 0, qkey(0, Quat{0, 0, 0, 0})); }, "zero quaternion");
    // validate() accepts unit length within 1e-3 only; an edit must not make what it rejects.
    expectRejected([](const Document& d) { insertQuatKey(d, kQuat, qkey(0.5, Quat{0, 0, 0, 2})); }, "length 2");
    expectRejected([](const Document& d) { setQuatKey(d, kQuat, 0, qkey(0, Quat{0.1, 0, 0, 1})); }, "length 1.005");
    // Quaternion edits on a track of another kind.
    const TrackRef translation{0, 0};
    expectRejected([&](const Document& d) { insertQuatKey(d, translation, qkey(0.5, Quat{})); }, "not quaternion");
    expectRejected([&](const Document& d) { deleteQuatKeys(d, translation, {}); }, "not quaternion");
    expectRejected([&](const Document& d) { setQuatKey(d, translation, 0, qkey(0.5, Quat{})); }, "not quaternion");
    expectRejected([&](const Document& d) { setQuatInterpolation(d, translation, Interpolation::Linear); },
                   "not quaternion");
}

TEST(Edits, BadTracksThrowAndChangeNothing)
{
    Track two = makeTrack(1, TrackKind::Translation);
    two.curves.pop_back();
    expectRejected([&](const Document& d) { addTrack(d, 0, two); }, "translation with 2 curves");
    Track eulerFour = makeTrack(1, TrackKind::EulerRotation);
    eulerFour.curves.emplace_back(Curve{});
    expectRejected([&](const Document& d) { addTrack(d, 0, eulerFour); }, "euler with 4 curves");
    Track quatWithCurve = makeTrack(1, TrackKind::QuatRotation);
    quatWithCurve.curves.emplace_back(Curve{});
    expectRejected([&](const Document& d) { addTrack(d, 0, quatWithCurve); }, "quaternion with a curve");
    Track noProperty = makeTrack(1, TrackKind::Property);
    noProperty.property = ".visible";
    noProperty.curves.clear();
    expectRejected([&](const Document& d) { addTrack(d, 0, noProperty); }, "property with no curve");
    expectRejected([](const Document& d) { addTrack(d, 0, makeTrack(1, TrackKind::Weights, 0)); }, "weights, none");
    expectRejected([](const Document& d) { addTrack(d, 0, makeTrack(4, TrackKind::Scale)); }, "unknown node 4");
    expectRejected([](const Document& d) { addTrack(d, 0, makeTrack(kNoNode, TrackKind::Scale)); }, "node 0");
    // Contents validate() rejects.
    Track badPath = makeTrack(1, TrackKind::Property);
    badPath.property = "material.opacity";
    expectRejected([&](const Document& d) { addTrack(d, 0, badPath); }, "property path without '.'");
    Track unsorted = makeTrack(1, TrackKind::Scale);
    unsorted.curves[0].edit().keys = {key(1, 0, Interpolation::Linear, TangentMode::Free),
                                      key(0, 0, Interpolation::Linear, TangentMode::Free)};
    expectRejected([&](const Document& d) { addTrack(d, 0, unsorted); }, "unsorted keys");
    Track nan = makeTrack(1, TrackKind::Scale);
    nan.curves[1].edit().keys = {key(0, kNaN, Interpolation::Linear, TangentMode::Free)};
    expectRejected([&](const Document& d) { addTrack(d, 0, nan); }, "NaN value");
    Track quatOnEuler = makeTrack(1, TrackKind::EulerRotation);
    quatOnEuler.rotation.edit().keys = {qkey(0, Quat{})};
    expectRejected([&](const Document& d) { addTrack(d, 0, quatOnEuler); }, "quaternion keys on an Euler track");
}

TEST(Edits, BadClipsThrowAndChangeNothing)
{
    Clip unnamed;
    expectRejected([&](const Document& d) { addClip(d, unnamed); }, "addClip without a name");
    Clip walk;
    walk.name = "walk";
    expectRejected([&](const Document& d) { addClip(d, walk); }, "addClip duplicate name");
    Clip negative;
    negative.name = "new";
    negative.duration = -1;
    expectRejected([&](const Document& d) { addClip(d, negative); }, "addClip negative duration");
    Clip zeroFps;
    zeroFps.name = "new";
    zeroFps.fps = 0;
    expectRejected([&](const Document& d) { addClip(d, zeroFps); }, "addClip fps 0");
    Clip ghost;
    ghost.name = "new";
    ghost.tracks.emplace_back(makeTrack(9, TrackKind::Scale));
    expectRejected([&](const Document& d) { addClip(d, ghost); }, "addClip with a track on a missing node");
    expectRejected([](const Document& d) { renameClip(d, 1, "walk"); }, "renameClip to an existing name");
    expectRejected([](const Document& d) { renameClip(d, 0, ""); }, "renameClip to empty");
    expectRejected([](const Document& d) { setClipDuration(d, 0, -0.5); }, "setClipDuration negative");
}

// --- structural sharing ---

TEST(Edits, KeyEditsShareEverythingTheyDoNotTouch)
{
    const Document before = makeDoc();
    const std::vector<std::function<Document(const Document&)>> edits = {
        [](const Document& d) { return insertKey(d, kMain, key(0.5, 1, Interpolation::Cubic, TangentMode::Auto)); },
        [](const Document& d) { return insertKeyOnCurve(d, kMain, 0.5); },
        [](const Document& d) { return deleteKeys(d, kMain, {2}); },
        [](const Document& d) { return moveKeys(d, kMain, {2}, 0.1, 0).doc; },
        [](const Document& d) { return setKey(d, kMain, 2, key(2, 1, Interpolation::Cubic, TangentMode::Auto)); },
        [](const Document& d) { return setKeyValue(d, kMain, 2, 7); },
        [](const Document& d) { return setKeySlopes(d, kMain, 2, 1, 2); },
        [](const Document& d) { return setTangentMode(d, kMain, 2, TangentMode::Flat); },
        [](const Document& d) { return setInterpolation(d, kMain, 2, Interpolation::Cubic); },
    };
    for (std::size_t i = 0; i < edits.size(); ++i) {
        const Document after = edits[i](before);
        EXPECT_NE(after, before) << "edit " << i;
        EXPECT_TRUE(after.scene.sharesWith(before.scene)) << "edit " << i;
        EXPECT_TRUE(after.clips[1].sharesWith(before.clips[1])) << "edit " << i;
        EXPECT_FALSE(after.clips[0].sharesWith(before.clips[0])) << "edit " << i;
        const Clip& a = *after.clips[0];
        const Clip& b = *before.clips[0];
        EXPECT_TRUE(a.tracks[1].sharesWith(b.tracks[1])) << "edit " << i;
        EXPECT_TRUE(a.tracks[2].sharesWith(b.tracks[2])) << "edit " << i;
        EXPECT_FALSE(a.tracks[0].sharesWith(b.tracks[0])) << "edit " << i;
        EXPECT_FALSE(a.tracks[0]->curves[0].sharesWith(b.tracks[0]->curves[0])) << "edit " << i;
        EXPECT_TRUE(a.tracks[0]->curves[1].sharesWith(b.tracks[0]->curves[1])) << "edit " << i;
        EXPECT_TRUE(a.tracks[0]->curves[2].sharesWith(b.tracks[0]->curves[2])) << "edit " << i;
        EXPECT_TRUE(a.tracks[0]->rotation.sharesWith(b.tracks[0]->rotation)) << "edit " << i;
        // The input itself is untouched.
        EXPECT_EQ(before, makeDoc()) << "edit " << i;
    }
}

TEST(Edits, QuaternionEditsShareTheScalarCurves)
{
    const Document before = makeDoc();
    const Document after = insertQuatKey(before, kQuat, qkey(0.5, Quat{}));
    const Clip& a = *after.clips[0];
    const Clip& b = *before.clips[0];
    EXPECT_FALSE(a.tracks[1]->rotation.sharesWith(b.tracks[1]->rotation));
    EXPECT_TRUE(a.tracks[0].sharesWith(b.tracks[0]));
    EXPECT_TRUE(a.tracks[2].sharesWith(b.tracks[2]));
    EXPECT_TRUE(after.clips[1].sharesWith(before.clips[1]));
    EXPECT_EQ(before, makeDoc());
}

TEST(Edits, ClipAndTrackEditsShareTheRest)
{
    const Document before = makeDoc();
    Document after = renameClip(before, 0, "stroll");
    for (std::size_t t = 0; t < 3; ++t) EXPECT_TRUE(after.clips[0]->tracks[t].sharesWith(before.clips[0]->tracks[t]));
    EXPECT_TRUE(after.clips[1].sharesWith(before.clips[1]));

    after = setClipDuration(before, 1, 3);
    EXPECT_TRUE(after.clips[0].sharesWith(before.clips[0]));
    EXPECT_TRUE(after.clips[1]->tracks[0].sharesWith(before.clips[1]->tracks[0]));

    after = renameTrack(before, {0, 2}, "spin");
    EXPECT_TRUE(after.clips[0]->tracks[0].sharesWith(before.clips[0]->tracks[0]));
    EXPECT_TRUE(after.clips[0]->tracks[2]->curves[2].sharesWith(before.clips[0]->tracks[2]->curves[2]));

    after = removeTrack(before, {0, 0});
    EXPECT_TRUE(after.clips[0]->tracks[0].sharesWith(before.clips[0]->tracks[1]));
    EXPECT_TRUE(after.clips[0]->tracks[1].sharesWith(before.clips[0]->tracks[2]));

    Clip extra;
    extra.name = "extra";
    after = addClip(before, extra);
    EXPECT_TRUE(after.clips[0].sharesWith(before.clips[0]));
    EXPECT_TRUE(after.clips[1].sharesWith(before.clips[1]));
    after = removeClip(before, 0);
    EXPECT_TRUE(after.clips[0].sharesWith(before.clips[1]));
    after = addTrack(before, 1, makeTrack(2, TrackKind::Scale));
    EXPECT_TRUE(after.clips[0].sharesWith(before.clips[0]));
    EXPECT_TRUE(after.clips[1]->tracks[0].sharesWith(before.clips[1]->tracks[0]));
    EXPECT_EQ(before, makeDoc());
}

}  // namespace
}  // namespace kinema

namespace kinema {
namespace {

TEST(InsertKeyOnCurveRest, AnEmptyCurveStartsFromTheNodesRestValue)
{
    // Node at rest (0, 5, 0) scaled (1, 2, 1), rotated 0.5 rad about X (Euler ZYX keeps x = 0.5).
    Document doc;
    Scene scene;
    Node node;
    node.id = 1;
    node.name = "arm";
    node.translation = {0, 5, 0};
    node.scale = {1, 2, 1};
    node.rotation = {std::sin(0.25), 0, 0, std::cos(0.25)};
    scene.nodes.push_back(node);
    doc.scene = scene;
    Clip clip;
    clip.name = "c";
    clip.duration = 1;
    clip.tracks.emplace_back(makeTrack(1, TrackKind::Translation));
    clip.tracks.emplace_back(makeTrack(1, TrackKind::Scale));
    Track euler = makeTrack(1, TrackKind::EulerRotation);
    euler.order = EulerOrder::ZYX;
    clip.tracks.emplace_back(euler);
    doc.clips.emplace_back(clip);

    EXPECT_DOUBLE_EQ(curveAt(insertKeyOnCurve(doc, {0, 0, 1}, 0.5), {0, 0, 1}).keys.at(0).value, 5.0);
    EXPECT_DOUBLE_EQ(curveAt(insertKeyOnCurve(doc, {0, 1, 1}, 0.5), {0, 1, 1}).keys.at(0).value, 2.0);
    EXPECT_NEAR(curveAt(insertKeyOnCurve(doc, {0, 2, 0}, 0.5), {0, 2, 0}).keys.at(0).value, 0.5, 1e-15);
}

}  // namespace
}  // namespace kinema

namespace kinema {
namespace {

// Clip fps and scene node edits: the effect, the refusals (input unchanged) and sharing.
TEST(NodeAndFpsEdits, SetClipFps)
{
    const Document before = makeDoc();
    const Document after = setClipFps(before, 1, 24);
    EXPECT_EQ(clipAt(after, 1).fps, 24);
    EXPECT_EQ(clipAt(after, 0).fps, clipAt(before, 0).fps);
    EXPECT_TRUE(after.clips[0].sharesWith(before.clips[0]));
    EXPECT_THROW(setClipFps(before, 1, 0), EditError);
    EXPECT_THROW(setClipFps(before, 1, -30), EditError);
    EXPECT_THROW(setClipFps(before, 1, kNaN), EditError);
    EXPECT_THROW(setClipFps(before, 2, 24), EditError);
    EXPECT_EQ(before, makeDoc());
}

TEST(NodeAndFpsEdits, SetNodeNameChangesOnlyThatNode)
{
    const Document before = makeDoc();
    const Document after = setNodeName(before, 2, "forearm");
    ASSERT_EQ(after.scene->nodes.size(), 3u);
    EXPECT_EQ(after.scene->nodes[1].name, "forearm");
    EXPECT_EQ(after.scene->nodes[0].name, "root");
    EXPECT_EQ(after.scene->nodes[2].name, "hand");
    EXPECT_EQ(after.scene->nodes[1].parent, before.scene->nodes[1].parent);
    EXPECT_TRUE(after.clips[0].sharesWith(before.clips[0]));
    EXPECT_THROW(setNodeName(before, 9, "x"), EditError);
    EXPECT_THROW(setNodeName(before, kNoNode, "x"), EditError);
    EXPECT_EQ(before, makeDoc());
}

TEST(NodeAndFpsEdits, SetNodeRestStoresTheGivenTrs)
{
    const Document before = makeDoc();
    const Quat r = aboutZ(0.75);
    const Document after = setNodeRest(before, 3, {1, -2, 0.5}, r, {2, 2, 3});
    const Node& hand = after.scene->nodes[2];
    EXPECT_EQ(hand.translation, glm::dvec3(1, -2, 0.5));
    EXPECT_EQ(hand.rotation, r);  // stored as given, not renormalised
    EXPECT_EQ(hand.scale, glm::dvec3(2, 2, 3));
    EXPECT_EQ(after.scene->nodes[0], before.scene->nodes[0]);
    EXPECT_EQ(after.scene->nodes[1], before.scene->nodes[1]);
    EXPECT_EQ(hand.name, "hand");

    EXPECT_THROW(setNodeRest(before, 9, {}, {}, {1, 1, 1}), EditError);
    EXPECT_THROW(setNodeRest(before, 3, {kNaN, 0, 0}, {}, {1, 1, 1}), EditError);
    EXPECT_THROW(setNodeRest(before, 3, {}, {}, {1, kInf, 1}), EditError);
    EXPECT_THROW(setNodeRest(before, 3, {}, {0, 0, 0, 0}, {1, 1, 1}), EditError);
    EXPECT_THROW(setNodeRest(before, 3, {}, {0, 0, 0.5, 0.5}, {1, 1, 1}), EditError);
    EXPECT_THROW(setNodeRest(before, 3, {}, {0, 0, kNaN, 1}, {1, 1, 1}), EditError);
    EXPECT_EQ(before, makeDoc());
}

}  // namespace
}  // namespace kinema
