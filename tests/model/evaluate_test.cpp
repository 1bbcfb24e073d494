// Pose evaluation (model/evaluate.h): rest pose, every track kind, bindings.
#include "model/evaluate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace kinema {
namespace {

constexpr double kPi = std::numbers::pi;

Quat axisAngle(int axis, double angle)
{
    Quat q{0, 0, 0, std::cos(angle / 2)};
    (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = std::sin(angle / 2);
    return q;
}

Key linearKey(double t, double v)
{
    Key k;
    k.time = t;
    k.value = v;
    k.interpolation = Interpolation::Linear;
    k.tangentMode = TangentMode::Linear;
    return k;
}

Curve line(double t0, double v0, double t1, double v1)
{
    Curve c;
    c.keys = {linearKey(t0, v0), linearKey(t1, v1)};
    return c;
}

// Nodes: index 0 id 10 "base", 1 id 20 "arm" (parent 10), 2 id 30 "head" (parent 20).
Scene scene()
{
    Scene s;
    Node base;
    base.id = 10;
    base.name = "base";
    base.translation = {1, 2, 3};
    base.rotation = axisAngle(1, 0.5);
    base.scale = {2, 2, 2};
    Node arm;
    arm.id = 20;
    arm.name = "arm";
    arm.parent = 10;
    arm.translation = {0, 1, 0};
    arm.weights = {0.25, 0.75};
    Node head;
    head.id = 30;
    head.name = "head";
    head.parent = 20;
    head.rotation = axisAngle(0, -0.3);
    head.scale = {1, 3, 1};
    s.nodes = {base, arm, head};
    return s;
}

void expectQuatNear(const Quat& a, const Quat& b, double tol)
{
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
    EXPECT_NEAR(a.w, b.w, tol);
}

TEST(Evaluate, RestPoseCopiesTheSceneRestTRS)
{
    const Scene s = scene();
    const Pose p = restPose(s);
    ASSERT_EQ(p.nodes.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(p.nodes[i].translation, s.nodes[i].translation);
        EXPECT_EQ(p.nodes[i].rotation, s.nodes[i].rotation);
        EXPECT_EQ(p.nodes[i].scale, s.nodes[i].scale);
        EXPECT_EQ(p.nodes[i].weights, s.nodes[i].weights);
        EXPECT_TRUE(p.nodes[i].properties.empty());
    }
}

TEST(Evaluate, EmptyClipGivesTheRestPose)
{
    const Scene s = scene();
    EXPECT_EQ(sampleClip(s, Clip{}, 0.5), restPose(s));
}

TEST(Evaluate, TranslationTrackReplacesOnlyItsNodesTranslation)
{
    const Scene s = scene();
    Clip clip;
    Track t = makeTrack(20, TrackKind::Translation);
    t.curves[0] = line(0, 0, 2, 4);     // x: 2 per second
    t.curves[1] = line(0, 10, 1, 10);   // y: constant 10
    t.curves[2] = line(1, -1, 3, 1);    // z: -1 until t = 1, then 1 per second
    clip.tracks.emplace_back(t);
    const Pose p = sampleClip(s, clip, 1.5);
    EXPECT_NEAR(p.nodes[1].translation.x, 3.0, 1e-12);
    EXPECT_NEAR(p.nodes[1].translation.y, 10.0, 1e-12);
    EXPECT_NEAR(p.nodes[1].translation.z, -0.5, 1e-12);
    // The rest of node 1 and the unanimated nodes keep their rest values.
    const Pose rest = restPose(s);
    EXPECT_EQ(p.nodes[1].rotation, rest.nodes[1].rotation);
    EXPECT_EQ(p.nodes[1].scale, rest.nodes[1].scale);
    EXPECT_EQ(p.nodes[1].weights, rest.nodes[1].weights);
    EXPECT_EQ(p.nodes[0], rest.nodes[0]);
    EXPECT_EQ(p.nodes[2], rest.nodes[2]);
}

TEST(Evaluate, EmptyComponentCurveFallsBackToTheRestComponent)
{
    const Scene s = scene();
    Clip clip;
    Track t = makeTrack(10, TrackKind::Scale);
    t.curves[1] = line(0, 5, 1, 6);  // only y animated
    clip.tracks.emplace_back(t);
    const Pose p = sampleClip(s, clip, 0.5);
    EXPECT_EQ(p.nodes[0].scale.x, 2.0);
    EXPECT_NEAR(p.nodes[0].scale.y, 5.5, 1e-12);
    EXPECT_EQ(p.nodes[0].scale.z, 2.0);
}

TEST(Evaluate, EulerTrackUsesItsOrder)
{
    const Scene s = scene();
    for (EulerOrder order : {EulerOrder::XYZ, EulerOrder::ZYX, EulerOrder::YZX}) {
        Clip clip;
        Track t = makeTrack(30, TrackKind::EulerRotation);
        t.order = order;
        t.curves[0] = line(0, 0, 1, 0.4);   // x
        t.curves[1] = line(0, 0, 1, -0.8);  // y
        t.curves[2] = line(0, 0, 1, 1.2);   // z
        clip.tracks.emplace_back(t);
        const Pose p = sampleClip(s, clip, 0.5);
        const Quat qx = axisAngle(0, 0.2), qy = axisAngle(1, -0.4), qz = axisAngle(2, 0.6);
        // Intrinsic: order "ABC" is qA * qB * qC.
        const Quat expected = order == EulerOrder::XYZ   ? multiply(multiply(qx, qy), qz)
                              : order == EulerOrder::ZYX ? multiply(multiply(qz, qy), qx)
                                                         : multiply(multiply(qy, qz), qx);
        expectQuatNear(p.nodes[2].rotation, expected, 1e-14);
    }
}

TEST(Evaluate, EulerTrackWithAMissingComponentKeepsTheRestAngle)
{
    // Head rests at -0.3 about X; a Z-only Euler track keeps that X angle.
    const Scene s = scene();
    Clip clip;
    Track t = makeTrack(30, TrackKind::EulerRotation);
    t.curves[2] = line(0, 0, 1, 1.0);
    clip.tracks.emplace_back(t);
    const Pose p = sampleClip(s, clip, 1.0);
    expectQuatNear(p.nodes[2].rotation, multiply(axisAngle(0, -0.3), axisAngle(2, 1.0)), 1e-12);
}

TEST(Evaluate, QuaternionTrack)
{
    const Scene s = scene();
    Clip clip;
    Track t = makeTrack(10, TrackKind::QuatRotation);
    t.rotation.edit().keys = {QuatKey{0, Quat{}, {0, 0, 0, 0}, {0, 0, 0, 0}},
                              QuatKey{1, axisAngle(2, kPi / 2), {0, 0, 0, 0}, {0, 0, 0, 0}}};
    clip.tracks.emplace_back(t);
    expectQuatNear(sampleClip(s, clip, 0.5).nodes[0].rotation, axisAngle(2, kPi / 4), 1e-12);
    // An empty quaternion curve leaves the rest rotation.
    Clip empty;
    empty.tracks.emplace_back(makeTrack(10, TrackKind::QuatRotation));
    EXPECT_EQ(sampleClip(s, empty, 0.5).nodes[0].rotation, s.nodes[0].rotation);
    EXPECT_EQ(rotationAt(makeTrack(10, TrackKind::QuatRotation), 1.0, axisAngle(0, 0.1)), axisAngle(0, 0.1));
}

TEST(Evaluate, WeightsTrack)
{
    const Scene s = scene();
    Clip clip;
    Track t = makeTrack(20, TrackKind::Weights, 2);
    t.curves[1] = line(0, 0, 1, 1);  // weight 0 keeps its rest 0.25
    clip.tracks.emplace_back(t);
    Pose p = sampleClip(s, clip, 0.25);
    ASSERT_EQ(p.nodes[1].weights.size(), 2u);
    EXPECT_EQ(p.nodes[1].weights[0], 0.25);
    EXPECT_NEAR(p.nodes[1].weights[1], 0.25, 1e-12);
    // A node without rest weights gets them, zero where no curve has keys.
    Clip more;
    Track w = makeTrack(30, TrackKind::Weights, 3);
    w.curves[2] = line(0, 2, 1, 4);
    more.tracks.emplace_back(w);
    p = sampleClip(s, more, 0.5);
    ASSERT_EQ(p.nodes[2].weights.size(), 3u);
    EXPECT_EQ(p.nodes[2].weights[0], 0.0);
    EXPECT_EQ(p.nodes[2].weights[1], 0.0);
    EXPECT_NEAR(p.nodes[2].weights[2], 3.0, 1e-12);
}

TEST(Evaluate, PropertyTracks)
{
    const Scene s = scene();
    Clip clip;
    Track opacity = makeTrack(10, TrackKind::Property);
    opacity.property = ".material.opacity";
    opacity.curves[0] = line(0, 1, 2, 0);
    Track intensity = makeTrack(10, TrackKind::Property);
    intensity.property = ".intensity";
    intensity.curves[0] = line(0, 5, 1, 5);
    clip.tracks.emplace_back(opacity);
    clip.tracks.emplace_back(intensity);
    const Pose p = sampleClip(s, clip, 0.5);
    ASSERT_EQ(p.nodes[0].properties.size(), 2u);
    EXPECT_EQ(p.nodes[0].properties[0].first, ".material.opacity");
    EXPECT_NEAR(p.nodes[0].properties[0].second, 0.75, 1e-12);
    EXPECT_EQ(p.nodes[0].properties[1].first, ".intensity");
    EXPECT_EQ(p.nodes[0].properties[1].second, 5.0);
    // A later track on the same path replaces the value instead of adding an entry.
    Track again = opacity;
    again.curves[0] = line(0, 0.1, 1, 0.1);
    clip.tracks.emplace_back(again);
    const Pose q = sampleClip(s, clip, 0.5);
    ASSERT_EQ(q.nodes[0].properties.size(), 2u);
    EXPECT_NEAR(q.nodes[0].properties[0].second, 0.1, 1e-15);
}

TEST(Evaluate, TracksOnMissingNodesAreIgnored)
{
    const Scene s = scene();
    Clip clip;
    Track ghost = makeTrack(99, TrackKind::Translation);
    ghost.curves[0] = line(0, 100, 1, 100);
    Track real = makeTrack(30, TrackKind::Scale);
    real.curves[0] = line(0, 7, 1, 7);
    clip.tracks.emplace_back(ghost);
    clip.tracks.emplace_back(real);
    const ClipBinding binding = bindClip(s, clip);
    EXPECT_EQ(binding.nodeIndex, (std::vector<int>{-1, 2}));
    const Pose p = sampleClip(s, clip, 0.5);
    const Pose rest = restPose(s);
    EXPECT_EQ(p.nodes[0], rest.nodes[0]);
    EXPECT_EQ(p.nodes[1], rest.nodes[1]);
    EXPECT_EQ(p.nodes[2].scale.x, 7.0);
    EXPECT_EQ(animatedNodes(s, clip), (std::vector<int>{2}));
}

TEST(Evaluate, BindingsPastThePoseAreIgnored)
{
    // A binding made for a larger scene, applied to a smaller pose.
    Clip clip;
    Track t = makeTrack(30, TrackKind::Translation);
    t.curves[0] = line(0, 5, 1, 5);
    clip.tracks.emplace_back(t);
    ClipBinding binding;
    binding.nodeIndex = {3};
    Pose pose = restPose(scene());
    applyClip(clip, binding, 0.5, pose);
    EXPECT_EQ(pose, restPose(scene()));
}

TEST(Evaluate, AnimatedNodesAreUniqueAndAscending)
{
    const Scene s = scene();
    Clip clip;
    clip.tracks.emplace_back(makeTrack(30, TrackKind::Scale));
    clip.tracks.emplace_back(makeTrack(10, TrackKind::Translation));
    clip.tracks.emplace_back(makeTrack(30, TrackKind::QuatRotation));
    clip.tracks.emplace_back(makeTrack(5, TrackKind::Scale));
    EXPECT_EQ(animatedNodes(s, clip), (std::vector<int>{0, 2}));
    EXPECT_TRUE(animatedNodes(s, Clip{}).empty());
}

TEST(Evaluate, ApplyClipWritesOverTheGivenPose)
{
    const Scene s = scene();
    Clip clip;
    Track t = makeTrack(20, TrackKind::Translation);
    t.curves[0] = line(0, 1, 1, 1);
    clip.tracks.emplace_back(t);
    Pose pose = restPose(s);
    pose.nodes[1].translation = {9, 9, 9};
    pose.nodes[1].scale = {4, 4, 4};
    applyClip(clip, bindClip(s, clip), 0.5, pose);
    // Components with keys replace; empty components keep what the pose had (9), not rest.
    EXPECT_EQ(pose.nodes[1].translation, glm::dvec3(1, 9, 9));
    EXPECT_EQ(pose.nodes[1].scale, glm::dvec3(4, 4, 4));
}

TEST(Evaluate, IsAPureFunctionOfTime)
{
    const Scene s = scene();
    Clip clip;
    Track t = makeTrack(20, TrackKind::Translation);
    t.curves[0] = line(0, 0, 2, 4);
    clip.tracks.emplace_back(t);
    const Pose first = sampleClip(s, clip, 1.25);
    sampleClip(s, clip, 0.1);
    sampleClip(s, clip, 1.9);
    EXPECT_EQ(sampleClip(s, clip, 1.25), first);
}

}  // namespace
}  // namespace kinema
