// GraphEvaluator's fused pass (graph/evaluate_fused.cpp) against its general pass
// (GraphEvaluatorOptions{false}), to the bit: the fused pass claims the same operations in
// the same order. The general pass is itself checked by hand (graph_evaluate_test.cpp) and
// against three.js (tests/conformance/graph_recipe_test.cpp runs both passes). The
// document: 7 nodes (an odd count, so the rotation pairs end with a single one), four
// clips with translation, LINEAR quaternion rotation and scale on every node; "wide" turns
// far between keys (the slerp branch, both dot signs), "near" a little (the lerp branch).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "graph/evaluate_graph.h"
#include "tests/graph/graph_fixtures.h"

namespace kinema {
namespace {

using namespace kinema::testing;

double uniform(std::mt19937_64& rng, double lo, double hi)
{
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

Quat randomQuat(std::mt19937_64& rng, double spread)
{
    return normalize(Quat{uniform(rng, -spread, spread), uniform(rng, -spread, spread), uniform(rng, -spread, spread),
                          uniform(rng, -1, 1) + (spread < 1 ? 1.0 : 0.0)});
}

// How a clip's tracks are built, which decides where the playback runtime puts their
// values (model/playback_build.cpp): LINEAR rotations after every curve's numbers, CUBICSPLINE
// ones among them in track order.
enum class Rotations { Linear, Cubic, Alternating };
enum class Order { PerNode, VectorsFirst };

Clip trsClip(const Scene& scene, const std::string& name, double spread, std::uint64_t seed,
             Rotations rotations = Rotations::Linear, Order order = Order::PerNode)
{
    std::mt19937_64 rng(seed);
    std::vector<Track> vectors, turns;
    for (const Node& node : scene.nodes) {
        for (const TrackKind kind : {TrackKind::Translation, TrackKind::Scale}) {
            Track t = makeTrack(node.id, kind);
            for (auto& c : t.curves) c = line(0, uniform(rng, -2, 2), 2, uniform(rng, -2, 2));
            vectors.push_back(std::move(t));
        }
        Track r = makeTrack(node.id, TrackKind::QuatRotation);
        QuatCurve q;
        const bool cubic = rotations == Rotations::Cubic || (rotations == Rotations::Alternating && node.id % 2 == 0);
        q.interpolation = cubic ? Interpolation::Cubic : Interpolation::Linear;
        for (int k = 0; k < 5; ++k) q.keys.push_back({0.5 * k, randomQuat(rng, spread), {0, 0, 0, 0}, {0, 0, 0, 0}});
        r.rotation = q;
        if (order == Order::PerNode) vectors.push_back(std::move(r));
        else turns.push_back(std::move(r));
    }
    for (Track& r : turns) vectors.push_back(std::move(r));
    return clip(name, 2, std::move(vectors));
}

// Translations alone: no rotation for the pass to mix.
Clip slideClip(const Scene& scene, const std::string& name, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::vector<Track> tracks;
    for (const Node& node : scene.nodes) {
        Track t = makeTrack(node.id, TrackKind::Translation);
        for (auto& c : t.curves) c = line(0, uniform(rng, -2, 2), 2, uniform(rng, -2, 2));
        tracks.push_back(std::move(t));
    }
    return clip(name, 2, std::move(tracks));
}

Document rigDoc()
{
    Document doc;
    Scene scene;
    for (NodeId i = 1; i <= 7; ++i)
        scene.nodes.push_back({i, "n" + std::to_string(i), i == 1 ? kNoNode : (i - 2) / 2 + 1, {0.1 * i, 0, 0},
                               aboutZ(0.2 * i), {1, 1, 1}, {}});
    doc.scene = scene;
    doc.clips.emplace_back(trsClip(scene, "wide", 1, 1));
    doc.clips.emplace_back(trsClip(scene, "wide2", 1, 2));
    doc.clips.emplace_back(trsClip(scene, "near", 0.02, 3));
    doc.clips.emplace_back(trsClip(scene, "layer", 0.3, 4));
    // Clips whose values lie elsewhere: the fused pass gathers them (FusedLayout).
    doc.clips.emplace_back(trsClip(scene, "cubic", 1, 5, Rotations::Cubic));
    doc.clips.emplace_back(trsClip(scene, "cubic2", 0.3, 6, Rotations::Cubic));
    doc.clips.emplace_back(trsClip(scene, "mixed", 1, 7, Rotations::Alternating, Order::VectorsFirst));
    doc.clips.emplace_back(trsClip(scene, "mixed2", 0.3, 8, Rotations::Alternating, Order::VectorsFirst));
    doc.clips.emplace_back(slideClip(scene, "slide", 9));
    doc.clips.emplace_back(slideClip(scene, "slide2", 10));
    return doc;
}

bool sameBits(const Pose& a, const Pose& b, std::string& where)
{
    if (a.nodes.size() != b.nodes.size()) return false;
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
        const NodePose &x = a.nodes[i], &y = b.nodes[i];
        const bool same = std::memcmp(&x.translation, &y.translation, sizeof(x.translation)) == 0 &&
                          std::memcmp(&x.rotation, &y.rotation, sizeof(x.rotation)) == 0 &&
                          std::memcmp(&x.scale, &y.scale, sizeof(x.scale)) == 0;
        if (!same) {
            where = "node " + std::to_string(i);
            return false;
        }
    }
    return true;
}

// Which of the fused pass's readings a graph takes: its translations and scales mixed as
// one run, its rotations read where they were sampled.
struct InPlace {
    bool vectors = true, rotations = true;
};

void expectFusedIsGeneral(const Document& doc, const BlendGraph& g, const char* what, InPlace layout = {})
{
    const GraphEvaluator fused(doc, g), general(doc, g, GraphEvaluatorOptions{false});
    ASSERT_TRUE(fused.fused()) << what;
    EXPECT_EQ(fused.fusedLayout().vectors, layout.vectors) << what;
    EXPECT_EQ(fused.fusedLayout().rotations, layout.rotations) << what;
    ASSERT_FALSE(general.fused()) << what;
    GraphScratch s1, s2;
    Pose p1, p2;
    for (int f = 0; f < 150; ++f) {
        const double t = f / 50.0;  // 0 .. 3 s: fades start and end, clips loop
        fused.evaluate(t, s1, p1);
        general.evaluate(t, s2, p2);
        std::string where;
        ASSERT_TRUE(sameBits(p1, p2, where)) << what << " t " << t << " " << where;
    }
}

TEST(GraphFused, SameBitsAsTheGeneralPass)
{
    const Document doc = rigDoc();
    {
        Build b;  // the benchmark's shape: a timed crossfade under an additive layer
        expectFusedIsGeneral(doc, b.out(b.additive(0.5, 0, b.timed(0.2, 1.3, false, b.clip("wide"), b.clip("wide2")), b.clip("layer"))),
                             "timed crossfade + additive");
    }
    {
        Build b;  // nested constant crossfades: three normal paths (the timed fade above sums below 1)
        expectFusedIsGeneral(doc, b.out(b.constant(0.6, b.constant(0.3, b.clip("wide"), b.clip("near")), b.clip("wide2"))),
                             "nested constant crossfades");
    }
    {
        Build b;  // two additive layers: the second adds onto the first's sum
        expectFusedIsGeneral(doc, b.out(b.additive(0.7, 0.5, b.additive(0.4, 0, b.clip("near"), b.clip("layer")), b.clip("wide"))),
                             "two additive layers");
    }
    {
        Build b;  // an additive layer alone (no normal path until its start), warp
        expectFusedIsGeneral(doc, b.out(b.additive(1, 0, b.clip("wide", 1), b.clip("layer"))), "late base");
        Build c;
        expectFusedIsGeneral(doc, c.out(c.timed(0.5, 1, true, c.clip("wide"), c.clip("near", 0, 1.5))), "warped crossfade");
    }
    {
        Build b;
        expectFusedIsGeneral(doc, b.out(b.clip("wide")), "single clip");
    }
    // The same graphs over clips whose values the pass gathers: a CUBICSPLINE rotation
    // among the numbers breaks both runs; offsets that differ between paths break them
    // too; rotations of both kinds in one clip leave the numbers a run.
    {
        Build b;
        expectFusedIsGeneral(doc, b.out(b.additive(0.5, 0, b.timed(0.2, 1.3, false, b.clip("cubic"), b.clip("cubic2")), b.clip("cubic2"))),
                             "cubic rotations", {false, false});
        Build c;
        expectFusedIsGeneral(doc, c.out(c.additive(0.7, 0.5, c.constant(0.3, c.clip("wide"), c.clip("cubic")), c.clip("layer"))),
                             "linear and cubic clips", {false, false});
        Build d;
        expectFusedIsGeneral(doc, d.out(d.additive(0.5, 0, d.timed(0.2, 1.3, false, d.clip("mixed"), d.clip("mixed2")), d.clip("mixed2"))),
                             "rotations of both kinds", {true, false});
        Build e;
        expectFusedIsGeneral(doc, e.out(e.clip("cubic")), "single cubic clip", {false, false});
        Build f;
        expectFusedIsGeneral(doc, f.out(f.additive(0.5, 0, f.timed(0.2, 1.3, false, f.clip("slide"), f.clip("slide2")), f.clip("slide2"))),
                             "translations alone", {true, false});
    }
}

TEST(GraphFused, AGraphOverNoSceneNodeGivesAnEmptyPose)
{
    // Every track on a node the scene lacks: no op to mix, no node to write.
    Document doc = rigDoc();
    Scene empty;
    doc.scene = empty;
    Build b;
    const GraphEvaluator g(doc, b.out(b.additive(0.5, 0, b.timed(0.2, 1.3, false, b.clip("wide"), b.clip("wide2")), b.clip("layer"))));
    ASSERT_TRUE(g.fused());
    GraphScratch s;
    Pose p;
    for (double t : {0.0, 0.5, 1.0}) {
        g.evaluate(t, s, p);
        EXPECT_TRUE(p.nodes.empty());
    }
}

TEST(GraphFused, OnlyGraphsWhosePathsMixTheSameProperties)
{
    // handDoc's clips animate different nodes and axes, and a mask changes a path's ops.
    const Document hand = handDoc();
    Build b;
    EXPECT_FALSE(GraphEvaluator(hand, b.out(b.constant(0.5, b.clip("ramp"), b.clip("high")))).fused());
    const Document doc = rigDoc();
    Build m;
    MaskNode mask;
    mask.entries.push_back({2, true});
    const GraphNodeId masked = m.in(m.add(mask), m.clip("wide"), m.clip("near"));
    EXPECT_FALSE(GraphEvaluator(doc, m.out(masked)).fused());
}

}  // namespace
}  // namespace kinema
