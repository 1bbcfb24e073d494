#include "model/evaluate.h"

#include <algorithm>

namespace kinema {

Pose restPose(const Scene& scene)
{
    Pose pose;
    pose.nodes.reserve(scene.nodes.size());
    for (const Node& node : scene.nodes) {
        NodePose p;
        p.translation = node.translation;
        p.rotation = node.rotation;
        p.scale = node.scale;
        p.weights = node.weights;
        pose.nodes.push_back(std::move(p));
    }
    return pose;
}

ClipBinding bindClip(const Scene& scene, const Clip& clip)
{
    ClipBinding binding;
    binding.nodeIndex.reserve(clip.tracks.size());
    const NodeLookup lookup(scene);
    for (const auto& track : clip.tracks) binding.nodeIndex.push_back(lookup.indexOf(track->node));
    return binding;
}

namespace {
glm::dvec3 evaluate3(const Track& track, double t, const glm::dvec3& rest)
{
    if (track.curves.size() < 3) return rest;  // validate() reports such a track
    return {evaluate(*track.curves[0], t, rest.x), evaluate(*track.curves[1], t, rest.y),
            evaluate(*track.curves[2], t, rest.z)};
}
}  // namespace

Quat rotationAt(const Track& track, double t, const Quat& rest)
{
    if (track.kind == TrackKind::QuatRotation) return evaluate(*track.rotation, t, rest);
    // A missing Euler component falls back to the rest rotation's angle in this order.
    const bool complete = track.curves.size() >= 3 &&
                          std::none_of(track.curves.begin(), track.curves.end(),
                                       [](const Cow<Curve>& c) { return c->keys.empty(); });
    const glm::dvec3 restAngles = complete ? glm::dvec3(0.0) : eulerFromQuat(rest, track.order);
    return quatFromEuler(evaluate3(track, t, restAngles), track.order);
}

void applyTrack(const Track& track, double t, NodePose& node)
{
    switch (track.kind) {
    case TrackKind::Translation: node.translation = evaluate3(track, t, node.translation); return;
    case TrackKind::Scale: node.scale = evaluate3(track, t, node.scale); return;
    case TrackKind::EulerRotation:
    case TrackKind::QuatRotation: node.rotation = rotationAt(track, t, node.rotation); return;
    case TrackKind::Weights:
        if (node.weights.size() < track.curves.size()) node.weights.resize(track.curves.size(), 0.0);
        for (std::size_t i = 0; i < track.curves.size(); ++i)
            node.weights[i] = evaluate(*track.curves[i], t, node.weights[i]);
        return;
    case TrackKind::Property: {
        if (track.curves.empty()) return;
        auto it = std::find_if(node.properties.begin(), node.properties.end(),
                               [&](const auto& p) { return p.first == track.property; });
        const double v = evaluate(*track.curves[0], t, it == node.properties.end() ? 0.0 : it->second);
        if (it == node.properties.end())
            node.properties.emplace_back(track.property, v);
        else
            it->second = v;
        return;
    }
    }
}

void applyClip(const Clip& clip, const ClipBinding& binding, double t, Pose& pose)
{
    for (std::size_t i = 0; i < clip.tracks.size(); ++i) {
        const int index = binding.nodeIndex[i];
        if (index < 0 || index >= static_cast<int>(pose.nodes.size())) continue;
        applyTrack(*clip.tracks[i], t, pose.nodes[static_cast<std::size_t>(index)]);
    }
}

Pose sampleClip(const Scene& scene, const Clip& clip, double t)
{
    Pose pose = restPose(scene);
    applyClip(clip, bindClip(scene, clip), t, pose);
    return pose;
}

std::vector<int> animatedNodes(const Scene& scene, const Clip& clip)
{
    std::vector<int> nodes;
    const NodeLookup lookup(scene);
    for (const auto& track : clip.tracks) {
        const int index = lookup.indexOf(track->node);
        if (index >= 0) nodes.push_back(index);
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return nodes;
}

}  // namespace kinema
