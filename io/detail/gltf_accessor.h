#pragma once
// Checked reading of glTF accessors. tinygltf 2.7 parses accessors but checks none of
// their ranges, so every offset, stride, count and sparse index is checked here before a
// byte is read.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace kinema::gltf {

// An accessor problem; the message starts with "accessor N: ".
struct AccessorError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct AccessorData {
    std::size_t count = 0;       // elements
    int components = 0;          // per element (1 for SCALAR, 3 for VEC3, ...)
    int componentType = 0;       // the glTF component type
    bool normalized = false;
    std::vector<double> values;  // count * components
};

int componentCount(int tinygltfType);  // 0 for an unknown type
const char* typeName(int tinygltfType);
const char* componentTypeName(int componentType);

// Reads accessor `index` element by element, honouring byteStride and sparse
// substitution; an accessor without a bufferView reads as zeros. Values are what
// three.js's GLTFLoader gives an animation: float32 as stored; normalised integers times
// 1/127, 1/255, 1/32767 or 1/65535 (getNormalizedComponentScale, no clamp at -1) and
// rounded to float32 as its Float32Array does; other integers as they are. Non-finite
// floats are refused. The count is checked against the bytes of the bufferView before
// anything is allocated; an accessor without one (zeros, or sparse over zeros) may have
// at most `maxUnbackedElements` elements.
AccessorData readAccessor(const tinygltf::Model& model, int index, std::size_t maxUnbackedElements = std::size_t(1) << 24);

}  // namespace kinema::gltf
