// model/playback_curve.h against model/evaluate.h's per-sample binary search (the
// evaluation the runtime replaced, itself checked against three.js in tests/conformance),
// against hand values, and against the clip runtime (model/playback.h) it copies: every
// interpolation, STEP jumps, holds before the first and from the last key, empty and
// one-key curves, quaternion components (slerp, its lerp branch, sign flips, equal keys,
// CUBICSPLINE normalised, a zero quaternion), times forward, backward, at random, on keys,
// a ulp below keys, outside, infinite and NaN, and cursors that outlive a rebuild.
//
// Random curves: 1,000 scalar and 300 x 3 quaternion ones by default (about 0.1 s), 20,000
// and 5,000 x 3 with KINEMA_STRESS=1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "model/evaluate.h"
#include "model/playback.h"
#include "model/playback_curve.h"

namespace kinema {
namespace {

using Rng = std::mt19937_64;
constexpr double kTolerance = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool stress() { return std::getenv("KINEMA_STRESS") && std::string(std::getenv("KINEMA_STRESS")) == "1"; }

double component(const Quat& q, int c) { return c == 0 ? q.x : c == 1 ? q.y : c == 2 ? q.z : q.w; }

Key key(double t, double v, Interpolation i = Interpolation::Linear, double in = 0, double out = 0)
{
    Key k;
    k.time = t;
    k.value = v;
    k.inSlope = in;
    k.outSlope = out;
    k.interpolation = i;
    return k;
}

Curve randomCurve(Rng& rng, std::size_t keys, bool jitter)
{
    std::uniform_real_distribution<double> value(-2, 2), slope(-5, 5), dt(0.01, 3);
    std::uniform_int_distribution<int> interp(0, 2);
    Curve c;
    double t = std::uniform_real_distribution<double>(-3, 3)(rng);
    for (std::size_t k = 0; k < keys; ++k) {
        c.keys.push_back(key(t, value(rng), static_cast<Interpolation>(interp(rng)), slope(rng), slope(rng)));
        t += jitter ? dt(rng) : 1.0 / 30;
    }
    return c;
}

Quat randomQuat(Rng& rng)
{
    std::normal_distribution<double> n;
    return normalize(Quat{n(rng), n(rng), n(rng), n(rng)});
}

QuatCurve randomQuatCurve(Rng& rng, std::size_t keys, Interpolation interpolation)
{
    std::normal_distribution<double> n(0, 0.3);
    QuatCurve c;
    c.interpolation = interpolation;
    Quat q = randomQuat(rng);
    for (std::size_t k = 0; k < keys; ++k) {
        // A sign flip, a near-equal pair (slerpFlat's lerp branch), a big jump, a small
        // step, an exact repeat (slerpFlat's a == b).
        switch (k % 5) {
        case 1: q = -q; break;
        case 2: q = normalize(Quat{q.x + 1e-4, q.y, q.z, q.w}); break;
        case 3: q = randomQuat(rng); break;
        case 4: q = normalize(q + Quat{n(rng), n(rng), n(rng), n(rng)}); break;
        default: break;
        }
        QuatKey qk;
        qk.time = 0.1 + 0.25 * static_cast<double>(k) + (k % 3 == 0 ? 0.07 : 0.0);
        qk.value = q;
        qk.inTangent = {n(rng), n(rng), n(rng), n(rng)};
        qk.outTangent = {n(rng), n(rng), n(rng), n(rng)};
        c.keys.push_back(qk);
    }
    return c;
}

// Times that exercise a curve: on every key, a ulp below it, midway, outside, and the
// infinities; then NaN.
std::vector<double> probeTimes(const std::vector<double>& keyTimes)
{
    std::vector<double> t = {-kInf, -1e300};
    if (!keyTimes.empty()) t.push_back(keyTimes.front() - 1);
    for (std::size_t k = 0; k < keyTimes.size(); ++k) {
        t.push_back(std::nextafter(keyTimes[k], -kInf));
        t.push_back(keyTimes[k]);
        t.push_back(std::nextafter(keyTimes[k], kInf));
        if (k + 1 < keyTimes.size()) {
            t.push_back(0.5 * (keyTimes[k] + keyTimes[k + 1]));
            t.push_back(keyTimes[k] + 0.9 * (keyTimes[k + 1] - keyTimes[k]));
        }
    }
    if (!keyTimes.empty()) t.push_back(keyTimes.back() + 1);
    t.push_back(1e300);
    t.push_back(kInf);
    t.push_back(std::numeric_limits<double>::quiet_NaN());
    return t;
}

std::vector<double> timesOf(const Curve& c)
{
    std::vector<double> t;
    for (const Key& k : c.keys) t.push_back(k.time);
    return t;
}

std::vector<double> timesOf(const QuatCurve& c)
{
    std::vector<double> t;
    for (const QuatKey& k : c.keys) t.push_back(k.time);
    return t;
}

// Forward in order (the curve editor's columns), then backward, then shuffled, each with
// one cursor, against the reference at every time.
template <class Reference>
void expectSame(const PlaybackCurve& form, std::vector<double> times, Reference reference, const std::string& what)
{
    std::vector<double> backward(times.rbegin() + 1, times.rend());  // NaN last in `times`
    std::vector<double> shuffled = times;
    std::shuffle(shuffled.begin(), shuffled.end(), Rng(3));
    for (const std::vector<double>* order : {&times, &backward, &shuffled}) {
        PlaybackCurveCursor cursor;
        for (double t : *order) {
            const double want = reference(t), got = form.sample(t, cursor);
            ASSERT_NEAR(got, want, kTolerance) << what << " at t = " << t;
        }
    }
}

void expectSameAsEvaluate(const Curve& curve, double fallback, const std::string& what)
{
    const PlaybackCurve form(curve, fallback);
    expectSame(form, probeTimes(timesOf(curve)), [&](double t) { return evaluate(curve, t, fallback); }, what);
}

void expectSameAsEvaluate(const QuatCurve& curve, const Quat& fallback, const std::string& what)
{
    for (int c = 0; c < 4; ++c) {
        const PlaybackCurve form(curve, c, fallback);
        expectSame(form, probeTimes(timesOf(curve)), [&](double t) { return component(evaluate(curve, t, fallback), c); },
                   what + " component " + std::to_string(c));
    }
}

TEST(PlaybackCurve, HandValuesOfEachInterpolation)
{
    // Constant 1 on [0, 1), linear 3 -> 5 on [1, 2), cubic 5 -> 5 with slopes 0 and 3 on
    // [2, 4): h(s) = 5 + t_d (h3 3) = 5 + 2 * 3 (s^3 - s^2); at t = 3 (s = 1/2): 5 - 0.75.
    Curve c;
    c.keys = {key(0, 1, Interpolation::Constant), key(1, 3, Interpolation::Linear),
              key(2, 5, Interpolation::Cubic, 0, 0), key(4, 5, Interpolation::Cubic, 3, 0)};
    const PlaybackCurve form(c, 7);
    PlaybackCurveCursor cursor;
    EXPECT_EQ(form.sample(-1, cursor), 1);                       // hold before the first key
    EXPECT_EQ(form.sample(0.5, cursor), 1);                      // constant
    EXPECT_EQ(form.sample(std::nextafter(1.0, 0.0), cursor), 1);  // a ulp before the jump
    EXPECT_EQ(form.sample(1, cursor), 3);                        // the jump is at the key
    EXPECT_NEAR(form.sample(1.25, cursor), 3.5, 1e-15);          // linear
    EXPECT_NEAR(form.sample(3, cursor), 4.25, 1e-14);            // cubic
    EXPECT_EQ(form.sample(4, cursor), 5);                        // the last key
    EXPECT_EQ(form.sample(kInf, cursor), 5);                     // hold from the last key
    EXPECT_EQ(form.sample(std::numeric_limits<double>::quiet_NaN(), cursor), 1);  // NaN: before the first
}

TEST(PlaybackCurve, EmptyAndOneKeyCurves)
{
    PlaybackCurveCursor cursor;
    EXPECT_EQ(PlaybackCurve().sample(1, cursor), 0);
    EXPECT_EQ(PlaybackCurve(Curve{}, 2.5).sample(1, cursor), 2.5);
    EXPECT_EQ(PlaybackCurve(QuatCurve{}, 2, Quat{0.1, 0.2, 0.3, 0.9}).sample(1, cursor), 0.3);
    Curve one;
    one.keys = {key(2, -4, Interpolation::Cubic, 9, 9)};
    expectSameAsEvaluate(one, 1, "one key");
    EXPECT_EQ(PlaybackCurve(one, 1).sample(0, cursor), -4);
    EXPECT_EQ(PlaybackCurve(one, 1).sample(5, cursor), -4);
    QuatCurve q;
    q.keys.push_back({3, Quat{0, 0, 0.6, 0.6}, {}, {}});  // unnormalised: held as stored
    expectSameAsEvaluate(q, Quat{}, "one quaternion key");
    EXPECT_EQ(PlaybackCurve(q, 3, Quat{}).sample(4, cursor), 0.6);
}

TEST(PlaybackCurve, SlerpHandValues)
{
    // Identity to 90 degrees about Z: halfway is 45 degrees, (0, 0, sin 22.5, cos 22.5).
    QuatCurve q;
    q.interpolation = Interpolation::Linear;
    const double h = std::numbers::pi / 4;
    q.keys.push_back({0, Quat{}, {}, {}});
    q.keys.push_back({2, Quat{0, 0, std::sin(h), std::cos(h)}, {}, {}});
    // ... then to the same rotation with the other sign: the short way is no motion.
    q.keys.push_back({3, Quat{0, 0, -std::sin(h), -std::cos(h)}, {}, {}});
    PlaybackCurveCursor z, w;
    const PlaybackCurve fz(q, 2, Quat{}), fw(q, 3, Quat{});
    EXPECT_NEAR(fz.sample(1, z), std::sin(std::numbers::pi / 8), 1e-15);
    EXPECT_NEAR(fw.sample(1, w), std::cos(std::numbers::pi / 8), 1e-15);
    EXPECT_NEAR(fz.sample(2.5, z), std::sin(h), 1e-12);
    EXPECT_NEAR(fw.sample(2.5, w), std::cos(h), 1e-12);
    EXPECT_EQ(fw.sample(3, w), -std::cos(h));  // from the last key: the key as stored
    expectSameAsEvaluate(q, Quat{}, "slerp by hand");
}

TEST(PlaybackCurve, CubicQuaternionThroughZeroIsTheIdentity)
{
    // Both keys zero with zero tangents: the Hermite is 0 on the whole segment, which three.js
    // normalises to the identity.
    QuatCurve q;
    q.interpolation = Interpolation::Cubic;
    q.keys.push_back({0, Quat{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}});
    q.keys.push_back({1, Quat{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}});
    PlaybackCurveCursor cursor;
    EXPECT_EQ(PlaybackCurve(q, 3, Quat{}).sample(0.5, cursor), 1);
    EXPECT_EQ(PlaybackCurve(q, 0, Quat{}).sample(0.5, cursor), 0);
    expectSameAsEvaluate(q, Quat{}, "cubic through zero");
}

TEST(PlaybackCurve, RandomScalarCurvesEqualEvaluate)
{
    Rng rng(11);
    const int count = stress() ? 20000 : 1000;
    for (int i = 0; i < count; ++i) {
        const std::size_t keys = static_cast<std::size_t>(i % 40);
        expectSameAsEvaluate(randomCurve(rng, keys, i % 2 == 0), 0.25, "curve " + std::to_string(i));
    }
}

TEST(PlaybackCurve, RandomQuaternionCurvesEqualEvaluate)
{
    Rng rng(12);
    const int count = stress() ? 5000 : 300;
    for (int i = 0; i < count; ++i)
        for (Interpolation interp : {Interpolation::Constant, Interpolation::Linear, Interpolation::Cubic})
            expectSameAsEvaluate(randomQuatCurve(rng, static_cast<std::size_t>(i % 12), interp), randomQuat(rng),
                                 "quaternion curve " + std::to_string(i) + " interpolation " +
                                     std::to_string(static_cast<int>(interp)));
}

TEST(PlaybackCurve, UnevenAndExtremeKeyTimes)
{
    // Keys crowded at one end (long gallops between far times), and a span that
    // overflows double.
    Curve crowded;
    for (int k = 0; k < 60; ++k) crowded.keys.push_back(key(std::pow(1.3, k) - 1, std::sin(k), Interpolation::Linear));
    expectSameAsEvaluate(crowded, 0, "crowded keys");
    Curve huge;
    huge.keys = {key(-1e308, 1), key(0, 2), key(1e308, 3), key(1.7e308, -1)};
    expectSameAsEvaluate(huge, 0, "overflowing span");
}

TEST(PlaybackCurve, ACursorOutlivesARebuild)
{
    Rng rng(5);
    const Curve thirty = randomCurve(rng, 30, false);
    PlaybackCurve form(thirty, 0);
    PlaybackCurveCursor cursor;
    form.sample(thirty.keys[25].time + 0.01, cursor);
    EXPECT_EQ(cursor.segment, 25u);
    // Rebuilt with fewer keys: the cursor's segment is past the new curve's end.
    Curve shorter;
    shorter.keys = {key(thirty.keys[25].time - 5, 1), key(thirty.keys[25].time + 5, 2)};
    form.assign(shorter, 0);
    EXPECT_NEAR(form.sample(thirty.keys[25].time + 0.01, cursor), 1.501, 1e-12);
    EXPECT_EQ(cursor.segment, 0u);
    // Two cursors on one form do not disturb each other.
    const Curve c = randomCurve(rng, 50, true);
    form.assign(c, 0);
    PlaybackCurveCursor a, b;
    const std::vector<double> times = probeTimes(timesOf(c));
    for (std::size_t i = 0; i + 1 < times.size(); ++i) {
        const double ta = times[i], tb = times[times.size() - 2 - i];
        ASSERT_NEAR(form.sample(ta, a), evaluate(c, ta), kTolerance);
        ASSERT_NEAR(form.sample(tb, b), evaluate(c, tb), kTolerance);
    }
}

// The clip runtime plays the same curve: the form copies its records, so a scalar curve
// agrees within rounding; a slerp within the runtime's shorter series for sin and cos
// (its error is up to 1.1e-10, the form's below 1e-17: model/playback_curve.cpp).
TEST(PlaybackCurve, MatchesTheClipRuntime)
{
    Rng rng(21);
    Scene scene;
    Node node;
    node.id = 1;
    scene.nodes.push_back(node);
    for (int i = 0; i < 20; ++i) {
        Clip clip;
        Track property = makeTrack(1, TrackKind::Property);
        property.property = ".p";
        const Curve curve = randomCurve(rng, 2 + static_cast<std::size_t>(i), i % 2 == 0);
        property.curves[0] = curve;
        Track rotation = makeTrack(1, TrackKind::QuatRotation);
        const Interpolation interp = i % 3 == 0 ? Interpolation::Constant : i % 3 == 1 ? Interpolation::Linear : Interpolation::Cubic;
        const QuatCurve quat = randomQuatCurve(rng, 2 + static_cast<std::size_t>(i), interp);
        rotation.rotation = quat;
        clip.tracks.push_back(property);
        clip.tracks.push_back(rotation);
        const PlaybackClip playback(scene, clip);
        PlaybackContext context;
        const PlaybackCurve scalar(curve, 0);
        PlaybackCurveCursor sc;
        std::vector<PlaybackCurve> components;
        std::vector<PlaybackCurveCursor> qc(4);
        for (int c = 0; c < 4; ++c) components.emplace_back(quat, c, Quat{});
        std::vector<double> times = probeTimes(timesOf(curve));
        const std::vector<double> more = probeTimes(timesOf(quat));
        times.insert(times.end(), more.begin(), more.end());
        std::sort(times.begin(), times.end(), [](double a, double b) { return a < b || (a == a && b != b); });
        for (double t : times) {
            const double* v = samplePlayback(playback, t, context);
            ASSERT_NEAR(scalar.sample(t, sc), v[playback.tracks()[0].offset], 1e-12) << "t = " << t;
            for (int c = 0; c < 4; ++c)
                ASSERT_NEAR(components[static_cast<std::size_t>(c)].sample(t, qc[static_cast<std::size_t>(c)]),
                            v[playback.tracks()[1].offset + static_cast<std::uint32_t>(c)], 2e-10)
                    << "t = " << t << " component " << c;
        }
    }
}

}  // namespace
}  // namespace kinema
