#pragma once
// What an imported file holds that Kinema does not edit (meshes, materials, textures,
// skins, cameras, extensions, extras), kept so that export writes it back unchanged.
#include <string>
#include <vector>

namespace kinema {

struct SourceAsset {
    std::string gltfJson;              // the file's JSON as it was read
    std::vector<std::string> buffers;  // the bytes of each buffer, by buffer index
    std::string folder;                // where its relative image URIs resolve
    bool operator==(const SourceAsset&) const = default;
    bool empty() const { return gltfJson.empty(); }
};

}  // namespace kinema
