#pragma once
// What a gizmo drag writes, Document -> Document (EditError as model/edits.h): one part
// (translation, rotation or scale) of one node's local transform, either as a key at t in
// a clip or as the node's rest transform.
//
// Keying: the node's track of that part in the clip takes a key at t with the value (a key
// already at t changes value; a new one is inserted as Insert key inserts it, so the
// curve's tangent modes carry on). With no track, one is made (a quaternion track for
// rotation, as glTF stores rotations) whose first key is the value. An Euler track keeps
// its order, and the angles are the quaternion's in that order unwrapped to the nearest
// of the angles the track showed at t, so a drag never flips an angle by 360 degrees.
#include <cstddef>

#include "model/document.h"
#include "model/pose.h"

namespace kinema::editor {

enum class PosePart : unsigned char { Translation, Rotation, Scale };

Document keyPosePart(Document doc, std::size_t clip, NodeId node, double t, PosePart part, const NodePose& value);
Document setRestPart(Document doc, NodeId node, PosePart part, const NodePose& value);

}  // namespace kinema::editor
