#include "model/world_transform.h"

#include "model/rotation.h"

namespace kinema {

glm::dmat4 localMatrix(const NodePose& node)
{
    const Mat3 r = matrixFromQuat(node.rotation);
    glm::dmat4 m(1.0);  // glm is column-major: m[col][row]
    for (int col = 0; col < 3; ++col) {
        const double s = node.scale[col];
        for (int row = 0; row < 3; ++row) m[col][row] = r.m[row][col] * s;
    }
    m[3] = glm::dvec4(node.translation, 1.0);
    return m;
}

std::vector<glm::dmat4> worldMatrices(const Scene& scene, const Pose& pose)
{
    const std::size_t n = scene.nodes.size();
    std::vector<glm::dmat4> world(n, glm::dmat4(1.0));
    std::vector<char> done(n, 0);
    const NodeLookup lookup(scene);
    std::vector<std::size_t> chain;
    for (std::size_t i = 0; i < n; ++i) {
        // Walk up to the first node already done (or a root), then down again. The import
        // and the model refuse cycles; the step bound keeps a bad document from hanging.
        chain.clear();
        std::size_t at = i;
        while (!done[at] && chain.size() <= n) {
            chain.push_back(at);
            const int p = lookup.indexOf(scene.nodes[at].parent);
            if (p < 0) break;
            at = static_cast<std::size_t>(p);
        }
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            const std::size_t c = *it;
            if (done[c]) continue;
            const glm::dmat4 local = c < pose.nodes.size() ? localMatrix(pose.nodes[c]) : glm::dmat4(1.0);
            const int p = lookup.indexOf(scene.nodes[c].parent);
            world[c] = p >= 0 && done[static_cast<std::size_t>(p)] ? world[static_cast<std::size_t>(p)] * local : local;
            done[c] = 1;
        }
    }
    return world;
}

}  // namespace kinema
