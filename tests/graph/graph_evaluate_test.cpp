// GraphEvaluator (graph/evaluate_graph.h) on hand-computed cases, one group per node kind.
// Expected values are worked out in the comments from three.js's rules
// (../shared/research/threejs-semantics.md §3-6); tests/conformance/graph_recipe_test.cpp
// checks the same rules against three.js itself.
#include "graph/evaluate_graph.h"

#include <gtest/gtest.h>

#include "graph/validate_graph.h"
#include "tests/graph/graph_fixtures.h"

namespace kinema {
namespace {

using namespace kinema::testing;
constexpr double kEps = 1e-9;

double ax(const Document& doc, const BlendGraph& g, double t) { return GraphEvaluator(doc, g).evaluate(t).nodes[0].translation.x; }

TEST(GraphClipNode, StartSpeedAndLoopModes)
{
    const Document doc = handDoc();
    {
        Build b;
        const BlendGraph g = b.out(b.clip("ramp"));
        EXPECT_NEAR(ax(doc, g, 0.5), 0.5, kEps);
        EXPECT_NEAR(ax(doc, g, 2.5), 0.5, kEps);  // LoopRepeat: [0, D)
        EXPECT_NEAR(ax(doc, g, 2.0), 0.0, kEps);  // exactly at D the first frame shows
    }
    {
        Build b;  // speed = timeScale
        const BlendGraph g = b.out(b.clip("ramp", 0, 2));
        EXPECT_NEAR(ax(doc, g, 0.5), 1.0, kEps);
    }
    {
        Build b;  // start = startAt: frame 0 until then
        const BlendGraph g = b.out(b.clip("ramp", 1));
        EXPECT_NEAR(ax(doc, g, 0.5), 0.0, kEps);
        EXPECT_NEAR(ax(doc, g, 1.5), 0.5, kEps);
    }
    {
        Build b;  // negative start: already playing
        const BlendGraph g = b.out(b.clip("ramp", -0.5));
        EXPECT_NEAR(ax(doc, g, 0.25), 0.75, kEps);
    }
    {
        Build b;
        const BlendGraph g = b.out(b.clip("ramp", 0, 1, LoopMode::PingPong));
        EXPECT_NEAR(ax(doc, g, 2.5), 1.5, kEps);  // odd loop: D - time
        EXPECT_NEAR(ax(doc, g, 4.5), 0.5, kEps);
    }
    {
        Build b;
        const BlendGraph g = b.out(b.clip("ramp", 0, 1, LoopMode::Once));
        EXPECT_NEAR(ax(doc, g, 3.0), 2.0, kEps);  // clampWhenFinished: the end pose
    }
}

TEST(GraphClipNode, TrimPlaysAPartOfTheClip)
{
    const Document doc = handDoc();
    Build b;
    ClipNode n;
    n.clip = "ramp";
    n.trim = TrimRange{0.5, 1.5};
    const BlendGraph g = b.out(b.add(n));
    EXPECT_NEAR(ax(doc, g, 0.0), 0.5, kEps);
    EXPECT_NEAR(ax(doc, g, 1.25), 0.75, kEps);  // repeat over the 1 s span: 0.5 + 0.25
}

TEST(GraphCrossfade, ConstantWeightIsANormalisedBlendAndFillsTheRestBelowOne)
{
    const Document doc = handDoc();
    Build b;
    const BlendGraph g = b.out(b.constant(0.25, b.clip("ramp"), b.clip("high")));
    const Pose p = GraphEvaluator(doc, g).evaluate(1);
    // a.x: both animate it, W = 0.75 + 0.25 = 1: 0.75 * 1 + 0.25 * 10.
    EXPECT_NEAR(p.nodes[0].translation.x, 3.25, kEps);
    // b.x: only "high" (weight 0.25), W < 1, so 0.25 * 5 + 0.75 * rest (0).
    EXPECT_NEAR(p.nodes[1].translation.x, 1.25, kEps);
    // c: not animated, rest.
    EXPECT_EQ(p.nodes[2].translation, glm::dvec3(0.0));
}

TEST(GraphCrossfade, CurveWeightFollowsTheCurveClamped)
{
    const Document doc = handDoc();
    Build b;
    CrossfadeNode n;
    n.mode = CrossfadeMode::Curve;
    n.curve = line(0, 0, 2, 1);
    const BlendGraph g = b.out(b.in(b.add(n), b.clip("ramp", 0, 1, LoopMode::Once), b.clip("high")));
    EXPECT_NEAR(ax(doc, g, 1), 0.5 * 1 + 0.5 * 10, kEps);
    EXPECT_NEAR(ax(doc, g, 5), 10, kEps);
}

TEST(GraphCrossfade, TimedTransitionGoesFromAToB)
{
    const Document doc = handDoc();
    Build b;
    const BlendGraph g = b.out(b.timed(1, 2, false, b.clip("ramp", 0, 1, LoopMode::Once), b.clip("high")));
    EXPECT_NEAR(ax(doc, g, 0.5), 0.5, kEps);           // before the start: a only
    EXPECT_NEAR(ax(doc, g, 2.0), 0.5 * 2 + 0.5 * 10, kEps);  // halfway
    EXPECT_NEAR(ax(doc, g, 3.5), 10, kEps);            // after: b only
    // b.x is only in "high": weight 0.5 halfway fills with the rest (0).
    EXPECT_NEAR(GraphEvaluator(doc, g).evaluate(2).nodes[1].translation.x, 2.5, kEps);
}

TEST(GraphCrossfade, WarpRampsBothTimeScalesAsCrossFadeToWithWarp)
{
    // ramp (D = 2) to slow (D = 4) over [0, 1]: ramp's time scale goes 1 -> 2/4, slow's
    // 4/2 -> 1. Clip times at 0.5: ramp 0.5 - 0.0625 = 0.4375, slow 1 - 0.125 = 0.875;
    // at 1: slow 1.5; afterwards slow plays at its own speed again: 2.5 at t = 2.
    const Document doc = handDoc();
    Build b;
    const BlendGraph g = b.out(b.timed(0, 1, true, b.clip("ramp"), b.clip("slow")));
    EXPECT_NEAR(ax(doc, g, 0.5), 0.5 * 0.4375 + 0.5 * 0.875, 1e-7);
    EXPECT_NEAR(ax(doc, g, 1.0), 1.5, 1e-7);
    EXPECT_NEAR(ax(doc, g, 2.0), 2.5, 1e-7);
}

TEST(GraphAdditive, LayerIsADifferenceAgainstItsReferenceFrame)
{
    const Document doc = handDoc();
    {
        // base ramp: a = (t, 0, 0); layer lift: y = 1 + t, reference t = 0 so y - 1 = t
        // (x and z have no keys: rest - rest = 0). Weight 0.5 at t = 1: (1, 0.5, 0).
        Build b;
        const BlendGraph g = b.out(b.additive(0.5, 0, b.clip("ramp"), b.clip("lift")));
        EXPECT_NEAR(GraphEvaluator(doc, g).evaluate(1).nodes[0].translation.y, 0.5, kEps);
        EXPECT_NEAR(GraphEvaluator(doc, g).evaluate(1).nodes[0].translation.x, 1.0, kEps);
    }
    {
        // Rotation: slerp(identity, q_ref^-1 * q, w) after the base (the rest here).
        Build b;
        const BlendGraph g = b.out(b.additive(0.5, 0, b.clip("ramp"), b.clip("turn", 0, 1, LoopMode::Once)));
        const Quat q = GraphEvaluator(doc, g).evaluate(1).nodes[0].rotation;
        const Quat want = aboutZ(std::numbers::pi / 4);
        EXPECT_NEAR(q.z, want.z, kEps);
        EXPECT_NEAR(q.w, want.w, kEps);
    }
    {
        // Reference at the clip's end: at t = 1 the layer adds nothing.
        Build b;
        const BlendGraph g = b.out(b.additive(1, 1, b.clip("ramp"), b.clip("turn", 0, 1, LoopMode::Once)));
        const Quat q = GraphEvaluator(doc, g).evaluate(1).nodes[0].rotation;
        EXPECT_NEAR(std::abs(q.w), 1, kEps);
    }
}

TEST(GraphAdditive, PropertyAndMorphWeightLayersAddTheirDifference)
{
    // layer "fade": opacity 0.2 -> 1.0 and morph weight 0 -> 1 over 2 s, reference t = 0
    // (0.2 and 0). Neither is in the base, so each starts from its rest value (opacity 0,
    // the node has no weights: 0). At t = 1 with weight 0.5: opacity 0 + 0.5 (0.6 - 0.2)
    // = 0.2, weight 0 + 0.5 (0.5 - 0) = 0.25.
    Document doc = handDoc();
    Track opacity = makeTrack(1, TrackKind::Property);
    opacity.property = ".material.opacity";
    opacity.curves[0] = line(0, 0.2, 2, 1.0);
    Track weights = makeTrack(1, TrackKind::Weights, 1);
    weights.curves[0] = line(0, 0, 2, 1);
    doc.clips.emplace_back(clip("fade", 2, {opacity, weights}));
    Build b;
    const BlendGraph g = b.out(b.additive(0.5, 0, b.clip("ramp"), b.clip("fade")));
    const NodePose a = GraphEvaluator(doc, g).evaluate(1).nodes[0];
    ASSERT_EQ(a.properties.size(), 1u);
    EXPECT_EQ(a.properties[0].first, ".material.opacity");
    EXPECT_NEAR(a.properties[0].second, 0.2, kEps);
    ASSERT_EQ(a.weights.size(), 1u);
    EXPECT_NEAR(a.weights[0], 0.25, kEps);
    EXPECT_NEAR(a.translation.x, 1.0, kEps);  // the base ramp
}

TEST(GraphMask, MaskedBranchOnlyForChosenNodesOrSubtrees)
{
    const Document doc = handDoc();
    for (const bool subtree : {false, true}) {
        Build b;
        MaskNode m;
        m.entries = {{1, subtree}};
        const BlendGraph g = b.out(b.in(b.add(m), b.clip("high"), b.clip("ramp")));
        const Pose p = GraphEvaluator(doc, g).evaluate(1);
        EXPECT_NEAR(p.nodes[0].translation.x, 10, kEps);  // a: from "high"
        // b: from "high" only when the mask takes a's sub-tree; "ramp" does not animate b.
        EXPECT_NEAR(p.nodes[1].translation.x, subtree ? 5 : 0, kEps);
    }
}

TEST(GraphTimeScale, ScalesTheTimeItsInputSees)
{
    const Document doc = handDoc();
    Build b;
    const GraphNodeId ts = b.add(TimeScaleNode{2});
    b.in(ts, b.clip("ramp", 0.25));
    const BlendGraph g = b.out(ts);
    EXPECT_NEAR(ax(doc, g, 0.5), 0.75, kEps);  // input time 1, clip started at 0.25
}

TEST(GraphEvaluation, IsPureAndDeterministic)
{
    const Document doc = handDoc();
    Build b;
    const BlendGraph g = b.out(b.additive(0.5, 0, b.timed(0.5, 1, true, b.clip("ramp"), b.clip("slow")), b.clip("lift")));
    const GraphEvaluator e(doc, g);
    GraphScratch scratch;
    Pose p1, p2;
    e.evaluate(0.7, scratch, p1);
    e.evaluate(3.3, scratch, p2);
    e.evaluate(0.7, scratch, p2);
    EXPECT_EQ(p1, p2);
    EXPECT_EQ(GraphEvaluator(doc, g).evaluate(0.7), p1);
}

TEST(GraphEvaluation, AnInvalidGraphIsRefused)
{
    const Document doc = handDoc();
    Build b;
    b.clip("ramp");
    EXPECT_THROW(GraphEvaluator(doc, b.g), GraphError);
}

}  // namespace
}  // namespace kinema
