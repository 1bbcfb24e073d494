#include "graph/validate_graph.h"

#include <algorithm>
#include <set>

namespace kinema {

namespace {

std::string at(const BlendGraph& g) { return "graph \"" + g.name + "\""; }
std::string at(const BlendGraph& g, const GraphNode& n) { return at(g) + ", " + describe(n); }
std::string at(const BlendGraph& g, const GraphNode& n, int port)
{
    const auto ports = inputPorts(n.params);
    const std::string name = port >= 0 && static_cast<std::size_t>(port) < ports.size()
                                     ? "\"" + std::string(ports[static_cast<std::size_t>(port)]) + "\""
                                     : std::to_string(port);
    return at(g, n) + ", input " + name;
}

// Depth-first search for a cycle through inputs; returns a node on it, or nullptr.
const GraphNode* findCycle(const BlendGraph& g)
{
    enum State : char { Unseen, Active, Done };
    std::vector<State> state(g.nodes.size(), Unseen);
    const GraphNode* found = nullptr;
    auto visit = [&](auto& self, std::size_t i) -> void {
        if (found) return;
        state[i] = Active;
        for (const Edge& e : g.edges) {
            if (e.toNode != g.nodes[i].id) continue;
            const int from = g.indexOf(e.fromNode);
            if (from < 0) continue;
            const auto f = static_cast<std::size_t>(from);
            if (state[f] == Active) {
                found = &g.nodes[f];
                return;
            }
            if (state[f] == Unseen) self(self, f);
            if (found) return;
        }
        state[i] = Done;
    };
    for (std::size_t i = 0; i < g.nodes.size() && !found; ++i)
        if (state[i] == Unseen) visit(visit, i);
    return found;
}

}  // namespace

std::vector<GraphProblem> locateGraphProblems(const BlendGraph& g, const Document& doc)
{
    std::vector<GraphProblem> out;
    std::set<GraphNodeId> ids;
    std::vector<const GraphNode*> outputs;
    for (const GraphNode& n : g.nodes) {
        if (n.id == 0) out.push_back({{at(g, n), "node ids start at 1"}, n.id, -1});
        if (!ids.insert(n.id).second) out.push_back({{at(g, n), "id " + std::to_string(n.id) + " is used twice"}, n.id, -1});
        if (std::holds_alternative<OutputNode>(n.params)) outputs.push_back(&n);
        for (const std::string& p : parameterProblems(n.params)) out.push_back({{at(g, n), p}, n.id, -1});
        if (const auto* clip = std::get_if<ClipNode>(&n.params); clip && !clip->clip.empty() && doc.clipIndex(clip->clip) < 0)
            out.push_back({{at(g, n), "no clip named \"" + clip->clip + "\""}, n.id, -1});
        if (const auto* mask = std::get_if<MaskNode>(&n.params))
            for (const MaskEntry& e : mask->entries)
                if (doc.scene->indexOf(e.node) < 0) out.push_back({{at(g, n), "no scene node with id " + std::to_string(e.node)}, n.id, -1});
    }
    if (outputs.empty()) out.push_back({{at(g), "no output node"}, 0, -1});
    for (std::size_t i = 1; i < outputs.size(); ++i)
        out.push_back({{at(g, *outputs[i]), "a second output node (a graph has exactly one)"}, outputs[i]->id, -1});

    for (std::size_t i = 0; i < g.edges.size(); ++i) {
        const Edge& e = g.edges[i];
        const std::string edge = at(g) + ", edge " + std::to_string(i);
        const GraphNode* from = g.find(e.fromNode);
        const GraphNode* to = g.find(e.toNode);
        if (!from) out.push_back({{edge, "no node " + std::to_string(e.fromNode) + " to come from"}, 0, -1});
        if (!to) out.push_back({{edge, "no node " + std::to_string(e.toNode) + " to go to"}, 0, -1});
        if (!from || !to) continue;
        if (!hasOutput(from->params) || e.fromPort != 0)
            out.push_back({{at(g, *from), "no output port " + std::to_string(e.fromPort)}, from->id, -1});
        const auto ports = inputPorts(to->params);
        if (e.toPort < 0 || static_cast<std::size_t>(e.toPort) >= ports.size()) {
            out.push_back({{at(g, *to), "no input port " + std::to_string(e.toPort)}, to->id, -1});
            continue;
        }
        for (std::size_t j = 0; j < i; ++j)
            if (g.edges[j].toNode == e.toNode && g.edges[j].toPort == e.toPort)
                out.push_back({{at(g, *to, e.toPort), "connected twice (edges " + std::to_string(j) + " and " + std::to_string(i) + ")"}, to->id, e.toPort});
    }
    if (const GraphNode* n = findCycle(g)) out.push_back({{at(g, *n), "is on a cycle"}, n->id, -1});

    for (const GraphNode& n : g.nodes) {
        const auto ports = inputPorts(n.params);
        for (std::size_t p = 0; p < ports.size(); ++p)
            if (!g.inputEdge(n.id, static_cast<int>(p))) out.push_back({{at(g, n, static_cast<int>(p)), "not connected"}, n.id, static_cast<int>(p)});
        const auto* fade = std::get_if<CrossfadeNode>(&n.params);
        if (fade && fade->mode == CrossfadeMode::Timed && fade->warp)
            for (int p = 0; p < 2; ++p)
                if (const Edge* e = g.inputEdge(n.id, p); e && g.find(e->fromNode) &&
                                                          !std::holds_alternative<ClipNode>(g.find(e->fromNode)->params))
                    out.push_back({{at(g, n, p), "a warped crossfade needs a Clip node here (three.js warps two actions)"}, n.id, p});
    }
    return out;
}

std::vector<Problem> validateGraph(const BlendGraph& graph, const Document& doc)
{
    std::vector<Problem> out;
    for (GraphProblem& p : locateGraphProblems(graph, doc)) out.push_back(std::move(p.problem));
    return out;
}

void requireValidGraph(const BlendGraph& graph, const Document& doc)
{
    const auto problems = validateGraph(graph, doc);
    if (problems.empty()) return;
    std::string text;
    for (const Problem& p : problems) text += (text.empty() ? "" : "\n") + p.where + ": " + p.what;
    throw GraphError(text);
}

}  // namespace kinema
