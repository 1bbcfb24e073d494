#pragma once
// Import into: the clips of another document (an opened glTF or .kinema) added to this one.
// Tracks are matched to this document's nodes by node name, as Blender's and three.js's
// name-based binding do; a track whose node has no namesake here is left out and reported.
// Keys are copied exactly: what is added plays as it did in its own document.
#include <cstddef>
#include <string>
#include <vector>

#include "model/document.h"

namespace kinema {

struct ClipImport {
    Document doc;
    // One line per fact: clips renamed because the name was taken, tracks left out and why.
    std::vector<std::string> report;
    std::size_t clipsAdded = 0;
    std::size_t tracksAdded = 0;
    std::size_t tracksLeftOut = 0;
};

// Adds every clip of `from` to `into`. A clip whose name is taken gets "<name>_1" (then
// _2, ...). A node name that several nodes of `into` share binds to the first (reported).
// Clips that keep no track are still added (empty), so the user sees them.
ClipImport importClips(Document into, const Document& from);

}  // namespace kinema
