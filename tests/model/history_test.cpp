// Undo history (model/history.h): a property test over random edit sequences drawn from
// all of model/edits.h, a reference model of gestures and the clean marker, and the
// individual rules.
#include "model/history.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <string>

#include "model/blend_graph_edits.h"
#include "model/edits.h"
#include "model/tangents.h"
#include "model/validate.h"

namespace kinema {
namespace {

// ---------------------------------------------------------------------------------------
// Deep copies: every Cow gets fresh storage, so operator== against a clone compares
// values all the way down instead of stopping at a shared pointer.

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

// ---------------------------------------------------------------------------------------
// Random small documents and random valid edits.

class Rng {
public:
    explicit Rng(unsigned seed) : gen_(seed) {}
    int between(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }
    std::size_t index(std::size_t size) { return static_cast<std::size_t>(between(0, static_cast<int>(size) - 1)); }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
    bool chance(double p) { return std::bernoulli_distribution(p)(gen_); }
    // Times on a 1/4 s grid, so moves and inserts often land exactly on other keys.
    double gridTime() { return 0.25 * between(-4, 24); }
    unsigned next() { return static_cast<unsigned>(gen_()); }

private:
    std::mt19937 gen_;
};

constexpr std::array<TangentMode, 6> kModes = {TangentMode::Auto, TangentMode::AutoClamped, TangentMode::Flat,
                                               TangentMode::Linear, TangentMode::Free, TangentMode::Broken};
constexpr std::array<Interpolation, 3> kInterpolations = {Interpolation::Constant, Interpolation::Linear,
                                                          Interpolation::Cubic};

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

// Nodes 1..n with edges only from a lower to a higher id, so never a cycle.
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

std::vector<CurveRef> allCurves(const Document& doc, bool withKeys)
{
    std::vector<CurveRef> refs;
    for (std::size_t c = 0; c < doc.clips.size(); ++c)
        for (std::size_t t = 0; t < doc.clips[c]->tracks.size(); ++t)
            for (std::size_t k = 0; k < doc.clips[c]->tracks[t]->curves.size(); ++k)
                if (!withKeys || !doc.clips[c]->tracks[t]->curves[k]->keys.empty()) refs.push_back({c, t, k});
    return refs;
}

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

constexpr int kEditKinds = 29;
const char* const kEditNames[kEditKinds] = {
    "insertKey",     "insertKeyOnCurve", "deleteKeys",     "moveKeys",       "setKey",
    "setKeyValue",   "setKeySlopes",     "setTangentMode", "setInterpolation", "insertQuatKey",
    "deleteQuatKeys", "setQuatKey",      "setQuatInterpolation", "addTrack", "removeTrack",
    "renameTrack",   "addClip",          "removeClip",     "renameClip",     "setClipDuration",
    "addGraph",      "removeGraph",      "renameGraph",    "addGraphNode",   "removeGraphNode",
    "renameGraphNode", "setGraphNodeParams", "connect",   "disconnect",
};

// Edit `kind` with valid arguments, or nothing when the document has nothing it applies to.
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

// ---------------------------------------------------------------------------------------

TEST(HistoryProperty, UndoingEverythingGivesBackTheOriginalAndRedoingTheFinal)
{
    Rng r(0x5eed);
    std::array<int, kEditKinds> used{};
    constexpr int kSequences = 10000;
    int totalEdits = 0;
    for (int seq = 0; seq < kSequences; ++seq) {
        const Document original = randomDoc(r);
        ASSERT_EQ(validate(original), std::vector<Problem>{}) << "sequence " << seq;
        History history(original);
        std::vector<Document> states{deepClone(original)};
        std::vector<std::string> labels{""};
        const int n = r.between(1, 8);
        for (int i = 0; i < n; ++i) {
            std::string label;
            Document next = randomEdit(history.current(), r, used, label);
            // An edit with valid arguments keeps the document valid.
            ASSERT_TRUE(validate(next).empty()) << "sequence " << seq << ", edit " << i << " (" << label << "): "
                                                << validate(next)[0].where << ": " << validate(next)[0].what;
            states.push_back(deepClone(next));
            labels.push_back(label);
            history.push(std::move(next), label);
        }
        totalEdits += n;
        ASSERT_EQ(history.size(), static_cast<std::size_t>(n + 1));
        ASSERT_EQ(history.current(), states.back());
        for (int i = n; i > 0; --i) {
            ASSERT_EQ(history.undoLabel(), labels[static_cast<std::size_t>(i)]);
            ASSERT_TRUE(history.undo());
            ASSERT_EQ(history.current(), states[static_cast<std::size_t>(i - 1)])
                << "sequence " << seq << ", undo " << i;
        }
        ASSERT_FALSE(history.undo());
        ASSERT_EQ(history.current(), deepClone(original)) << "sequence " << seq;
        for (int i = 1; i <= n; ++i) {
            ASSERT_TRUE(history.redo());
            ASSERT_EQ(history.current(), states[static_cast<std::size_t>(i)]) << "sequence " << seq << ", redo " << i;
        }
        ASSERT_FALSE(history.redo());
        ASSERT_EQ(history.current(), states.back()) << "sequence " << seq;
    }
    EXPECT_GT(totalEdits, 3 * kSequences);
    // Every edit of edits.h took part, many times.
    for (int k = 0; k < kEditKinds; ++k) EXPECT_GT(used[static_cast<std::size_t>(k)], 300) << kEditNames[k];
}

// A reference model of the rules in history.h, to run random operations against.
struct HistoryModel {
    std::vector<Document> docs;
    std::vector<std::string> labels, keys;
    std::size_t index = 0;
    bool open = false;  // only the current entry can be open
    long clean = 0;

    explicit HistoryModel(const Document& d) : docs{deepClone(d)}, labels{""}, keys{""} {}

    void push(const Document& d, const std::string& label, const std::string& key, bool commit)
    {
        if (index + 1 < docs.size()) {
            docs.resize(index + 1);
            labels.resize(index + 1);
            keys.resize(index + 1);
            if (clean > static_cast<long>(index)) clean = -1;
        }
        if (index > 0 && open && !key.empty() && keys[index] == key) {
            docs[index] = deepClone(d);
            labels[index] = label;
            if (clean == static_cast<long>(index)) clean = -1;
        } else {
            docs.push_back(deepClone(d));
            labels.push_back(label);
            keys.push_back(key);
            ++index;
        }
        open = !commit;
    }
    void undo()
    {
        if (index == 0) return;
        open = false;
        --index;
    }
    void redo()
    {
        if (index + 1 == docs.size()) return;
        open = false;
        ++index;
    }
};

TEST(HistoryProperty, GesturesUndoRedoAndTheCleanMarkerFollowTheRules)
{
    Rng r(42);
    const std::array<std::string, 3> mergeKeys = {"", "drag", "scrub"};
    for (int seq = 0; seq < 1000; ++seq) {
        const Document start = randomDoc(r);
        History history(start);
        HistoryModel model(start);
        std::array<int, kEditKinds> used{};
        for (int step = 0; step < 30; ++step) {
            const int op = r.between(0, 9);
            if (op < 5) {
                std::string label;
                const Document next = randomEdit(history.current(), r, used, label);
                const std::string& key = mergeKeys[r.index(mergeKeys.size())];
                const bool commit = r.chance(0.3);
                history.push(next, label, key, commit);
                model.push(next, label, key, commit);
            } else if (op == 5) {
                EXPECT_EQ(history.undo(), model.index > 0);
                model.undo();
            } else if (op == 6) {
                EXPECT_EQ(history.redo(), model.index + 1 < model.docs.size());
                model.redo();
            } else if (op == 7) {
                history.commit();
                model.open = false;
            } else {
                history.markClean();
                model.clean = static_cast<long>(model.index);
            }
            ASSERT_EQ(history.size(), model.docs.size()) << "sequence " << seq << ", step " << step;
            ASSERT_EQ(history.index(), model.index) << "sequence " << seq << ", step " << step;
            ASSERT_EQ(history.current(), model.docs[model.index]) << "sequence " << seq << ", step " << step;
            ASSERT_EQ(history.isClean(), model.clean == static_cast<long>(model.index))
                << "sequence " << seq << ", step " << step;
            ASSERT_EQ(history.canUndo(), model.index > 0);
            ASSERT_EQ(history.canRedo(), model.index + 1 < model.docs.size());
            ASSERT_EQ(history.undoLabel(), model.index > 0 ? model.labels[model.index] : "");
            ASSERT_EQ(history.redoLabel(), model.index + 1 < model.docs.size() ? model.labels[model.index + 1] : "");
        }
    }
}

// ---------------------------------------------------------------------------------------
// The rules one by one, on documents that differ in one clip duration.

Document docWithDuration(double duration)
{
    Document doc;
    Clip c;
    c.name = "c";
    c.duration = duration;
    doc.clips.emplace_back(c);
    return doc;
}

double durationOf(const Document& doc) { return doc.clips.at(0)->duration; }

TEST(History, StartsWithTheInitialDocument)
{
    History empty;
    EXPECT_EQ(empty.size(), 1u);
    EXPECT_EQ(empty.current(), Document{});
    EXPECT_FALSE(empty.canUndo());
    EXPECT_FALSE(empty.canRedo());
    EXPECT_FALSE(empty.undo());
    EXPECT_FALSE(empty.redo());
    EXPECT_TRUE(empty.isClean());
    EXPECT_EQ(empty.undoLabel(), "");
    EXPECT_EQ(empty.redoLabel(), "");
    History h(docWithDuration(1));
    EXPECT_EQ(durationOf(h.current()), 1.0);
}

TEST(History, PushUndoRedoWithLabels)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "one");
    h.push(docWithDuration(2), "two");
    EXPECT_EQ(h.size(), 3u);
    EXPECT_EQ(h.label(1), "one");
    EXPECT_EQ(h.label(2), "two");
    EXPECT_EQ(h.undoLabel(), "two");
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(durationOf(h.current()), 1.0);
    EXPECT_EQ(h.undoLabel(), "one");
    EXPECT_EQ(h.redoLabel(), "two");
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(durationOf(h.current()), 0.0);
    EXPECT_FALSE(h.undo());
    EXPECT_TRUE(h.redo());
    EXPECT_TRUE(h.redo());
    EXPECT_FALSE(h.redo());
    EXPECT_EQ(durationOf(h.current()), 2.0);
}

TEST(History, AMergedGestureIsOneEntry)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "drag", "move-key", false);
    h.push(docWithDuration(2), "drag", "move-key", false);
    h.push(docWithDuration(3), "drag", "move-key", false);
    h.commit();
    EXPECT_EQ(h.size(), 2u);
    EXPECT_EQ(durationOf(h.current()), 3.0);
    EXPECT_EQ(h.undoLabel(), "drag");
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(durationOf(h.current()), 0.0);
    EXPECT_TRUE(h.redo());
    EXPECT_EQ(durationOf(h.current()), 3.0);
}

TEST(History, AGestureMayEndWithACommittingPush)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "drag", "k", false);
    h.push(docWithDuration(2), "drag end", "k", true);  // merges, then closes
    EXPECT_EQ(h.size(), 2u);
    EXPECT_EQ(h.undoLabel(), "drag end");
    h.push(docWithDuration(3), "drag", "k", false);  // a new gesture
    EXPECT_EQ(h.size(), 3u);
}

TEST(History, TwoGesturesWithTheSameKeyAreTwoEntries)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "drag", "move-key", false);
    h.push(docWithDuration(2), "drag", "move-key", false);
    h.commit();
    h.push(docWithDuration(3), "drag", "move-key", false);
    h.push(docWithDuration(4), "drag", "move-key", false);
    h.commit();
    EXPECT_EQ(h.size(), 3u);
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(durationOf(h.current()), 2.0);
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(durationOf(h.current()), 0.0);
}

TEST(History, OnlyAnOpenEntryWithTheSameKeyMerges)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "a", "k", false);
    h.push(docWithDuration(2), "b", "other", false);  // a different key: new entry
    EXPECT_EQ(h.size(), 3u);
    h.push(docWithDuration(3), "c", "", false);  // an empty key never merges
    h.push(docWithDuration(4), "d", "", false);
    EXPECT_EQ(h.size(), 5u);
    h.push(docWithDuration(5), "e", "k", true);  // committed: closed at once
    h.push(docWithDuration(6), "f", "k", false);
    EXPECT_EQ(h.size(), 7u);
}

TEST(History, UndoClosesTheGesture)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "drag", "k", false);
    EXPECT_TRUE(h.undo());
    EXPECT_TRUE(h.redo());
    h.push(docWithDuration(2), "drag", "k", false);
    EXPECT_EQ(h.size(), 3u);
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(durationOf(h.current()), 1.0);
}

TEST(History, APushAfterUndoDropsTheRedoBranch)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "one");
    h.push(docWithDuration(2), "two");
    h.push(docWithDuration(3), "three");
    h.undo();
    h.undo();
    h.push(docWithDuration(9), "nine");
    EXPECT_EQ(h.size(), 3u);
    EXPECT_FALSE(h.canRedo());
    EXPECT_FALSE(h.redo());
    EXPECT_EQ(durationOf(h.current()), 9.0);
    EXPECT_EQ(h.label(2), "nine");
    h.undo();
    EXPECT_EQ(durationOf(h.current()), 1.0);
    h.undo();
    EXPECT_EQ(durationOf(h.current()), 0.0);
}

TEST(History, APushAfterUndoNeverMergesIntoTheDroppedEntry)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "one");
    h.push(docWithDuration(2), "drag", "k", false);
    h.undo();
    h.push(docWithDuration(3), "drag", "k", false);
    EXPECT_EQ(h.size(), 3u);
    h.undo();
    EXPECT_EQ(durationOf(h.current()), 1.0);  // entry "one" was not overwritten
}

TEST(History, CleanMarkerThroughUndoRedoAndPush)
{
    History h(docWithDuration(0));
    EXPECT_TRUE(h.isClean());
    h.push(docWithDuration(1), "one");
    EXPECT_FALSE(h.isClean());
    h.undo();
    EXPECT_TRUE(h.isClean());
    h.redo();
    h.markClean();
    EXPECT_TRUE(h.isClean());
    h.push(docWithDuration(2), "two");
    EXPECT_FALSE(h.isClean());
    h.undo();
    EXPECT_TRUE(h.isClean());
    h.undo();
    EXPECT_FALSE(h.isClean());
    // Pushing from here drops the saved entry: nothing is clean any more.
    h.push(docWithDuration(5), "five");
    EXPECT_FALSE(h.isClean());
    h.undo();
    EXPECT_FALSE(h.isClean());
    h.redo();
    EXPECT_FALSE(h.isClean());
    h.markClean();
    EXPECT_TRUE(h.isClean());
}

TEST(History, CleanMarkerAndMerging)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "drag", "k", false);
    h.markClean();  // saved mid-gesture
    EXPECT_TRUE(h.isClean());
    h.push(docWithDuration(2), "drag", "k", false);  // the saved state is replaced
    EXPECT_FALSE(h.isClean());
    h.commit();
    h.undo();
    EXPECT_FALSE(h.isClean());
    h.redo();
    EXPECT_FALSE(h.isClean());

    History g(docWithDuration(0));
    g.push(docWithDuration(1), "drag", "k", false);
    g.commit();
    g.markClean();
    g.push(docWithDuration(2), "drag", "k", false);  // a new entry: the clean one survives
    EXPECT_FALSE(g.isClean());
    g.undo();
    EXPECT_TRUE(g.isClean());
}

TEST(History, SnapshotsShareUnchangedParts)
{
    // History keeps what edits return; an edit shares what it did not touch, so consecutive
    // entries share storage.
    Rng r(7);
    const Document start = randomDoc(r);
    History h(start);
    Clip extra;
    extra.name = freshClipName(r, start);
    h.push(addClip(h.current(), extra), "add clip");
    const Document& now = h.current();
    h.undo();
    const Document& before = h.current();
    EXPECT_TRUE(now.scene.sharesWith(before.scene));
    for (std::size_t c = 0; c < before.clips.size(); ++c) EXPECT_TRUE(now.clips[c].sharesWith(before.clips[c]));
}

}  // namespace
}  // namespace kinema
