#pragma once
// Where the graph editor shows nodes that were never placed (a graph from a file older
// than node positions): columns left to right by depth from the Output, so inputs sit
// left of what they feed. Display only; nothing is written until the user moves a node.
#include <vector>

#include "model/blend_graph.h"

namespace kinema::editor {

struct LayoutOptions {
    double columnWidth = 220;  // scene units between columns
    double rowHeight = 120;    // scene units between nodes of a column
};

struct LaidOutNode {
    GraphNodeId node = 0;
    double x = 0, y = 0;
    bool operator==(const LaidOutNode&) const = default;
};

// One entry per node, in graph order. A node's depth is the longest path from it to a
// node with no outgoing edge (the Output, or a loose end); depth d goes to column
// maxDepth - d. Within a column nodes keep graph order. Assumes no cycle (the edits
// refuse them); an edge in a cycle is ignored rather than looping.
std::vector<LaidOutNode> layeredLayout(const BlendGraph& graph, const LayoutOptions& options = {});

}  // namespace kinema::editor
