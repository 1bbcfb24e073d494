#pragma once
// The object hierarchy of a three.js ObjectLoader JSON file ({"metadata": {"type":
// "Object"}, "object": {...}, "animations": [...]}) as Kinema scene nodes, read as
// ObjectLoader.parseObject reads it: every object becomes a node, in depth-first
// pre-order (the top object is node 0), with its name and uuid; its rest TRS from
// `matrix` (Matrix4.decompose, as ObjectLoader does when matrixAutoUpdate) or from
// position / quaternion / rotation / scale; a mesh's morph targets from its geometry's
// morphAttributes (Mesh.updateMorphTargets) or its morphTargetDictionary, and its rest
// weights from morphTargetInfluences. The hierarchy is walked with an explicit stack.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "io/detail/three_bind.h"

namespace kinema::detail {

struct ThreeObjectScene {
    BindScene bind;
    // Per json.animations[i]: the node whose `animations` lists the clip's uuid (the root
    // a mixer on that object binds from), or 0 (the top object).
    std::vector<int> clipRoots;
    std::vector<std::string> warnings;
};

bool isObjectLoaderJson(const nlohmann::json& file);

// Throws ImportError naming `where` (the file) and the JSON path.
ThreeObjectScene readThreeObjects(const nlohmann::json& file, const std::string& where);

}  // namespace kinema::detail
