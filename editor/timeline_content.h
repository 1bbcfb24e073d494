#pragma once
// What the timeline shows of a document, as pure functions of the document and the views'
// ids (editor/document_model.h holds those ids): the span it plays and the key ticks.
#include <vector>

#include "editor/transport.h"
#include "model/document.h"

namespace kinema::editor {

// The span of what the views show, starting at 0: a graph when `graph` != 0 (up to its
// natural duration, graph/evaluate_graph.h), else clip `clip` (up to its play duration, the
// later of its duration and its last key, as three.js plays it). {0, 0} when there is no
// such graph or clip, or the graph is not valid.
PlayRange shownRange(const Document& doc, ClipId clip, GraphId graph);

// The distinct key times, ascending, of the tracks of clip `clip` that animate one of
// `nodes`; of all its tracks when `nodes` is empty. Empty when there is no such clip.
std::vector<double> keyTimes(const Document& doc, ClipId clip, const std::vector<NodeId>& nodes);

}  // namespace kinema::editor
