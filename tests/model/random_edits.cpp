#include "tests/model/random_edits.h"

#include <algorithm>
#include <cmath>

#include "model/blend_graph_edits.h"
#include "model/tangents.h"

namespace kinema::testing {

Track deepClone(const Track& track)
{
    Track t = track;
    for (auto& curve : t.curves) curve = Cow<Curve>(Curve(*curve));
    t.rotation = Cow<QuatCurve>(QuatCurve(*t.rotation));
    return t;
}

Document deepClone(const Document& doc)
{
    Document d = doc;  // any other part of a document is at least equal
    d.scene = Cow<Scene>(Scene(*doc.scene));
    d.clips.clear();
    for (const auto& clip : doc.clips) {
        Clip c = *clip;
        for (auto& track : c.tracks) track = Cow<Track>(deepClone(*track));
        d.clips.emplace_back(std::move(c));
    }
    d.graphs.clear();
    for (const auto& graph : doc.graphs) d.graphs.emplace_back(BlendGraph(*graph));
    return d;
}





Key randomKey(Rng& r, double time)
{
    Key k;
    k.time = time;
    k.value = r.uniform(-5, 5);
    k.tangentMode = kModes[r.index(kModes.size())];
    k.interpolation = kInterpolations[r.index(kInterpolations.size())];
    k.inSlope = r.uniform(-3, 3);
    k.outSlope = k.tangentMode == TangentMode::Broken ? r.uniform(-3, 3) : k.inSlope;
    return k;
}

Curve randomCurve(Rng& r)
{
    Curve c;
    double t = 0.25 * r.between(-2, 2);
    const int n = r.between(0, 4);
    for (int i = 0; i < n; ++i) {
        c.keys.push_back(randomKey(r, t));
        t += 0.25 * r.between(1, 6);
    }
    updateTangents(c);
    return c;
}

Quat randomUnitQuat(Rng& r)
{
    const Quat q{r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)};
    return norm(q) < 0.1 ? Quat{} : normalize(q);
}

QuatKey randomQuatKey(Rng& r, double time)
{
    QuatKey k;
    k.time = time;
    k.value = randomUnitQuat(r);
    k.inTangent = {r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)};
    k.outTangent = {r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)};
    return k;
}

Track randomTrack(Rng& r, const Scene& scene)
{
    const NodeId node = scene.nodes[r.index(scene.nodes.size())].id;
    const int kind = r.between(0, 5);
    Track t;
    switch (kind) {
    case 0: t = makeTrack(node, TrackKind::Translation); break;
    case 1: t = makeTrack(node, TrackKind::Scale); break;
    case 2:
        t = makeTrack(node, TrackKind::EulerRotation);
        t.order = kAllEulerOrders[r.index(kAllEulerOrders.size())];
        break;
    case 3: {
        t = makeTrack(node, TrackKind::QuatRotation);
        QuatCurve q;
        q.interpolation = kInterpolations[r.index(kInterpolations.size())];
        double time = 0;
        for (int i = r.between(0, 3); i > 0; --i) {
            q.keys.push_back(randomQuatKey(r, time));
            time += 0.25 * r.between(1, 4);
        }
        t.rotation = q;
        break;
    }
    case 4: t = makeTrack(node, TrackKind::Weights, static_cast<std::size_t>(r.between(1, 3))); break;
    default:
        t = makeTrack(node, TrackKind::Property);
        t.property = r.chance(0.5) ? ".material.opacity" : ".intensity";
        break;
    }
    for (auto& curve : t.curves) curve = randomCurve(r);
    if (r.chance(0.3)) t.name = "track" + std::to_string(r.between(0, 99));
    return t;
}

Clip randomClip(Rng& r, const Scene& scene, std::string name)
{
    Clip c;
    c.name = std::move(name);
    c.duration = 0.25 * r.between(0, 20);
    for (int i = r.between(0, 3); i > 0; --i) c.tracks.emplace_back(randomTrack(r, scene));
    return c;
}

std::string freshClipName(Rng& r, const Document& doc)
{
    for (;;) {
        std::string name = "clip" + std::to_string(r.between(0, 999));
        if (doc.clipIndex(name) < 0) return name;
    }
}

std::string freshGraphName(Rng& r, const Document& doc)
{
    for (;;) {
        std::string name = "graph" + std::to_string(r.between(0, 999));
        if (doc.graphIndex(name) < 0) return name;
    }
}

GraphNodeParams randomGraphParams(Rng& r, const Document& doc)
{
    switch (r.between(0, 5)) {
    case 0: {
        ClipNode n;
        n.clip = doc.clips[r.index(doc.clips.size())]->name;
        n.start = 0.25 * r.between(-4, 4);
        n.speed = 0.25 * r.between(0, 8);
        n.loop = static_cast<LoopMode>(r.between(0, 2));
        if (r.chance(0.3)) n.trim = TrimRange{0.25 * r.between(0, 2), 0.25 * r.between(3, 8)};
        return n;
    }
    case 1: {
        CrossfadeNode n;
        n.mode = static_cast<CrossfadeMode>(r.between(0, 2));
        n.weight = r.uniform(0, 1);
        if (n.mode == CrossfadeMode::Curve) n.curve.keys = {{0, 0}, {1, r.uniform(0, 1)}};
        n.start = 0.25 * r.between(0, 8);
        n.duration = 0.25 * r.between(1, 8);
        n.warp = r.chance(0.3);
        return n;
    }
    case 2: return AdditiveNode{r.uniform(0, 1), 0.25 * r.between(0, 4)};
    case 3: {
        MaskNode n;
        for (int i = r.between(1, 2); i > 0; --i) n.entries.push_back({doc.scene->nodes[r.index(doc.scene->nodes.size())].id, r.chance(0.5)});
        return n;
    }
    case 4: return TimeScaleNode{0.25 * r.between(0, 8)};
    default: return OutputNode{};
    }
}

BlendGraph randomGraph(Rng& r, const Document& doc, std::string name)
{
    BlendGraph g;
    g.name = std::move(name);
    for (int i = r.between(0, 4); i > 0; --i)
        g.nodes.push_back({static_cast<GraphNodeId>(g.nodes.size() + 1), r.chance(0.3) ? "n" : "", randomGraphParams(r, doc)});
    for (std::size_t to = 0; to < g.nodes.size(); ++to) {
        const auto ports = inputPorts(g.nodes[to].params);
        for (std::size_t port = 0; port < ports.size(); ++port) {
            if (to == 0 || r.chance(0.3)) continue;
            const std::size_t from = r.index(to);
            if (hasOutput(g.nodes[from].params))
                g.edges.push_back({g.nodes[from].id, 0, g.nodes[to].id, static_cast<int>(port)});
        }
    }
    return g;
}

Document randomDoc(Rng& r)
{
    Document doc;
    Scene scene;
    const int nodes = r.between(2, 4);
    for (int i = 1; i <= nodes; ++i) {
        Node n;
        n.id = static_cast<NodeId>(i);
        n.name = "node" + std::to_string(i);
        n.parent = i == 1 ? kNoNode : static_cast<NodeId>(r.between(1, i - 1));
        n.translation = {r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)};
        n.rotation = randomUnitQuat(r);
        scene.nodes.push_back(n);
    }
    doc.scene = scene;
    for (int i = r.between(2, 3); i > 0; --i)
        doc.clips.emplace_back(randomClip(r, *doc.scene, freshClipName(r, doc)));
    // Make sure there are curves to edit.
    Clip& first = doc.clips[0].edit();
    first.tracks.emplace_back(randomTrack(r, *doc.scene));
    if (r.chance(0.5)) doc.graphs.emplace_back(randomGraph(r, doc, freshGraphName(r, doc)));
    return doc;
}

namespace {
std::vector<CurveRef> allCurves(const Document& doc, bool withKeys)
{
    std::vector<CurveRef> refs;
    for (std::size_t c = 0; c < doc.clips.size(); ++c)
        for (std::size_t t = 0; t < doc.clips[c]->tracks.size(); ++t)
            for (std::size_t k = 0; k < doc.clips[c]->tracks[t]->curves.size(); ++k)
                if (!withKeys || !doc.clips[c]->tracks[t]->curves[k]->keys.empty()) refs.push_back({c, t, k});
    return refs;
}
}  // namespace

namespace {
std::vector<TrackRef> allTracks(const Document& doc, bool quatOnly, bool withKeys)
{
    std::vector<TrackRef> refs;
    for (std::size_t c = 0; c < doc.clips.size(); ++c)
        for (std::size_t t = 0; t < doc.clips[c]->tracks.size(); ++t) {
            const Track& track = *doc.clips[c]->tracks[t];
            if (quatOnly && track.kind != TrackKind::QuatRotation) continue;
            if (withKeys && track.rotation->keys.empty()) continue;
            refs.push_back({c, t});
        }
    return refs;
}
}  // namespace

namespace {
std::vector<std::size_t> randomSubset(Rng& r, std::size_t size, bool distinctOnly)
{
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < size; ++i)
        if (r.chance(0.4)) out.push_back(i);
    if (out.empty()) out.push_back(r.index(size));
    std::shuffle(out.begin(), out.end(), std::mt19937(r.next()));
    if (!distinctOnly && r.chance(0.2)) out.push_back(out.front());  // deleteKeys accepts repeats
    return out;
}
}  // namespace



std::optional<Document> tryEdit(const Document& doc, Rng& r, int kind)
{
    const auto curves = allCurves(doc, false);
    const auto keyed = allCurves(doc, true);
    const auto quats = allTracks(doc, true, false);
    const auto quatsKeyed = allTracks(doc, true, true);
    const auto tracks = allTracks(doc, false, false);
    auto pick = [&](const auto& v) { return v[r.index(v.size())]; };
    auto keyCount = [&](CurveRef ref) { return curveAt(doc, ref).keys.size(); };
    switch (kind) {
    case 0:
        if (curves.empty()) return std::nullopt;
        return insertKey(doc, pick(curves), randomKey(r, r.gridTime()));
    case 1:
        if (curves.empty()) return std::nullopt;
        return insertKeyOnCurve(doc, pick(curves), r.chance(0.5) ? r.gridTime() : r.uniform(-1, 6));
    case 2: {
        if (keyed.empty()) return std::nullopt;
        const CurveRef ref = pick(keyed);
        return deleteKeys(doc, ref, randomSubset(r, keyCount(ref), false));
    }
    case 3: {
        if (keyed.empty()) return std::nullopt;
        const CurveRef ref = pick(keyed);
        const double dt = r.chance(0.7) ? 0.25 * r.between(-6, 6) : r.uniform(-2, 2);
        return moveKeys(doc, ref, randomSubset(r, keyCount(ref), true), dt, r.chance(0.5) ? 0 : r.uniform(-2, 2)).doc;
    }
    case 4: {
        if (keyed.empty()) return std::nullopt;
        const CurveRef ref = pick(keyed);
        return setKey(doc, ref, r.index(keyCount(ref)), randomKey(r, r.gridTime()));
    }
    case 5: {
        if (keyed.empty()) return std::nullopt;
        const CurveRef ref = pick(keyed);
        return setKeyValue(doc, ref, r.index(keyCount(ref)), r.uniform(-5, 5));
    }
    case 6: {
        if (keyed.empty()) return std::nullopt;
        const CurveRef ref = pick(keyed);
        const double in = r.uniform(-3, 3);
        return setKeySlopes(doc, ref, r.index(keyCount(ref)), in, r.chance(0.5) ? in : r.uniform(-3, 3));
    }
    case 7: {
        if (keyed.empty()) return std::nullopt;
        const CurveRef ref = pick(keyed);
        return setTangentMode(doc, ref, r.index(keyCount(ref)), kModes[r.index(kModes.size())]);
    }
    case 8: {
        if (keyed.empty()) return std::nullopt;
        const CurveRef ref = pick(keyed);
        return setInterpolation(doc, ref, r.index(keyCount(ref)), kInterpolations[r.index(kInterpolations.size())]);
    }
    case 9:
        if (quats.empty()) return std::nullopt;
        return insertQuatKey(doc, pick(quats), randomQuatKey(r, r.gridTime()));
    case 10: {
        if (quatsKeyed.empty()) return std::nullopt;
        const TrackRef ref = pick(quatsKeyed);
        return deleteQuatKeys(doc, ref, randomSubset(r, trackAt(doc, ref).rotation->keys.size(), false));
    }
    case 11: {
        if (quatsKeyed.empty()) return std::nullopt;
        const TrackRef ref = pick(quatsKeyed);
        return setQuatKey(doc, ref, r.index(trackAt(doc, ref).rotation->keys.size()), randomQuatKey(r, r.gridTime()));
    }
    case 12:
        if (quats.empty()) return std::nullopt;
        return setQuatInterpolation(doc, pick(quats), kInterpolations[r.index(kInterpolations.size())]);
    case 13:
        if (doc.clips.empty()) return std::nullopt;
        return addTrack(doc, r.index(doc.clips.size()), randomTrack(r, *doc.scene));
    case 14:
        if (tracks.size() < 2) return std::nullopt;
        return removeTrack(doc, pick(tracks));
    case 15:
        if (tracks.empty()) return std::nullopt;
        return renameTrack(doc, pick(tracks), "renamed" + std::to_string(r.between(0, 9)));
    case 16:
        return addClip(doc, randomClip(r, *doc.scene, freshClipName(r, doc)));
    case 17:
        if (doc.clips.size() < 2) return std::nullopt;
        return removeClip(doc, r.index(doc.clips.size()));
    case 18: {
        if (doc.clips.empty()) return std::nullopt;
        const std::size_t clip = r.index(doc.clips.size());
        return renameClip(doc, clip, r.chance(0.1) ? doc.clips[clip]->name : freshClipName(r, doc));
    }
    case 19:
        if (doc.clips.empty()) return std::nullopt;
        return setClipDuration(doc, r.index(doc.clips.size()), 0.25 * r.between(0, 40));
    case 29:
        if (doc.clips.empty()) return std::nullopt;
        return setClipFps(doc, r.index(doc.clips.size()), r.chance(0.5) ? 24.0 * r.between(1, 5) : r.uniform(1, 120));
    case 30: {
        const Node& node = doc.scene->nodes[r.index(doc.scene->nodes.size())];
        return setNodeName(doc, node.id, r.chance(0.2) ? node.name : "node" + std::to_string(r.between(0, 99)));
    }
    case 31: {
        const Node& node = doc.scene->nodes[r.index(doc.scene->nodes.size())];
        const glm::dvec3 t{r.uniform(-2, 2), r.uniform(-2, 2), r.uniform(-2, 2)};
        const glm::dvec3 s{r.uniform(0.1, 3), r.uniform(0.1, 3), r.uniform(0.1, 3)};
        return setNodeRest(doc, node.id, t, r.chance(0.3) ? node.rotation : randomUnitQuat(r), s);
    }
    }
    // Graph edits (model/blend_graph_edits.h).
    if (kind == 20) return addGraph(doc, randomGraph(r, doc, freshGraphName(r, doc)));
    if (doc.graphs.empty()) return std::nullopt;
    const std::size_t g = r.index(doc.graphs.size());
    const BlendGraph& graph = *doc.graphs[g];
    const auto pickNode = [&] { return graph.nodes[r.index(graph.nodes.size())].id; };
    switch (kind) {
    case 21: return removeGraph(doc, g);
    case 22: return renameGraph(doc, g, r.chance(0.1) ? graph.name : freshGraphName(r, doc));
    case 23: return addGraphNode(doc, g, {0, r.chance(0.5) ? "added" : "", randomGraphParams(r, doc)});
    case 24:
        if (graph.nodes.empty()) return std::nullopt;
        return removeGraphNode(doc, g, pickNode());
    case 25:
        if (graph.nodes.empty()) return std::nullopt;
        return renameGraphNode(doc, g, pickNode(), "renamed" + std::to_string(r.between(0, 9)));
    case 26: {
        if (graph.nodes.empty() || doc.clips.empty()) return std::nullopt;
        const GraphNode& node = graph.nodes[r.index(graph.nodes.size())];
        for (;;) {  // new parameters of the node's kind
            GraphNodeParams params = randomGraphParams(r, doc);
            if (params.index() == node.params.index()) return setGraphNodeParams(doc, g, node.id, std::move(params));
        }
    }
    case 27: {
        std::vector<const GraphNode*> sources, sinks;
        for (const GraphNode& n : graph.nodes) {
            if (hasOutput(n.params)) sources.push_back(&n);
            if (!inputPorts(n.params).empty()) sinks.push_back(&n);
        }
        if (sources.empty() || sinks.empty()) return std::nullopt;
        const GraphNode& from = *pick(sources);
        const GraphNode& to = *pick(sinks);
        if (from.id == to.id) return std::nullopt;
        try {
            return connect(doc, g, {from.id, 0, to.id, static_cast<int>(r.index(inputPorts(to.params).size()))});
        } catch (const EditError&) {
            return std::nullopt;  // it would have made a cycle
        }
    }
    case 28:
        if (graph.edges.empty()) return std::nullopt;
        return disconnect(doc, g, graph.edges[r.index(graph.edges.size())]);
    case 32: {
        if (graph.nodes.empty()) return std::nullopt;
        std::vector<GraphNodePosition> moves;
        for (const GraphNode& n : graph.nodes)
            if (r.chance(0.5)) moves.push_back({n.id, 10.0 * r.between(-50, 50), r.uniform(-500, 500)});
        return moveGraphNodes(doc, g, moves);
    }
    }
    return std::nullopt;
}

Document randomEdit(const Document& doc, Rng& r, std::array<int, kEditKinds>& used, std::string& label)
{
    for (;;) {
        const int kind = r.between(0, kEditKinds - 1);
        if (auto next = tryEdit(doc, r, kind)) {
            ++used[static_cast<std::size_t>(kind)];
            label = kEditNames[kind];
            return std::move(*next);
        }
    }
}

}  // namespace kinema::testing
