#pragma once
// The structural rules of glTF 2.0 that Kinema checks in parts of a file it does not
// interpret (meshes, materials, cameras, skins, ...): required properties, types, empty
// arrays, references, and the simple value rules. Import keeps such content unchanged, so
// a problem here is a warning that names the object, not a refusal; the Khronos
// validator has the complete rule set.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "io/detail/gltf_accessor.h"

namespace tinygltf {
class Model;
}

namespace kinema::gltf {

// Each message is "<object>: <what>", the object in JSON-path form: "meshes[4].primitives[1]".
std::vector<std::string> checkStructure(const nlohmann::json& gltf, bool glb, bool glbHasBin);

// Rules that need the loaded buffers: buffer lengths, accessor ranges, min/max and values.
// `buffers`: each buffer's bytes (gltf_accessor.h bufferBytes, or where the import holds them).
std::vector<std::string> checkData(const nlohmann::json& gltf, const tinygltf::Model& model, const std::vector<BufferBytes>& buffers,
                                   std::size_t maxUnbackedElements = std::size_t(1) << 24);

}  // namespace kinema::gltf
