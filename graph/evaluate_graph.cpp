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

glm::dvec3 value3(const Track& track, double t, const glm::dvec3& rest)
{
    if (track.curves.size() < 3) return rest;
    return {evaluate(*track.curves[0], t, rest.x), evaluate(*track.curves[1], t, rest.y),
            evaluate(*track.curves[2], t, rest.z)};
}

double restWeight(const NodePose& rest, std::size_t i) { return i < rest.weights.size() ? rest.weights[i] : 0.0; }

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

GraphEvaluator::GraphEvaluator(const Document& doc, const BlendGraph& graph) : doc_(doc), graph_(graph)
{
    requireValidGraph(graph_, doc_);
    rest_ = restPose(*doc_.scene);
    for (std::size_t i = 0; i < graph_.nodes.size(); ++i)
        if (std::holds_alternative<OutputNode>(graph_.nodes[i].params)) {
            GraphPath root;
            const std::size_t from = follow(root, i, 0);
            buildPaths(from, std::move(root));
        }
}

std::size_t GraphEvaluator::follow(GraphPath& path, std::size_t node, int port) const
{
    const Edge* e = graph_.inputEdge(graph_.nodes[node].id, port);
    path.edges.push_back(static_cast<std::size_t>(e - graph_.edges.data()));  // validated: present
    return static_cast<std::size_t>(graph_.indexOf(e->fromNode));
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
        if (p.additive) {
            // makeClipAdditive: the reference is each track's value at the reference time
            // (its end keys outside them), for the rest pose where a curve has no keys.
            for (std::size_t k = 0; k < clip.tracks.size(); ++k) {
                const Track& track = *clip.tracks[k];
                const int n = p.binding.nodeIndex[k];
                const NodePose rest = n >= 0 ? rest_.nodes[static_cast<std::size_t>(n)] : NodePose{};
                const double rt = p.referenceTime;
                p.refVec.push_back(track.kind == TrackKind::Scale ? value3(track, rt, rest.scale) : value3(track, rt, rest.translation));
                p.refQuatInverse.push_back(conjugate(normalize(rotationAt(track, rt, rest.rotation))));
                std::vector<double> scalars;
                for (std::size_t i = 0; i < track.curves.size(); ++i)
                    scalars.push_back(kinema::evaluate(*track.curves[i], rt, track.kind == TrackKind::Weights ? restWeight(rest, i) : 0.0));
                p.refScalars.push_back(std::move(scalars));
            }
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
    const std::size_t n = rest_.nodes.size();
    s.translation.assign(n, {});
    s.scale.assign(n, {});
    s.rotation.assign(n, {});
    s.weights.resize(n);
    s.properties.resize(n);
    for (auto& w : s.weights) w.clear();
    for (auto& p : s.properties) p.clear();

    for (const GraphPath& p : paths_) {
        const double w = pathWeight(p, t);
        if (w == 0) continue;  // the mixer skips actions of weight 0
        const double c = pathClipTime(p, t);
        const Clip& clip = *doc_.clips[p.clip];
        for (std::size_t k = 0; k < clip.tracks.size(); ++k) {
            const int ni = p.binding.nodeIndex[k];
            if (ni < 0) continue;
            const auto i = static_cast<std::size_t>(ni);
            if (!p.mask.empty() && !p.mask[i]) continue;
            const Track& track = *clip.tracks[k];
            const NodePose& rest = rest_.nodes[i];
            switch (track.kind) {
            case TrackKind::Translation:
            case TrackKind::Scale: {
                const bool isScale = track.kind == TrackKind::Scale;
                const glm::dvec3 v = value3(track, c, isScale ? rest.scale : rest.translation);
                MixedVec3& m = isScale ? s.scale[i] : s.translation[i];
                if (p.additive)
                    accumulateAdditive(m, v - p.refVec[k], w);
                else
                    accumulate(m, v, w);
                break;
            }
            case TrackKind::EulerRotation:
            case TrackKind::QuatRotation: {
                const Quat q = rotationAt(track, c, rest.rotation);
                if (p.additive)
                    accumulateAdditive(s.rotation[i], multiply(p.refQuatInverse[k], q), w);
                else
                    accumulate(s.rotation[i], q, w);
                break;
            }
            case TrackKind::Weights: {
                auto& ws = s.weights[i];
                if (ws.size() < track.curves.size()) ws.resize(track.curves.size());
                for (std::size_t j = 0; j < track.curves.size(); ++j) {
                    const double v = kinema::evaluate(*track.curves[j], c, restWeight(rest, j));
                    if (p.additive)
                        accumulateAdditive(ws[j], v - p.refScalars[k][j], w);
                    else
                        accumulate(ws[j], v, w);
                }
                break;
            }
            case TrackKind::Property: {
                if (track.curves.empty()) break;
                auto& props = s.properties[i];
                auto it = std::find_if(props.begin(), props.end(), [&](const auto& e) { return e.first == track.property; });
                if (it == props.end()) it = props.insert(props.end(), {track.property, MixedScalar{}});
                const double v = kinema::evaluate(*track.curves[0], c, 0.0);
                if (p.additive)
                    accumulateAdditive(it->second, v - p.refScalars[k][0], w);
                else
                    accumulate(it->second, v, w);
                break;
            }
            }
        }
    }

    out = rest_;
    for (std::size_t i = 0; i < n; ++i) {
        NodePose& pose = out.nodes[i];
        if (s.translation[i].weight > 0 || s.translation[i].additiveWeight > 0) pose.translation = result(s.translation[i], pose.translation);
        if (s.scale[i].weight > 0 || s.scale[i].additiveWeight > 0) pose.scale = result(s.scale[i], pose.scale);
        if (s.rotation[i].weight > 0 || s.rotation[i].additiveWeight > 0) pose.rotation = result(s.rotation[i], pose.rotation);
        const auto& ws = s.weights[i];
        if (pose.weights.size() < ws.size()) pose.weights.resize(ws.size(), 0.0);
        for (std::size_t j = 0; j < ws.size(); ++j) pose.weights[j] = result(ws[j], pose.weights[j]);
        for (const auto& [path, m] : s.properties[i]) pose.properties.emplace_back(path, result(m, 0.0));
    }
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
