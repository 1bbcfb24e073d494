#pragma once
// Blend-graph edits, Document -> Document like model/edits.h (same EditError, same
// all-or-nothing rule): only the graph edited is copied. They keep a graph's structure
// sound (unique node ids, edges between existing ports, one edge per input, no cycle,
// parameters in range, clips that exist); what a graph may still lack (an output, an
// input left unconnected) is graph/validate_graph.h's to report.
#include <cstddef>
#include <string>
#include <vector>

#include "model/blend_graph.h"
#include "model/document.h"

namespace kinema {

const BlendGraph& graphAt(const Document& doc, std::size_t graph);

// Graph names are unique and not empty.
Document addGraph(Document doc, BlendGraph graph);
Document removeGraph(Document doc, std::size_t graph);
Document renameGraph(Document doc, std::size_t graph, std::string name);

// A node with id 0 gets the graph's next free id (graph.nodes.back().id afterwards).
Document addGraphNode(Document doc, std::size_t graph, GraphNode node);
// Also removes the node's edges.
Document removeGraphNode(Document doc, std::size_t graph, GraphNodeId node);
Document renameGraphNode(Document doc, std::size_t graph, GraphNodeId node, std::string name);
// The new parameters must be of the node's kind (its ports stay the same).
Document setGraphNodeParams(Document doc, std::size_t graph, GraphNodeId node, GraphNodeParams params);

struct GraphNodePosition {
    GraphNodeId node = 0;
    double x = 0, y = 0;
};
// Sets each listed node's editor position; all finite, all nodes existing.
Document moveGraphNodes(Document doc, std::size_t graph, const std::vector<GraphNodePosition>& positions);

// Comment frames. A frame with id 0 gets the graph's next free frame id
// (graph.frames.back().id afterwards); setGraphFrame replaces the frame of the same id
// (moved, resized, renamed, recoloured). Moving the nodes a frame holds is the caller's
// moveGraphNodes, pushed with it as one step.
Document addGraphFrame(Document doc, std::size_t graph, CommentFrame frame);
Document setGraphFrame(Document doc, std::size_t graph, CommentFrame frame);
Document removeGraphFrame(Document doc, std::size_t graph, CommentFrameId frame);

// An edge into an input that already has one replaces it.
Document connect(Document doc, std::size_t graph, Edge edge);
Document disconnect(Document doc, std::size_t graph, Edge edge);

}  // namespace kinema
