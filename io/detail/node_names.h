#pragma once
// Node names that three.js's GLTFLoader binds back to the right nodes.
//
// The loader sanitises names (whitespace to '_', drops [ ] . : /) and de-duplicates them
// with "_1", "_2", ... from one counter per sanitised name (GLTFParser.createUniqueName).
// Nodes "a", "a", "a_1" load as "a", "a_1", "a_1", and a track meant for the third binds
// to the second. The loader names, in one synchronous pass, every scene (when named),
// every node reached from the scenes or from an animation (when named), and every camera
// and light attached to them; mesh objects are named later, once per primitive, after
// their materials have loaded. So a node can lose its name to a scene, camera or light
// of the same name, never to a mesh, but a mesh named like a node makes the loader
// generate "<name>_1" for it.
//
// The names chosen here load exactly as written (after sanitising): distinct, not the
// name of a scene, camera or light, and never "<base>_<k>" where the loader will
// generate that name for another object. A name is changed only when it has to be, and
// then the file keeps the user's spelling where it can; unnamed nodes stay unnamed
// unless they need a name (three.js binds an unnamed node's glTF track by uuid, but a
// three.js JSON clip can only name it).
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace kinema {
struct Document;
}

namespace kinema::gltf {

std::string sanitizeNodeName(const std::string& name);  // PropertyBinding.sanitizeNodeName

// The names GLTFLoader gives a file's other objects.
struct LoaderNames {
    std::vector<std::string> first;  // scenes, cameras, lights: may take a name before a node
    std::vector<std::string> later;  // mesh objects, one per primitive: named after every node
};
LoaderNames loaderNames(const nlohmann::json& gltf);

struct UniqueNames {
    std::vector<std::string> names;   // to write in the file ("" stays unnamed)
    std::vector<std::string> loaded;  // what three.js will call each node (sanitised)
    std::vector<std::string> changes;  // "node 2: \"a\" written as \"a_2\" so that ..." for each rename
};

// needsName[i]: node i must have a name even if it has none.
UniqueNames uniqueNodeNames(const std::vector<std::string>& names, const std::vector<bool>& needsName, const LoaderNames& others);

// The names both exports (glTF and three.js JSON) give a document's scene nodes; `gltf` is
// the glTF JSON being written (the imported file's, or a fresh scene). A node needs a name
// when a clip animates it.
UniqueNames exportNodeNames(const Document& doc, const nlohmann::json& gltf);

}  // namespace kinema::gltf
