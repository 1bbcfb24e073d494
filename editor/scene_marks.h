#pragma once
// What an imported glTF attaches to each scene node (a mesh, a skin, a camera), read from
// the JSON the document keeps of it (model/asset.h). Node i of that file is scene node i
// (io/gltf_import.h), so the marks go to scene.nodes[i].id.
#include <unordered_map>

#include "model/document.h"

namespace kinema::editor {

struct NodeMarks {
    bool mesh = false, skin = false, camera = false;
    bool operator==(const NodeMarks&) const = default;
};

// The marked nodes by id; empty for a document with no glTF source or JSON that does
// not parse (export reports that, the outliner only shows less).
std::unordered_map<NodeId, NodeMarks> sceneMarks(const Document& doc);

}  // namespace kinema::editor
