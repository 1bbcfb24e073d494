#include "editor/viewport_gizmo.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/rotation.h"

namespace kinema::editor {

namespace {

constexpr double kPi = 3.14159265358979323846;
const glm::vec3 kAxisColours[3] = {{0.95f, 0.25f, 0.25f}, {0.35f, 0.90f, 0.30f}, {0.30f, 0.50f, 1.00f}};
const glm::vec3 kActiveColour{1.0f, 0.95f, 0.2f};

double segmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b)
{
    const glm::dvec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + ab * t));
}

// Two unit vectors spanning the plane at right angles to `axis`.
void ringBasis(const std::array<glm::dvec3, 3>& axes, int a, glm::dvec3& u, glm::dvec3& v)
{
    u = axes[static_cast<std::size_t>((a + 1) % 3)];
    v = axes[static_cast<std::size_t>((a + 2) % 3)];
}

Quat axisAngle(const glm::dvec3& axis, double angle)
{
    const double s = std::sin(angle / 2);
    return {axis.x * s, axis.y * s, axis.z * s, std::cos(angle / 2)};
}

Quat rotationOf(const glm::dmat4& m)
{
    Mat3 r;
    for (int col = 0; col < 3; ++col) {
        glm::dvec3 c(m[col]);
        const double len = glm::length(c);
        if (len > 0) c /= len;
        for (int row = 0; row < 3; ++row) r.m[row][col] = c[row];
    }
    return normalize(quatFromMatrix(r));
}

}  // namespace

std::array<glm::dvec3, 3> gizmoAxes(const glm::dmat4& world, bool local)
{
    std::array<glm::dvec3, 3> axes{glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)};
    if (!local) return axes;
    for (int a = 0; a < 3; ++a) {
        const glm::dvec3 c(world[a]);
        const double len = glm::length(c);
        if (len > 0) axes[static_cast<std::size_t>(a)] = c / len;
    }
    return axes;
}

std::vector<glm::dvec3> handlePoints(GizmoMode mode, const glm::dvec3& origin, const glm::dvec3& axisDir, const glm::dvec3& ringU,
                                     const glm::dvec3& ringV, double length)
{
    if (mode != GizmoMode::Rotate) return {origin + axisDir * (0.2 * length), origin + axisDir * length};
    std::vector<glm::dvec3> ring;
    for (int k = 0; k <= 64; ++k) {
        const double a = 2 * kPi * k / 64;
        ring.push_back(origin + (ringU * std::cos(a) + ringV * std::sin(a)) * (0.8 * length));
    }
    return ring;
}

int hitHandle(GizmoMode mode, const glm::dmat4& world, bool local, double length, const Projector& project, glm::dvec2 at, double pixels)
{
    const auto axes = gizmoAxes(world, local);
    const glm::dvec3 origin(world[3]);
    int best = -1;
    double bestDistance = pixels;
    for (int a = 0; a < 3; ++a) {
        glm::dvec3 u, v;
        ringBasis(axes, a, u, v);
        const auto points = handlePoints(mode, origin, axes[static_cast<std::size_t>(a)], u, v, length);
        for (std::size_t k = 0; k + 1 < points.size(); ++k) {
            const double d = segmentDistance(at, project(points[k]), project(points[k + 1]));
            if (d < bestDistance) {
                bestDistance = d;
                best = a;
            }
        }
    }
    return best;
}

void addGizmo(std::vector<LineVertex>& out, GizmoMode mode, const glm::dmat4& world, bool local, double length, int active)
{
    const auto axes = gizmoAxes(world, local);
    const glm::dvec3 origin(world[3]);
    for (int a = 0; a < 3; ++a) {
        const glm::vec3 colour = a == active ? kActiveColour : kAxisColours[a];
        glm::dvec3 u, v;
        ringBasis(axes, a, u, v);
        const glm::dvec3 dir = axes[static_cast<std::size_t>(a)];
        const auto points = handlePoints(mode, origin, dir, u, v, length);
        for (std::size_t k = 0; k + 1 < points.size(); ++k) addLine(out, points[k], points[k + 1], colour);
        const glm::dvec3 tip = origin + dir * length;
        if (mode == GizmoMode::Translate) {  // an arrow head of four lines
            for (const glm::dvec3& side : {u, -u, v, -v}) addLine(out, tip, tip - dir * (0.15 * length) + side * (0.05 * length), colour);
        } else if (mode == GizmoMode::Scale) {  // a small square at the tip
            const double s = 0.05 * length;
            const glm::dvec3 c[4] = {tip + (u + v) * s, tip + (u - v) * s, tip + (-u - v) * s, tip + (-u + v) * s};
            for (int k = 0; k < 4; ++k) addLine(out, c[k], c[(k + 1) % 4], colour);
        }
    }
}

double dragAmount(const GizmoState& d, const Projector& project, const glm::dvec3& eye, glm::dvec2 at)
{
    const glm::dvec2 centre = project(d.origin);
    const glm::dvec2 delta = at - d.pressAt;
    if (d.mode == GizmoMode::Rotate) {
        const glm::dvec2 a = d.pressAt - centre, b = at - centre;
        if (glm::length(a) < 1 || glm::length(b) < 1) return 0;
        // Screen y points down, so a turn that looks counter-clockwise has a negative angle
        // here; it is a positive turn about an axis that points at the camera.
        double angle = -(std::atan2(b.y, b.x) - std::atan2(a.y, a.x));
        if (angle > kPi) angle -= 2 * kPi;
        if (angle < -kPi) angle += 2 * kPi;
        return glm::dot(d.axisDir, eye - d.origin) >= 0 ? angle : -angle;
    }
    const glm::dvec2 s = project(d.origin + d.axisDir * d.length) - centre;  // pixels per gizmo length
    const double len2 = glm::dot(s, s);
    const double along = len2 > 1e-6 ? glm::dot(delta, s) / len2 * d.length : 0.0;  // metres
    if (d.mode == GizmoMode::Translate) return along;
    return std::max(1e-3, 1.0 + along / d.length);  // the handle's tip dragged to twice its length doubles
}

NodePose dragged(const GizmoState& d, double amount)
{
    NodePose p = d.start;
    const glm::dmat3 parent(d.parentWorld);
    switch (d.mode) {
    case GizmoMode::Translate: {
        const double det = glm::determinant(parent);
        if (std::abs(det) > 1e-12) p.translation += glm::inverse(parent) * (d.axisDir * amount);
        break;
    }
    case GizmoMode::Rotate: {
        // A turn about the world axis through the node's origin: in the parent's frame,
        // q_local' = q_parent^-1 * q_turn * q_parent * q_local (a uniformly scaled parent).
        const Quat parentRot = rotationOf(d.parentWorld);
        p.rotation = normalize(multiply(multiply(multiply(conjugate(parentRot), axisAngle(d.axisDir, amount)), parentRot), d.start.rotation));
        break;
    }
    case GizmoMode::Scale: {
        // Scale handles act on the node's own axes (in world mode too: a node's scale has
        // no other axes); the handle nearest the dragged world axis takes the factor.
        const Quat r = multiply(rotationOf(d.parentWorld), d.start.rotation);
        const Mat3 m = matrixFromQuat(r);
        int best = 0;
        double bestDot = -1;
        for (int a = 0; a < 3; ++a) {
            const double dd = std::abs(m.m[0][a] * d.axisDir.x + m.m[1][a] * d.axisDir.y + m.m[2][a] * d.axisDir.z);
            if (dd > bestDot) {
                bestDot = dd;
                best = a;
            }
        }
        p.scale[best] *= amount;
        break;
    }
    }
    return p;
}

}  // namespace kinema::editor
