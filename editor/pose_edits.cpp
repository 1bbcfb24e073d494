#include "editor/pose_edits.h"

#include <cmath>

#include "editor/keying_edits.h"
#include "model/edits.h"
#include "model/rotation.h"

namespace kinema::editor {

namespace {

constexpr double kTwoPi = 6.283185307179586;

bool partOf(TrackKind kind, PosePart part)
{
    switch (part) {
    case PosePart::Translation: return kind == TrackKind::Translation;
    case PosePart::Scale: return kind == TrackKind::Scale;
    case PosePart::Rotation: return kind == TrackKind::EulerRotation || kind == TrackKind::QuatRotation;
    }
    return false;
}

int findTrack(const Document& doc, std::size_t clip, NodeId node, PosePart part)
{
    const Clip& c = clipAt(doc, clip);
    for (std::size_t i = 0; i < c.tracks.size(); ++i)
        if (c.tracks[i]->node == node && partOf(c.tracks[i]->kind, part)) return static_cast<int>(i);
    return -1;
}

Document keyCurve(Document doc, CurveRef ref, double t, double value)
{
    const Curve& before = curveAt(doc, ref);
    bool has = false;
    for (const Key& k : before.keys) has |= k.time == t;
    if (!has) doc = insertKeyOnCurve(std::move(doc), ref, t);
    const Curve& curve = curveAt(doc, ref);
    for (std::size_t k = 0; k < curve.keys.size(); ++k)
        if (curve.keys[k].time == t) return setKeyValue(std::move(doc), ref, k, value);
    throw EditError("the key at the playhead was not made");
}

}  // namespace

Document keyPosePart(Document doc, std::size_t clip, NodeId node, double t, PosePart part, const NodePose& value)
{
    int track = findTrack(doc, clip, node, part);
    if (track < 0) {
        NewTrack spec;
        spec.kind = part == PosePart::Translation ? TrackKind::Translation : part == PosePart::Scale ? TrackKind::Scale : TrackKind::QuatRotation;
        doc = addTrackAt(std::move(doc), clip, node, spec, t);
        track = findTrack(doc, clip, node, part);
        if (track < 0) throw EditError("the new track was not made");
    }
    const TrackRef ref{clip, static_cast<std::size_t>(track)};
    const Track& tr = trackAt(doc, ref);
    if (part != PosePart::Rotation) {
        const glm::dvec3 v = part == PosePart::Translation ? value.translation : value.scale;
        for (std::size_t c = 0; c < 3; ++c) doc = keyCurve(std::move(doc), {clip, ref.track, c}, t, v[static_cast<int>(c)]);
        return doc;
    }
    if (tr.kind == TrackKind::EulerRotation) {
        glm::dvec3 angles = eulerFromQuat(value.rotation, tr.order);
        for (std::size_t c = 0; c < 3; ++c) {
            const CurveRef cref{clip, ref.track, c};
            const double shown = evaluate(curveAt(doc, cref), t, restComponent(doc, cref));
            double& a = angles[static_cast<int>(c)];
            a += kTwoPi * std::round((shown - a) / kTwoPi);
        }
        for (std::size_t c = 0; c < 3; ++c) doc = keyCurve(std::move(doc), {clip, ref.track, c}, t, angles[static_cast<int>(c)]);
        return doc;
    }
    const int node_index = doc.scene->indexOf(node);
    const Quat rest = node_index >= 0 ? doc.scene->nodes[static_cast<std::size_t>(node_index)].rotation : Quat{};
    doc = insertQuatKeyOnCurve(std::move(doc), clip, ref.track, t, rest);
    const QuatCurve& curve = *trackAt(doc, ref).rotation;
    for (std::size_t k = 0; k < curve.keys.size(); ++k) {
        if (curve.keys[k].time != t) continue;
        QuatKey key = curve.keys[k];
        // The same rotation on the side of the old key's sign, so slerp to the neighbours
        // takes the way it took before.
        key.value = dot(value.rotation, key.value) < 0 ? -value.rotation : value.rotation;
        return setQuatKey(std::move(doc), ref, k, key);
    }
    throw EditError("the key at the playhead was not made");
}

Document setRestPart(Document doc, NodeId node, PosePart part, const NodePose& value)
{
    const int i = doc.scene->indexOf(node);
    if (i < 0) throw EditError("no node with id " + std::to_string(node));
    const Node& n = doc.scene->nodes[static_cast<std::size_t>(i)];
    glm::dvec3 t = n.translation, s = n.scale;
    Quat r = n.rotation;
    if (part == PosePart::Translation) t = value.translation;
    if (part == PosePart::Rotation) r = value.rotation;
    if (part == PosePart::Scale) s = value.scale;
    return setNodeRest(std::move(doc), node, t, r, s);
}

}  // namespace kinema::editor
