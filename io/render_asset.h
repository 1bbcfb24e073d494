#pragma once
// What the viewport draws of an imported glTF, read from the document's SourceAsset (the
// file's JSON and buffers, model/asset.h) without Qt: triangles with positions, normals,
// texture coordinates, joints and weights, morph target deltas, the base colour factor and
// texture; skins (joints as scene node indices, inverse bind matrices); which mesh and
// skin each scene node has. Node i of the file is the scene node with id i + 1
// (io/gltf_import.h).
//
// Accessors are read as the glTF 2.0 spec says (section 3.6.2): byteStride, sparse
// substitution, normalised integers as max(c / (2^(b-1) - 1), -1) or c / (2^b - 1). What
// cannot be drawn (a primitive of points or lines, a bad accessor) is left out with a
// warning naming the object; nothing here throws for a bad file.
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "model/asset.h"
#include "model/scene.h"

namespace kinema {

struct RenderPrimitive {
    std::vector<float> positions;  // xyz per vertex
    std::vector<float> normals;    // xyz per vertex (smooth normals made when the file has none)
    std::vector<float> uvs;        // TEXCOORD_0, uv per vertex; empty when none
    std::vector<float> joints;     // JOINTS_0, 4 per vertex (indices into the skin's joints); empty when none
    std::vector<float> weights;    // WEIGHTS_0, 4 per vertex
    std::vector<std::vector<float>> morphPositions;  // per morph target: xyz deltas per vertex
    std::vector<std::vector<float>> morphNormals;    // per morph target (empty ones when the target has none)
    std::vector<std::uint32_t> indices;              // triangles
    glm::vec4 baseColor{1.0f};                       // pbrMetallicRoughness.baseColorFactor
    int image = -1;                                  // the base colour texture's image, or -1
    std::size_t index = 0;                           // its place in the file's mesh.primitives
    std::size_t vertexCount() const { return positions.size() / 3; }
};

struct RenderMesh {
    std::string name;
    std::vector<RenderPrimitive> primitives;
    std::vector<double> weights;  // the mesh's default morph weights
};

struct RenderSkin {
    std::vector<int> joints;              // scene node index per joint (-1: not in the scene)
    std::vector<glm::dmat4> inverseBind;  // one per joint (identity when the file has none)
};

struct RenderImage {
    std::string bytes;     // the encoded image (PNG, JPEG), as the file holds it
    std::string mimeType;  // "" when the file does not say
};

struct RenderAsset {
    std::vector<RenderMesh> meshes;
    std::vector<RenderSkin> skins;
    std::vector<RenderImage> images;
    std::vector<int> nodeMesh;  // by scene node index: mesh index or -1
    std::vector<int> nodeSkin;  // by scene node index: skin index or -1
    std::vector<std::string> warnings;
    bool empty() const { return meshes.empty(); }
};

// An empty source gives an empty asset (a .kinema document made in Kinema has no meshes).
RenderAsset renderAsset(const SourceAsset& source, const Scene& scene);

}  // namespace kinema
