#pragma once
// A GLB for tinygltf without the bytes of its BIN chunk.
//
// tinygltf's LoadBinaryFromMemory copies the BIN chunk into each buffer that has no uri
// (ParseBuffer: resize, then memcpy of byteLength bytes), and reads no byte of a buffer
// itself except for images and Draco meshes. For the 187 MB bench fixture that copy was
// an eighth of the import, nearly all of it first-touch page faults. So when a GLB's
// buffers are plain (each has a non-empty string uri, or no uri and an integer
// byteLength from 1 to the BIN chunk's size, as tinygltf requires) and no image or Draco
// mesh reads a buffer, tinygltf gets the same JSON with each BIN buffer's byteLength 1
// and a 4-byte BIN chunk; the import then reads those buffers where the file's bytes are.
// Anything else gets the file as it is, so tinygltf sees and refuses exactly what it did.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/detail/gltf_accessor.h"

namespace kinema::gltf {

struct BinAside {
    std::string glb;                   // what tinygltf loads
    std::vector<std::size_t> lengths;  // per buffer: its byteLength if the BIN chunk holds it, else 0
};

// nullopt: give tinygltf the file itself (see above).
std::optional<BinAside> glbWithBinAside(const nlohmann::json& gltf, std::string_view bin);

// The bytes of each buffer, for the document to keep (SourceAsset::buffers). `buffers`
// says where each buffer's bytes are; `binPrefix[i]`: buffer i is the first bytes of the
// BIN chunk `bin`, which lies in `file`. The largest such buffer, when it is most of the
// file, takes the file's own string with its bytes moved to the front instead of a copy
// (at 187 MB a fresh copy costs more in page faults than the move); `file` is then empty.
std::vector<std::string> sourceBuffers(std::string& file, std::string_view bin, const std::vector<BufferBytes>& buffers,
                                       const std::vector<bool>& binPrefix);

}  // namespace kinema::gltf
