// branchGraph (graph/branch.h): a watched node's output. Compared with the node's clip
// sampled directly by model/evaluate (sampleClip) at the clip time worked out by hand from
// the Clip node's start, speed and loop, and with hand-computed crossfades.
#include "graph/branch.h"

#include <gtest/gtest.h>

#include "graph/evaluate_graph.h"
#include "graph/validate_graph.h"
#include "graph_fixtures.h"
#include "model/evaluate.h"

namespace kinema {
namespace {

using testing::Build;
using testing::handDoc;

TEST(GraphBranch, AWatchedClipNodeIsItsClipAtItsOwnClipTime)
{
    const Document doc = handDoc();
    Build b;
    const GraphNodeId ramp = b.clip("ramp", 0.5, 2, LoopMode::Once);  // clip time 2 (t - 0.5), held at 2
    const GraphNodeId high = b.clip("high");
    const GraphNodeId fade = b.constant(0.25, ramp, high);
    const BlendGraph g = b.out(fade);
    const GraphEvaluator watched(doc, branchGraph(g, ramp));
    for (double t : {0.0, 0.6, 1.0, 1.4, 3.0}) {
        const double clipTime = std::min(2.0, 2 * std::max(0.0, t - 0.5));
        const Pose expected = sampleClip(*doc.scene, *doc.clips[0], clipTime);
        const Pose got = watched.evaluate(t);
        for (std::size_t n = 0; n < expected.nodes.size(); ++n)
            EXPECT_NEAR(got.nodes[n].translation.x, expected.nodes[n].translation.x, 1e-12) << "t " << t << " node " << n;
    }
    // The whole graph mixes in "high" (a.x = 10) with 0.25: not what the watch shows.
    EXPECT_NEAR(GraphEvaluator(doc, g).evaluate(1.0).nodes[0].translation.x, 0.75 * 1 + 0.25 * 10, 1e-12);
}

TEST(GraphBranch, WatchingACrossfadeIsItsMixAndTheOutputIsTheGraph)
{
    const Document doc = handDoc();
    Build b;
    const GraphNodeId inner = b.constant(0.5, b.clip("ramp"), b.clip("high"));
    const GraphNodeId outer = b.constant(0.8, inner, b.clip("lift"));
    const BlendGraph g = b.out(outer);
    // inner at t = 1: a.x = 0.5 * 1 + 0.5 * 10, alone (the outer fade's 0.2 is not applied).
    EXPECT_NEAR(GraphEvaluator(doc, branchGraph(g, inner)).evaluate(1).nodes[0].translation.x, 5.5, 1e-12);
    const GraphNodeId output = g.nodes.back().id;
    EXPECT_EQ(branchGraph(g, output), g);
    EXPECT_THROW(branchGraph(g, 99), GraphError);
}

TEST(GraphBranch, AProblemOutsideTheBranchDoesNotStopIt)
{
    const Document doc = handDoc();
    Build b;
    const GraphNodeId ramp = b.clip("ramp");
    const GraphNodeId loose = b.add(CrossfadeNode{});  // no inputs, feeds nothing
    const BlendGraph g = b.out(b.constant(0.5, ramp, b.clip("high")));
    ASSERT_FALSE(validateGraph(g, doc).empty());
    const BlendGraph branch = branchGraph(g, ramp);
    EXPECT_TRUE(validateGraph(branch, doc).empty());
    EXPECT_EQ(branch.find(loose), nullptr);
    EXPECT_NEAR(GraphEvaluator(doc, branch).evaluate(1.5).nodes[0].translation.x, 1.5, 1e-12);
}

}  // namespace
}  // namespace kinema
