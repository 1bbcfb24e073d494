#pragma once
// The clip and graph edits the outliner offers, composed of model edits (model/edits.h,
// model/blend_graph_edits.h) and addressed by id. Each returns the edited document and
// throws EditError as those do, leaving nothing changed.
#include <string>

#include "model/document.h"

namespace kinema::editor {

// `base` when no clip (graph) has that name, else the first free of base_1, base_2, ...
std::string uniqueClipName(const Document& doc, const std::string& base);
std::string uniqueGraphName(const Document& doc, const std::string& base);

// An empty clip (no tracks, 1 s at 30 fps) named "clip", "clip_1", ..., appended last.
Document newClip(Document doc);
// A copy of the clip named "<name>_copy" (made unique), with a new id, appended last.
Document duplicateClip(Document doc, ClipId clip);
// Renames the clip and the clip nodes of every graph that play it (graphs name their
// clips: model/blend_graph.h), so a rename never leaves a graph pointing at nothing.
Document renameClipAndUses(Document doc, ClipId clip, std::string name);
Document removeClipById(Document doc, ClipId clip);

// A graph with just an Output node, named "graph", "graph_1", ..., appended last.
Document newGraph(Document doc);
Document duplicateGraph(Document doc, GraphId graph);
Document renameGraphById(Document doc, GraphId graph, std::string name);
Document removeGraphById(Document doc, GraphId graph);

}  // namespace kinema::editor
