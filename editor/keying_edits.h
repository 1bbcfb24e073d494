#pragma once
// Keying edits on one node of one clip, Document -> Document (EditError as model/edits.h).
// Values come from the model's evaluation, never from the editor: a key is inserted on
// what the clip shows at that time, so the animation does not change where it is keyed.
#include <cstddef>

#include "model/document.h"
#include "model/rotation.h"
#include "model/track.h"

namespace kinema::editor {

// Inserts a key at t on every curve of every track of `node` in clip `clip` (an index).
// Scalar curves use insertKeyOnCurve (exact de Casteljau split of a cubic segment).
// Quaternion curves take the evaluated rotation; on a linear (slerp) or constant curve
// that keeps the shape; on a cubic one the key takes the Hermite's direction and angular
// velocity at t (tangent = h'(t) / |h(t)|, the rotation's derivative there), so the curve
// keeps its value at t and its motion through it to first order, but is not exactly the
// old curve elsewhere: the old segment's Hermite was not of unit length at t, and a key
// value must be. Throws EditError when the node has no track in the clip.
Document insertKeysAt(Document doc, std::size_t clip, NodeId node, double t);

// The quaternion part of insertKeysAt, for one QuatRotation track; `rest` is what an
// empty curve shows. A key already at t: nothing changes.
Document insertQuatKeyOnCurve(Document doc, std::size_t clip, std::size_t track, double t, const Quat& rest);

struct NewTrack {
    TrackKind kind = TrackKind::Translation;  // Translation, Scale, EulerRotation, QuatRotation or Weights
    EulerOrder order = EulerOrder::XYZ;       // EulerRotation only
};

// Adds a track of `spec` for `node` whose first key, at t, holds the value the clip
// shows for that node at t (its rest value when nothing animates it). Refused when the
// node has a track of that property already (any rotation track counts for both
// rotation kinds), for weights when the node has no morph targets, and for Property.
Document addTrackAt(Document doc, std::size_t clip, NodeId node, NewTrack spec, double t);

}  // namespace kinema::editor
