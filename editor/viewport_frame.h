#pragma once
// One frame of the viewport as numbers (no Qt, no GL): the pose evaluated at a time, each
// node's world matrix, each skin's joint matrices (glTF 2.0 section 3.7.3.2:
// jointMatrix = world(joint) * inverseBindMatrix; the skinned mesh node's own transform
// is ignored) and each mesh node's morph weights (the pose's, else the mesh's defaults).
#include <glm/mat4x4.hpp>

#include <vector>

#include "io/render_asset.h"
#include "model/pose.h"
#include "model/scene.h"

namespace kinema::editor {

struct FrameData {
    Pose pose;
    std::vector<glm::dmat4> world;                  // by scene node index
    std::vector<std::vector<glm::mat4>> joints;     // by skin, by joint
    std::vector<std::vector<float>> morphWeights;   // by scene node index (empty: no morphing)
};

FrameData frameData(const Scene& scene, const RenderAsset& asset, Pose pose);

// Positions with the morph targets blended by `weights` (glTF 2.0 section 3.7.2.2:
// p = p0 + sum w_i * d_i); normals likewise when the targets have them.
void morphed(const RenderPrimitive& p, const std::vector<float>& weights, std::vector<float>& positions, std::vector<float>& normals);

// A sphere holding the scene at rest and its meshes' bounds (for Frame all), and one
// holding the given nodes' origins and meshes (Frame selected).
struct Bounds {
    glm::dvec3 centre{0.0};
    double radius = 1.0;
};
Bounds boundsOf(const Scene& scene, const RenderAsset& asset, const FrameData& frame, const std::vector<int>& nodes);

}  // namespace kinema::editor
