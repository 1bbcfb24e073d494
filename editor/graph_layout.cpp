#include "editor/graph_layout.h"

#include <algorithm>
#include <cstddef>

namespace kinema::editor {

namespace {

// Longest path downstream; `onStack` guards against a cycle in a hand-edited graph.
int depthOf(const BlendGraph& g, std::size_t i, std::vector<int>& depth, std::vector<bool>& onStack)
{
    if (depth[i] >= 0) return depth[i];
    if (onStack[i]) return 0;
    onStack[i] = true;
    int d = 0;
    for (const Edge& e : g.edges) {
        if (e.fromNode != g.nodes[i].id) continue;
        const int to = g.indexOf(e.toNode);
        if (to >= 0) d = std::max(d, 1 + depthOf(g, static_cast<std::size_t>(to), depth, onStack));
    }
    onStack[i] = false;
    depth[i] = d;
    return d;
}

}  // namespace

std::vector<LaidOutNode> layeredLayout(const BlendGraph& graph, const LayoutOptions& options)
{
    const std::size_t n = graph.nodes.size();
    std::vector<int> depth(n, -1);
    std::vector<bool> onStack(n, false);
    int maxDepth = 0;
    for (std::size_t i = 0; i < n; ++i) maxDepth = std::max(maxDepth, depthOf(graph, i, depth, onStack));
    std::vector<int> rows(static_cast<std::size_t>(maxDepth) + 1, 0);
    std::vector<LaidOutNode> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int column = maxDepth - depth[i];
        const int row = rows[static_cast<std::size_t>(column)]++;
        out.push_back({graph.nodes[i].id, column * options.columnWidth, row * options.rowHeight});
    }
    return out;
}

}  // namespace kinema::editor
