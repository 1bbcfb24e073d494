#include "editor/graph_clipboard.h"

#include <algorithm>
#include <map>

#include "io/kinema_file.h"
#include "model/blend_graph_edits.h"

namespace kinema::editor {

BlendGraph copyNodes(const BlendGraph& graph, const std::set<GraphNodeId>& ids, const std::set<CommentFrameId>& frames)
{
    BlendGraph piece;
    piece.name = "clipboard";
    for (const GraphNode& n : graph.nodes)
        if (ids.count(n.id)) piece.nodes.push_back(n);
    for (const Edge& e : graph.edges)
        if (ids.count(e.fromNode) && ids.count(e.toNode)) piece.edges.push_back(e);
    for (const CommentFrame& f : graph.frames)
        if (frames.count(f.id)) piece.frames.push_back(f);
    return piece;
}

std::string fragmentText(const BlendGraph& fragment)
{
    Document doc;
    doc.graphs.emplace_back(fragment);
    return toKinemaJson(doc);
}

BlendGraph parseFragment(const std::string& text)
{
    const Document doc = parseKinema(text, "clipboard");
    if (doc.graphs.size() != 1) throw LoadError("clipboard: not a copied piece of a graph (" + std::to_string(doc.graphs.size()) + " graphs)");
    return *doc.graphs[0];
}

PastedNodes pasteNodes(Document doc, std::size_t graph, const BlendGraph& fragment, double dx, double dy)
{
    PastedNodes out;
    std::map<GraphNodeId, GraphNodeId> fresh;
    for (GraphNode n : fragment.nodes) {
        const GraphNodeId old = n.id;
        n.id = 0;  // addGraphNode gives the next free id
        n.x += dx;
        n.y += dy;
        doc = addGraphNode(std::move(doc), graph, std::move(n));
        const GraphNodeId id = graphAt(doc, graph).nodes.back().id;
        fresh[old] = id;
        out.ids.push_back(id);
    }
    for (const Edge& e : fragment.edges) {
        const auto from = fresh.find(e.fromNode), to = fresh.find(e.toNode);
        if (from == fresh.end() || to == fresh.end()) continue;
        doc = kinema::connect(std::move(doc), graph, {from->second, e.fromPort, to->second, e.toPort});
    }
    for (CommentFrame f : fragment.frames) {
        f.id = 0;  // the next free frame id
        f.x += dx;
        f.y += dy;
        doc = addGraphFrame(std::move(doc), graph, std::move(f));
        out.frames.push_back(graphAt(doc, graph).frames.back().id);
    }
    out.doc = std::move(doc);
    return out;
}

}  // namespace kinema::editor
