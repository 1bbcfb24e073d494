#pragma once
// What the graph editor draws over a graph's data, all of it computed by graph/:
//   - validation problems, located on their node and port (graph/validate_graph.h);
//   - per node, whether three.js plays it live from the recipe or the graph must be baked,
//     with the recipe's reason (graph/recipe.h);
//   - the live trace at the playhead: weight on each edge and node, each Clip node's clip
//     time, each timed crossfade's progress (graph/trace.h).
// A graph with problems has no evaluator, hence no three.js status and no trace. Plain
// C++ (no Qt): the view asks it, the items read it while painting.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "graph/evaluate_graph.h"
#include "graph/trace.h"
#include "graph/validate_graph.h"

namespace kinema::editor {

class GraphOverlay {
public:
    enum class Three { Unknown, Live, BakeNode, BakeGraph };

    GraphOverlay();
    ~GraphOverlay();

    // After the document or the current graph changed (index -1: none).
    void setGraph(const Document& doc, int graphIndex);
    // After the time changed: the trace at graph time t.
    void setTime(double t);

    const std::vector<GraphProblem>& problems() const { return problems_; }
    // The problems on a node (port -1: on the node as a whole; any port: `anyPort`).
    std::vector<std::string> problemsOn(GraphNodeId node, int port, bool anyPort = false) const;
    bool hasProblem(GraphNodeId node) const { return !problemsOn(node, -1, true).empty(); }

    // Unknown when the graph has problems or the node is not reached from the output.
    Three threeStatus(GraphNodeId node) const;
    // The recipe's reasons naming the node; for BakeGraph, the graph's reasons.
    std::vector<std::string> threeReasons(GraphNodeId node) const;

    const GraphEvaluator* evaluator() const { return evaluator_.get(); }
    const std::optional<GraphTrace>& trace() const { return trace_; }
    std::optional<double> edgeWeight(const Edge& edge) const;
    std::optional<double> nodeWeight(GraphNodeId node) const;
    const ClipTrace* clip(GraphNodeId node) const;
    std::optional<double> fadeProgress(GraphNodeId node) const;

private:
    int nodeIndex(GraphNodeId node) const;

    std::vector<GraphProblem> problems_;
    std::unique_ptr<GraphEvaluator> evaluator_;
    std::vector<std::string> bakeReasons_;
    std::vector<GraphNodeId> bakeReasonNodes_;
    std::vector<char> reached_;  // by node index: some path passes it
    std::optional<GraphTrace> trace_;
    double time_ = 0;
};

}  // namespace kinema::editor
