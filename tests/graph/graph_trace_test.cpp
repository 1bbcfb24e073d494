// traceGraph (graph/trace.h): the weights, clip times and fade progress the graph editor
// shows live, checked against hand calculations from the three.js rules in
// docs/BLEND-GRAPHS.md (a crossfade's factor multiplies every path below it; timed fades
// are linear over their duration; clip time = speed * (t - start) looped).
#include "graph/trace.h"

#include <gtest/gtest.h>

#include "tests/graph/graph_fixtures.h"

namespace kinema {
namespace {

using namespace kinema::testing;
constexpr double kEps = 1e-9;

std::size_t edgeIndex(const BlendGraph& g, GraphNodeId from, GraphNodeId to, int port)
{
    for (std::size_t i = 0; i < g.edges.size(); ++i)
        if (g.edges[i].fromNode == from && g.edges[i].toNode == to && g.edges[i].toPort == port) return i;
    ADD_FAILURE() << "no edge " << from << " -> " << to << ":" << port;
    return 0;
}

std::size_t nodeIndex(const BlendGraph& g, GraphNodeId id) { return static_cast<std::size_t>(g.indexOf(id)); }

TEST(GraphTrace, NestedConstantCrossfadesMultiplyDownTheEdges)
{
    // Crossfade(Crossfade(A, B, 0.3), C, 0.5): A 0.5 * 0.7 = 0.35, B 0.5 * 0.3 = 0.15, C 0.5.
    Build b;
    const GraphNodeId a = b.clip("ramp"), bb = b.clip("high"), c = b.clip("slow");
    const GraphNodeId inner = b.constant(0.3, a, bb);
    const GraphNodeId outer = b.constant(0.5, inner, c);
    const BlendGraph g = b.out(outer);
    const GraphNodeId out = g.nodes.back().id;
    const GraphTrace tr = traceGraph(GraphEvaluator(handDoc(), g), 0.7);
    EXPECT_NEAR(tr.edgeWeight[edgeIndex(g, a, inner, 0)], 0.35, kEps);
    EXPECT_NEAR(tr.edgeWeight[edgeIndex(g, bb, inner, 1)], 0.15, kEps);
    EXPECT_NEAR(tr.edgeWeight[edgeIndex(g, inner, outer, 0)], 0.5, kEps);
    EXPECT_NEAR(tr.edgeWeight[edgeIndex(g, c, outer, 1)], 0.5, kEps);
    EXPECT_NEAR(tr.edgeWeight[edgeIndex(g, outer, out, 0)], 1.0, kEps);
    EXPECT_NEAR(tr.nodeWeight[nodeIndex(g, inner)], 0.5, kEps);
    EXPECT_NEAR(tr.nodeWeight[nodeIndex(g, out)], 1.0, kEps);
    EXPECT_FALSE(tr.fadeProgress[nodeIndex(g, inner)]);  // constant: no progress
    ASSERT_TRUE(tr.clip[nodeIndex(g, c)]);
    EXPECT_NEAR(tr.clip[nodeIndex(g, c)]->time, 0.7, kEps);
    EXPECT_NEAR(tr.clip[nodeIndex(g, c)]->duration, 4.0, kEps);
    EXPECT_FALSE(tr.clip[nodeIndex(g, inner)]);
}

TEST(GraphTrace, ATimedCrossfadeHalfwayGivesHalfAndHalf)
{
    // Fade from 1 s over 2 s: at t = 2 (half the duration in) a and b each carry 0.5.
    Build b;
    const GraphNodeId a = b.clip("ramp"), c = b.clip("slow");
    const GraphNodeId fade = b.timed(1, 2, false, a, c);
    const BlendGraph g = b.out(fade);
    const GraphEvaluator ev(handDoc(), g);
    const GraphTrace half = traceGraph(ev, 2.0);
    EXPECT_NEAR(half.edgeWeight[edgeIndex(g, a, fade, 0)], 0.5, kEps);
    EXPECT_NEAR(half.edgeWeight[edgeIndex(g, c, fade, 1)], 0.5, kEps);
    EXPECT_NEAR(*half.fadeProgress[nodeIndex(g, fade)], 0.5, kEps);
    // ramp repeats every 2 s, slow every 4 s: at 2.5 s they play 0.5 and 2.5; fade 0.75.
    const GraphTrace later = traceGraph(ev, 2.5);
    EXPECT_NEAR(later.clip[nodeIndex(g, a)]->time, 0.5, kEps);
    EXPECT_NEAR(later.clip[nodeIndex(g, c)]->time, 2.5, kEps);
    EXPECT_NEAR(*later.fadeProgress[nodeIndex(g, fade)], 0.75, kEps);
    EXPECT_NEAR(later.edgeWeight[edgeIndex(g, a, fade, 0)], 0.25, kEps);
    EXPECT_NEAR(*traceGraph(ev, 0.5).fadeProgress[nodeIndex(g, fade)], 0.0, kEps);  // before the fade
    EXPECT_NEAR(*traceGraph(ev, 4.0).fadeProgress[nodeIndex(g, fade)], 1.0, kEps);  // after it
}

TEST(GraphTrace, AnAdditiveLayerCarriesItsWeightAndAClipFeedingTwoInputsSumsThem)
{
    Build b;
    const GraphNodeId base = b.clip("ramp"), layer = b.clip("lift");
    const GraphNodeId add = b.additive(0.4, 0, base, layer);
    const BlendGraph g = b.out(add);
    const GraphTrace tr = traceGraph(GraphEvaluator(handDoc(), g), 1.0);
    EXPECT_NEAR(tr.edgeWeight[edgeIndex(g, base, add, 0)], 1.0, kEps);
    EXPECT_NEAR(tr.edgeWeight[edgeIndex(g, layer, add, 1)], 0.4, kEps);

    Build twice;  // one clip on both sides of a 0.25 crossfade: 0.75 on a, 0.25 on b
    const GraphNodeId clip = twice.clip("ramp");
    const GraphNodeId fade = twice.constant(0.25, clip, clip);
    const BlendGraph g2 = twice.out(fade);
    const GraphTrace t2 = traceGraph(GraphEvaluator(handDoc(), g2), 1.0);
    EXPECT_NEAR(t2.edgeWeight[edgeIndex(g2, clip, fade, 0)], 0.75, kEps);
    EXPECT_NEAR(t2.edgeWeight[edgeIndex(g2, clip, fade, 1)], 0.25, kEps);
    EXPECT_NEAR(t2.nodeWeight[nodeIndex(g2, clip)], 1.0, kEps);
    EXPECT_NEAR(t2.clip[nodeIndex(g2, clip)]->weight, 0.75, kEps);  // the heaviest path's time
}

TEST(GraphTrace, ALooseBranchCarriesNothing)
{
    Build b;
    const GraphNodeId used = b.clip("ramp");
    const GraphNodeId loose = b.clip("high");
    const GraphNodeId scaled = b.in(b.add(TimeScaleNode{2}), loose);
    const BlendGraph g = b.out(used);
    const GraphTrace tr = traceGraph(GraphEvaluator(handDoc(), g), 0.5);
    EXPECT_NEAR(tr.edgeWeight[edgeIndex(g, loose, scaled, 0)], 0.0, kEps);
    EXPECT_NEAR(tr.nodeWeight[nodeIndex(g, loose)], 0.0, kEps);
    EXPECT_FALSE(tr.clip[nodeIndex(g, loose)]);
    EXPECT_NEAR(tr.clip[nodeIndex(g, used)]->time, 0.5, kEps);
}

}  // namespace
}  // namespace kinema
