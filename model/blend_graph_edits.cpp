#include "model/blend_graph_edits.h"

#include <algorithm>
#include <cmath>

#include "model/edits.h"

namespace kinema {

namespace {

BlendGraph& editGraph(Document& doc, std::size_t graph)
{
    graphAt(doc, graph);
    return doc.graphs[graph].edit();
}

std::string where(const BlendGraph& g, GraphNodeId node)
{
    const GraphNode* n = g.find(node);
    return "graph \"" + g.name + "\", " + (n ? describe(*n) : "node " + std::to_string(node));
}

const GraphNode& nodeAt(const BlendGraph& g, GraphNodeId node)
{
    const GraphNode* n = g.find(node);
    if (!n) throw EditError("graph \"" + g.name + "\": no node " + std::to_string(node));
    return *n;
}

void checkParams(const Document& doc, const BlendGraph& g, const GraphNode& node)
{
    const auto problems = parameterProblems(node.params);
    if (!problems.empty()) throw EditError(where(g, node.id) + ": " + problems.front());
    if (const auto* clip = std::get_if<ClipNode>(&node.params); clip && doc.clipIndex(clip->clip) < 0)
        throw EditError(where(g, node.id) + ": no clip named \"" + clip->clip + "\"");
    if (const auto* mask = std::get_if<MaskNode>(&node.params))
        for (const MaskEntry& e : mask->entries)
            if (doc.scene->indexOf(e.node) < 0) throw EditError(where(g, node.id) + ": no scene node with id " + std::to_string(e.node));
}

// True if `to` is reachable from `from` along the edges (from's inputs, transitively).
bool feeds(const BlendGraph& g, GraphNodeId upstream, GraphNodeId node)
{
    std::vector<GraphNodeId> stack{node}, seen;
    while (!stack.empty()) {
        const GraphNodeId n = stack.back();
        stack.pop_back();
        if (n == upstream) return true;
        if (std::find(seen.begin(), seen.end(), n) != seen.end()) continue;
        seen.push_back(n);
        for (const Edge& e : g.edges)
            if (e.toNode == n) stack.push_back(e.fromNode);
    }
    return false;
}

void checkEdge(const BlendGraph& g, const Edge& edge)
{
    const GraphNode& from = nodeAt(g, edge.fromNode);
    const GraphNode& to = nodeAt(g, edge.toNode);
    if (!hasOutput(from.params) || edge.fromPort != 0)
        throw EditError(where(g, from.id) + ": no output port " + std::to_string(edge.fromPort));
    const auto ports = inputPorts(to.params);
    if (edge.toPort < 0 || static_cast<std::size_t>(edge.toPort) >= ports.size())
        throw EditError(where(g, to.id) + ": no input port " + std::to_string(edge.toPort));
    // The edge makes `from` an input of `to`: a cycle if `to` already feeds `from`.
    if (feeds(g, edge.toNode, edge.fromNode))
        throw EditError(where(g, to.id) + ", input \"" + std::string(ports[static_cast<std::size_t>(edge.toPort)]) +
                        "\": connecting " + describe(from) + " would make a cycle");
}

}  // namespace

const BlendGraph& graphAt(const Document& doc, std::size_t graph)
{
    if (graph >= doc.graphs.size()) throw EditError("no graph " + std::to_string(graph));
    return *doc.graphs[graph];
}

Document addGraph(Document doc, BlendGraph graph)
{
    if (graph.name.empty()) throw EditError("a graph needs a name");
    if (doc.graphIndex(graph.name) >= 0) throw EditError("a graph named \"" + graph.name + "\" exists already");
    BlendGraph built;
    built.id = graph.id == 0 || doc.graphIndexOf(graph.id) >= 0 ? doc.nextGraphId() : graph.id;
    built.name = graph.name;
    doc.graphs.emplace_back(built);
    const std::size_t index = doc.graphs.size() - 1;
    for (GraphNode& n : graph.nodes) {
        if (n.id == 0) throw EditError("graph \"" + graph.name + "\": node ids start at 1");
        doc = addGraphNode(std::move(doc), index, std::move(n));
    }
    for (const Edge& e : graph.edges) {
        if (doc.graphs[index]->inputEdge(e.toNode, e.toPort))
            throw EditError(where(*doc.graphs[index], e.toNode) + ": input " + std::to_string(e.toPort) + " has two edges");
        doc = connect(std::move(doc), index, e);
    }
    for (CommentFrame& f : graph.frames) {
        if (f.id == 0) throw EditError("graph \"" + graph.name + "\": frame ids start at 1");
        doc = addGraphFrame(std::move(doc), index, std::move(f));
    }
    return doc;
}

Document removeGraph(Document doc, std::size_t graph)
{
    graphAt(doc, graph);
    doc.graphs.erase(doc.graphs.begin() + static_cast<long>(graph));
    return doc;
}

Document renameGraph(Document doc, std::size_t graph, std::string name)
{
    graphAt(doc, graph);
    if (name.empty()) throw EditError("a graph needs a name");
    const int existing = doc.graphIndex(name);
    if (existing >= 0 && static_cast<std::size_t>(existing) != graph)
        throw EditError("a graph named \"" + name + "\" exists already");
    editGraph(doc, graph).name = std::move(name);
    return doc;
}

Document addGraphNode(Document doc, std::size_t graph, GraphNode node)
{
    const BlendGraph& g = graphAt(doc, graph);
    if (node.id == 0) node.id = g.nextFreeId();
    if (g.find(node.id)) throw EditError("graph \"" + g.name + "\": node id " + std::to_string(node.id) + " is used already");
    checkParams(doc, g, node);
    editGraph(doc, graph).nodes.push_back(std::move(node));
    return doc;
}

Document removeGraphNode(Document doc, std::size_t graph, GraphNodeId node)
{
    nodeAt(graphAt(doc, graph), node);
    BlendGraph& g = editGraph(doc, graph);
    g.nodes.erase(g.nodes.begin() + g.indexOf(node));
    std::erase_if(g.edges, [&](const Edge& e) { return e.fromNode == node || e.toNode == node; });
    return doc;
}

Document renameGraphNode(Document doc, std::size_t graph, GraphNodeId node, std::string name)
{
    nodeAt(graphAt(doc, graph), node);
    BlendGraph& g = editGraph(doc, graph);
    g.nodes[static_cast<std::size_t>(g.indexOf(node))].name = std::move(name);
    return doc;
}

Document setGraphNodeParams(Document doc, std::size_t graph, GraphNodeId node, GraphNodeParams params)
{
    const BlendGraph& g = graphAt(doc, graph);
    GraphNode changed = nodeAt(g, node);
    if (changed.params.index() != params.index())
        throw EditError(where(g, node) + ": cannot become a " + std::string(kindName(params)) + " node");
    changed.params = std::move(params);
    checkParams(doc, g, changed);
    BlendGraph& edited = editGraph(doc, graph);
    edited.nodes[static_cast<std::size_t>(edited.indexOf(node))] = std::move(changed);
    return doc;
}

Document moveGraphNodes(Document doc, std::size_t graph, const std::vector<GraphNodePosition>& positions)
{
    const BlendGraph& g = graphAt(doc, graph);
    for (const GraphNodePosition& p : positions) {
        nodeAt(g, p.node);
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw EditError(where(g, p.node) + ": position is not finite");
    }
    BlendGraph& edited = editGraph(doc, graph);
    for (const GraphNodePosition& p : positions) {
        GraphNode& n = edited.nodes[static_cast<std::size_t>(edited.indexOf(p.node))];
        n.x = p.x;
        n.y = p.y;
    }
    return doc;
}

namespace {
void checkFrame(const BlendGraph& g, const CommentFrame& frame)
{
    if (const auto problems = frameProblems(frame); !problems.empty())
        throw EditError("graph \"" + g.name + "\", frame " + std::to_string(frame.id) + ": " + problems.front());
}
std::size_t frameIndex(const BlendGraph& g, CommentFrameId frame)
{
    for (std::size_t i = 0; i < g.frames.size(); ++i)
        if (g.frames[i].id == frame) return i;
    throw EditError("graph \"" + g.name + "\": no frame " + std::to_string(frame));
}
}  // namespace

Document addGraphFrame(Document doc, std::size_t graph, CommentFrame frame)
{
    const BlendGraph& g = graphAt(doc, graph);
    if (frame.id == 0) frame.id = g.nextFreeFrameId();
    if (g.findFrame(frame.id)) throw EditError("graph \"" + g.name + "\": frame id " + std::to_string(frame.id) + " is used already");
    checkFrame(g, frame);
    editGraph(doc, graph).frames.push_back(std::move(frame));
    return doc;
}

Document setGraphFrame(Document doc, std::size_t graph, CommentFrame frame)
{
    const BlendGraph& g = graphAt(doc, graph);
    const std::size_t i = frameIndex(g, frame.id);
    checkFrame(g, frame);
    if (g.frames[i] == frame) return doc;  // nothing changes, nothing is copied
    editGraph(doc, graph).frames[i] = std::move(frame);
    return doc;
}

Document removeGraphFrame(Document doc, std::size_t graph, CommentFrameId frame)
{
    const std::size_t i = frameIndex(graphAt(doc, graph), frame);
    BlendGraph& g = editGraph(doc, graph);
    g.frames.erase(g.frames.begin() + static_cast<long>(i));
    return doc;
}

Document connect(Document doc, std::size_t graph, Edge edge)
{
    checkEdge(graphAt(doc, graph), edge);
    BlendGraph& g = editGraph(doc, graph);
    std::erase_if(g.edges, [&](const Edge& e) { return e.toNode == edge.toNode && e.toPort == edge.toPort; });
    g.edges.push_back(edge);
    return doc;
}

Document disconnect(Document doc, std::size_t graph, Edge edge)
{
    const BlendGraph& g = graphAt(doc, graph);
    if (std::find(g.edges.begin(), g.edges.end(), edge) == g.edges.end())
        throw EditError("graph \"" + g.name + "\": no edge from node " + std::to_string(edge.fromNode) + " to node " +
                        std::to_string(edge.toNode) + " input " + std::to_string(edge.toPort));
    std::erase(editGraph(doc, graph).edges, edge);
    return doc;
}

}  // namespace kinema
