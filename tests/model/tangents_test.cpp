// Tangent modes (model/tangents.h) with hand-computed slopes.
#include "model/tangents.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "model/document.h"
#include "model/edits.h"

namespace kinema {
namespace {

Key key(double time, double value, TangentMode mode, double inSlope = 0, double outSlope = 0)
{
    Key k;
    k.time = time;
    k.value = value;
    k.inSlope = inSlope;
    k.outSlope = outSlope;
    k.interpolation = Interpolation::Cubic;
    k.tangentMode = mode;
    return k;
}

// Keys (0, 0), (1, 2), (3, 3), (4, 0): secants 2, 0.5, -3. Slopes start at a junk value
// so a mode that forgets to write them shows.
Curve zigzag(TangentMode mode)
{
    Curve c;
    c.keys = {key(0, 0, mode, 99, 99), key(1, 2, mode, 99, 99), key(3, 3, mode, 99, 99), key(4, 0, mode, 99, 99)};
    return c;
}

void expectSlopes(const Key& k, double in, double out, const char* what)
{
    EXPECT_NEAR(k.inSlope, in, 1e-12) << what << " in-slope at t = " << k.time;
    EXPECT_NEAR(k.outSlope, out, 1e-12) << what << " out-slope at t = " << k.time;
}

TEST(Tangents, AutoIsTheMeanOfTheNeighbouringSecants)
{
    Curve c = zigzag(TangentMode::Auto);
    updateTangents(c);
    expectSlopes(c.keys[0], 2, 2, "end: its one secant");
    expectSlopes(c.keys[1], 1.25, 1.25, "(2 + 0.5) / 2");
    expectSlopes(c.keys[2], -1.25, -1.25, "(0.5 - 3) / 2");
    expectSlopes(c.keys[3], -3, -3, "end: its one secant");
}

TEST(Tangents, AutoUsesSecantSlopesNotValueDifferences)
{
    // Non-uniform intervals: secants (4 - 0) / 0.5 = 8 and (5 - 4) / 2 = 0.5.
    Curve c;
    c.keys = {key(0, 0, TangentMode::Auto), key(0.5, 4, TangentMode::Auto), key(2.5, 5, TangentMode::Auto)};
    updateTangents(c);
    expectSlopes(c.keys[0], 8, 8, "first");
    expectSlopes(c.keys[1], 4.25, 4.25, "(8 + 0.5) / 2");
    expectSlopes(c.keys[2], 0.5, 0.5, "last");
}

TEST(Tangents, AutoClampedIsFlatAtExtremaAndEnds)
{
    Curve c = zigzag(TangentMode::AutoClamped);
    updateTangents(c);
    expectSlopes(c.keys[0], 0, 0, "first key");
    expectSlopes(c.keys[1], 1.25, 1.25, "monotone, 1.25 <= 3 * min(2, 0.5)");
    expectSlopes(c.keys[2], 0, 0, "local maximum");
    expectSlopes(c.keys[3], 0, 0, "last key");
}

TEST(Tangents, AutoClampedIsFlatOnAPlateau)
{
    // A neighbour with the same value counts as an extremum.
    Curve c;
    c.keys = {key(0, 0, TangentMode::AutoClamped), key(1, 1, TangentMode::AutoClamped),
              key(2, 1, TangentMode::AutoClamped), key(3, 5, TangentMode::AutoClamped)};
    updateTangents(c);
    expectSlopes(c.keys[1], 0, 0, "right neighbour level");
    expectSlopes(c.keys[2], 0, 0, "left neighbour level");
}

TEST(Tangents, AutoClampedLimitsTheSlopeToThreeTimesTheSmallerSecant)
{
    // Secants 1 and 19: the mean 10 is over 3 * 1, so the slope becomes 3.
    Curve c;
    c.keys = {key(0, 0, TangentMode::AutoClamped), key(1, 1, TangentMode::AutoClamped),
              key(2, 20, TangentMode::AutoClamped)};
    updateTangents(c);
    expectSlopes(c.keys[1], 3, 3, "clamped");
    // Decreasing: secants -1 and -19 give -3.
    for (Key& k : c.keys) k.value = -k.value;
    updateTangents(c);
    expectSlopes(c.keys[1], -3, -3, "clamped, decreasing");
}

TEST(Tangents, AutoOvershootsWhereAutoClampedDoesNot)
{
    // The same data as above. Auto's slope 10 at key 1 makes segment [0, 1] dip below 0:
    // v(s) = 9s^3 - 9s^2 + s, so v(1/2) = -0.625. Auto-clamped stays within [0, 1].
    Curve a;
    a.keys = {key(0, 0, TangentMode::Auto), key(1, 1, TangentMode::Auto), key(2, 20, TangentMode::Auto)};
    updateTangents(a);
    EXPECT_NEAR(a.keys[1].outSlope, 10, 1e-12);
    EXPECT_NEAR(a.keys[0].outSlope, 1, 1e-12);
    EXPECT_NEAR(evaluate(a, 0.5), -0.625, 1e-12);

    Curve c = a;
    for (Key& k : c.keys) k.tangentMode = TangentMode::AutoClamped;
    updateTangents(c);
    for (int i = 0; i <= 1000; ++i) {
        const double v = evaluate(c, i / 1000.0);
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 1.0);
    }
}

// Every cubic segment of an auto-clamped curve stays within its two keys' values.
void expectNoOvershoot(const Curve& c)
{
    for (std::size_t k = 0; k + 1 < c.keys.size(); ++k) {
        const Key& a = c.keys[k];
        const Key& b = c.keys[k + 1];
        const double lo = std::min(a.value, b.value), hi = std::max(a.value, b.value);
        const double eps = 1e-12 * (1 + std::abs(lo) + std::abs(hi));
        for (int i = 0; i <= 200; ++i) {
            const double t = a.time + (b.time - a.time) * i / 200.0;
            const double v = evaluate(c, t);
            ASSERT_GE(v, lo - eps) << "segment " << k << " at t = " << t;
            ASSERT_LE(v, hi + eps) << "segment " << k << " at t = " << t;
        }
    }
}

TEST(Tangents, AutoClampedNeverOvershootsOnMonotonicData)
{
    Curve c;
    c.keys = {key(0, 0, TangentMode::AutoClamped), key(0.1, 5, TangentMode::AutoClamped),
              key(2, 5.5, TangentMode::AutoClamped), key(2.2, 20, TangentMode::AutoClamped),
              key(5, 21, TangentMode::AutoClamped), key(5.01, 100, TangentMode::AutoClamped)};
    updateTangents(c);
    expectNoOvershoot(c);

    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> dt(0.01, 3.0), dv(0.0, 10.0);
    std::bernoulli_distribution down(0.5);
    for (int curve = 0; curve < 300; ++curve) {
        Curve r;
        double t = 0, v = 0;
        const double sign = down(rng) ? -1 : 1;
        for (int i = 0; i < 8; ++i) {
            r.keys.push_back(key(t, v, TangentMode::AutoClamped));
            t += dt(rng);
            v += sign * dv(rng) * dv(rng);  // some steps tiny, some large
        }
        updateTangents(r);
        expectNoOvershoot(r);
        // Monotonic data gives a monotonic curve: sampled values never reverse.
        double previous = evaluate(r, 0.0);
        for (int i = 1; i <= 2000; ++i) {
            const double value = evaluate(r, r.keys.back().time * i / 2000.0);
            ASSERT_GE(sign * (value - previous), -1e-9) << "curve " << curve;
            previous = value;
        }
    }
}

TEST(Tangents, AutoClampedSegmentsStayWithinTheirKeysOnAnyData)
{
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> dt(0.01, 2.0), v(-10.0, 10.0);
    for (int curve = 0; curve < 300; ++curve) {
        Curve r;
        double t = 0;
        for (int i = 0; i < 8; ++i) {
            r.keys.push_back(key(t, v(rng), TangentMode::AutoClamped));
            t += dt(rng);
        }
        updateTangents(r);
        expectNoOvershoot(r);
    }
}

TEST(Tangents, FlatIsZero)
{
    Curve c = zigzag(TangentMode::Flat);
    updateTangents(c);
    for (const Key& k : c.keys) expectSlopes(k, 0, 0, "flat");
}

TEST(Tangents, LinearUsesTheLeftAndRightSecants)
{
    Curve c = zigzag(TangentMode::Linear);
    updateTangents(c);
    expectSlopes(c.keys[0], 2, 2, "first: its one secant for both");
    expectSlopes(c.keys[1], 2, 0.5, "left 2, right 0.5");
    expectSlopes(c.keys[2], 0.5, -3, "left 0.5, right -3");
    expectSlopes(c.keys[3], -3, -3, "last: its one secant for both");
    // With linear tangents a cubic curve follows the polyline: at the midpoint of [1, 3]
    // both slopes equal the secant, so the Hermite is the straight line.
    EXPECT_NEAR(evaluate(c, 2.0), 2.5, 1e-12);
}

TEST(Tangents, FreeAndBrokenAreLeftAlone)
{
    Curve c = zigzag(TangentMode::Auto);
    c.keys[1] = key(1, 2, TangentMode::Free, 5, 5);
    c.keys[2] = key(3, 3, TangentMode::Broken, 1, -7);
    updateTangents(c);
    expectSlopes(c.keys[1], 5, 5, "free");
    expectSlopes(c.keys[2], 1, -7, "broken");
    // The Auto neighbours still derive theirs: the end keys use their one secant.
    expectSlopes(c.keys[0], 2, 2, "auto first");
    expectSlopes(c.keys[3], -3, -3, "auto last");
}

TEST(Tangents, EachKeyUsesItsOwnMode)
{
    Curve c = zigzag(TangentMode::Auto);
    c.keys[0].tangentMode = TangentMode::Flat;
    c.keys[1].tangentMode = TangentMode::Linear;
    c.keys[2].tangentMode = TangentMode::AutoClamped;
    updateTangents(c);
    expectSlopes(c.keys[0], 0, 0, "flat");
    expectSlopes(c.keys[1], 2, 0.5, "linear");
    expectSlopes(c.keys[2], 0, 0, "auto-clamped extremum");
    expectSlopes(c.keys[3], -3, -3, "auto end");
}

TEST(Tangents, OneKeyHasZeroSlopesInEveryDerivedMode)
{
    for (TangentMode mode : {TangentMode::Auto, TangentMode::AutoClamped, TangentMode::Flat, TangentMode::Linear}) {
        Curve c;
        c.keys = {key(1, 5, mode, 3, 4)};
        updateTangents(c);
        expectSlopes(c.keys[0], 0, 0, "one key");
    }
    Curve c;
    c.keys = {key(1, 5, TangentMode::Broken, 3, 4)};
    updateTangents(c);
    expectSlopes(c.keys[0], 3, 4, "one broken key");
}

TEST(Tangents, EmptyCurveIsFine)
{
    Curve c;
    updateTangents(c);
    updateTangents(c, 0, 10);
    EXPECT_TRUE(c.keys.empty());
}

TEST(Tangents, RangeUpdateTouchesOnlyThatRange)
{
    Curve c = zigzag(TangentMode::Auto);
    updateTangents(c, 1, 2);
    expectSlopes(c.keys[0], 99, 99, "outside the range");
    expectSlopes(c.keys[1], 1.25, 1.25, "inside");
    expectSlopes(c.keys[2], -1.25, -1.25, "inside");
    expectSlopes(c.keys[3], 99, 99, "outside the range");
    updateTangents(c, 2, 1000);  // last is clamped to the curve
    expectSlopes(c.keys[3], -3, -3, "clamped range");
}

TEST(Tangents, DerivesSlopes)
{
    EXPECT_TRUE(derivesSlopes(TangentMode::Auto));
    EXPECT_TRUE(derivesSlopes(TangentMode::AutoClamped));
    EXPECT_TRUE(derivesSlopes(TangentMode::Flat));
    EXPECT_TRUE(derivesSlopes(TangentMode::Linear));
    EXPECT_FALSE(derivesSlopes(TangentMode::Free));
    EXPECT_FALSE(derivesSlopes(TangentMode::Broken));
}

// Through the edits: auto tangents follow when a neighbour key moves.
Document docWith(const Curve& curve)
{
    Scene scene;
    Node n;
    n.id = 1;
    n.name = "n";
    scene.nodes.push_back(n);
    Track track = makeTrack(1, TrackKind::Property);
    track.property = ".p";
    track.curves[0] = curve;
    Clip clip;
    clip.name = "c";
    clip.duration = 4;
    clip.tracks.emplace_back(track);
    Document doc;
    doc.scene = scene;
    doc.clips.emplace_back(clip);
    return doc;
}

TEST(Tangents, AutoFollowsANeighbourWhoseValueChanges)
{
    Curve c = zigzag(TangentMode::Auto);
    updateTangents(c);
    const CurveRef ref{0, 0, 0};
    // Key 2 from 3 to 6: secants become 2, 2, -6.
    const Document doc = setKeyValue(docWith(c), ref, 2, 6);
    const Curve& after = curveAt(doc, ref);
    expectSlopes(after.keys[0], 2, 2, "unchanged");
    expectSlopes(after.keys[1], 2, 2, "(2 + 2) / 2");
    expectSlopes(after.keys[2], -2, -2, "(2 - 6) / 2");
    expectSlopes(after.keys[3], -6, -6, "end");
}

TEST(Tangents, AutoFollowsANeighbourThatMovesInTime)
{
    Curve c = zigzag(TangentMode::Auto);
    updateTangents(c);
    const CurveRef ref{0, 0, 0};
    // Key 0 from t 0 to t 0.5 (value 0): secants become 4, 0.5, -3.
    const Document doc = moveKeys(docWith(c), ref, {0}, 0.5, 0).doc;
    const Curve& after = curveAt(doc, ref);
    expectSlopes(after.keys[0], 4, 4, "moved end");
    expectSlopes(after.keys[1], 2.25, 2.25, "(4 + 0.5) / 2");
    expectSlopes(after.keys[2], -1.25, -1.25, "unchanged");
}

TEST(Tangents, AutoClampedFollowsWhenANeighbourIsDeletedOrInserted)
{
    Curve c = zigzag(TangentMode::AutoClamped);
    updateTangents(c);
    const CurveRef ref{0, 0, 0};
    // Without key 2 (the maximum), key 1 becomes the maximum: flat.
    Document doc = deleteKeys(docWith(c), ref, {2});
    expectSlopes(curveAt(doc, ref).keys[1], 0, 0, "new extremum");
    // A key at (2, 2.5) between (1, 2) and (4, 0) makes key 1 monotone again: secants 2 and
    // 0.5, mean 1.25.
    doc = insertKey(doc, ref, key(2, 2.5, TangentMode::AutoClamped));
    expectSlopes(curveAt(doc, ref).keys[1], 1.25, 1.25, "monotone again");
}

}  // namespace
}  // namespace kinema
