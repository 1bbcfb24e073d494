// threeRecipe (graph/recipe.h): actions, weights, fades and blend modes for graphs three.js
// can express, and the reasons for those it cannot. Whether three.js then plays it as
// the graph is tests/conformance/graph_recipe_test.cpp.
#include "graph/recipe.h"

#include <gtest/gtest.h>

#include "tests/graph/graph_fixtures.h"

namespace kinema {
namespace {

using namespace kinema::testing;

TEST(GraphRecipe, ConstantAndTimedCrossfadesAndAdditiveLayers)
{
    const Document doc = handDoc();
    Build b;
    const GraphNodeId fade = b.timed(1, 0.5, true, b.clip("ramp"), b.clip("slow", 1, 1.5));
    const GraphNodeId mix = b.constant(0.25, fade, b.clip("high", 0, 1, LoopMode::PingPong));
    const BlendGraph g = b.out(b.additive(0.5, 0.25, mix, b.clip("lift")));
    const ThreeRecipe r = threeRecipe(GraphEvaluator(doc, g));
    ASSERT_TRUE(r.expressible()) << r.bakeReasons.front();
    ASSERT_EQ(r.actions.size(), 4u);
    EXPECT_EQ(r.actions[0].clip, "ramp");
    EXPECT_DOUBLE_EQ(r.actions[0].weight, 0.75);
    ASSERT_TRUE(r.actions[0].fade);
    EXPECT_FALSE(r.actions[0].fade->in);
    EXPECT_EQ(r.actions[1].clip, "slow");
    EXPECT_TRUE(r.actions[1].fade->in);
    EXPECT_DOUBLE_EQ(r.actions[1].startAt, 1);
    EXPECT_DOUBLE_EQ(r.actions[1].timeScale, 1.5);
    EXPECT_EQ(r.actions[2].clip, "high");
    EXPECT_DOUBLE_EQ(r.actions[2].weight, 0.25);
    EXPECT_EQ(r.actions[2].loop, LoopMode::PingPong);
    EXPECT_FALSE(r.actions[2].fade);
    EXPECT_TRUE(r.actions[3].additive);
    EXPECT_DOUBLE_EQ(r.actions[3].weight, 0.5);
    EXPECT_DOUBLE_EQ(r.actions[3].referenceTime, 0.25);
    ASSERT_EQ(r.warps.size(), 1u);
    EXPECT_EQ(r.warps[0].from, 0u);
    EXPECT_EQ(r.warps[0].to, 1u);
}

TEST(GraphRecipe, GraphsThreeJsCannotExpressSayWhy)
{
    const Document doc = handDoc();
    {
        Build b;
        MaskNode m;
        m.entries = {{1, true}};
        const GraphNodeId mask = b.add(m, "upper");
        const BlendGraph g = b.out(b.in(mask, b.clip("ramp"), b.clip("high")));
        const ThreeRecipe r = threeRecipe(GraphEvaluator(doc, g));
        ASSERT_EQ(r.bakeReasons.size(), 1u);
        EXPECT_NE(r.bakeReasons[0].find("node 1 \"upper\" (mask)"), std::string::npos) << r.bakeReasons[0];
        EXPECT_TRUE(r.actions.empty());
    }
    {
        Build b;
        const GraphNodeId ts = b.add(TimeScaleNode{2});
        b.in(ts, b.clip("ramp"));
        EXPECT_FALSE(threeRecipe(GraphEvaluator(doc, b.out(ts))).expressible());
    }
    {
        Build b;  // two timed fades on one path
        const GraphNodeId inner = b.timed(0, 1, false, b.clip("ramp"), b.clip("high"));
        const BlendGraph g = b.out(b.timed(2, 1, false, inner, b.clip("slow")));
        const ThreeRecipe r = threeRecipe(GraphEvaluator(doc, g));
        ASSERT_FALSE(r.expressible());
        EXPECT_NE(r.bakeReasons[0].find("2 timed crossfades"), std::string::npos) << r.bakeReasons[0];
    }
    {
        Build b;
        ClipNode n;
        n.clip = "ramp";
        n.trim = TrimRange{0, 1};
        EXPECT_FALSE(threeRecipe(GraphEvaluator(doc, b.out(b.add(n)))).expressible());
    }
}

}  // namespace
}  // namespace kinema
