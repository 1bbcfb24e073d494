#pragma once
// What three.js's PropertyBinding.findNode searches, for a Kinema scene: the nodes in
// depth-first pre-order (children in scene order), each with the name a track must use
// (for a glTF scene the name GLTFLoader gives it, sanitised), its uuid when the file had
// one (ObjectLoader), and its morph target dictionary (name -> index).
#include <map>
#include <string>
#include <vector>

#include "model/scene.h"

namespace kinema::detail {

struct BindScene {
    Scene scene;
    std::vector<std::string> names;                   // per node: the name tracks match
    std::vector<std::string> uuids;                   // per node; "" when none
    std::vector<std::map<std::string, int>> morphNames;  // per node
    // Per node, a second name that binds only when no node has the track's name as its
    // own: the name Kinema's exports give the node (io/detail/node_names.h), so that clips
    // Kinema exported bind back to the model they came from. "" for none.
    std::vector<std::string> aliases;
    // Synthesised from the tracks themselves (a clip file without a scene): every name a
    // track uses becomes a root node.
    bool synthesise = false;
};

// The nodes of `scene` with their own names (sanitise: as GLTFLoader sanitises them).
BindScene bindSceneOf(const Scene& scene, bool sanitise);

// PropertyBinding.findNode(root, name): `root` is a node index, or -1 for a group above
// the scene's roots (GLTFLoader's scene, ObjectLoader's top object when it is not a node).
// The root itself when the name is empty, "." or the root's name or uuid; else the first
// node in depth-first pre-order under it whose name or uuid matches; then the first
// whose alias matches; -1 when none.
// `order` is preorder(bind.scene, root), computed once per root by the caller.
int findThreeNode(const BindScene& bind, int root, const std::vector<int>& order, const std::string& name);

// Depth-first pre-order of the scene (iterative: nesting depth costs no stack).
std::vector<int> preorder(const Scene& scene, int root);

}  // namespace kinema::detail
