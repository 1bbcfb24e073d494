#include "editor/keying_edits.h"

#include <algorithm>
#include <string>

#include "model/edits.h"
#include "model/evaluate.h"

namespace kinema::editor {

namespace {

bool isRotation(TrackKind kind) { return kind == TrackKind::EulerRotation || kind == TrackKind::QuatRotation; }

// d/ds of the glTF cubic Hermite (model/curve.h hermite) at s, per unit of s.
double hermiteDs(double v0, double outSlope0, double v1, double inSlope1, double td, double s)
{
    const double ss = s * s;
    const double dh2 = -6 * ss + 6 * s;
    const double dh3 = 3 * ss - 2 * s;
    const double dh1 = 3 * ss - 4 * s + 1;
    return -dh2 * v0 + dh1 * (outSlope0 * td) + dh2 * v1 + dh3 * (inSlope1 * td);
}

}  // namespace

Document insertQuatKeyOnCurve(Document doc, std::size_t clip, std::size_t track, double t, const Quat& rest)
{
    const Track& tr = trackAt(doc, {clip, track});
    if (tr.kind != TrackKind::QuatRotation) throw EditError("not a quaternion rotation track");
    const QuatCurve& curve = *tr.rotation;
    const auto& keys = curve.keys;
    const auto found = std::lower_bound(keys.begin(), keys.end(), t, [](const QuatKey& k, double time) { return k.time < time; });
    if (found != keys.end() && found->time == t) return doc;
    QuatKey key;
    key.time = t;
    key.value = evaluate(curve, t, rest);
    const bool inside = keys.size() >= 2 && t > keys.front().time && t < keys.back().time;
    if (inside && curve.interpolation == Interpolation::Cubic) {
        const QuatKey& a = *(found - 1);
        const QuatKey& b = *found;
        const double td = b.time - a.time;
        const double s = (t - a.time) / td;
        const Quat h{hermite(a.value.x, a.outTangent.x, b.value.x, b.inTangent.x, td, s),
                     hermite(a.value.y, a.outTangent.y, b.value.y, b.inTangent.y, td, s),
                     hermite(a.value.z, a.outTangent.z, b.value.z, b.inTangent.z, td, s),
                     hermite(a.value.w, a.outTangent.w, b.value.w, b.inTangent.w, td, s)};
        const Quat dh{hermiteDs(a.value.x, a.outTangent.x, b.value.x, b.inTangent.x, td, s),
                      hermiteDs(a.value.y, a.outTangent.y, b.value.y, b.inTangent.y, td, s),
                      hermiteDs(a.value.z, a.outTangent.z, b.value.z, b.inTangent.z, td, s),
                      hermiteDs(a.value.w, a.outTangent.w, b.value.w, b.inTangent.w, td, s)};
        // Tangents are per second (model/quat_curve.h): d/dt = d/ds / td.
        const double n = norm(h);
        if (n > 0) key.inTangent = key.outTangent = dh * (1 / (td * n));
    }
    return insertQuatKey(std::move(doc), {clip, track}, key);
}

Document insertKeysAt(Document doc, std::size_t clip, NodeId node, double t)
{
    const Clip& c = clipAt(doc, clip);
    const int nodeIndex = doc.scene->indexOf(node);
    if (nodeIndex < 0) throw EditError("no node with id " + std::to_string(node));
    const Quat rest = doc.scene->nodes[static_cast<std::size_t>(nodeIndex)].rotation;
    std::vector<std::size_t> tracks;
    for (std::size_t i = 0; i < c.tracks.size(); ++i)
        if (c.tracks[i]->node == node) tracks.push_back(i);
    if (tracks.empty()) throw EditError("the node has no track in clip \"" + c.name + "\": add one first");
    for (std::size_t i : tracks) {
        const Track& track = trackAt(doc, {clip, i});
        if (track.kind == TrackKind::QuatRotation) {
            doc = insertQuatKeyOnCurve(std::move(doc), clip, i, t, rest);
            continue;
        }
        const std::size_t curves = track.curves.size();
        for (std::size_t k = 0; k < curves; ++k) doc = insertKeyOnCurve(std::move(doc), {clip, i, k}, t);
    }
    return doc;
}

Document addTrackAt(Document doc, std::size_t clip, NodeId node, NewTrack spec, double t)
{
    const Clip& c = clipAt(doc, clip);
    const int nodeIndex = doc.scene->indexOf(node);
    if (nodeIndex < 0) throw EditError("no node with id " + std::to_string(node));
    if (spec.kind == TrackKind::Property) throw EditError("property tracks are bound by path, not added here");
    for (const auto& track : c.tracks)
        if (track->node == node && (track->kind == spec.kind || (isRotation(track->kind) && isRotation(spec.kind))))
            throw EditError("the node has a " + std::string(toString(track->kind)) + " track in clip \"" + c.name +
                            "\" already");
    // The clip's value for the node at t: rest, with whatever its tracks animate.
    const NodePose pose = sampleClip(*doc.scene, c, t).nodes[static_cast<std::size_t>(nodeIndex)];
    if (spec.kind == TrackKind::Weights && pose.weights.empty()) throw EditError("the node has no morph targets");
    Track track = makeTrack(node, spec.kind, pose.weights.size());
    track.order = spec.order;
    const auto keyAt = [&](double value) {
        Key k;
        k.time = t;
        k.value = value;
        Curve curve;
        curve.keys = {k};
        return Cow<Curve>(curve);
    };
    switch (spec.kind) {
    case TrackKind::Translation:
        for (int i = 0; i < 3; ++i) track.curves[static_cast<std::size_t>(i)] = keyAt(pose.translation[i]);
        break;
    case TrackKind::Scale:
        for (int i = 0; i < 3; ++i) track.curves[static_cast<std::size_t>(i)] = keyAt(pose.scale[i]);
        break;
    case TrackKind::EulerRotation: {
        const glm::dvec3 angles = eulerFromQuat(pose.rotation, spec.order);
        for (int i = 0; i < 3; ++i) track.curves[static_cast<std::size_t>(i)] = keyAt(angles[i]);
        break;
    }
    case TrackKind::QuatRotation: {
        QuatCurve rotation;
        rotation.keys = {QuatKey{t, pose.rotation, {0, 0, 0, 0}, {0, 0, 0, 0}}};
        track.rotation = rotation;
        break;
    }
    case TrackKind::Weights:
        for (std::size_t i = 0; i < pose.weights.size(); ++i) track.curves[i] = keyAt(pose.weights[i]);
        break;
    case TrackKind::Property: break;
    }
    return addTrack(std::move(doc), clip, std::move(track));
}

}  // namespace kinema::editor
