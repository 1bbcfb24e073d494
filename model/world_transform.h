#pragma once
// World matrices of a posed scene: local = T * R * S (three.js Matrix4.compose, glTF
// 2.0 section 3.5.3), world = parent's world * local. The viewport draws with these and
// skins with them (glTF 2.0 section 3.7.3: joint matrix = joint world * inverse bind).
#include <glm/mat4x4.hpp>

#include <vector>

#include "model/pose.h"
#include "model/scene.h"

namespace kinema {

glm::dmat4 localMatrix(const NodePose& node);

// One matrix per scene node, indexed like Scene::nodes. A node whose parent id is not in
// the scene is a root.
std::vector<glm::dmat4> worldMatrices(const Scene& scene, const Pose& pose);

}  // namespace kinema
