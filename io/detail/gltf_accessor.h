#pragma once
// Checked reading of glTF accessors. tinygltf 2.7 parses accessors but checks none of
// their ranges, so every offset, stride, count and sparse index is checked here before a
// byte is read.
#include <cstddef>
#include <cstdint>
#include <cstring>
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

// A checked accessor (viewAccessor), read in place: a dense accessor (a bufferView, no
// sparse substitution) is read straight from its buffer's bytes, element by element, with
// nothing allocated; a sparse accessor or one without a bufferView is read into `values`
// first. The view points into the model's buffer: it is valid while the model's buffers
// are.
struct AccessorView {
    std::size_t count = 0;       // elements
    int components = 0;          // per element (1 for SCALAR, 3 for VEC3, ...)
    int componentType = 0;       // the glTF component type
    bool normalized = false;
    const unsigned char* bytes = nullptr;  // element 0 in the buffer; null: `values` holds them
    std::size_t stride = 0;                // bytes from one element to the next
    std::vector<double> values;            // count * components, when `bytes` is null

    // Component `component` of element `element`, decoded (see viewAccessor).
    double at(std::size_t element, std::size_t component) const;
    bool floatsInPlace() const { return bytes != nullptr && componentType == kFloat; }

    static constexpr int kFloat = 5126;  // glTF's FLOAT (TINYGLTF_COMPONENT_TYPE_FLOAT)
};

int componentCount(int tinygltfType);  // 0 for an unknown type
const char* typeName(int tinygltfType);
const char* componentTypeName(int componentType);
// Bytes of one component: 1, 2 or 4; 0 for what is not a glTF 2.0 component type.
std::size_t componentBytes(int componentType);

// Checks accessor `index` and gives its elements, honouring byteStride and sparse
// substitution; an accessor without a bufferView reads as zeros. Values are what
// three.js's GLTFLoader gives an animation: float32 as stored; normalised integers times
// 1/127, 1/255, 1/32767 or 1/65535 (getNormalizedComponentScale, no clamp at -1) and
// rounded to float32 as its Float32Array does; other integers as they are. Non-finite
// floats are refused (dense FLOAT data is scanned once for them). The count is checked
// against the bytes of the bufferView before anything is read or allocated; an accessor
// without one (zeros, or sparse over zeros) may have at most `maxUnbackedElements`
// elements.
//
// The bytes come from `buffers`, one entry per buffer of the model: bufferBytes(model)
// unless the caller holds a buffer's bytes elsewhere (the import reads a GLB's BIN chunk
// where the file's bytes are).
struct BufferBytes {
    const unsigned char* data = nullptr;
    std::size_t size = 0;
};
std::vector<BufferBytes> bufferBytes(const tinygltf::Model& model);  // each buffer's data as tinygltf loaded it
AccessorView viewAccessor(const tinygltf::Model& model, const std::vector<BufferBytes>& buffers, int index,
                          std::size_t maxUnbackedElements = std::size_t(1) << 24);
inline AccessorView viewAccessor(const tinygltf::Model& model, int index, std::size_t maxUnbackedElements = std::size_t(1) << 24)
{
    return viewAccessor(model, bufferBytes(model), index, maxUnbackedElements);
}

// One component as viewAccessor decodes it; `p` points at its bytes.
double decodeComponent(const unsigned char* p, int componentType, bool normalized);

inline double AccessorView::at(std::size_t element, std::size_t component) const
{
    if (!bytes) return values[element * static_cast<std::size_t>(components) + component];
    const unsigned char* p = bytes + element * stride;
    if (componentType == kFloat) {  // the common case: no switch
        float f;
        std::memcpy(&f, p + component * sizeof f, sizeof f);
        return f;
    }
    return decodeComponent(p + component * componentBytes(componentType), componentType, normalized);
}

}  // namespace kinema::gltf
