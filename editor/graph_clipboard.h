#pragma once
// Cut, copy, paste and duplicate of graph nodes (the Graph Editor's Ctrl+X/C/V/D), as plain
// functions on model values: a copied piece is a BlendGraph holding the chosen nodes and
// only the edges between them (an edge from or to a node left behind is not copied). On the
// system clipboard it is a .kinema document holding that one graph (mime type
// kGraphNodesMime), so a piece pastes into any graph of any open document.
#include <set>
#include <string>
#include <vector>

#include "model/blend_graph.h"
#include "model/document.h"

namespace kinema::editor {

inline constexpr const char* kGraphNodesMime = "application/x-kinema-graph-nodes";

// The nodes `ids` of `graph` (in graph order), the edges among them and the comment
// frames `frames`.
BlendGraph copyNodes(const BlendGraph& graph, const std::set<GraphNodeId>& ids, const std::set<CommentFrameId>& frames = {});

std::string fragmentText(const BlendGraph& fragment);
// Throws LoadError (io/kinema_file.h) naming "clipboard" for text that is not a copied piece.
BlendGraph parseFragment(const std::string& text);

struct PastedNodes {
    Document doc;
    std::vector<GraphNodeId> ids;  // the new ids, in the fragment's order
    std::vector<CommentFrameId> frames;  // the new frame ids, in the fragment's order
};
// Adds the fragment's nodes and frames to graph `graph` with fresh ids, moved by (dx, dy),
// and its edges between the new ids. Throws EditError (a Clip node naming a clip the document
// lacks, a parameter out of range) and adds nothing then.
PastedNodes pasteNodes(Document doc, std::size_t graph, const BlendGraph& fragment, double dx, double dy);

}  // namespace kinema::editor
