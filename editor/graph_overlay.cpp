#include "editor/graph_overlay.h"

#include <algorithm>

#include "graph/recipe.h"

namespace kinema::editor {

GraphOverlay::GraphOverlay() = default;
GraphOverlay::~GraphOverlay() = default;

void GraphOverlay::setGraph(const Document& doc, int graphIndex)
{
    problems_.clear();
    evaluator_.reset();
    bakeReasons_.clear();
    bakeReasonNodes_.clear();
    reached_.clear();
    trace_.reset();
    if (graphIndex < 0) return;
    const BlendGraph& graph = *doc.graphs[static_cast<std::size_t>(graphIndex)];
    problems_ = locateGraphProblems(graph, doc);
    if (!problems_.empty()) return;
    try {
        evaluator_ = std::make_unique<GraphEvaluator>(doc, graph);
    } catch (const GraphError&) {
        return;  // validated above; kept for safety: no overlay rather than a crash
    }
    const ThreeRecipe recipe = threeRecipe(*evaluator_);
    bakeReasons_ = recipe.bakeReasons;
    bakeReasonNodes_ = recipe.bakeReasonNodes;
    reached_.assign(graph.nodes.size(), 0);
    for (const GraphPath& p : evaluator_->paths()) {
        reached_[p.clipNode] = 1;
        for (const std::size_t e : p.edges) {
            reached_[static_cast<std::size_t>(graph.indexOf(graph.edges[e].fromNode))] = 1;
            reached_[static_cast<std::size_t>(graph.indexOf(graph.edges[e].toNode))] = 1;
        }
    }
    setTime(time_);
}

void GraphOverlay::setTime(double t)
{
    time_ = t;
    if (evaluator_) trace_ = traceGraph(*evaluator_, t);
}

std::vector<std::string> GraphOverlay::problemsOn(GraphNodeId node, int port, bool anyPort) const
{
    std::vector<std::string> out;
    for (const GraphProblem& p : problems_)
        if (p.node == node && (anyPort || p.port == port)) out.push_back(p.problem.what);
    return out;
}

int GraphOverlay::nodeIndex(GraphNodeId node) const { return evaluator_ ? evaluator_->graph().indexOf(node) : -1; }

GraphOverlay::Three GraphOverlay::threeStatus(GraphNodeId node) const
{
    const int i = nodeIndex(node);
    if (i < 0 || !reached_[static_cast<std::size_t>(i)]) return Three::Unknown;
    if (std::find(bakeReasonNodes_.begin(), bakeReasonNodes_.end(), node) != bakeReasonNodes_.end()) return Three::BakeNode;
    return bakeReasons_.empty() ? Three::Live : Three::BakeGraph;
}

std::vector<std::string> GraphOverlay::threeReasons(GraphNodeId node) const
{
    std::vector<std::string> own;
    for (std::size_t k = 0; k < bakeReasons_.size(); ++k)
        if (bakeReasonNodes_[k] == node) own.push_back(bakeReasons_[k]);
    return own.empty() ? bakeReasons_ : own;
}

std::optional<double> GraphOverlay::edgeWeight(const Edge& edge) const
{
    if (!trace_) return std::nullopt;
    const auto& edges = evaluator_->graph().edges;
    const auto it = std::find(edges.begin(), edges.end(), edge);
    if (it == edges.end()) return std::nullopt;
    return trace_->edgeWeight[static_cast<std::size_t>(it - edges.begin())];
}

std::optional<double> GraphOverlay::nodeWeight(GraphNodeId node) const
{
    const int i = nodeIndex(node);
    if (!trace_ || i < 0) return std::nullopt;
    return trace_->nodeWeight[static_cast<std::size_t>(i)];
}

const ClipTrace* GraphOverlay::clip(GraphNodeId node) const
{
    const int i = nodeIndex(node);
    if (!trace_ || i < 0) return nullptr;
    const auto& c = trace_->clip[static_cast<std::size_t>(i)];
    return c ? &*c : nullptr;
}

std::optional<double> GraphOverlay::fadeProgress(GraphNodeId node) const
{
    const int i = nodeIndex(node);
    if (!trace_ || i < 0) return std::nullopt;
    return trace_->fadeProgress[static_cast<std::size_t>(i)];
}

}  // namespace kinema::editor
