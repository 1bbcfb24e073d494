#include "editor/viewport_camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace kinema::editor {

glm::dvec3 OrbitCamera::eye() const
{
    const glm::dvec3 back(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
    return target + back * distance;
}

glm::dmat4 OrbitCamera::view() const { return glm::lookAt(eye(), target, up()); }

glm::dmat4 OrbitCamera::projection(double aspect) const { return glm::perspective(fovY, aspect, nearPlane(), farPlane()); }

void OrbitCamera::orbit(double dxPixels, double dyPixels)
{
    constexpr double kRadiansPerPixel = 0.008;
    yaw -= dxPixels * kRadiansPerPixel;
    pitch = std::clamp(pitch + dyPixels * kRadiansPerPixel, -1.55, 1.55);
}

void OrbitCamera::pan(double dxPixels, double dyPixels, double height)
{
    // One pixel moves the target by the size of a pixel at the target's depth, so the
    // point under the cursor stays under it.
    const double perPixel = 2.0 * distance * std::tan(fovY / 2.0) / std::max(1.0, height);
    const glm::dvec3 forward = glm::normalize(target - eye());
    const glm::dvec3 right = glm::normalize(glm::cross(forward, up()));
    const glm::dvec3 upOnScreen = glm::cross(right, forward);
    target += (-dxPixels * right + dyPixels * upOnScreen) * perPixel;
}

void OrbitCamera::zoom(double steps) { distance = std::clamp(distance * std::pow(0.85, steps), 1e-4, 1e6); }

void OrbitCamera::frame(const glm::dvec3& centre, double radius)
{
    target = centre;
    distance = std::max(1e-3, radius) / std::sin(fovY / 2.0) * 1.1;
}

}  // namespace kinema::editor
