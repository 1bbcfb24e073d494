#pragma once
// The data of a blend graph: nodes with parameters and edges, nothing that evaluates them
// (graph/ validates, evaluates, bakes and maps graphs to three.js; docs/BLEND-GRAPHS.md
// has the semantics). It lives in model/ so that a Document holds graphs and graph edits
// are Document -> Document with undo like every other edit.
//
// Ports: every node but Output has one output, port 0. Inputs by kind:
//   Clip: none; Crossfade: 0 "a", 1 "b"; Additive: 0 "base", 1 "layer";
//   Mask: 0 "masked", 1 "rest"; TimeScale: 0 "in"; Output: 0 "in".
// Edges are the one source of truth for connections: {fromNode, fromPort, toNode, toPort}.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "model/curve.h"
#include "model/scene.h"

namespace kinema {

using GraphNodeId = std::uint32_t;  // ids start at 1 and are unique within a graph

// three.js LoopOnce (with clampWhenFinished), LoopRepeat, LoopPingPong; unlimited repetitions.
enum class LoopMode : unsigned char { Once, Repeat, PingPong };

struct TrimRange {
    double start = 0;  // clip seconds
    double end = 0;
    bool operator==(const TrimRange&) const = default;
};

// Plays `clip` from graph time `start` (three.js action.startAt) at `speed` (timeScale).
struct ClipNode {
    std::string clip;
    double start = 0;
    double speed = 1;
    LoopMode loop = LoopMode::Repeat;
    std::optional<TrimRange> trim;  // play only [start, end] of the clip
    bool operator==(const ClipNode&) const = default;
};

enum class CrossfadeMode : unsigned char { Constant, Curve, Timed };

// Weight of input b; a gets 1 - weight. Timed: 0 before `start`, rising linearly to 1 over
// `duration` (three.js a.crossFadeTo(b, duration, warp) at mixer time `start`).
struct CrossfadeNode {
    CrossfadeMode mode = CrossfadeMode::Constant;
    double weight = 0.5;  // Constant
    Curve curve;          // Curve: weight over graph time, clamped to [0, 1]
    double start = 0;     // Timed
    double duration = 1;  // Timed, > 0
    bool warp = false;    // Timed; both inputs must be Clip nodes
    bool operator==(const CrossfadeNode&) const = default;
};

// base + weight * (layer - layer's clips at referenceTime), as AnimationUtils.makeClipAdditive.
struct AdditiveNode {
    double weight = 1;
    double referenceTime = 0;  // clip seconds of each layer clip (makeClipAdditive's frame / fps)
    bool operator==(const AdditiveNode&) const = default;
};

struct MaskEntry {
    NodeId node = kNoNode;
    bool subtree = false;  // the node and all its descendants
    bool operator==(const MaskEntry&) const = default;
};

// Scene nodes in `entries` take the "masked" input, all others the "rest" input.
struct MaskNode {
    std::vector<MaskEntry> entries;
    bool operator==(const MaskNode&) const = default;
};

// Its input sees graph time * scale.
struct TimeScaleNode {
    double scale = 1;
    bool operator==(const TimeScaleNode&) const = default;
};

struct OutputNode {
    bool operator==(const OutputNode&) const = default;
};

using GraphNodeParams = std::variant<ClipNode, CrossfadeNode, AdditiveNode, MaskNode, TimeScaleNode, OutputNode>;

struct GraphNode {
    GraphNodeId id = 0;
    std::string name;  // the user's label; may be empty
    GraphNodeParams params;
    // The node's top-left in the graph editor, in scene units. (0, 0) also means "never
    // placed" (files before positions): the editor lays such nodes out for display.
    double x = 0, y = 0;
    bool operator==(const GraphNode&) const = default;
};

struct Edge {
    GraphNodeId fromNode = 0;
    int fromPort = 0;
    GraphNodeId toNode = 0;
    int toPort = 0;
    bool operator==(const Edge&) const = default;
};

using GraphId = std::uint32_t;  // unique in its document; 0: not assigned (model/ids.h)
using CommentFrameId = std::uint32_t;  // ids start at 1 and are unique within a graph

// A comment frame of the graph editor: a titled, coloured rectangle behind the nodes that
// groups them. It has no part in evaluation. Which nodes it holds is not stored: the
// editor takes the nodes lying wholly inside it when the frame is moved.
struct CommentFrame {
    CommentFrameId id = 0;
    std::string title;
    double x = 0, y = 0;            // top-left, scene units
    double width = 300, height = 200;  // > 0
    std::uint32_t colour = 0x5a7896;   // 0xRRGGBB
    bool operator==(const CommentFrame&) const = default;
};

struct BlendGraph {
    GraphId id = 0;
    std::string name;
    std::vector<GraphNode> nodes;
    std::vector<Edge> edges;
    std::vector<CommentFrame> frames;  // drawn in this order, the first at the back
    bool operator==(const BlendGraph&) const = default;

    // nullptr / -1 when no node has this id.
    const GraphNode* find(GraphNodeId node) const;
    int indexOf(GraphNodeId node) const;
    GraphNodeId nextFreeId() const;
    // The edge into (node, port), or nullptr.
    const Edge* inputEdge(GraphNodeId node, int port) const;
    const CommentFrame* findFrame(CommentFrameId frame) const;
    CommentFrameId nextFreeFrameId() const;
};

// "clip", "crossfade", "additive", "mask", "time-scale", "output".
std::string_view kindName(const GraphNodeParams& params);
// The input port names of a kind, in port order.
std::vector<std::string_view> inputPorts(const GraphNodeParams& params);
bool hasOutput(const GraphNodeParams& params);
// What is wrong with a node's own parameters, each naming the parameter: every number
// finite; weights in [0, 1]; speed and scale >= 0; a timed crossfade's duration > 0; a
// trim range with 0 <= start < end; a clip name given. Whether the clip exists is the
// graph's validation (graph/validate_graph.h).
std::vector<std::string> parameterProblems(const GraphNodeParams& params);
// What is wrong with a frame: a position or size not finite, a width or height not > 0,
// a colour above 0xFFFFFF.
std::vector<std::string> frameProblems(const CommentFrame& frame);
// "node 3 \"fade\" (crossfade)" for messages.
std::string describe(const GraphNode& node);

}  // namespace kinema
