#pragma once
// A branch of a blend graph as a graph of its own, for watching (soloing) one node in the
// editor: evaluating branchGraph(g, n) gives node n's output, what n passes downstream,
// with the same evaluator as the whole graph (graph/evaluate_graph.h), so a watched node
// shows exactly what flows out of it. Its timing is the branch's own: a crossfade further
// down does not weigh it, and a TimeScale further down does not scale its time.
#include "model/blend_graph.h"

namespace kinema {

// Node `node` and every node upstream of it (what feeds it, transitively), the edges among
// them and a new Output fed by `node`; frames are left out. The Output node itself gives
// the graph unchanged. Throws GraphError (graph/validate_graph.h) when the graph has no
// such node. Whether the branch can be evaluated is validateGraph's, as for any graph:
// problems elsewhere in the graph do not stop a sound branch from playing.
BlendGraph branchGraph(const BlendGraph& graph, GraphNodeId node);

}  // namespace kinema
