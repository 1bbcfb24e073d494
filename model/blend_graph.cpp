#include "model/blend_graph.h"

#include <algorithm>
#include <cmath>

namespace kinema {

const GraphNode* BlendGraph::find(GraphNodeId node) const
{
    const int i = indexOf(node);
    return i < 0 ? nullptr : &nodes[static_cast<std::size_t>(i)];
}

int BlendGraph::indexOf(GraphNodeId node) const
{
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].id == node) return static_cast<int>(i);
    return -1;
}

GraphNodeId BlendGraph::nextFreeId() const
{
    GraphNodeId next = 1;
    for (const GraphNode& n : nodes) next = std::max(next, n.id + 1);
    return next;
}

const Edge* BlendGraph::inputEdge(GraphNodeId node, int port) const
{
    for (const Edge& e : edges)
        if (e.toNode == node && e.toPort == port) return &e;
    return nullptr;
}

const CommentFrame* BlendGraph::findFrame(CommentFrameId frame) const
{
    for (const CommentFrame& f : frames)
        if (f.id == frame) return &f;
    return nullptr;
}

CommentFrameId BlendGraph::nextFreeFrameId() const
{
    CommentFrameId next = 1;
    for (const CommentFrame& f : frames) next = std::max(next, f.id + 1);
    return next;
}

std::vector<std::string> frameProblems(const CommentFrame& frame)
{
    std::vector<std::string> out;
    if (!std::isfinite(frame.x) || !std::isfinite(frame.y)) out.push_back("position is not finite");
    if (!std::isfinite(frame.width) || !std::isfinite(frame.height)) out.push_back("size is not finite");
    else if (!(frame.width > 0) || !(frame.height > 0)) out.push_back("width and height must be positive");
    if (frame.colour > 0xFFFFFFu) out.push_back("colour is not 0xRRGGBB");
    return out;
}

namespace {
struct KindNames {
    std::string_view operator()(const ClipNode&) const { return "clip"; }
    std::string_view operator()(const CrossfadeNode&) const { return "crossfade"; }
    std::string_view operator()(const AdditiveNode&) const { return "additive"; }
    std::string_view operator()(const MaskNode&) const { return "mask"; }
    std::string_view operator()(const TimeScaleNode&) const { return "time-scale"; }
    std::string_view operator()(const OutputNode&) const { return "output"; }
};
struct PortNames {
    std::vector<std::string_view> operator()(const ClipNode&) const { return {}; }
    std::vector<std::string_view> operator()(const CrossfadeNode&) const { return {"a", "b"}; }
    std::vector<std::string_view> operator()(const AdditiveNode&) const { return {"base", "layer"}; }
    std::vector<std::string_view> operator()(const MaskNode&) const { return {"masked", "rest"}; }
    std::vector<std::string_view> operator()(const TimeScaleNode&) const { return {"in"}; }
    std::vector<std::string_view> operator()(const OutputNode&) const { return {"in"}; }
};
}  // namespace

std::string_view kindName(const GraphNodeParams& params) { return std::visit(KindNames{}, params); }
std::vector<std::string_view> inputPorts(const GraphNodeParams& params) { return std::visit(PortNames{}, params); }
bool hasOutput(const GraphNodeParams& params) { return !std::holds_alternative<OutputNode>(params); }

namespace {
struct ParameterChecks {
    std::vector<std::string>& out;
    void finite(double v, const char* what)
    {
        if (!std::isfinite(v)) out.push_back(std::string(what) + " is not a finite number");
    }
    void unit(double v, const char* what)
    {
        finite(v, what);
        if (std::isfinite(v) && (v < 0 || v > 1)) out.push_back(std::string(what) + " " + std::to_string(v) + " is not in [0, 1]");
    }
    void nonNegative(double v, const char* what)
    {
        finite(v, what);
        if (std::isfinite(v) && v < 0) out.push_back(std::string(what) + " " + std::to_string(v) + " is negative");
    }
    void operator()(const ClipNode& n)
    {
        if (n.clip.empty()) out.push_back("clip: no clip named");
        finite(n.start, "start");
        nonNegative(n.speed, "speed");
        if (n.trim) {
            nonNegative(n.trim->start, "trim start");
            finite(n.trim->end, "trim end");
            if (!(n.trim->start < n.trim->end)) out.push_back("trim: start is not before end");
        }
    }
    void operator()(const CrossfadeNode& n)
    {
        switch (n.mode) {
        case CrossfadeMode::Constant: unit(n.weight, "weight"); break;
        case CrossfadeMode::Curve:
            if (n.curve.keys.empty()) out.push_back("weight curve has no keys");
            for (const Key& k : n.curve.keys) {
                finite(k.time, "weight curve key time");
                unit(k.value, "weight curve key value");
            }
            break;
        case CrossfadeMode::Timed:
            finite(n.start, "start");
            finite(n.duration, "duration");
            if (std::isfinite(n.duration) && !(n.duration > 0)) out.push_back("duration is not positive");
            break;
        }
    }
    void operator()(const AdditiveNode& n)
    {
        unit(n.weight, "weight");
        finite(n.referenceTime, "reference time");
    }
    void operator()(const MaskNode& n)
    {
        if (n.entries.empty()) out.push_back("mask selects no node");
    }
    void operator()(const TimeScaleNode& n) { nonNegative(n.scale, "scale"); }
    void operator()(const OutputNode&) {}
};
}  // namespace

std::vector<std::string> parameterProblems(const GraphNodeParams& params)
{
    std::vector<std::string> out;
    std::visit(ParameterChecks{out}, params);
    return out;
}

std::string describe(const GraphNode& node)
{
    std::string text = "node " + std::to_string(node.id);
    if (!node.name.empty()) text += " \"" + node.name + "\"";
    return text + " (" + std::string(kindName(node.params)) + ")";
}

}  // namespace kinema
