#pragma once
// The viewport tests' own world matrices, computed on the CPU from a pose as the glTF spec
// defines a node's transform (T * R * S, composed from the root down) and independent of
// editor/'s code: what viewport_test and subdivision_test compare the GPU's skinning with.
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "model/pose.h"
#include "model/scene.h"

namespace kinema::reference {

inline glm::dmat4 local(const NodePose& p)
{
    const glm::dquat q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);  // glm: (w, x, y, z)
    return glm::translate(glm::dmat4(1.0), p.translation) * glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), p.scale);
}

inline glm::dmat4 world(const Scene& scene, const Pose& pose, int index)
{
    glm::dmat4 m(1.0);
    for (int i = index; i >= 0; i = scene.indexOf(scene.nodes[static_cast<std::size_t>(i)].parent))
        m = local(pose.nodes[static_cast<std::size_t>(i)]) * m;
    return m;
}

}  // namespace kinema::reference
