#pragma once
// The viewport's camera: an orbit camera around a target point (Blender's and Maya's
// model), Y up. Plain GLM, no Qt and no GL, so tests can build the same projection from
// its parameters (eye, target, fovY, near, far) on their own.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace kinema::editor {

struct OrbitCamera {
    glm::dvec3 target{0.0, 0.5, 0.0};
    double distance = 3.0;
    double yaw = 0.7;     // radians about +Y; 0 looks down -Z from +Z
    double pitch = 0.45;  // radians above the horizon, within (-pi/2, pi/2)
    double fovY = 0.7853981633974483;  // 45 degrees

    glm::dvec3 eye() const;
    glm::dvec3 up() const { return {0.0, 1.0, 0.0}; }
    double nearPlane() const { return distance * 0.01; }
    double farPlane() const { return distance * 1000.0; }
    glm::dmat4 view() const;                       // glm::lookAt(eye, target, up)
    glm::dmat4 projection(double aspect) const;    // glm::perspective(fovY, aspect, near, far)

    // Mouse gestures in pixels of a viewport `height` pixels tall.
    void orbit(double dxPixels, double dyPixels);
    void pan(double dxPixels, double dyPixels, double height);
    void zoom(double steps);  // > 0 comes closer; one wheel notch is 1
    // Shows a sphere (centre, radius) whole, keeping the direction of view.
    void frame(const glm::dvec3& centre, double radius);
};

}  // namespace kinema::editor
