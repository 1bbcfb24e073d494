#pragma once
// The orientation trail of a rotation track (no Qt, no GL; docs/VIEWPORT.md): the track's
// rotation at every frame of its clip, drawn as the tips of the node's three local axes
// (X red, Y green, Z blue) on a sphere round the node where it is at the playhead, in its
// parent's frame at the playhead. Only the track's own rotation moves the tips (not the
// parents' motion, not the node's translation), so a spin past 180 degrees shows as a tip
// going more than half way round, and a flip or a gap (a turn of more than `jumpDegrees`
// between two frames) as a red segment, listed in `jumps`.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <vector>

#include "editor/viewport_lines.h"
#include "model/document.h"
#include "model/edits.h"

namespace kinema::editor {

struct OrientationTrail {
    int node = -1;                                // scene index; -1: no trail
    std::vector<double> times;                    // 0, 1/fps, ..., the clip's duration
    std::vector<std::array<glm::dvec3, 3>> axes;  // local X, Y, Z in the parent's frame at each time
    std::vector<std::size_t> jumps;               // k where the turn from times[k-1] to times[k] > jumpDegrees
    double sweptDegrees = 0;                      // the sum of the turns between frames
};

struct OrientationTrailOptions {
    double jumpDegrees = 30;  // a larger turn in one frame is marked
    std::size_t maxFrames = 2000;
};

// The trail of `track` (an EulerRotation or QuatRotation track; any other kind, or a bad
// reference, gives node -1): the node's local rotation with its clip applied over the rest
// pose (model/evaluate.h), at the clip's frames.
OrientationTrail orientationTrail(const Document& doc, const TrackRef& track, const OrientationTrailOptions& options = {});

// The tips at each time: origin + length * (the parent's world rotation, scale removed) * axis.
std::vector<std::array<glm::dvec3, 3>> trailTips(const OrientationTrail& trail, const glm::dmat4& parentWorld, const glm::dvec3& origin,
                                                 double length);

// The tip curves, a tick towards the origin at each frame's tips and the jumps in red.
void addOrientationTrail(std::vector<LineVertex>& out, const OrientationTrail& trail, const glm::dmat4& parentWorld, const glm::dvec3& origin,
                         double length, double tick);

}  // namespace kinema::editor
