// The playback runtime against model/evaluate.h (itself checked against three.js in
// tests/conformance): every track kind and interpolation, lanes with their own key
// times, empty curves, unbound tracks, and times played forward, backward, scrubbed at
// random, on keys, outside the keys and NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <random>

#include "model/evaluate.h"
#include "model/playback.h"

namespace kinema {
namespace {

using Rng = std::mt19937_64;

Curve randomCurve(Rng& rng, std::size_t keys, double t0, double spacing, bool jitter)
{
    std::uniform_real_distribution<double> value(-2, 2), slope(-5, 5), dt(0.2, 1.8);
    std::uniform_int_distribution<int> interp(0, 2);
    Curve c;
    double t = t0;
    for (std::size_t k = 0; k < keys; ++k) {
        Key key;
        key.time = t;
        key.value = value(rng);
        key.inSlope = slope(rng);
        key.outSlope = slope(rng);
        key.interpolation = static_cast<Interpolation>(interp(rng));
        c.keys.push_back(key);
        t += spacing * (jitter ? dt(rng) : 1.0);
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
        QuatKey key;
        key.time = 0.1 + 0.25 * static_cast<double>(k);
        // Small steps, big steps, an exact repeat (slerpFlat's a == b), a sign flip and
        // a near-equal pair (its lerp branch).
        if (k % 5 == 1) q = -q;
        else if (k % 5 == 2) q = normalize(Quat{q.x + 1e-4, q.y, q.z, q.w});
        else if (k % 5 == 3) q = randomQuat(rng);
        else if (k % 5 == 4) q = normalize(q + Quat{n(rng), n(rng), n(rng), n(rng)});
        key.value = q;
        key.inTangent = {n(rng), n(rng), n(rng), n(rng)};
        key.outTangent = {n(rng), n(rng), n(rng), n(rng)};
        c.keys.push_back(key);
    }
    return c;
}

Scene sceneOf(std::size_t nodes)
{
    Scene scene;
    std::uniform_real_distribution<double> u(-1, 1);
    Rng rng(3);
    for (std::size_t i = 0; i < nodes; ++i) {
        Node n;
        n.id = static_cast<NodeId>(i + 1);
        n.name = "n" + std::to_string(i);
        n.translation = {u(rng), u(rng), u(rng)};
        n.rotation = randomQuat(rng);
        n.scale = {1 + u(rng) * 0.5, 1, 1};
        n.weights = {0.25, 0.5};
        scene.nodes.push_back(n);
    }
    return scene;
}

// A clip with every kind of track, on nodes 1..6 and on node 99 that is not in the scene.
Clip everyKindOfTrack(std::uint64_t seed)
{
    Rng rng(seed);
    Clip clip;
    clip.duration = 4;
    auto vec = [&](NodeId node, TrackKind kind, bool sharedTimes) {
        Track t = makeTrack(node, kind);
        for (auto& c : t.curves) c = randomCurve(rng, 9, 0.2, 0.4, !sharedTimes);
        if (sharedTimes)
            for (std::size_t i = 1; i < t.curves.size(); ++i) {
                Curve c = *t.curves[i];
                for (std::size_t k = 0; k < c.keys.size(); ++k) c.keys[k].time = t.curves[0]->keys[k].time;
                t.curves[i] = c;
            }
        return t;
    };
    clip.tracks.emplace_back(vec(1, TrackKind::Translation, true));
    clip.tracks.emplace_back(vec(1, TrackKind::Scale, false));
    for (Interpolation i : {Interpolation::Linear, Interpolation::Cubic, Interpolation::Constant}) {
        Track q = makeTrack(static_cast<NodeId>(2 + static_cast<int>(i)), TrackKind::QuatRotation);
        q.rotation = randomQuatCurve(rng, 14, i);
        clip.tracks.emplace_back(std::move(q));
    }
    int node = 1;
    for (EulerOrder order : kAllEulerOrders) {
        Track e = vec(static_cast<NodeId>(node++), TrackKind::EulerRotation, order != EulerOrder::ZYX);
        e.order = order;
        if (order == EulerOrder::YXZ) e.curves[1] = Curve{};  // the rest rotation's angle
        clip.tracks.emplace_back(std::move(e));
    }
    Track w = makeTrack(5, TrackKind::Weights, 3);  // more curves than the node's 2 weights
    for (auto& c : w.curves) c = randomCurve(rng, 6, 0.0, 0.7, false);
    w.curves[1] = Curve{};
    clip.tracks.emplace_back(std::move(w));
    Track p = makeTrack(6, TrackKind::Property);
    p.property = ".material.opacity";
    p.curves[0] = randomCurve(rng, 5, 1.0, 0.5, true);
    clip.tracks.emplace_back(std::move(p));
    Track oneKey = makeTrack(6, TrackKind::Translation);
    for (auto& c : oneKey.curves) c = randomCurve(rng, 1, 1.5, 1, false);
    oneKey.curves[2] = Curve{};
    clip.tracks.emplace_back(std::move(oneKey));
    clip.tracks.emplace_back(vec(99, TrackKind::Translation, true));
    Track emptyQuat = makeTrack(4, TrackKind::QuatRotation);
    clip.tracks.emplace_back(std::move(emptyQuat));
    return clip;
}

void expectSamePose(const Pose& expected, const Pose& actual, double t)
{
    ASSERT_EQ(expected.nodes.size(), actual.nodes.size());
    for (std::size_t i = 0; i < expected.nodes.size(); ++i) {
        const NodePose& e = expected.nodes[i];
        const NodePose& a = actual.nodes[i];
        SCOPED_TRACE("node " + std::to_string(i) + " at t = " + std::to_string(t));
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(e.translation[c], a.translation[c], 1e-9);
            EXPECT_NEAR(e.scale[c], a.scale[c], 1e-9);
        }
        EXPECT_NEAR(e.rotation.x, a.rotation.x, 1e-9);
        EXPECT_NEAR(e.rotation.y, a.rotation.y, 1e-9);
        EXPECT_NEAR(e.rotation.z, a.rotation.z, 1e-9);
        EXPECT_NEAR(e.rotation.w, a.rotation.w, 1e-9);
        ASSERT_EQ(e.weights.size(), a.weights.size());
        for (std::size_t w = 0; w < e.weights.size(); ++w) EXPECT_NEAR(e.weights[w], a.weights[w], 1e-9);
        ASSERT_EQ(e.properties.size(), a.properties.size());
        for (std::size_t p = 0; p < e.properties.size(); ++p) {
            EXPECT_EQ(e.properties[p].first, a.properties[p].first);
            EXPECT_NEAR(e.properties[p].second, a.properties[p].second, 1e-9);
        }
    }
}

// The runtime against applyClip over the rest pose at each time, in the order given (the
// cursors see forward play, reversals and jumps as the list makes them).
void expectPlaysAsApplyClip(const Scene& scene, const Clip& clip, const std::vector<double>& times)
{
    const ClipBinding binding = bindClip(scene, clip);
    const PlaybackClip playback(scene, clip);
    PlaybackContext context;
    for (double t : times) {
        Pose expected = restPose(scene);
        applyClip(clip, binding, t, expected);
        Pose actual = restPose(scene);
        samplePlayback(playback, t, context);
        applyPlayback(playback, context, actual);
        expectSamePose(expected, actual, t);
        if (::testing::Test::HasFailure()) return;
    }
}

class PlaybackAgainstModel : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(PlaybackAgainstModel, EveryTrackKindAtTimesPlayedEveryWay)
{
    const Scene scene = sceneOf(6);
    const Clip clip = everyKindOfTrack(GetParam());
    std::vector<double> times;
    for (double t = -0.5; t < 5; t += 1.0 / 60) times.push_back(t);                // forward
    for (double t = 5; t > -0.5; t -= 1.0 / 24) times.push_back(t);                // backward
    Rng rng(GetParam());
    std::uniform_real_distribution<double> u(-1, 5.5);
    for (int i = 0; i < 300; ++i) times.push_back(u(rng));                          // scrubbing
    for (const auto& track : clip.tracks)                                          // on keys
        for (const auto& c : track->curves)
            for (const Key& k : c->keys) times.push_back(k.time);
    for (const QuatKey& k : clip.tracks[2]->rotation->keys) times.push_back(k.time);
    times.push_back(std::numeric_limits<double>::quiet_NaN());
    times.push_back(1e300);
    times.push_back(-1e300);
    expectPlaysAsApplyClip(scene, clip, times);
}

INSTANTIATE_TEST_SUITE_P(Seeds, PlaybackAgainstModel, ::testing::Values(1u, 2u, 3u, 4u, 5u));

// Two tracks of one clip on the same property (validate() allows it, glTF does not):
// applyClip applies them in order, so a later track's component without keys keeps what
// the earlier one left, not the rest value. On every kind: translation (a keyless curve,
// and a track of 2 curves, which evaluate3 holds whole), scale under a track with no keys
// at all (which changes nothing), an Euler angle after a quaternion track of either
// interpolation and after another Euler track, weights and a property.
TEST(Playback, TracksSharingATargetPlayAsApplyClip)
{
    Rng rng(17);
    const Scene scene = sceneOf(3);
    Clip clip;
    clip.duration = 4;
    const auto curves = [&](NodeId node, TrackKind kind, std::size_t count = 3) {
        Track t = makeTrack(node, kind, count);
        for (auto& c : t.curves) c = randomCurve(rng, 7, 0.1, 0.5, true);
        return t;
    };
    // The track with the curves at `which` emptied (no keys).
    const auto keyless = [](Track t, std::initializer_list<std::size_t> which) {
        for (std::size_t i : which) t.curves[i] = Curve{};
        return t;
    };
    clip.tracks.emplace_back(curves(1, TrackKind::Translation));
    clip.tracks.emplace_back(keyless(curves(1, TrackKind::Translation), {1, 2}));
    Track two = curves(1, TrackKind::Translation);
    two.curves.resize(2);
    clip.tracks.emplace_back(two);
    clip.tracks.emplace_back(curves(1, TrackKind::Scale));
    Track nothing = makeTrack(1, TrackKind::Scale);  // no keys: leaves the scale alone
    clip.tracks.emplace_back(nothing);
    clip.tracks.emplace_back(keyless(curves(1, TrackKind::Scale), {0}));

    Track quat = makeTrack(2, TrackKind::QuatRotation);
    quat.rotation = randomQuatCurve(rng, 9, Interpolation::Linear);
    clip.tracks.emplace_back(std::move(quat));
    Track zyx = keyless(curves(2, TrackKind::EulerRotation), {1});
    zyx.order = EulerOrder::ZYX;
    clip.tracks.emplace_back(zyx);
    clip.tracks.emplace_back(keyless(curves(2, TrackKind::EulerRotation), {0, 2}));

    Track euler = curves(3, TrackKind::EulerRotation);
    clip.tracks.emplace_back(euler);
    Track cubic = makeTrack(3, TrackKind::QuatRotation);
    cubic.rotation = randomQuatCurve(rng, 6, Interpolation::Cubic);
    clip.tracks.emplace_back(std::move(cubic));
    Track yxz = keyless(curves(3, TrackKind::EulerRotation), {2});
    yxz.order = EulerOrder::YXZ;
    clip.tracks.emplace_back(yxz);

    clip.tracks.emplace_back(curves(2, TrackKind::Weights, 2));
    // No earlier weight 2: the rest (none: 0).
    clip.tracks.emplace_back(keyless(curves(2, TrackKind::Weights, 3), {0, 2}));
    Track opacity = curves(3, TrackKind::Property, 1);
    opacity.property = ".material.opacity";
    clip.tracks.emplace_back(opacity);
    Track keylessOpacity = makeTrack(3, TrackKind::Property);
    keylessOpacity.property = ".material.opacity";
    clip.tracks.emplace_back(keylessOpacity);
    Track keylessOther = makeTrack(3, TrackKind::Property);
    keylessOther.property = ".material.roughness";
    clip.tracks.emplace_back(keylessOther);

    std::vector<double> times;
    for (double t = -0.5; t < 4.5; t += 1.0 / 60) times.push_back(t);
    std::uniform_real_distribution<double> u(-1, 5);
    for (int i = 0; i < 200; ++i) times.push_back(u(rng));
    expectPlaysAsApplyClip(scene, clip, times);
    if (HasFailure()) return;
    // Not the rest: the later translation's y is the earlier track's.
    Pose atOne = restPose(scene);
    applyClip(clip, bindClip(scene, clip), 1.0, atOne);
    EXPECT_NE(atOne.nodes[0].translation.y, scene.nodes[0].translation.y);
}

TEST(Playback, ChannelsShareCursorsOnlyWhereKeyTimesAreShared)
{
    const Scene scene = sceneOf(6);
    Clip clip;
    Rng rng(9);
    Track shared = makeTrack(1, TrackKind::Translation);
    const Curve c = randomCurve(rng, 4, 0, 1, false);
    for (auto& curve : shared.curves) curve = c;
    clip.tracks.emplace_back(shared);
    Track own = makeTrack(2, TrackKind::Scale);
    for (auto& curve : own.curves) curve = randomCurve(rng, 4, 0, 1, true);
    clip.tracks.emplace_back(own);
    const PlaybackClip playback(scene, clip);
    // One channel for the shared vector, three for the one whose curves have their own times.
    EXPECT_EQ(playback.channelCount(), 4u);
    EXPECT_EQ(playback.valueCount(), 6u);
}

// Tracks with the same key times share one cursor and take s from their group's first
// record: here a slerp whose first segment holds (its two keys are equal), ahead of a
// slerp that moves on the same times (Poly members would come first), then a vector on
// those times and one on other times, in a second clip.
TEST(Playback, TracksSharingKeyTimesPlayAsTheModelDoes)
{
    const Scene scene = sceneOf(6);
    Rng rng(21);
    Track holding = makeTrack(1, TrackKind::QuatRotation);
    QuatCurve hold = randomQuatCurve(rng, 8, Interpolation::Linear);
    hold.keys[1].value = hold.keys[0].value;
    holding.rotation = hold;
    Track moving = makeTrack(2, TrackKind::QuatRotation);
    QuatCurve move = randomQuatCurve(rng, 8, Interpolation::Linear);
    for (QuatKey& k : move.keys) k.value = randomQuat(rng);
    moving.rotation = move;
    Track vector = makeTrack(3, TrackKind::Translation);
    for (auto& c : vector.curves) {
        Curve curve = randomCurve(rng, 8, 0, 1, false);
        for (std::size_t k = 0; k < 8; ++k) curve.keys[k].time = hold.keys[k].time;
        c = curve;
    }
    Track other = makeTrack(4, TrackKind::Scale);
    for (auto& c : other.curves) c = randomCurve(rng, 5, 0.05, 0.3, false);
    Clip slerps, mixed;
    slerps.duration = mixed.duration = 3;
    for (Track* t : {&holding, &moving}) slerps.tracks.emplace_back(*t);
    for (Track* t : {&holding, &moving, &vector, &other}) mixed.tracks.emplace_back(*t);
    for (const Clip* clip : {&slerps, &mixed}) {
        const PlaybackClip playback(scene, *clip);
        PlaybackContext context;
        const ClipBinding binding = bindClip(scene, *clip);
        for (double t = -0.1; t < 2.2; t += 1.0 / 60) {
            Pose expected = restPose(scene);
            applyClip(*clip, binding, t, expected);
            Pose actual = restPose(scene);
            samplePlayback(playback, t, context);
            applyPlayback(playback, context, actual);
            expectSamePose(expected, actual, t);
            if (HasFailure()) return;
        }
    }
}

TEST(Playback, OneClipPlaysInTwoContextsAtDifferentTimes)
{
    const Scene scene = sceneOf(6);
    const Clip clip = everyKindOfTrack(11);
    const PlaybackClip playback(scene, clip);
    PlaybackContext a, b;
    for (int f = 0; f < 120; ++f) {
        const double ta = f / 30.0, tb = 4 - f / 30.0;
        samplePlayback(playback, ta, a);
        samplePlayback(playback, tb, b);
        Pose pa = restPose(scene), pb = restPose(scene);
        applyPlayback(playback, a, pa);
        applyPlayback(playback, b, pb);
        expectSamePose(sampleClip(scene, clip, ta), pa, ta);
        expectSamePose(sampleClip(scene, clip, tb), pb, tb);
        if (::testing::Test::HasFailure()) return;
    }
}

}  // namespace
}  // namespace kinema
