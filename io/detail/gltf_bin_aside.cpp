#include "io/detail/gltf_bin_aside.h"

#include <cstdint>
#include <cstring>

namespace kinema::gltf {

namespace {

bool readsBuffers(const nlohmann::json& gltf)
{
    if (auto images = gltf.find("images"); images != gltf.end() && images->is_array())
        for (const auto& image : *images)
            if (!image.is_object() || image.contains("bufferView")) return true;
    for (const char* list : {"extensionsUsed", "extensionsRequired"})
        if (auto used = gltf.find(list); used != gltf.end()) {
            if (!used->is_array()) return true;
            for (const auto& name : *used)
                if (!name.is_string() || name.get_ref<const std::string&>() == "KHR_draco_mesh_compression") return true;
        }
    return false;
}

void put32(std::string& out, std::uint32_t v)
{
    char bytes[4];
    std::memcpy(bytes, &v, 4);  // GLB is little-endian, like every machine Kinema builds for
    out.append(bytes, 4);
}

}  // namespace

std::optional<BinAside> glbWithBinAside(const nlohmann::json& gltf, std::string_view bin)
{
    if (bin.size() < 4 || readsBuffers(gltf)) return std::nullopt;
    auto buffers = gltf.find("buffers");
    if (buffers == gltf.end() || !buffers->is_array()) return std::nullopt;
    BinAside aside;
    nlohmann::json shown = gltf;
    bool any = false;
    for (std::size_t i = 0; i < buffers->size(); ++i) {
        const auto& b = (*buffers)[i];
        if (!b.is_object()) return std::nullopt;
        if (auto uri = b.find("uri"); uri != b.end()) {
            if (!uri->is_string() || uri->get_ref<const std::string&>().empty()) return std::nullopt;
            aside.lengths.push_back(0);
            continue;
        }
        auto length = b.find("byteLength");
        if (length == b.end() || !length->is_number_unsigned()) return std::nullopt;
        const auto n = length->get<std::uint64_t>();
        if (n < 1 || n > bin.size()) return std::nullopt;
        aside.lengths.push_back(static_cast<std::size_t>(n));
        shown["buffers"][i]["byteLength"] = 1;
        any = true;
    }
    if (!any) return std::nullopt;
    std::string json = shown.dump();
    json.append((4 - json.size() % 4) % 4, ' ');  // chunks are 4-byte aligned; JSON pads with spaces
    const std::size_t total = 12 + 8 + json.size() + 8 + 4;
    aside.glb.reserve(total);
    put32(aside.glb, 0x46546C67);  // "glTF"
    put32(aside.glb, 2);
    put32(aside.glb, static_cast<std::uint32_t>(total));
    put32(aside.glb, static_cast<std::uint32_t>(json.size()));
    put32(aside.glb, 0x4E4F534A);  // "JSON"
    aside.glb += json;
    put32(aside.glb, 4);
    put32(aside.glb, 0x004E4942);  // "BIN\0"
    aside.glb.append(bin.substr(0, 4));
    return aside;
}

std::vector<std::string> sourceBuffers(std::string& file, std::string_view bin, const std::vector<BufferBytes>& buffers,
                                       const std::vector<bool>& binPrefix)
{
    std::size_t take = buffers.size();
    for (std::size_t i = 0; i < buffers.size(); ++i)
        if (binPrefix[i] && buffers[i].size >= file.size() / 2 && (take == buffers.size() || buffers[i].size > buffers[take].size))
            take = i;
    std::vector<std::string> out(buffers.size());
    for (std::size_t i = 0; i < buffers.size(); ++i)  // first, while `file` is as it was read
        if (i != take) out[i].assign(reinterpret_cast<const char*>(buffers[i].data), buffers[i].size);
    if (take < buffers.size()) {
        const std::size_t offset = static_cast<std::size_t>(bin.data() - file.data());
        std::memmove(file.data(), file.data() + offset, buffers[take].size);
        file.resize(buffers[take].size);
        out[take] = std::move(file);
        file.clear();
    }
    return out;
}

}  // namespace kinema::gltf
