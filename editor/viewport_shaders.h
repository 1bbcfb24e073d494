#pragma once
// Kinema's own GLSL 3.30 core shaders for the viewport, as raw strings.
//
// Meshes: linear blend skinning on the GPU (glTF 2.0 section 3.7.3.2: skinMatrix =
// sum_i weight_i * jointMatrix[joint_i]), the joint matrices read from a float texture,
// four texels a joint, so a skin has no uniform-array size limit. The vertex shader's
// world position `vWorld` is also what transform feedback captures (the skinning test
// reads the GPU's own positions back). Lighting: a key light from over the camera's
// shoulder, a fill from below and a hemisphere ambient, on the base colour (factor times
// texture, the texture decoded from sRGB by the GL), written out gamma-encoded.
namespace kinema::editor::shaders {

extern const char* const kMeshVertex;
extern const char* const kMeshFragment;
extern const char* const kLineVertex;
extern const char* const kLineFragment;

}  // namespace kinema::editor::shaders
