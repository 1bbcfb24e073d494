#pragma once
// The imported file's JSON with its animations taken out, ready for new ones: accessors
// and buffer views only animations used are removed (indices of the rest renumbered
// wherever glTF and the extensions Kinema knows refer to them) and the remaining buffer
// views are packed into one buffer, byte for byte and with their alignment kept.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "model/asset.h"

namespace kinema::gltf {

struct Rewritten {
    nlohmann::json json;    // "buffers" holds one buffer (index 0) whose bytes are `bin`
    std::string bin;
    std::vector<std::string> warnings;
};

// Throws std::runtime_error when the file uses an extension that may refer to accessors,
// buffer views or buffers in ways Kinema cannot renumber safely.
Rewritten withoutAnimations(const SourceAsset& source);

}  // namespace kinema::gltf
