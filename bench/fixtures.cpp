#include "bench/fixtures.h"

#include <string>

#include "model/rotation.h"
#include "model/tangents.h"
#include "model/track.h"

namespace kinema::bench {

Curve makeCurve(std::size_t keys, Interpolation interpolation, double spacing, Rng& rng)
{
    std::normal_distribution<double> step(0.0, 0.2);
    Curve curve;
    curve.keys.reserve(keys);
    double value = 0;
    for (std::size_t k = 0; k < keys; ++k) {
        Key key;
        key.time = static_cast<double>(k) * spacing;
        key.value = value;
        key.interpolation = interpolation;
        key.tangentMode = TangentMode::AutoClamped;
        curve.keys.push_back(key);
        value += step(rng);
    }
    updateTangents(curve);
    return curve;
}

QuatCurve makeQuatCurve(std::size_t keys, Interpolation interpolation, double spacing, Rng& rng, double stepRadians)
{
    std::normal_distribution<double> angle(0.0, stepRadians);
    QuatCurve curve;
    curve.interpolation = interpolation;
    curve.keys.reserve(keys);
    Quat q;
    for (std::size_t k = 0; k < keys; ++k) {
        QuatKey key;
        key.time = static_cast<double>(k) * spacing;
        key.value = q;
        curve.keys.push_back(key);
        q = normalize(multiply(q, quatFromEuler({angle(rng), angle(rng), angle(rng)}, EulerOrder::XYZ)));
    }
    return curve;
}

Scene makeScene(std::size_t nodes)
{
    Scene scene;
    scene.nodes.reserve(nodes);
    for (std::size_t i = 0; i < nodes; ++i) {
        Node node;
        node.id = static_cast<NodeId>(i + 1);
        node.name = "node" + std::to_string(i);
        node.parent = i == 0 ? kNoNode : static_cast<NodeId>((i - 1) / 2 + 1);
        scene.nodes.push_back(std::move(node));
    }
    return scene;
}

namespace {

Track makeCurveTrack(NodeId node, TrackKind kind, std::size_t keys, double spacing, Rng& rng,
                     Interpolation interpolation = Interpolation::Cubic)
{
    Track track = makeTrack(node, kind);
    for (auto& curve : track.curves) curve = makeCurve(keys, interpolation, spacing, rng);
    return track;
}

}  // namespace

Clip makeTrsClip(const Scene& scene, std::size_t keysPerCurve, double spacing, RotationTracks rotation,
                 std::uint64_t seed, Interpolation curves)
{
    Rng rng(seed);
    Clip clip;
    clip.name = "trs";
    clip.duration = static_cast<double>(keysPerCurve - 1) * spacing;
    clip.tracks.reserve(3 * scene.nodes.size());
    for (const Node& node : scene.nodes) {
        clip.tracks.emplace_back(makeCurveTrack(node.id, TrackKind::Translation, keysPerCurve, spacing, rng, curves));
        if (rotation == RotationTracks::Quaternion) {
            Track track = makeTrack(node.id, TrackKind::QuatRotation);
            track.rotation = makeQuatCurve(keysPerCurve, Interpolation::Linear, spacing, rng);
            clip.tracks.emplace_back(std::move(track));
        } else {
            clip.tracks.emplace_back(makeCurveTrack(node.id, TrackKind::EulerRotation, keysPerCurve, spacing, rng, curves));
        }
        clip.tracks.emplace_back(makeCurveTrack(node.id, TrackKind::Scale, keysPerCurve, spacing, rng, curves));
    }
    return clip;
}

Document makeDocument(std::size_t clips, std::size_t nodes, std::size_t keysPerCurve, std::uint64_t seed)
{
    constexpr double kSpacing = 1.0 / 30;
    Rng rng(seed);
    Document doc;
    doc.scene = makeScene(nodes);
    doc.clips.reserve(clips);
    for (std::size_t c = 0; c < clips; ++c) {
        Clip clip;
        clip.name = "clip" + std::to_string(c);
        clip.duration = static_cast<double>(keysPerCurve - 1) * kSpacing;
        clip.tracks.reserve(4 * nodes);
        for (const Node& node : doc.scene->nodes) {
            for (TrackKind kind : {TrackKind::Translation, TrackKind::EulerRotation, TrackKind::Scale})
                clip.tracks.emplace_back(makeCurveTrack(node.id, kind, keysPerCurve, kSpacing, rng));
            Track opacity = makeCurveTrack(node.id, TrackKind::Property, keysPerCurve, kSpacing, rng);
            opacity.property = ".material.opacity";
            clip.tracks.emplace_back(std::move(opacity));
        }
        doc.clips.emplace_back(std::move(clip));
    }
    return doc;
}

std::size_t keyCount(const Document& doc)
{
    std::size_t keys = 0;
    for (const auto& clip : doc.clips)
        for (const auto& track : clip->tracks) keys += track->keyCount();
    return keys;
}

}  // namespace kinema::bench
