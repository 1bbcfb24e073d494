#include "graph/trace.h"

namespace kinema {

GraphTrace traceGraph(const GraphEvaluator& graph, double t)
{
    const BlendGraph& g = graph.graph();
    GraphTrace out;
    out.time = t;
    out.edgeWeight.assign(g.edges.size(), 0.0);
    out.nodeWeight.assign(g.nodes.size(), 0.0);
    out.clip.assign(g.nodes.size(), std::nullopt);
    out.fadeProgress.assign(g.nodes.size(), std::nullopt);
    for (const GraphPath& p : graph.paths()) {
        const double w = graph.pathWeight(p, t);
        for (std::size_t k = 0; k < p.edges.size(); ++k) {
            const Edge& e = g.edges[p.edges[k]];
            out.edgeWeight[p.edges[k]] += w;
            out.nodeWeight[static_cast<std::size_t>(g.indexOf(e.fromNode))] += w;
            if (k == 0) out.nodeWeight[static_cast<std::size_t>(g.indexOf(e.toNode))] += w;  // the Output
        }
        auto& clip = out.clip[p.clipNode];
        if (!clip || w > clip->weight) clip = ClipTrace{graph.pathClipTime(p, t), p.duration, w};
        for (const PathFactor& f : p.factors) {
            const auto* fade = std::get_if<CrossfadeNode>(&g.nodes[f.node].params);
            if (!fade || fade->mode != CrossfadeMode::Timed || out.fadeProgress[f.node]) continue;
            out.fadeProgress[f.node] = graph.factorWeight({PathFactor::CrossfadeB, f.node, f.timeScale}, t);
        }
    }
    return out;
}

}  // namespace kinema
