#pragma once
// Node names that three.js's GLTFLoader binds back to the right nodes. The loader
// sanitises names (whitespace to '_', drops [ ] . : /) and de-duplicates them with "_1",
// "_2", ... from one counter per name shared with meshes, cameras, lights and scenes, so
// nodes named "a", "a", "a_1" load as "a", "a_1", "a_1" and a track meant for the third
// binds to the second. Names given here are distinct after sanitising, never empty, never
// the name of another object, and never <a name the loader will suffix>_<digits>, so the
// loader keeps every one as it is. A name is changed only when it has to be.
#include <string>
#include <vector>

namespace kinema::gltf {

std::string sanitizeNodeName(const std::string& name);  // PropertyBinding.sanitizeNodeName

struct UniqueNames {
    std::vector<std::string> names;
    std::vector<std::string> changes;  // "node 2: \"a\" written as \"a_2\"" for each rename
};

// `others` are the names of meshes, cameras, lights and scenes in the same file.
UniqueNames uniqueNodeNames(const std::vector<std::string>& names, const std::vector<std::string>& others);

}  // namespace kinema::gltf
