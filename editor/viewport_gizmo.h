#pragma once
// Posing gizmos as geometry (no Qt, no GL): translate arrows, rotate rings and scale
// handles on a node, in world or local axes, sized to a constant number of pixels; which
// handle a screen point is on; and the node's new local transform for a drag by some
// amount along or about a handle's axis.
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <functional>
#include <vector>

#include "editor/viewport_lines.h"
#include "model/pose.h"
#include "model/scene.h"

namespace kinema::editor {

enum class GizmoMode : unsigned char { Translate, Rotate, Scale };

struct GizmoState {
    GizmoMode mode = GizmoMode::Translate;
    bool local = false;
    // The drag in progress (axis < 0: none).
    int axis = -1;
    NodeId node = kNoNode;
    NodePose start;            // the node's local TRS when the drag began
    glm::dmat4 parentWorld{1.0};
    glm::dvec3 origin{0.0};    // the node's world position
    glm::dvec3 axisDir{1, 0, 0};  // world direction of the dragged axis
    glm::dvec2 pressAt{0.0};   // widget pixels
    double length = 1;         // the gizmo's size in metres
};

// World directions of the gizmo's X, Y, Z: the world's, or the node's own (unit length).
std::array<glm::dvec3, 3> gizmoAxes(const glm::dmat4& world, bool local);

// A world point on the screen, in widget pixels.
using Projector = std::function<glm::dvec2(const glm::dvec3&)>;

// Screen points of handle `axis`: the arrow or scale line (2 points) or the ring (65).
std::vector<glm::dvec3> handlePoints(GizmoMode mode, const glm::dvec3& origin, const glm::dvec3& axisDir, const glm::dvec3& ringU,
                                     const glm::dvec3& ringV, double length);
// The handle within `pixels` of `at`, or -1.
int hitHandle(GizmoMode mode, const glm::dmat4& world, bool local, double length, const Projector& project, glm::dvec2 at,
              double pixels = 8);
// The gizmo's lines; handle `active` (or -1) drawn highlighted.
void addGizmo(std::vector<LineVertex>& out, GizmoMode mode, const glm::dmat4& world, bool local, double length, int active);

// How far a drag from d.pressAt to `at` goes: metres along the axis (translate), radians
// about it (rotate, right-handed about axisDir), a factor (scale).
double dragAmount(const GizmoState& d, const Projector& project, const glm::dvec3& eye, glm::dvec2 at);
// The node's new local transform after dragging by `amount`.
NodePose dragged(const GizmoState& d, double amount);

}  // namespace kinema::editor
