#include "editor/viewport_frame.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <limits>

#include "model/world_transform.h"

namespace kinema::editor {

FrameData frameData(const Scene& scene, const RenderAsset& asset, Pose pose)
{
    FrameData f;
    f.world = worldMatrices(scene, pose);
    f.joints.resize(asset.skins.size());
    for (std::size_t s = 0; s < asset.skins.size(); ++s) {
        const RenderSkin& skin = asset.skins[s];
        f.joints[s].resize(skin.joints.size(), glm::mat4(1.0f));
        for (std::size_t k = 0; k < skin.joints.size(); ++k) {
            const int j = skin.joints[k];
            const glm::dmat4 world = j >= 0 && static_cast<std::size_t>(j) < f.world.size() ? f.world[static_cast<std::size_t>(j)] : glm::dmat4(1.0);
            f.joints[s][k] = glm::mat4(world * skin.inverseBind[k]);
        }
    }
    f.morphWeights.resize(scene.nodes.size());
    for (std::size_t i = 0; i < scene.nodes.size() && i < asset.nodeMesh.size(); ++i) {
        const int m = asset.nodeMesh[i];
        if (m < 0) continue;
        const RenderMesh& mesh = asset.meshes[static_cast<std::size_t>(m)];
        if (mesh.weights.empty()) continue;
        const std::vector<double>& w = i < pose.nodes.size() && pose.nodes[i].weights.size() == mesh.weights.size() ? pose.nodes[i].weights : mesh.weights;
        f.morphWeights[i].assign(w.begin(), w.end());
        for (std::size_t k = 0; k < w.size(); ++k) f.morphWeights[i][k] = static_cast<float>(w[k]);
    }
    f.pose = std::move(pose);
    return f;
}

void morphed(const RenderPrimitive& p, const std::vector<float>& weights, std::vector<float>& positions, std::vector<float>& normals)
{
    positions = p.positions;
    normals = p.normals;
    for (std::size_t t = 0; t < p.morphPositions.size() && t < weights.size(); ++t) {
        const float w = weights[t];
        if (w == 0.0f) continue;
        const std::vector<float>& d = p.morphPositions[t];
        for (std::size_t k = 0; k < positions.size() && k < d.size(); ++k) positions[k] += w * d[k];
        const std::vector<float>& dn = p.morphNormals[t];
        for (std::size_t k = 0; k < normals.size() && k < dn.size(); ++k) normals[k] += w * dn[k];
    }
}

Bounds boundsOf(const Scene& scene, const RenderAsset& asset, const FrameData& frame, const std::vector<int>& nodes)
{
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    auto take = [&](const glm::dvec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    };
    for (int i : nodes) {
        if (i < 0 || static_cast<std::size_t>(i) >= scene.nodes.size()) continue;
        const glm::dmat4& w = frame.world[static_cast<std::size_t>(i)];
        take(glm::dvec3(w[3]));
        const int m = static_cast<std::size_t>(i) < asset.nodeMesh.size() ? asset.nodeMesh[static_cast<std::size_t>(i)] : -1;
        if (m < 0) continue;
        const bool skinned = asset.nodeSkin[static_cast<std::size_t>(i)] >= 0;
        for (const RenderPrimitive& p : asset.meshes[static_cast<std::size_t>(m)].primitives)
            for (std::size_t k = 0; k + 2 < p.positions.size(); k += 3) {
                const glm::dvec3 v(p.positions[k], p.positions[k + 1], p.positions[k + 2]);
                take(skinned ? v : glm::dvec3(w * glm::dvec4(v, 1.0)));  // a skinned mesh's bind pose is in world space
            }
    }
    Bounds b;
    if (lo.x > hi.x) return b;
    b.centre = (lo + hi) * 0.5;
    b.radius = std::max(0.05, glm::length(hi - lo) * 0.5);
    return b;
}

}  // namespace kinema::editor
