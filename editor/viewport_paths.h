#pragma once
// Motion paths (no Qt, no GL): the world positions of some nodes over the span the
// timeline plays, sampled at every frame of the frame rate, and the places of diagnose's
// findings (model/diagnose.h) on the node's own tracks at their times, so a flip or a gap
// can be seen where it happens on the path.
#include <glm/vec3.hpp>

#include <vector>

#include "editor/viewport_lines.h"
#include "editor/viewport_pose.h"
#include "model/diagnose.h"

namespace kinema::editor {

struct MotionPath {
    int node = -1;                     // scene index
    std::vector<glm::dvec3> points;    // one per frame, from start to end
    std::vector<glm::dvec3> findings;  // where a finding on this node's tracks is
};

// `clip` is the clip shown (-1: a graph or nothing: no findings are placed). Frames from
// 0 to `end` at `fps`, at most 2,000 samples.
std::vector<MotionPath> motionPaths(const Scene& scene, const PoseSource& poses, const std::vector<int>& nodes, double end, double fps,
                                    const Document& doc, int clip, const std::vector<Finding>& findings);

// The path as lines, a small cross at each frame and a larger red one at each finding;
// `size` is the ticks' half size in metres.
void addMotionPath(std::vector<LineVertex>& out, const MotionPath& path, double size);

}  // namespace kinema::editor
