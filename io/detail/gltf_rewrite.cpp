#include "io/detail/gltf_rewrite.h"

#include <map>
#include <set>
#include <stdexcept>

namespace kinema::gltf {

using nlohmann::json;

namespace {

// Extensions whose objects refer to no accessor, buffer view or buffer, or only in the
// places renumbered below.
bool knownSafe(const std::string& ext)
{
    static const std::set<std::string> safe = {
        "KHR_texture_transform", "KHR_texture_basisu", "EXT_texture_webp", "EXT_texture_avif", "KHR_lights_punctual",
        "KHR_mesh_quantization", "KHR_materials_variants", "KHR_xmp_json_ld", "EXT_mesh_gpu_instancing",
        "KHR_animation_pointer", "KHR_materials_emissive_strength"};
    return safe.count(ext) || ext.rfind("KHR_materials_", 0) == 0;
}

template <class F>
void forEachAccessorRef(json& j, F&& f)
{
    auto ref = [&](json& holder, const char* key) {
        if (holder.is_object() && holder.contains(key) && holder[key].is_number_integer()) f(holder[key]);
    };
    if (j.contains("meshes") && j["meshes"].is_array())
        for (json& mesh : j["meshes"]) {
            if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
            for (json& p : mesh["primitives"]) {
                if (!p.is_object()) continue;
                if (p.contains("attributes") && p["attributes"].is_object())
                    for (auto& [name, v] : p["attributes"].items()) {
                        (void)name;
                        if (v.is_number_integer()) f(v);
                    }
                ref(p, "indices");
                if (p.contains("targets") && p["targets"].is_array())
                    for (json& t : p["targets"])
                        if (t.is_object())
                            for (auto& [name, v] : t.items()) {
                                (void)name;
                                if (v.is_number_integer()) f(v);
                            }
            }
        }
    if (j.contains("skins") && j["skins"].is_array())
        for (json& skin : j["skins"]) ref(skin, "inverseBindMatrices");
    if (j.contains("nodes") && j["nodes"].is_array())
        for (json& node : j["nodes"]) {
            if (!node.is_object() || !node.contains("extensions") || !node["extensions"].is_object()) continue;
            json& ext = node["extensions"];
            if (ext.contains("EXT_mesh_gpu_instancing") && ext["EXT_mesh_gpu_instancing"].contains("attributes") &&
                ext["EXT_mesh_gpu_instancing"]["attributes"].is_object())
                for (auto& [name, v] : ext["EXT_mesh_gpu_instancing"]["attributes"].items()) {
                    (void)name;
                    if (v.is_number_integer()) f(v);
                }
        }
}

template <class F>
void forEachBufferViewRef(json& j, F&& f)
{
    if (j.contains("accessors") && j["accessors"].is_array())
        for (json& a : j["accessors"]) {
            if (!a.is_object()) continue;
            if (a.contains("bufferView") && a["bufferView"].is_number_integer()) f(a["bufferView"]);
            if (a.contains("sparse") && a["sparse"].is_object())
                for (const char* part : {"indices", "values"}) {
                    json& s = a["sparse"];
                    if (s.contains(part) && s[part].is_object() && s[part].contains("bufferView") && s[part]["bufferView"].is_number_integer())
                        f(s[part]["bufferView"]);
                }
        }
    if (j.contains("images") && j["images"].is_array())
        for (json& image : j["images"])
            if (image.is_object() && image.contains("bufferView") && image["bufferView"].is_number_integer()) f(image["bufferView"]);
}

std::set<long> animationAccessors(const json& j)
{
    std::set<long> used;
    if (!j.contains("animations") || !j["animations"].is_array()) return used;
    for (const json& anim : j["animations"]) {
        if (!anim.is_object() || !anim.contains("samplers") || !anim["samplers"].is_array()) continue;
        for (const json& s : anim["samplers"])
            for (const char* key : {"input", "output"})
                if (s.is_object() && s.contains(key) && s[key].is_number_integer()) used.insert(s[key].get<long>());
    }
    return used;
}

}  // namespace

Rewritten withoutAnimations(const SourceAsset& source)
{
    Rewritten out;
    json j = json::parse(source.gltfJson);
    for (const char* list : {"extensionsUsed", "extensionsRequired"})
        if (j.contains(list) && j[list].is_array())
            for (const json& e : j[list])
                if (e.is_string() && !knownSafe(e.get<std::string>()))
                    throw std::runtime_error("the file uses the extension " + e.get<std::string>() +
                                             ", which may refer to buffer data in ways Kinema cannot rewrite safely");
    const std::set<long> animOnly = [&] {
        std::set<long> anim = animationAccessors(j), other;
        forEachAccessorRef(j, [&](json& v) { other.insert(v.get<long>()); });
        std::set<long> only;
        for (long a : anim)
            if (!other.count(a)) only.insert(a);
        return only;
    }();
    j.erase("animations");

    // Accessors: drop the animation-only ones, renumber the rest.
    const std::size_t accessorCount = j.contains("accessors") && j["accessors"].is_array() ? j["accessors"].size() : 0;
    std::map<long, long> accessorIndex;
    json accessors = json::array();
    for (std::size_t i = 0; i < accessorCount; ++i) {
        if (animOnly.count(static_cast<long>(i))) continue;
        accessorIndex[static_cast<long>(i)] = static_cast<long>(accessors.size());
        accessors.push_back(j["accessors"][i]);
    }
    forEachAccessorRef(j, [&](json& v) {
        auto it = accessorIndex.find(v.get<long>());
        if (it != accessorIndex.end()) v = it->second;
    });
    if (accessorCount) j["accessors"] = std::move(accessors);
    if (j.contains("accessors") && j["accessors"].empty()) j.erase("accessors");

    // Buffer views: keep those still referred to, packed into one buffer.
    std::set<long> usedViews;
    forEachBufferViewRef(j, [&](json& v) { usedViews.insert(v.get<long>()); });
    const std::size_t viewCount = j.contains("bufferViews") && j["bufferViews"].is_array() ? j["bufferViews"].size() : 0;
    std::map<long, long> viewIndex;
    json views = json::array();
    for (std::size_t i = 0; i < viewCount; ++i) {
        if (!usedViews.count(static_cast<long>(i))) continue;
        json view = j["bufferViews"][i];
        const long buffer = view.value("buffer", -1L);
        const std::size_t offset = view.value("byteOffset", std::size_t(0)), length = view.value("byteLength", std::size_t(0));
        if (buffer < 0 || static_cast<std::size_t>(buffer) >= source.buffers.size() ||
            offset > source.buffers[static_cast<std::size_t>(buffer)].size() ||
            length > source.buffers[static_cast<std::size_t>(buffer)].size() - offset)
            throw std::runtime_error("bufferViews[" + std::to_string(i) + "] lies outside its buffer");
        // Same offset modulo 16 as before, so every accessor inside stays aligned.
        while (out.bin.size() % 16 != offset % 16) out.bin.push_back('\0');
        view["buffer"] = 0;
        view["byteOffset"] = out.bin.size();
        out.bin.append(source.buffers[static_cast<std::size_t>(buffer)], offset, length);
        viewIndex[static_cast<long>(i)] = static_cast<long>(views.size());
        views.push_back(std::move(view));
    }
    forEachBufferViewRef(j, [&](json& v) {
        auto it = viewIndex.find(v.get<long>());
        if (it != viewIndex.end()) v = it->second;
    });
    if (viewCount) j["bufferViews"] = std::move(views);
    if (j.contains("bufferViews") && j["bufferViews"].empty()) j.erase("bufferViews");
    j.erase("buffers");
    if (j.contains("images") && j["images"].is_array())
        for (std::size_t i = 0; i < j["images"].size(); ++i) {
            const json& image = j["images"][i];
            if (image.is_object() && image.contains("uri") && image["uri"].is_string() && image["uri"].get<std::string>().rfind("data:", 0) != 0)
                out.warnings.push_back("images[" + std::to_string(i) + "].uri \"" + image["uri"].get<std::string>() +
                                       "\" is kept as it is: it resolves beside the exported file, so copy it there from " + source.folder);
        }
    out.json = std::move(j);
    return out;
}

}  // namespace kinema::gltf
