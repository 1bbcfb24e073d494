#pragma once
// Local TRS (+ morph weights and scalar properties) of every scene node, indexed like
// Scene::nodes.
#include <glm/vec3.hpp>

#include <string>
#include <utility>
#include <vector>

#include "model/quat.h"
#include "model/scene.h"

namespace kinema {

struct NodePose {
    glm::dvec3 translation{0.0};
    Quat rotation;
    glm::dvec3 scale{1.0};
    std::vector<double> weights;
    std::vector<std::pair<std::string, double>> properties;  // three.js property path -> value
    bool operator==(const NodePose&) const = default;
};

struct Pose {
    std::vector<NodePose> nodes;
    bool operator==(const Pose&) const = default;
};

Pose restPose(const Scene& scene);

}  // namespace kinema
