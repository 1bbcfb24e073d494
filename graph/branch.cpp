#include "graph/branch.h"

#include <set>
#include <string>
#include <vector>

#include "graph/validate_graph.h"

namespace kinema {

BlendGraph branchGraph(const BlendGraph& graph, GraphNodeId node)
{
    const GraphNode* watched = graph.find(node);
    if (!watched) throw GraphError("graph \"" + graph.name + "\": no node " + std::to_string(node) + " to watch");
    if (std::holds_alternative<OutputNode>(watched->params)) return graph;
    std::set<GraphNodeId> upstream;
    std::vector<GraphNodeId> stack{node};
    while (!stack.empty()) {
        const GraphNodeId n = stack.back();
        stack.pop_back();
        if (!upstream.insert(n).second) continue;  // seen (a cycle is validateGraph's to report)
        for (const Edge& e : graph.edges)
            if (e.toNode == n) stack.push_back(e.fromNode);
    }
    BlendGraph branch;
    branch.id = graph.id;
    branch.name = graph.name;
    for (const GraphNode& n : graph.nodes)
        if (upstream.count(n.id)) branch.nodes.push_back(n);
    for (const Edge& e : graph.edges)
        if (upstream.count(e.toNode)) branch.edges.push_back(e);
    GraphNode output;
    output.id = graph.nextFreeId();
    output.name = "watch";
    output.params = OutputNode{};
    branch.nodes.push_back(output);
    branch.edges.push_back({node, 0, output.id, 0});
    return branch;
}

}  // namespace kinema
