#pragma once
// The GLB container (glTF 2.0 spec, "Binary glTF Layout"), checked before tinygltf sees
// it: a 12-byte header, a JSON chunk, then an optional BIN chunk.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace kinema::gltf {

struct GlbError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct GlbChunks {
    std::string_view json;
    std::string_view bin;  // empty when the file has no BIN chunk
};

bool looksLikeGlb(std::string_view bytes);
// Throws GlbError("GLB header: ...") / ("GLB chunk 1: ...") on a malformed container.
GlbChunks parseGlb(std::string_view bytes);

}  // namespace kinema::gltf
