#pragma once
// Stable ids for clips, tracks and graphs (model/clip.h). Readers keep the ids a file has
// and leave 0 where it has none (older .kinema files, glTF); the editor's document calls
// assignMissingIds once when it takes a document, so every view can refer by id. Ids are
// given in order (the lowest free one first), so the same file always gets the same ids.
#include "model/document.h"

namespace kinema {

// Gives every track of `clip` with id 0, or with an id an earlier track has, a fresh one.
// Returns whether anything changed.
bool assignMissingIds(Clip& clip);
// The same for every clip, every clip's tracks and every graph of `doc`; shares all that
// already had ids.
bool assignMissingIds(Document& doc);

}  // namespace kinema
