// Blend-graph edits (model/blend_graph_edits.h): each edit's effect, what it refuses, and
// that only the graph edited is copied.
#include "model/blend_graph_edits.h"

#include <gtest/gtest.h>

#include <limits>

#include "model/edits.h"

namespace kinema {
namespace {

ClipNode clipNode(std::string clip)
{
    ClipNode n;
    n.clip = std::move(clip);
    return n;
}

CrossfadeNode fade(double weight)
{
    CrossfadeNode n;
    n.weight = weight;
    return n;
}

Document baseDoc()
{
    Document doc;
    Scene scene;
    scene.nodes.push_back({1, "root", kNoNode, {}, {}, {1, 1, 1}, {}});
    doc.scene = scene;
    Clip walk;
    walk.name = "walk";
    walk.duration = 1;
    doc.clips.emplace_back(walk);
    BlendGraph g;
    g.name = "main";
    doc = addGraph(doc, g);
    doc = addGraphNode(doc, 0, {0, "a", clipNode("walk")});
    doc = addGraphNode(doc, 0, {0, "b", clipNode("walk")});
    doc = addGraphNode(doc, 0, {0, "fade", CrossfadeNode{}});
    doc = addGraphNode(doc, 0, {0, "out", OutputNode{}});
    return doc;
}

TEST(BlendGraphEdits, AddNodeGivesTheNextFreeId)
{
    const Document doc = baseDoc();
    ASSERT_EQ(doc.graphs[0]->nodes.size(), 4u);
    EXPECT_EQ(doc.graphs[0]->nodes[0].id, 1u);
    EXPECT_EQ(doc.graphs[0]->nodes[3].id, 4u);
    EXPECT_THROW(addGraphNode(doc, 0, {2, "dup", OutputNode{}}), EditError);
}

TEST(BlendGraphEdits, ConnectReplacesTheEdgeIntoAnInputAndRefusesCycles)
{
    Document doc = baseDoc();
    doc = connect(doc, 0, {1, 0, 3, 0});
    doc = connect(doc, 0, {2, 0, 3, 0});
    ASSERT_EQ(doc.graphs[0]->edges.size(), 1u);
    EXPECT_EQ(doc.graphs[0]->edges[0], (Edge{2, 0, 3, 0}));
    doc = addGraphNode(doc, 0, {0, "scale", TimeScaleNode{2}});
    doc = connect(doc, 0, {3, 0, 5, 0});
    try {
        connect(doc, 0, {5, 0, 3, 1});
        FAIL() << "a cycle was accepted";
    } catch (const EditError& e) {
        EXPECT_NE(std::string(e.what()).find("input \"b\""), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos) << e.what();
    }
    EXPECT_THROW(connect(doc, 0, {4, 0, 3, 1}), EditError);  // an output node has no output
    EXPECT_THROW(connect(doc, 0, {1, 0, 3, 2}), EditError);  // a crossfade has inputs 0 and 1
    EXPECT_THROW(connect(doc, 0, {1, 0, 9, 0}), EditError);  // no node 9
}

TEST(BlendGraphEdits, RemovingANodeRemovesItsEdges)
{
    Document doc = baseDoc();
    doc = connect(doc, 0, {1, 0, 3, 0});
    doc = connect(doc, 0, {2, 0, 3, 1});
    doc = connect(doc, 0, {3, 0, 4, 0});
    doc = removeGraphNode(doc, 0, 3);
    EXPECT_TRUE(doc.graphs[0]->edges.empty());
    EXPECT_EQ(doc.graphs[0]->nodes.size(), 3u);
    EXPECT_THROW(disconnect(doc, 0, {1, 0, 3, 0}), EditError);
}

TEST(BlendGraphEdits, ParametersAreCheckedAndKeepTheirKind)
{
    const Document doc = baseDoc();
    CrossfadeNode heavy;
    heavy.weight = 1.5;
    try {
        setGraphNodeParams(doc, 0, 3, heavy);
        FAIL() << "weight 1.5 was accepted";
    } catch (const EditError& e) {
        EXPECT_NE(std::string(e.what()).find("node 3 \"fade\" (crossfade): weight"), std::string::npos) << e.what();
    }
    EXPECT_THROW(setGraphNodeParams(doc, 0, 3, AdditiveNode{}), EditError);
    EXPECT_THROW(setGraphNodeParams(doc, 0, 1, clipNode("run")), EditError);  // no such clip
    const Document set = setGraphNodeParams(doc, 0, 3, fade(0.25));
    EXPECT_EQ(std::get<CrossfadeNode>(set.graphs[0]->nodes[2].params).weight, 0.25);
}

TEST(BlendGraphEdits, GraphNamesAreUniqueAndOnlyTheEditedGraphIsCopied)
{
    Document doc = baseDoc();
    BlendGraph other;
    other.name = "main";
    EXPECT_THROW(addGraph(doc, other), EditError);
    other.name = "second";
    doc = addGraph(doc, other);
    const Document renamed = renameGraphNode(doc, 0, 1, "left");
    EXPECT_TRUE(renamed.graphs[1].sharesWith(doc.graphs[1]));
    EXPECT_FALSE(renamed.graphs[0].sharesWith(doc.graphs[0]));
    EXPECT_TRUE(renamed.clips[0].sharesWith(doc.clips[0]));
    EXPECT_THROW(renameGraph(doc, 1, "main"), EditError);
    EXPECT_EQ(removeGraph(doc, 0).graphs.size(), 1u);
}

TEST(BlendGraphEdits, MoveSetsPositionsOfTheListedNodesOnly)
{
    const Document doc = baseDoc();
    const Document moved = moveGraphNodes(doc, 0, {{1, 10.5, -20}, {3, 300, 40}});
    const BlendGraph& g = *moved.graphs[0];
    EXPECT_EQ(g.nodes[0].x, 10.5);
    EXPECT_EQ(g.nodes[0].y, -20);
    EXPECT_EQ(g.nodes[2].x, 300);
    EXPECT_EQ(g.nodes[2].y, 40);
    EXPECT_EQ(g.nodes[1], doc.graphs[0]->nodes[1]);
    EXPECT_EQ(g.nodes[3], doc.graphs[0]->nodes[3]);
    EXPECT_EQ(g.nodes[0].params, doc.graphs[0]->nodes[0].params);
}

TEST(BlendGraphEdits, MoveRefusesUnknownNodesAndNonFinitePositions)
{
    const Document doc = baseDoc();
    EXPECT_THROW(moveGraphNodes(doc, 0, {{9, 1, 1}}), EditError);
    EXPECT_THROW(moveGraphNodes(doc, 0, {{1, std::numeric_limits<double>::quiet_NaN(), 0}}), EditError);
    EXPECT_THROW(moveGraphNodes(doc, 0, {{1, 0, std::numeric_limits<double>::infinity()}}), EditError);
    EXPECT_THROW(moveGraphNodes(doc, 1, {{1, 0, 0}}), EditError);
    // All or nothing: a bad entry after a good one changes nothing (the input is returned untouched).
    EXPECT_THROW(moveGraphNodes(doc, 0, {{1, 5, 5}, {9, 1, 1}}), EditError);
}

TEST(BlendGraphEdits, CommentFramesAreAddedChangedAndRemovedByIdAndCheckedForSize)
{
    Document doc = baseDoc();
    doc = addGraphFrame(doc, 0, {0, "legs", 10, 20, 300, 150, 0x336699});
    doc = addGraphFrame(doc, 0, {0, "arms", 400, 20, 200, 100, 0x993333});
    const BlendGraph& g = *doc.graphs[0];
    ASSERT_EQ(g.frames.size(), 2u);
    EXPECT_EQ(g.frames[0].id, 1u);
    EXPECT_EQ(g.frames[1].id, 2u);
    const Document before = doc;
    // Moved, resized and renamed in one setter; the nodes and the other frame keep their values.
    doc = setGraphFrame(doc, 0, {2, "hands", 410, 30, 250, 120, 0x993333});
    EXPECT_EQ(doc.graphs[0]->frames[1], (CommentFrame{2, "hands", 410, 30, 250, 120, 0x993333}));
    EXPECT_EQ(doc.graphs[0]->frames[0], before.graphs[0]->frames[0]);
    EXPECT_EQ(doc.graphs[0]->nodes, before.graphs[0]->nodes);
    EXPECT_THROW(setGraphFrame(doc, 0, {7, "none", 0, 0, 10, 10, 0}), EditError);
    EXPECT_THROW(setGraphFrame(doc, 0, {2, "flat", 0, 0, 10, 0, 0}), EditError);
    EXPECT_THROW(setGraphFrame(doc, 0, {2, "nan", std::numeric_limits<double>::quiet_NaN(), 0, 10, 10, 0}), EditError);
    EXPECT_THROW(addGraphFrame(doc, 0, {1, "dup", 0, 0, 10, 10, 0}), EditError);
    EXPECT_THROW(addGraphFrame(doc, 0, {0, "colour", 0, 0, 10, 10, 0x1000000}), EditError);
    doc = removeGraphFrame(doc, 0, 1);
    ASSERT_EQ(doc.graphs[0]->frames.size(), 1u);
    EXPECT_EQ(doc.graphs[0]->frames[0].id, 2u);
    EXPECT_THROW(removeGraphFrame(doc, 0, 1), EditError);
    // A duplicated graph (addGraph of a copy) keeps its frames.
    BlendGraph copy = *doc.graphs[0];
    copy.name = "copy";
    copy.id = 0;
    doc = addGraph(doc, copy);
    EXPECT_EQ(doc.graphs[1]->frames, doc.graphs[0]->frames);
}

// The key edits of model/edits.h reach a crossfade's weight curve through
// CurveRef::weightCurve, and refuse what the graph refuses.
TEST(BlendGraphEdits, KeyEditsOnAWeightCurveChangeOnlyThatCurveAndKeepItInRange)
{
    Document doc = baseDoc();
    CrossfadeNode curved;
    curved.mode = CrossfadeMode::Curve;
    curved.curve.keys = {{0, 0.25}, {2, 0.75}};
    doc = setGraphNodeParams(doc, 0, 3, curved);
    const CurveRef ref = CurveRef::weightCurve(0, 3);
    EXPECT_EQ(curveAt(doc, ref).keys.size(), 2u);
    const MoveResult moved = moveKeys(doc, ref, {1}, 0.5, 0.125);
    const auto& keys = std::get<CrossfadeNode>(moved.doc.graphs[0]->find(3)->params).curve.keys;
    ASSERT_EQ(keys.size(), 2u);
    EXPECT_EQ(keys[1].time, 2.5);
    EXPECT_EQ(keys[1].value, 0.875);
    EXPECT_EQ(keys[0].value, 0.25);
    EXPECT_TRUE(moved.doc.clips[0].sharesWith(doc.clips[0]));  // no clip is touched
    EXPECT_THROW(moveKeys(doc, ref, {1}, 0, 0.5), EditError);  // 1.25 is not a weight
    EXPECT_THROW(setKeyValue(doc, ref, 0, -0.1), EditError);
    EXPECT_THROW(deleteKeys(doc, ref, {0, 1}), EditError);     // a weight curve needs keys
    const Document one = insertKeyOnCurve(doc, ref, 1);
    EXPECT_EQ(curveAt(one, ref).keys.size(), 3u);
    EXPECT_THROW(curveAt(doc, CurveRef::weightCurve(0, 1)), EditError);  // a clip node has no weight curve
    EXPECT_THROW(curveAt(doc, CurveRef::weightCurve(5, 3)), EditError);
}

}  // namespace
}  // namespace kinema
