#pragma once
// The viewport's line drawing as plain vertex lists (no Qt, no GL): the ground grid, a
// node's axes, a bone, the view-axis gizmo. Colours are as they appear on screen, RGB in [0, 1].
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace kinema::editor {

struct LineVertex {
    glm::vec3 position;
    glm::vec3 colour;
};

// What a selected node's axes and bones are drawn in (tests look for it).
inline constexpr glm::vec3 kSelectedColour{1.0f, 0.55f, 0.0f};
inline constexpr glm::vec3 kBoneColour{0.40f, 0.78f, 0.95f};
inline constexpr glm::vec3 kLinkColour{0.55f, 0.55f, 0.50f};

// A square grid on y = 0 of `half` metres each way, a line every `step`; the X axis red
// and the Z axis blue as in Blender.
void addGrid(std::vector<LineVertex>& out, double half, double step);
// The node's local X, Y, Z axes (red, green, blue; all kSelectedColour when selected),
// `length` metres long in world units whatever the node's scale.
void addAxes(std::vector<LineVertex>& out, const glm::dmat4& world, double length, bool selected);
void addLine(std::vector<LineVertex>& out, const glm::dvec3& a, const glm::dvec3& b, const glm::vec3& colour);

}  // namespace kinema::editor
