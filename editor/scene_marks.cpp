#include "editor/scene_marks.h"

#include <nlohmann/json.hpp>

namespace kinema::editor {

std::unordered_map<NodeId, NodeMarks> sceneMarks(const Document& doc)
{
    std::unordered_map<NodeId, NodeMarks> marks;
    if (doc.source->empty()) return marks;
    const auto json = nlohmann::json::parse(doc.source->gltfJson, nullptr, /*allow_exceptions=*/false);
    if (!json.is_object() || !json.contains("nodes") || !json["nodes"].is_array()) return marks;
    const auto& nodes = json["nodes"];
    const std::size_t count = std::min(nodes.size(), doc.scene->nodes.size());
    for (std::size_t i = 0; i < count; ++i) {
        const auto& n = nodes[i];
        if (!n.is_object()) continue;
        // glTF 2.0 node.mesh / node.skin / node.camera: an index, when present.
        const NodeMarks m{n.contains("mesh"), n.contains("skin"), n.contains("camera")};
        if (m != NodeMarks{}) marks[doc.scene->nodes[i].id] = m;
    }
    return marks;
}

}  // namespace kinema::editor
