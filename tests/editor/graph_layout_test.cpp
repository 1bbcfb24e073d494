// The layered layout of never-placed graph nodes (editor/graph_layout.h), checked against
// positions worked out by hand.
#include <QtTest>

#include "editor/graph_layout.h"

using namespace kinema;
using namespace kinema::editor;

namespace {
GraphNode node(GraphNodeId id, GraphNodeParams params)
{
    GraphNode n;
    n.id = id;
    n.params = std::move(params);
    return n;
}
}  // namespace

class GraphLayoutTest : public QObject {
    Q_OBJECT
private slots:
    void columnsByDepthFromTheOutput()
    {
        // 1, 2 -> 3 (crossfade) -> 4 (output); 5 is a loose clip: depth 0, like the output.
        BlendGraph g;
        g.nodes = {node(1, ClipNode{}), node(2, ClipNode{}), node(3, CrossfadeNode{}), node(4, OutputNode{}), node(5, ClipNode{})};
        g.edges = {{1, 0, 3, 0}, {2, 0, 3, 1}, {3, 0, 4, 0}};
        const std::vector<LaidOutNode> expected = {{1, 0, 0}, {2, 0, 120}, {3, 220, 0}, {4, 440, 0}, {5, 440, 120}};
        QCOMPARE(layeredLayout(g), expected);
    }
    void longestPathDecidesTheColumn()
    {
        // 1 feeds the additive 2 directly and through the time scale 4: its longest path
        // (1-4-2-3) puts it left of 4, not beside it.
        BlendGraph g;
        g.nodes = {node(1, ClipNode{}), node(2, AdditiveNode{}), node(3, OutputNode{}), node(4, TimeScaleNode{})};
        g.edges = {{1, 0, 4, 0}, {4, 0, 2, 0}, {1, 0, 2, 1}, {2, 0, 3, 0}};
        const std::vector<LaidOutNode> expected = {{1, 0, 0}, {2, 200, 0}, {3, 300, 0}, {4, 100, 0}};
        QCOMPARE(layeredLayout(g, {100, 50}), expected);
    }
    void aCycleDoesNotLoop()
    {
        BlendGraph g;
        g.nodes = {node(1, TimeScaleNode{}), node(2, TimeScaleNode{})};
        g.edges = {{1, 0, 2, 0}, {2, 0, 1, 0}};
        QCOMPARE(layeredLayout(g).size(), std::size_t(2));
    }
};

QTEST_MAIN(GraphLayoutTest)
#include "graph_layout_test.moc"
