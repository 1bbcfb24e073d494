// validateGraph (graph/validate_graph.h): every rule, each error naming the node and port.
#include "graph/validate_graph.h"

#include <gtest/gtest.h>

#include "tests/graph/graph_fixtures.h"

namespace kinema {
namespace {

using namespace kinema::testing;

// The single problem's text, "where: what".
std::string only(const BlendGraph& g, const Document& doc)
{
    const auto problems = validateGraph(g, doc);
    std::string text;
    for (const Problem& p : problems) text += (text.empty() ? "" : " | ") + p.where + ": " + p.what;
    EXPECT_EQ(problems.size(), 1u) << text;
    return text;
}

TEST(GraphValidation, AValidGraphHasNoProblems)
{
    Build b;
    const BlendGraph g = b.out(b.constant(0.5, b.clip("ramp"), b.clip("high")));
    EXPECT_TRUE(validateGraph(g, handDoc()).empty());
}

TEST(GraphValidation, NoOutput)
{
    Build b;
    b.clip("ramp");
    EXPECT_EQ(only(b.g, handDoc()), "graph \"g\": no output node");
}

TEST(GraphValidation, TwoOutputs)
{
    Build b;
    const GraphNodeId c = b.clip("ramp");
    b.in(b.add(OutputNode{}, "second"), c);
    const BlendGraph g = b.out(c);
    EXPECT_EQ(only(g, handDoc()), "graph \"g\", node 3 (output): a second output node (a graph has exactly one)");
}

TEST(GraphValidation, UnconnectedInputNamesTheNodeAndPort)
{
    Build b;
    const GraphNodeId fade = b.add(CrossfadeNode{}, "fade");
    b.in(fade, b.clip("ramp"));
    const BlendGraph g = b.out(fade);
    EXPECT_EQ(only(g, handDoc()), "graph \"g\", node 1 \"fade\" (crossfade), input \"b\": not connected");
}

TEST(GraphValidation, Cycle)
{
    Build b;
    const GraphNodeId t1 = b.add(TimeScaleNode{1});
    const GraphNodeId t2 = b.add(TimeScaleNode{1});
    b.in(t1, t2);
    b.in(t2, t1);
    const BlendGraph g = b.out(t1);
    EXPECT_NE(only(g, handDoc()).find("is on a cycle"), std::string::npos);
}

TEST(GraphValidation, MissingClip)
{
    Build b;
    const BlendGraph g = b.out(b.clip("run"));
    EXPECT_EQ(only(g, handDoc()), "graph \"g\", node 1 (clip): no clip named \"run\"");
}

TEST(GraphValidation, WeightOutOfRange)
{
    Build b;
    const BlendGraph g = b.out(b.additive(1.5, 0, b.clip("ramp"), b.clip("lift")));
    EXPECT_NE(only(g, handDoc()).find("node 3 (additive): weight 1.5"), std::string::npos);
    Build c;
    const BlendGraph h = c.out(c.constant(-0.1, c.clip("ramp"), c.clip("lift")));
    EXPECT_NE(only(h, handDoc()).find("node 3 (crossfade): weight -0.1"), std::string::npos);
}

TEST(GraphValidation, EdgesToMissingNodesOrPortsAndDoubleInputs)
{
    {
        Build b;
        const BlendGraph g = b.out(b.clip("ramp"));
        BlendGraph bad = g;
        bad.edges.push_back({9, 0, 2, 0});
        const auto problems = validateGraph(bad, handDoc());
        ASSERT_FALSE(problems.empty());
        EXPECT_EQ(problems[0].where + ": " + problems[0].what, "graph \"g\", edge 1: no node 9 to come from");
    }
    {
        Build b;
        const GraphNodeId c = b.clip("ramp");
        BlendGraph g = b.out(c);
        g.edges.push_back({c, 0, 2, 3});
        EXPECT_EQ(only(g, handDoc()), "graph \"g\", node 2 (output): no input port 3");
    }
    {
        Build b;
        const GraphNodeId c = b.clip("ramp");
        const GraphNodeId other = b.clip("high");
        BlendGraph g = b.out(c);
        g.edges.push_back({other, 0, 3, 0});
        EXPECT_NE(only(g, handDoc()).find("node 3 (output), input \"in\": connected twice"), std::string::npos);
    }
}

TEST(GraphValidation, WarpNeedsClipInputs)
{
    Build b;
    const GraphNodeId ts = b.add(TimeScaleNode{1});
    b.in(ts, b.clip("slow"));
    const BlendGraph g = b.out(b.timed(0, 1, true, b.clip("ramp"), ts));
    EXPECT_NE(only(g, handDoc()).find("input \"b\": a warped crossfade needs a Clip node here"), std::string::npos);
}

TEST(GraphValidation, MaskEntryMustBeASceneNode)
{
    Build b;
    MaskNode m;
    m.entries = {{42, false}};
    const GraphNodeId mask = b.add(m);
    const BlendGraph g = b.out(b.in(mask, b.clip("ramp"), b.clip("high")));
    EXPECT_EQ(only(g, handDoc()), "graph \"g\", node 1 (mask): no scene node with id 42");
}

TEST(GraphValidation, DuplicateNodeIdsAndBadTimedDuration)
{
    Build b;
    BlendGraph g = b.out(b.clip("ramp"));
    g.nodes.push_back({1, "again", OutputNode{}});
    const auto problems = validateGraph(g, handDoc());
    bool dup = false;
    for (const Problem& p : problems) dup |= p.what == "id 1 is used twice";
    EXPECT_TRUE(dup);
    Build c;
    const BlendGraph h = c.out(c.timed(0, 0, false, c.clip("ramp"), c.clip("high")));
    EXPECT_EQ(only(h, handDoc()), "graph \"g\", node 3 (crossfade): duration is not positive");
}

}  // namespace
}  // namespace kinema
