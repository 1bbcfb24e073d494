#pragma once
// A document: the scene, its clips, its blend graphs and, for an imported file, what
// Kinema keeps of it unedited. A plain
// value whose parts are shared between copies (model/cow.h), so a History snapshot costs
// only what an edit changed.
#include <vector>

#include "model/asset.h"
#include "model/blend_graph.h"
#include "model/clip.h"
#include "model/cow.h"
#include "model/scene.h"

namespace kinema {

struct Document {
    Cow<Scene> scene;
    std::vector<Cow<Clip>> clips;
    std::vector<Cow<BlendGraph>> graphs;  // names unique
    Cow<SourceAsset> source;  // empty unless the document was imported from glTF
    bool operator==(const Document&) const = default;

    // -1 when no clip has this name.
    int clipIndex(const std::string& name) const;
    int graphIndex(const std::string& name) const;
    // -1 when no clip / graph has this id.
    int clipIndexOf(ClipId id) const;
    int graphIndexOf(GraphId id) const;
    ClipId nextClipId() const;
    GraphId nextGraphId() const;
};

}  // namespace kinema
