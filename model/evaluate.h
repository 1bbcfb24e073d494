#pragma once
// Evaluation is a pure function of (data, time). One implementation serves the editor's
// drawing, the viewport, baking, the CLI and the tests.
#include <vector>

#include "model/clip.h"
#include "model/pose.h"
#include "model/scene.h"
#include "model/track.h"

namespace kinema {

// Which scene node each track of a clip drives (-1: its node is not in the scene).
// Built once per (scene, clip) and passed in, so per-frame evaluation never searches ids.
struct ClipBinding {
    std::vector<int> nodeIndex;
};

ClipBinding bindClip(const Scene& scene, const Clip& clip);

// Writes the value of every track at time t over `pose` (which the caller starts from
// restPose): tracks replace the property they animate, the rest is left as it is.
void applyClip(const Clip& clip, const ClipBinding& binding, double t, Pose& pose);

void applyTrack(const Track& track, double t, NodePose& node);

// Convenience: the rest pose with the clip applied at t.
Pose sampleClip(const Scene& scene, const Clip& clip, double t);

// Scene indices of the nodes the clip animates, ascending.
std::vector<int> animatedNodes(const Scene& scene, const Clip& clip);

// The rotation a track gives at t (Euler tracks converted with their order).
Quat rotationAt(const Track& track, double t, const Quat& rest);

}  // namespace kinema
