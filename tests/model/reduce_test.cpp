// Keyframe reduction (model/reduce.h) on motion whose shape is known in closed form:
// every check of the deviation evaluates the input and the output at 16 points per input
// interval (four times denser than the fit measures) with model/evaluate.h.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/evaluate.h"
#include "model/reduce.h"
#include "model/rotation.h"

namespace kinema {
namespace {

constexpr double kPi = std::numbers::pi;

// Samples f at `fps` over [0, seconds] as LINEAR keys, as a baked export stores motion.
template <class F>
Curve baked(F f, double seconds, double fps)
{
    Curve c;
    const int n = static_cast<int>(std::lround(seconds * fps));
    for (int i = 0; i <= n; ++i) {
        Key k;
        k.time = i / fps;
        k.value = f(k.time);
        k.interpolation = Interpolation::Linear;
        k.tangentMode = TangentMode::Linear;
        c.keys.push_back(k);
    }
    return c;
}

Track vectorTrack(TrackKind kind, Curve x, Curve y, Curve z)
{
    Track t = makeTrack(1, kind);
    t.id = 7;
    t.curves[0] = std::move(x);
    t.curves[1] = std::move(y);
    t.curves[2] = std::move(z);
    return t;
}

double worstVectorError(const Track& a, const Track& b)
{
    double worst = 0;
    const auto& keys = a.curves[0]->keys;
    for (std::size_t k = 0; k + 1 < keys.size(); ++k)
        for (int q = 0; q < 16; ++q) {
            const double t = keys[k].time + (keys[k + 1].time - keys[k].time) * q / 16;
            double sum = 0;
            for (std::size_t c = 0; c < 3; ++c) {
                const double d = evaluate(*a.curves[c], t) - evaluate(*b.curves[c], t);
                sum += d * d;
            }
            worst = std::max(worst, std::sqrt(sum));
        }
    return worst;
}

double worstRotationError(const Track& a, const Track& b, const std::vector<double>& keyTimes)
{
    double worst = 0;
    for (std::size_t k = 0; k + 1 < keyTimes.size(); ++k)
        for (int q = 0; q < 16; ++q) {
            const double t = keyTimes[k] + (keyTimes[k + 1] - keyTimes[k]) * q / 16;
            worst = std::max(worst, angleBetween(rotationAt(a, t, {}), rotationAt(b, t, {})));
        }
    return worst;
}

TEST(Reduce, SmoothBakedTranslationKeepsFewKeysWithinTheTolerance)
{
    // 4 s at 60 fps of a smooth path: 241 keys on each curve.
    const Track in = vectorTrack(TrackKind::Translation, baked([](double t) { return std::sin(kPi * t); }, 4, 60),
                                 baked([](double t) { return 0.5 * std::cos(1.3 * t); }, 4, 60),
                                 baked([](double t) { return 0.1 * t * t; }, 4, 60));
    for (ReduceOptions::Mode mode : {ReduceOptions::Mode::Cubic, ReduceOptions::Mode::Linear}) {
        ReduceOptions o;
        o.mode = mode;
        o.positionTolerance = 1e-3;
        TrackReduction r;
        const Track out = reduceTrack(in, o, r);
        EXPECT_EQ(r.keysBefore, 241u);
        EXPECT_TRUE(r.changed);
        EXPECT_EQ(out.id, in.id);
        for (const auto& c : out.curves) EXPECT_EQ(c->keys.size(), r.keysAfter);  // shared key times
        EXPECT_LE(r.largestError, o.positionTolerance);
        EXPECT_LE(worstVectorError(in, out), o.positionTolerance * 1.05);
        // A cubic through a sine at this tolerance needs a key every few tenths of a second.
        // Lines need more: the chord of sin(pi t) over h departs by pi^2 h^2 / 8, so at
        // 1e-3 h is at most 0.028 s, about 141 keys over 4 s at best; keys on frames
        // (1/60 s) cost the greedy fit a little more.
        if (mode == ReduceOptions::Mode::Cubic) EXPECT_LT(r.keysAfter, 30u) << r.keysAfter;
        else EXPECT_LT(r.keysAfter, 180u) << r.keysAfter;
    }
}

TEST(Reduce, LinearModeFindsThePolylineUnderDenseSamples)
{
    // Three straight pieces with kinks at 1 s and 2.5 s, baked at 60 fps.
    auto piece = [](double t) { return t < 1 ? t : t < 2.5 ? 1 - 2 * (t - 1) : -2 + 0.5 * (t - 2.5); };
    const Track in = vectorTrack(TrackKind::Translation, baked(piece, 4, 60), baked([](double) { return 2.0; }, 4, 60),
                                 baked([](double) { return 0.0; }, 4, 60));
    ReduceOptions o;
    o.mode = ReduceOptions::Mode::Linear;
    TrackReduction r;
    const Track out = reduceTrack(in, o, r);
    ASSERT_EQ(r.keysAfter, 4u);
    const auto& keys = out.curves[0]->keys;
    EXPECT_DOUBLE_EQ(keys[1].time, 1.0);
    EXPECT_DOUBLE_EQ(keys[2].time, 2.5);
    EXPECT_LE(worstVectorError(in, out), 1e-9);
}

TEST(Reduce, CubicModeFitsABakedEaseWithAboutItsOwnKeys)
{
    // Blender's default Bezier keys (flat handles a third of the way) are cubics in time:
    // a hump 0 -> 1 -> 0 eased in and out over 1 s each is 3s^2 - 2s^3 and back, so 3 keys
    // hold it exactly. Baked at 120 fps, the LINEAR chords depart from it by at most
    // v''h^2/8 = 6/120^2/8 = 5.2e-5, inside the tolerance, so a fit should need about 3
    // keys. Central differences of the samples miss the flat ends (the first chord's slope
    // is 0.025/s), so the end slopes are fitted to the samples instead.
    auto ease = [](double s) { return 3 * s * s - 2 * s * s * s; };
    auto hump = [&](double t) { return t < 1 ? ease(t) : ease(2 - t); };
    const Track in = vectorTrack(TrackKind::Translation, baked(hump, 2, 120), baked([](double) { return 0.0; }, 2, 120),
                                 baked([](double) { return 0.0; }, 2, 120));
    TrackReduction r;
    const Track out = reduceTrack(in, {}, r);
    EXPECT_EQ(r.keysBefore, 241u);
    EXPECT_EQ(r.keysAfter, 3u);  // central differences at the keys needed 5
    EXPECT_LE(r.largestError, 1e-4);
    EXPECT_LE(worstVectorError(in, out), 1e-4 * 1.05);
}

TEST(Reduce, AConstantChannelCollapsesToOneKey)
{
    const Track in = vectorTrack(TrackKind::Scale, baked([](double t) { return 1 + 1e-6 * std::sin(t); }, 2, 30),
                                 baked([](double) { return 1.0; }, 2, 30), baked([](double) { return 1.0; }, 2, 30));
    TrackReduction r;
    const Track out = reduceTrack(in, {}, r);
    EXPECT_EQ(r.keysAfter, 1u);
    for (const auto& c : out.curves) ASSERT_EQ(c->keys.size(), 1u);
    EXPECT_LE(worstVectorError(in, out), 1e-4);
}

TEST(Reduce, StepsAreKeptExactly)
{
    // A stepped (STEP) curve among smooth ones: no cubic or line fits across a jump, so
    // its intervals are kept as they are and the motion does not change at all.
    Curve steps;
    for (int i = 0; i <= 20; ++i) {
        Key k;
        k.time = i * 0.1;
        k.value = (i / 5) % 2 ? 1.0 : 0.0;
        k.interpolation = Interpolation::Constant;
        steps.keys.push_back(k);
    }
    const Track in = vectorTrack(TrackKind::Translation, steps, baked([](double t) { return t; }, 2, 10),
                                 baked([](double) { return 0.0; }, 2, 10));
    TrackReduction r;
    const Track out = reduceTrack(in, {}, r);
    EXPECT_LE(worstVectorError(in, out), 1e-12);
    for (double t : {0.49, 0.5, 0.51, 0.99, 1.0, 1.01, 1.5}) EXPECT_DOUBLE_EQ(evaluate(*out.curves[0], t), evaluate(steps, t)) << t;
}

TEST(Reduce, StepsDropOnlyKeysWithinTheToleranceOfTheHeldValue)
{
    // A STEP scale and a STEP rotation as Blender bakes them: the held value repeated with
    // float32 noise (0.99999994 for 1, a quaternion 1e-8 off), then real steps.
    Curve noisy;
    const double values[] = {1, 0.99999994, 1, 0.99999994, 1.96, 1.96, 1, 1};
    for (int i = 0; i < 8; ++i) {
        Key k;
        k.time = i / 24.0;
        k.value = values[i];
        k.interpolation = Interpolation::Constant;
        noisy.keys.push_back(k);
    }
    const Track scale = vectorTrack(TrackKind::Scale, noisy, noisy, noisy);
    TrackReduction r;
    const Track out = reduceTrack(scale, {}, r);
    // By hand: the steps at keys 4 (to 1.96) and 6 (back to 1), key 0, and the last key.
    ASSERT_EQ(r.keysAfter, 4u);
    const double kept[] = {0, 4 / 24.0, 6 / 24.0, 7 / 24.0};
    for (std::size_t i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(out.curves[0]->keys[i].time, kept[i]);
    EXPECT_LE(worstVectorError(scale, out), std::sqrt(3.0) * 6e-8 + 1e-15);

    Track turn = makeTrack(1, TrackKind::QuatRotation);
    QuatCurve q;
    q.interpolation = Interpolation::Constant;
    const Quat a{0, 0, 0, 1}, nearA{1e-8, 0, 0, 1}, b = quatFromEuler({0.5, 0, 0}, EulerOrder::XYZ);
    const Quat sequence[] = {a, nearA, a, b, -b, b};  // -b is the same rotation as b
    for (int i = 0; i < 6; ++i) q.keys.push_back({i / 24.0, sequence[i], {0, 0, 0, 0}, {0, 0, 0, 0}});
    turn.rotation = q;
    const Track turned = reduceTrack(turn, {}, r);
    ASSERT_EQ(r.keysAfter, 3u);  // key 0, the step to b at key 3, the last key
    EXPECT_EQ(turned.rotation->interpolation, Interpolation::Constant);
    EXPECT_DOUBLE_EQ(turned.rotation->keys[1].time, 3 / 24.0);
    std::vector<double> times;
    for (const QuatKey& k : q.keys) times.push_back(k.time);
    EXPECT_LE(worstRotationError(turn, turned, times), 1e-7);
}

TEST(Reduce, QuaternionsAreMeasuredByAngleInBothModes)
{
    // A wobble: yaw sin(t), pitch 0.3 sin(2t) as LINEAR quaternion keys at 60 fps, 3 s.
    Track in = makeTrack(1, TrackKind::QuatRotation);
    QuatCurve q;
    q.interpolation = Interpolation::Linear;
    std::vector<double> times;
    for (int i = 0; i <= 180; ++i) {
        const double t = i / 60.0;
        Quat v = quatFromEuler({0.3 * std::sin(2 * t), std::sin(t), 0}, EulerOrder::YXZ);
        if (i % 7 == 3) v = -v;  // sign flips, as sign-canonicalised exports have
        q.keys.push_back({t, v, {0, 0, 0, 0}, {0, 0, 0, 0}});
        times.push_back(t);
    }
    in.rotation = q;
    for (ReduceOptions::Mode mode : {ReduceOptions::Mode::Cubic, ReduceOptions::Mode::Linear}) {
        ReduceOptions o;
        o.mode = mode;
        o.rotationToleranceDeg = 0.05;
        TrackReduction r;
        const Track out = reduceTrack(in, o, r);
        const double tol = 0.05 * std::numbers::pi / 180;
        EXPECT_LE(r.largestError, tol);
        EXPECT_LE(worstRotationError(in, out, times), tol * 1.05);
        EXPECT_LT(r.keysAfter, mode == ReduceOptions::Mode::Cubic ? 25u : 90u) << r.keysAfter;
        EXPECT_EQ(out.rotation->interpolation, mode == ReduceOptions::Mode::Cubic ? Interpolation::Cubic : Interpolation::Linear);
        // Cubic keys stay on one hemisphere, so three.js's componentwise Hermite is continuous.
        const auto& keys = out.rotation->keys;
        for (std::size_t k = 1; k < keys.size(); ++k) EXPECT_GE(dot(keys[k - 1].value, keys[k].value), 0);
    }
}

TEST(Reduce, EulerTracksKeepSharedTimesAndTheRotationWithinTheTolerance)
{
    Track in = vectorTrack(TrackKind::EulerRotation, baked([](double t) { return 0.2 * std::sin(3 * t); }, 2, 60),
                           baked([](double t) { return t; }, 2, 60), baked([](double) { return 0.1; }, 2, 60));
    in.order = EulerOrder::ZXY;
    TrackReduction r;
    const Track out = reduceTrack(in, {}, r);
    std::vector<double> times;
    for (const Key& k : in.curves[0]->keys) times.push_back(k.time);
    EXPECT_LE(worstRotationError(in, out, times), 0.01 * std::numbers::pi / 180 * 1.05);
    EXPECT_LT(r.keysAfter, r.keysBefore / 4);
    EXPECT_EQ(out.order, EulerOrder::ZXY);
}

TEST(Reduce, TheEditReducesOnlyTheChosenTracks)
{
    Document doc;
    Scene scene;
    scene.nodes.push_back({1, "a", kNoNode, {}, {}, {1, 1, 1}, {}});
    doc.scene = scene;
    Clip clip;
    clip.id = 3;
    clip.name = "take";
    clip.duration = 2;
    Track a = vectorTrack(TrackKind::Translation, baked([](double t) { return t * t; }, 2, 30),
                          baked([](double) { return 0.0; }, 2, 30), baked([](double) { return 0.0; }, 2, 30));
    a.id = 1;
    Track b = a;
    b.id = 2;
    b.kind = TrackKind::Scale;
    clip.tracks.emplace_back(a);
    clip.tracks.emplace_back(b);
    doc.clips.emplace_back(clip);
    // t^2 baked at 30 fps departs from the parabola by up to 2.8e-4 between keys, so a
    // tolerance of 1e-4 would rightly keep every interval; 1e-3 lets cubics span many.
    ReduceOptions options;
    options.scaleTolerance = 1e-3;
    ReduceReport report;
    const Document out = reduceClipTracks(doc, 3, {2}, options, report);
    ASSERT_EQ(report.tracks.size(), 1u);
    EXPECT_EQ(report.tracks[0].track, 2u);
    EXPECT_EQ(out.clips[0]->tracks[0]->curves[0]->keys.size(), 61u);  // not chosen: unchanged
    EXPECT_LT(out.clips[0]->tracks[1]->curves[0]->keys.size(), 61u);
    EXPECT_EQ(report.keysBefore, 61u);
    EXPECT_EQ(report.keysAfter, out.clips[0]->tracks[1]->curves[0]->keys.size());
}

}  // namespace
}  // namespace kinema
