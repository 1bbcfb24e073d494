#include "graph/evaluate_graph.h"

#include <algorithm>
#include <cmath>

#include "graph/validate_graph.h"

namespace kinema {

namespace {

double f32(double v) { return static_cast<double>(static_cast<float>(v)); }

std::size_t inputIndex(const BlendGraph& g, std::size_t node, int port)
{
    const Edge* e = g.inputEdge(g.nodes[node].id, port);
    return static_cast<std::size_t>(g.indexOf(e->fromNode));  // validated: present
}

glm::dvec3 vec3At(const double* v) { return {v[0], v[1], v[2]}; }
Quat quatAt(const double* v) { return {v[0], v[1], v[2], v[3]}; }

// Scene indices selected by a mask: each entry's node, and with `subtree` its descendants.
std::vector<char> maskSet(const Scene& scene, const MaskNode& mask)
{
    std::vector<char> in(scene.nodes.size(), 0);
    const NodeLookup lookup(scene);
    for (const MaskEntry& e : mask.entries) {
        const int i = lookup.indexOf(e.node);
        if (i >= 0) in[static_cast<std::size_t>(i)] = 1;
    }
    for (const MaskEntry& e : mask.entries) {
        if (!e.subtree) continue;
        // A node is in the sub-tree if walking up its parents reaches e.node.
        for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
            NodeId p = scene.nodes[i].parent;
            for (std::size_t guard = 0; p != kNoNode && guard <= scene.nodes.size(); ++guard) {
                if (p == e.node) {
                    in[i] = 1;
                    break;
                }
                const int pi = lookup.indexOf(p);
                p = pi < 0 ? kNoNode : scene.nodes[static_cast<std::size_t>(pi)].parent;
            }
        }
    }
    return in;
}

void restrict(std::vector<char>& mask, const std::vector<char>& by, bool keepSelected)
{
    if (mask.empty()) mask.assign(by.size(), 1);
    for (std::size_t i = 0; i < mask.size(); ++i)
        if ((by[i] != 0) != keepSelected) mask[i] = 0;
}

// ∫_lo^hi of a rate that is `base` outside [w0, w1] and ramps linearly from a to b inside.
double integrateRate(double lo, double hi, double base, double w0, double w1, double a, double b)
{
    if (hi <= lo) return 0;
    double total = 0;
    const double before = std::min(hi, w0) - lo;
    if (before > 0) total += base * before;
    const double after = hi - std::max(lo, w1);
    if (after > 0) total += base * after;
    const double x0 = std::max(lo, w0), x1 = std::min(hi, w1);
    if (x1 > x0) {
        const auto ramp = [&](double x) { return a + (b - a) * (x - w0) / (w1 - w0); };
        total += 0.5 * (ramp(x0) + ramp(x1)) * (x1 - x0);
    }
    return total;
}

}  // namespace

double playDuration(const Clip& clip) { return std::max(clip.duration, lastKeyTime(clip)); }

GraphEvaluator::GraphEvaluator(const Document& doc, const BlendGraph& graph, GraphEvaluatorOptions options)
    : doc_(doc), graph_(graph)
{
    requireValidGraph(graph_, doc_);
    rest_ = restPose(*doc_.scene);
    for (std::size_t i = 0; i < graph_.nodes.size(); ++i)
        if (std::holds_alternative<OutputNode>(graph_.nodes[i].params)) {
            GraphPath root;
            const std::size_t from = follow(root, i, 0);
            buildPaths(from, std::move(root));
        }
    std::vector<char> on(rest_.nodes.size(), 0);
    for (const GraphPath& p : paths_)
        for (const MixOp& op : p.ops) on[op.node] = 1;
    for (std::size_t i = 0; i < on.size(); ++i)
        if (on[i]) touched_.push_back(static_cast<std::uint32_t>(i));
    fused_ = options.fuse && pathsAligned();
    if (fused_) layOutFused();
}

std::size_t GraphEvaluator::follow(GraphPath& path, std::size_t node, int port) const
{
    const Edge* e = graph_.inputEdge(graph_.nodes[node].id, port);
    path.edges.push_back(static_cast<std::size_t>(e - graph_.edges.data()));  // validated: present
    return static_cast<std::size_t>(graph_.indexOf(e->fromNode));
}

const PlaybackClip& GraphEvaluator::playbackOf(std::size_t clip)
{
    auto it = playback_.find(clip);
    if (it == playback_.end()) it = playback_.emplace(clip, PlaybackClip(*doc_.scene, *doc_.clips[clip])).first;
    return it->second;
}

void GraphEvaluator::buildPaths(std::size_t node, GraphPath context)
{
    const GraphNodeParams& params = graph_.nodes[node].params;
    const long warpAbove = context.warpNode;
    context.warpNode = -1;  // a warp applies only to the Clip node right below it
    if (const auto* ts = std::get_if<TimeScaleNode>(&params)) {
        context.timeScale *= ts->scale;
        const std::size_t from = follow(context, node, 0);
        buildPaths(from, std::move(context));
    } else if (const auto* fade = std::get_if<CrossfadeNode>(&params)) {
        const bool warp = fade->mode == CrossfadeMode::Timed && fade->warp;
        for (int side = 0; side < 2; ++side) {
            GraphPath c = context;
            c.factors.push_back({side == 0 ? PathFactor::CrossfadeA : PathFactor::CrossfadeB, node, context.timeScale});
            if (warp) {
                c.warpNode = static_cast<long>(node);
                c.incoming = side == 1;
                const auto& other = std::get<ClipNode>(graph_.nodes[inputIndex(graph_, node, 1 - side)].params);
                const Clip& otherClip = *doc_.clips[static_cast<std::size_t>(doc_.clipIndex(other.clip))];
                c.otherDuration = other.trim ? other.trim->end - other.trim->start : playDuration(otherClip);
            }
            const std::size_t from = follow(c, node, side);
            buildPaths(from, std::move(c));
        }
    } else if (const auto* add = std::get_if<AdditiveNode>(&params)) {
        GraphPath base = context;
        const std::size_t baseFrom = follow(base, node, 0);
        buildPaths(baseFrom, std::move(base));
        GraphPath c = std::move(context);
        c.factors.push_back({PathFactor::Additive, node, c.timeScale});
        if (!c.additive) {
            c.additive = true;
            c.referenceTime = add->referenceTime;
        }
        const std::size_t layerFrom = follow(c, node, 1);
        buildPaths(layerFrom, std::move(c));
    } else if (const auto* mask = std::get_if<MaskNode>(&params)) {
        const std::vector<char> set = maskSet(*doc_.scene, *mask);
        GraphPath masked = context;
        restrict(masked.mask, set, true);
        const std::size_t maskedFrom = follow(masked, node, 0);
        buildPaths(maskedFrom, std::move(masked));
        restrict(context.mask, set, false);
        const std::size_t restFrom = follow(context, node, 1);
        buildPaths(restFrom, std::move(context));
    } else if (const auto* clipNode = std::get_if<ClipNode>(&params)) {
        GraphPath p = std::move(context);
        p.warpNode = warpAbove;
        p.clipNode = node;
        p.clip = static_cast<std::size_t>(doc_.clipIndex(clipNode->clip));
        const Clip& clip = *doc_.clips[p.clip];
        p.duration = clipNode->trim ? clipNode->trim->end - clipNode->trim->start : playDuration(clip);
        p.trimStart = clipNode->trim ? clipNode->trim->start : 0.0;
        p.binding = bindClip(*doc_.scene, clip);
        p.playback = playbackOf(p.clip);
        if (p.additive) {
            // makeClipAdditive: the reference is each track's value at the reference time
            // (its end keys outside them), for the rest pose where a curve has no keys.
            PlaybackContext reference;
            const double* v = samplePlayback(p.playback, p.referenceTime, reference);
            for (const PlaybackTrack& track : p.playback.tracks()) {
                const double* x = v + track.offset;
                const bool vector = track.kind == TrackKind::Translation || track.kind == TrackKind::Scale;
                const bool rotation = track.kind == TrackKind::QuatRotation || track.kind == TrackKind::EulerRotation;
                p.refVec.push_back(vector ? vec3At(x) : glm::dvec3(0.0));
                p.refQuatInverse.push_back(rotation ? conjugate(normalize(quatAt(x))) : Quat{});
                // Weights and a property: one reference per value.
                p.refScalars.emplace_back(vector || rotation ? x + track.size : x, x + track.size);
            }
        }
        for (std::size_t k = 0; k < p.playback.tracks().size(); ++k) {
            const PlaybackTrack& track = p.playback.tracks()[k];
            if (track.node < 0 || track.size == 0) continue;
            const auto i = static_cast<std::size_t>(track.node);
            if (!p.mask.empty() && !p.mask[i]) continue;
            MixOp op;
            switch (track.kind) {
            case TrackKind::Translation: op.kind = MixOp::Translation; break;
            case TrackKind::Scale: op.kind = MixOp::Scale; break;
            case TrackKind::EulerRotation:
            case TrackKind::QuatRotation: op.kind = MixOp::Rotation; break;
            case TrackKind::Weights: op.kind = MixOp::Weights; break;
            case TrackKind::Property: op.kind = MixOp::Property; break;
            }
            op.node = static_cast<std::uint32_t>(i);
            op.offset = track.offset;
            op.size = track.size;
            op.track = static_cast<std::uint32_t>(k);
            p.ops.push_back(op);
        }
        // Grouped by kind, so that mixing runs one loop per kind without a switch; each
        // op has its own property, so the order between kinds changes no sum.
        std::stable_sort(p.ops.begin(), p.ops.end(), [](const MixOp& a, const MixOp& b) { return a.kind < b.kind; });
        for (const MixOp& op : p.ops)
            for (int k = op.kind; k < 5; ++k) ++p.kindEnd[k];
        // The fused pass's view of the ops (graph/evaluate_fused.cpp): offsets, targets and
        // additive references by op, side by side.
        for (std::uint32_t j = 0; j < p.kindEnd[MixOp::Rotation]; ++j) {
            const MixOp& op = p.ops[j];
            const bool rotation = op.kind == MixOp::Rotation;
            (rotation ? p.rotationOffsets : p.vectorOffsets).push_back(op.offset);
            if (rotation) p.rotationNodes.push_back(op.node);
            if (!rotation) p.vectorTargets.push_back(2 * op.node + (op.kind == MixOp::Scale ? 1 : 0));
            if (p.additive && rotation) p.refRotationOps.push_back(p.refQuatInverse[op.track]);
        }
        paths_.push_back(std::move(p));
    }
}

double GraphEvaluator::pathWeight(const GraphPath& p, double t) const
{
    double w = 1;
    for (const PathFactor& f : p.factors) {
        w *= factorWeight(f, t);
        if (w == 0) return 0;
    }
    return w;
}

double GraphEvaluator::factorWeight(const PathFactor& f, double t) const
{
    const GraphNodeParams& params = graph_.nodes[f.node].params;
    const double local = t * f.timeScale;
    if (f.kind == PathFactor::Additive) return std::get<AdditiveNode>(params).weight;
    const auto& fade = std::get<CrossfadeNode>(params);
    const bool b = f.kind == PathFactor::CrossfadeB;
    switch (fade.mode) {
    case CrossfadeMode::Constant: return b ? fade.weight : 1 - fade.weight;
    case CrossfadeMode::Curve: {
        const double v = std::clamp(kinema::evaluate(fade.curve, local), 0.0, 1.0);
        return b ? v : 1 - v;
    }
    case CrossfadeMode::Timed: {
        // fadeIn/fadeOut: a LinearInterpolant over float32 times [now, now + d] whose
        // result is stored in a Float32Array (AnimationAction._scheduleFading).
        const double t0 = f32(fade.start), t1 = f32(fade.start + fade.duration);
        if (local < t0) return b ? 0.0 : 1.0;
        if (local >= t1) return b ? 1.0 : 0.0;
        const double s = (local - t0) / (t1 - t0);
        return f32(b ? s : 1 - s);
    }
    }
    return 1;
}

double GraphEvaluator::pathClipTime(const GraphPath& p, double t) const
{
    const auto& node = std::get<ClipNode>(graph_.nodes[p.clipNode].params);
    const double local = t * p.timeScale;
    double u;
    if (p.warpNode < 0) {
        u = node.speed * std::max(0.0, local - node.start);
    } else {
        // crossFadeTo(b, d, true) (AnimationAction.crossFadeFrom): the outgoing action's time
        // scale ramps 1 -> D_out / D_in and the incoming one's D_in / D_out -> 1 over the fade (factors stored as float32 over
        // the action's timeScale), then each returns to its own (_restoreTimeScale).
        const auto& fade = std::get<CrossfadeNode>(graph_.nodes[static_cast<std::size_t>(p.warpNode)].params);
        const double w0 = f32(fade.start), w1 = f32(fade.start + fade.duration);
        const double mine = p.duration, other = p.otherDuration;
        double a = p.incoming ? mine / other : 1.0;
        double b = p.incoming ? 1.0 : mine / other;
        if (node.speed != 0) {
            a = node.speed * f32(a / node.speed);
            b = node.speed * f32(b / node.speed);
        }
        u = integrateRate(node.start, local, node.speed, w0, w1, a, b);
    }
    const double d = p.duration;
    double c;
    if (!(d > 0)) {
        c = 0;
    } else {
        switch (node.loop) {
        case LoopMode::Once: c = std::min(u, d); break;
        case LoopMode::Repeat: c = u - d * std::floor(u / d); break;
        case LoopMode::PingPong: {
            const double n = std::floor(u / d);
            c = u - d * n;
            if (std::fmod(n, 2.0) == 1.0) c = d - c;
            break;
        }
        default: c = u;
        }
    }
    return p.trimStart + c;
}

Pose GraphEvaluator::evaluate(double t) const
{
    GraphScratch scratch;
    Pose pose;
    evaluate(t, scratch, pose);
    return pose;
}

void GraphEvaluator::evaluate(double t, GraphScratch& s, Pose& out) const
{
    if (s.playback.size() != paths_.size()) {
        s.playback.clear();
        s.playback.resize(paths_.size());
    }
    if (fused_) return evaluateFused(t, s, out);  // without the per-node sums below
    const std::size_t n = rest_.nodes.size();
    if (s.translation.size() != n) {
        s.translation.assign(n, {});
        s.scale.assign(n, {});
        s.rotation.assign(n, {});
        s.weights.assign(n, {});
        s.properties.assign(n, {});
    }
    // Only the nodes some path mixes are read, so only they are reset: a scratch used by
    // another evaluator before may hold stale sums elsewhere, which nothing reads.
    for (const std::uint32_t i : touched_) {
        s.translation[i] = {};
        s.scale[i] = {};
        s.rotation[i] = {};
        s.weights[i].clear();  // keeps its capacity
        s.properties[i].clear();
    }

    for (std::size_t pi = 0; pi < paths_.size(); ++pi) {
        const GraphPath& p = paths_[pi];
        const double w = pathWeight(p, t);
        if (w == 0) continue;  // the mixer skips actions of weight 0
        const double* values = samplePlayback(p.playback, pathClipTime(p, t), s.playback[pi]);
        if (p.additive)
            mixAdditive(p, values, w, s);
        else
            mix(p, values, w, s);
    }

    copyRest(out);
    // Rotations two nodes at a time (graph/mix.h's result2); a node nothing mixed keeps
    // its rest rotation, which is what result gives it.
    const std::size_t touched = touched_.size();
    for (std::size_t k = 0; k + 1 < touched; k += 2) {
        const std::uint32_t i = touched_[k], j = touched_[k + 1];
        NodePose &a = out.nodes[i], &b = out.nodes[j];
        result2(s.rotation[i], a.rotation, s.rotation[j], b.rotation, a.rotation, b.rotation);
    }
    if (touched % 2 == 1) {
        const std::uint32_t i = touched_[touched - 1];
        out.nodes[i].rotation = result(s.rotation[i], out.nodes[i].rotation);
    }
    for (const std::uint32_t i : touched_) {
        NodePose& pose = out.nodes[i];
        if (s.translation[i].weight > 0 || s.translation[i].additiveWeight > 0) pose.translation = result(s.translation[i], pose.translation);
        if (s.scale[i].weight > 0 || s.scale[i].additiveWeight > 0) pose.scale = result(s.scale[i], pose.scale);
        const auto& ws = s.weights[i];
        if (pose.weights.size() < ws.size()) pose.weights.resize(ws.size(), 0.0);
        for (std::size_t j = 0; j < ws.size(); ++j) pose.weights[j] = result(ws[j], pose.weights[j]);
        for (const auto& [path, m] : s.properties[i]) pose.properties.emplace_back(path, result(m, 0.0));
    }
}

namespace {
// The ops of one kind of a path.
struct OpRange {
    const MixOp* first;
    const MixOp* last;
    const MixOp* begin() const { return first; }
    const MixOp* end() const { return last; }
};
OpRange opsOf(const GraphPath& p, MixOp::Kind k)
{
    const MixOp* ops = p.ops.data();
    return {ops + (k == 0 ? 0 : p.kindEnd[k - 1]), ops + p.kindEnd[k]};
}

// Rotation ops two at a time (graph/mix.h's pairs), one by one where two in a row are the
// same node's (a clip with two rotation tracks on a node) and for an odd last one.
template <class Pair, class One>
void forRotationPairs(OpRange ops, Pair pair, One one)
{
    const MixOp* op = ops.first;
    for (; ops.last - op >= 2; op += 2) {
        if (op[0].node == op[1].node) {
            one(op[0]);
            one(op[1]);
        } else {
            pair(op[0], op[1]);
        }
    }
    if (op != ops.last) one(*op);
}
}  // namespace

void GraphEvaluator::copyRest(Pose& out) const
{
    const std::size_t n = rest_.nodes.size();
    if (out.nodes.size() != n) out = rest_;
    for (std::size_t i = 0; i < n; ++i) {
        // Untouched nodes are the rest pose: copy their TRS (cheap) and their weights and
        // properties only when they differ, so that a reused pose costs no allocation.
        NodePose& pose = out.nodes[i];
        const NodePose& rest = rest_.nodes[i];
        pose.translation = rest.translation;
        pose.rotation = rest.rotation;
        pose.scale = rest.scale;
        if (pose.weights != rest.weights) pose.weights = rest.weights;
        if (!pose.properties.empty() || !rest.properties.empty()) pose.properties = rest.properties;
    }
}

void GraphEvaluator::mix(const GraphPath& p, const double* values, double w, GraphScratch& s) const
{
    for (const MixOp& op : opsOf(p, MixOp::Translation)) accumulate(s.translation[op.node], vec3At(values + op.offset), w);
    for (const MixOp& op : opsOf(p, MixOp::Scale)) accumulate(s.scale[op.node], vec3At(values + op.offset), w);
    forRotationPairs(opsOf(p, MixOp::Rotation), [&](const MixOp& a, const MixOp& b) {
        accumulate2(s.rotation[a.node], quatAt(values + a.offset), s.rotation[b.node], quatAt(values + b.offset), w);
    }, [&](const MixOp& a) { accumulate(s.rotation[a.node], quatAt(values + a.offset), w); });
    for (const MixOp& op : opsOf(p, MixOp::Weights)) {
        const double* x = values + op.offset;
        auto& ws = s.weights[op.node];
        if (ws.size() < op.size) ws.resize(op.size);
        for (std::size_t j = 0; j < op.size; ++j) accumulate(ws[j], x[j], w);
    }
    for (const MixOp& op : opsOf(p, MixOp::Property)) accumulate(propertySlot(s, op, p), values[op.offset], w);
}

void GraphEvaluator::mixAdditive(const GraphPath& p, const double* values, double w, GraphScratch& s) const
{
    for (const MixOp& op : opsOf(p, MixOp::Translation))
        accumulateAdditive(s.translation[op.node], vec3At(values + op.offset) - p.refVec[op.track], w);
    for (const MixOp& op : opsOf(p, MixOp::Scale))
        accumulateAdditive(s.scale[op.node], vec3At(values + op.offset) - p.refVec[op.track], w);
    const auto delta = [&](const MixOp& op) { return multiply(p.refQuatInverse[op.track], quatAt(values + op.offset)); };
    forRotationPairs(opsOf(p, MixOp::Rotation), [&](const MixOp& a, const MixOp& b) {
        accumulateAdditive2(s.rotation[a.node], delta(a), s.rotation[b.node], delta(b), w);
    }, [&](const MixOp& a) { accumulateAdditive(s.rotation[a.node], delta(a), w); });
    for (const MixOp& op : opsOf(p, MixOp::Weights)) {
        const double* x = values + op.offset;
        auto& ws = s.weights[op.node];
        if (ws.size() < op.size) ws.resize(op.size);
        for (std::size_t j = 0; j < op.size; ++j) accumulateAdditive(ws[j], x[j] - p.refScalars[op.track][j], w);
    }
    for (const MixOp& op : opsOf(p, MixOp::Property))
        accumulateAdditive(propertySlot(s, op, p), values[op.offset] - p.refScalars[op.track][0], w);
}

MixedScalar& GraphEvaluator::propertySlot(GraphScratch& s, const MixOp& op, const GraphPath& p)
{
    const std::string& name = p.playback.tracks()[op.track].property;
    auto& props = s.properties[op.node];
    auto it = std::find_if(props.begin(), props.end(), [&](const auto& e) { return e.first == name; });
    if (it == props.end()) it = props.insert(props.end(), {name, MixedScalar{}});
    return it->second;
}

std::vector<int> GraphEvaluator::animatedNodes() const
{
    std::vector<char> on(rest_.nodes.size(), 0);
    for (const GraphPath& p : paths_)
        for (const int ni : p.binding.nodeIndex)
            if (ni >= 0 && (p.mask.empty() || p.mask[static_cast<std::size_t>(ni)])) on[static_cast<std::size_t>(ni)] = 1;
    std::vector<int> nodes;
    for (std::size_t i = 0; i < on.size(); ++i)
        if (on[i]) nodes.push_back(static_cast<int>(i));
    return nodes;
}

double GraphEvaluator::naturalDuration() const
{
    double end = 0;
    for (const GraphPath& p : paths_) {
        const auto& node = std::get<ClipNode>(graph_.nodes[p.clipNode].params);
        const double scale = p.timeScale > 0 ? p.timeScale : 1;
        end = std::max(end, (node.start + (node.speed > 0 ? p.duration / node.speed : 0.0)) / scale);
        for (const PathFactor& f : p.factors) {
            const auto* fade = std::get_if<CrossfadeNode>(&graph_.nodes[f.node].params);
            if (fade && fade->mode == CrossfadeMode::Timed)
                end = std::max(end, (fade->start + fade->duration) / (f.timeScale > 0 ? f.timeScale : 1));
        }
    }
    return end;
}

}  // namespace kinema
