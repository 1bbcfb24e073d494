#include "io/detail/glb.h"

#include <cstdint>
#include <cstring>

namespace kinema::gltf {

namespace {
constexpr std::uint32_t kMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kJson = 0x4E4F534A;   // "JSON"
constexpr std::uint32_t kBin = 0x004E4942;    // "BIN\0"

std::uint32_t u32(std::string_view bytes, std::size_t at)
{
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;  // GLB is little-endian, like every machine Kinema builds for
}
}  // namespace

bool looksLikeGlb(std::string_view bytes) { return bytes.size() >= 4 && u32(bytes, 0) == kMagic; }

GlbChunks parseGlb(std::string_view bytes)
{
    if (bytes.size() < 12) throw GlbError("GLB header: the file has " + std::to_string(bytes.size()) + " bytes, fewer than the 12 of a header");
    if (u32(bytes, 0) != kMagic) throw GlbError("GLB header: magic is not \"glTF\"");
    if (u32(bytes, 4) != 2) throw GlbError("GLB header: version " + std::to_string(u32(bytes, 4)) + " is not 2");
    const std::uint32_t length = u32(bytes, 8);
    if (length != bytes.size())
        throw GlbError("GLB header: length " + std::to_string(length) + " does not match the file's " + std::to_string(bytes.size()) + " bytes");
    GlbChunks chunks;
    std::size_t at = 12;
    for (int index = 0; at < bytes.size(); ++index) {
        const std::string who = "GLB chunk " + std::to_string(index);
        if (bytes.size() - at < 8) throw GlbError(who + ": the file ends inside the chunk header");
        const std::uint32_t chunkLength = u32(bytes, at), type = u32(bytes, at + 4);
        at += 8;
        if (chunkLength > bytes.size() - at)
            throw GlbError(who + ": length " + std::to_string(chunkLength) + " runs past the end of the file");
        if (chunkLength % 4 != 0) throw GlbError(who + ": length " + std::to_string(chunkLength) + " is not a multiple of 4");
        const std::string_view data = bytes.substr(at, chunkLength);
        if (index == 0) {
            if (type != kJson) throw GlbError(who + ": the first chunk is not JSON");
            chunks.json = data;
        } else if (index == 1 && type == kBin) {
            chunks.bin = data;
        } else if (type == kJson || type == kBin) {
            throw GlbError(who + ": a second " + std::string(type == kJson ? "JSON" : "BIN") + " chunk");
        }
        // Chunks of other types are to be ignored (glTF 2.0, "Chunks").
        at += chunkLength;
    }
    if (chunks.json.empty()) throw GlbError("GLB chunk 0: missing or empty JSON chunk");
    return chunks;
}

}  // namespace kinema::gltf
