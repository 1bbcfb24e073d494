#pragma once
// validateGraph() lists everything that stops a blend graph from being evaluated, each
// naming the graph, the node and, where it applies, the port. The rules:
// - exactly one Output node;
// - node ids non-zero and unique;
// - every edge goes from an existing node's output (port 0) to an existing input port,
//   and no input has two edges;
// - no cycles;
// - every input of every node is connected;
// - every Clip node names a clip of the document; every Mask entry a scene node;
// - parameters in range (model/blend_graph.h parameterProblems: weights in [0, 1], ...);
// - a warped timed Crossfade has Clip nodes on both inputs (three.js warps two actions).
#include <stdexcept>
#include <vector>

#include "model/blend_graph.h"
#include "model/document.h"
#include "model/validate.h"

namespace kinema {

std::vector<Problem> validateGraph(const BlendGraph& graph, const Document& doc);

// The same problems, each with the node it is on (0: the graph, or an edge naming a node
// that does not exist) and the input port (-1: the node as a whole), for the graph editor.
struct GraphProblem {
    Problem problem;
    GraphNodeId node = 0;
    int port = -1;
};
std::vector<GraphProblem> locateGraphProblems(const BlendGraph& graph, const Document& doc);

struct GraphError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Throws GraphError with every problem, one per line.
void requireValidGraph(const BlendGraph& graph, const Document& doc);

}  // namespace kinema
