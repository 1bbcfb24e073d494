#pragma once
// What flows through a blend graph at one time, for the graph editor's live overlay: the
// weight on every edge and node, each Clip node's clip time and each timed crossfade's
// progress. Every figure is the evaluator's own (GraphEvaluator::pathWeight, pathClipTime,
// factorWeight), summed over the paths (three.js actions) that pass there, so the overlay
// shows what evaluate() mixes, not a second computation.
#include <cstddef>
#include <optional>
#include <vector>

#include "graph/evaluate_graph.h"

namespace kinema {

struct ClipTrace {
    double time = 0;      // clip seconds played by the heaviest path through the node
    double duration = 0;  // the span it plays in (trimmed length or three.js duration)
    double weight = 0;    // that path's weight
};

struct GraphTrace {
    double time = 0;
    // By index in the graph's edges: the summed weight of the paths through the edge. An
    // edge no path uses (a loose branch) carries 0.
    std::vector<double> edgeWeight;
    // By index in the graph's nodes: the summed weight of the paths through the node
    // (the Output: of all paths). 0 for nodes no path reaches.
    std::vector<double> nodeWeight;
    // By node index: Clip nodes some path reaches.
    std::vector<std::optional<ClipTrace>> clip;
    // By node index: timed crossfades some path reaches, the weight of input b in [0, 1]
    // (0 before the fade starts, 1 after it ends).
    std::vector<std::optional<double>> fadeProgress;
};

GraphTrace traceGraph(const GraphEvaluator& graph, double t);

}  // namespace kinema
