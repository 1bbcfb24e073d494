#pragma once
// A document: the scene and its clips (graphs arrive with the blend-graph issue). A plain
// value whose parts are shared between copies (model/cow.h), so a History snapshot costs
// only what an edit changed.
#include <vector>

#include "model/clip.h"
#include "model/cow.h"
#include "model/scene.h"

namespace kinema {

struct Document {
    Cow<Scene> scene;
    std::vector<Cow<Clip>> clips;
    bool operator==(const Document&) const = default;

    // -1 when no clip has this name.
    int clipIndex(const std::string& name) const;
};

}  // namespace kinema
