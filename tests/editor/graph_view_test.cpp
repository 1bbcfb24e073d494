// The graph editor driven by real mouse and key events (QTest, offscreen) on a small graph
// built here; every expected document comes from the model's own edits
// (model/blend_graph_edits.h) applied to the original document.
#include <QApplication>
#include <QLineEdit>
#include <QListWidget>
#include <QMimeData>
#include <QTreeWidget>
#include <QWheelEvent>
#include <QtTest>

#include <cmath>

#include "editor/document_model.h"
#include "editor/graph_items.h"
#include "editor/graph_layout.h"
#include "editor/graph_view.h"
#include "editor/outliner.h"
#include "io/kinema_file.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"
#include "graph_test_document.h"

using namespace kinema;
using namespace kinema::editor;
using namespace kinema::editor::test;

namespace {

// walk (1) and run (2) clips; 1 -> fade (3) input a; fade -> slow (5, time scale) -> out (4).
// Fade's input b is free.
Document makeDocument()
{
    BlendGraph g;
    g.name = "main";
    g.nodes = {placed(1, clipNode("walk"), 10, 10), placed(2, clipNode("run"), 10, 160), placed(3, CrossfadeNode{}, 260, 60),
               placed(4, OutputNode{}, 740, 60), placed(5, TimeScaleNode{}, 500, 60)};
    g.edges = {{1, 0, 3, 0}, {3, 0, 5, 0}, {5, 0, 4, 0}};
    return clipsAndGraph({{"walk", 1.0}, {"run", 1.0}}, g);
}

}  // namespace

class GraphViewTest : public QObject {
    Q_OBJECT

    DocumentModel* model = nullptr;
    GraphView* view = nullptr;
    Document original;

    QPoint at(QPointF scenePos) const { return view->mapFromScene(scenePos); }
    void drag(QPoint from, QPoint to)
    {
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, from);
        for (int i = 1; i <= 4; ++i) QTest::mouseMove(view->viewport(), from + (to - from) * i / 4);
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, to);
    }
    void dragPorts(GraphNodeId a, bool aOut, int aPort, GraphNodeId b, bool bOut, int bPort)
    {
        drag(at(view->portPos(a, aOut, aPort)), at(view->portPos(b, bOut, bPort)));
    }
    void expectRefused(const QString& because)
    {
        QCOMPARE(model->document(), original);
        QCOMPARE(model->history().size(), std::size_t(1));
        QVERIFY2(view->lastRefusal().contains(because), qPrintable(view->lastRefusal()));
    }

private slots:
    void init()
    {
        model = new DocumentModel;
        model->reset(makeDocument());
        view = showGraphView(*model, {1100, 600});
        original = model->document();
        QVERIFY(view->isVisible());
    }
    void cleanup()
    {
        delete view;
        delete model;
    }

    void aPortDragConnectsExactlyThoseTwoPorts()
    {
        dragPorts(2, true, 0, 3, false, 1);
        QCOMPARE(model->document(), kinema::connect(original, 0, {2, 0, 3, 1}));
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(view->lastRefusal(), QString());
        // Dragging from the input end works the same way.
        model->undo();
        dragPorts(3, false, 1, 2, true, 0);
        QCOMPARE(model->document(), kinema::connect(original, 0, {2, 0, 3, 1}));
    }
    void aCycleIsRefused()
    {
        dragPorts(5, true, 0, 3, false, 1);  // slow already takes fade's output
        expectRefused("cycle");
    }
    void anOccupiedInputIsRefusedNotReplaced()
    {
        dragPorts(2, true, 0, 3, false, 0);  // fade's input a is walk's
        expectRefused("connected already");
    }
    void anInputToAnInputIsRefused()
    {
        dragPorts(3, false, 1, 4, false, 0);
        expectRefused("input to an input");
    }
    void tabThenCrossAddsACrossfadeAtTheCursor()
    {
        const QPoint cursor(400, 420);
        QTest::mouseMove(view->viewport(), cursor);
        QTest::keyClick(view, Qt::Key_Tab);
        QVERIFY(view->palette());
        auto* filter = view->palette()->findChild<QLineEdit*>();
        QVERIFY(filter);
        QTest::keyClicks(filter, QStringLiteral("cross"));
        QTest::keyClick(filter, Qt::Key_Return);
        const QPointF scenePos = view->mapToScene(cursor);
        QCOMPARE(model->document(), addGraphNode(original, 0, placed(0, CrossfadeNode{}, scenePos.x(), scenePos.y())));
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().label(1), std::string("Add graph node"));
    }
    void typingAClipNameAddsThatClip()
    {
        const QPoint cursor(300, 500);
        QTest::mouseMove(view->viewport(), cursor);
        QTest::keyClick(view, Qt::Key_Tab);
        QVERIFY(view->palette());
        auto* filter = view->palette()->findChild<QLineEdit*>();
        QTest::keyClicks(filter, QStringLiteral("run"));
        QTest::keyClick(filter, Qt::Key_Return);
        const QPointF scenePos = view->mapToScene(cursor);
        QCOMPARE(model->document(), addGraphNode(original, 0, placed(0, clipNode("run"), scenePos.x(), scenePos.y())));
    }
    void thePaletteMatchesSubsequences()
    {
        QCOMPARE(view->paletteEntries(QStringLiteral("tsc")), QStringList{QStringLiteral("Time scale")});
        QCOMPARE(view->paletteEntries(QStringLiteral("clip")), (QStringList{QStringLiteral("Clip: walk"), QStringLiteral("Clip: run")}));
    }
    void deleteRemovesTheNodeAndItsEdgesAndUndoRestores()
    {
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->nodePos(3)));
        QCOMPARE(model->currentGraphNode(), GraphNodeId(3));
        QTest::keyClick(view, Qt::Key_Delete);
        const Document expected = removeGraphNode(original, 0, 3);
        QCOMPARE(model->document(), expected);
        QCOMPARE(model->document().graphs[0]->edges, (std::vector<Edge>{{5, 0, 4, 0}}));
        QCOMPARE(model->history().size(), std::size_t(2));
        QVERIFY(model->undo());
        QCOMPARE(model->document(), original);
    }
    void clickingAnEdgeAndDeleteDisconnectsIt()
    {
        const QPointF mid = EdgeItem::wire(view->portPos(5, true, 0), view->portPos(4, false, 0)).pointAtPercent(0.5);
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(mid));
        QVERIFY(view->selectedEdge());
        QTest::keyClick(view, Qt::Key_Delete);
        QCOMPARE(model->document(), kinema::disconnect(original, 0, {5, 0, 4, 0}));
    }
    void aNodeDragMovesByTheDragDistanceAndIsOneStep()
    {
        const QPoint from = at(view->nodePos(1));
        drag(from, from + QPoint(50, 30));
        const double zoom = view->transform().m11();  // 1 unless zoomed
        const Document once = moveGraphNodes(original, 0, {{1, 10 + 50 / zoom, 10 + 30 / zoom}});
        QCOMPARE(model->document(), once);
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().label(1), std::string("Move graph nodes"));
        const QPoint again = at(view->nodePos(1));
        drag(again, again + QPoint(-20, 40));
        QCOMPARE(model->document(), moveGraphNodes(once, 0, {{1, 10 + 30 / zoom, 10 + 70 / zoom}}));
        QCOMPARE(model->history().size(), std::size_t(3));
        QVERIFY(model->undo());
        QCOMPARE(model->document(), once);
    }
    void ctrlClickSelectsSeveralAndTheyMoveTogether()
    {
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->nodePos(1)));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::ControlModifier, at(view->nodePos(2)));
        QCOMPARE(view->selectedNodes(), (std::set<GraphNodeId>{1, 2}));
        const QPoint from = at(view->nodePos(2));
        drag(from, from + QPoint(40, -10));
        const double zoom = view->transform().m11();
        QCOMPARE(model->document(), moveGraphNodes(original, 0, {{1, 10 + 40 / zoom, 10 - 10 / zoom}, {2, 10 + 40 / zoom, 160 - 10 / zoom}}));
        QCOMPARE(model->history().size(), std::size_t(2));
    }
    void choosingANodeElsewhereSelectsIt()
    {
        model->setCurrentGraphNode(5);
        QCOMPARE(view->selectedNodes(), (std::set<GraphNodeId>{5}));
        QTest::keyClick(view, Qt::Key_Delete);
        QCOMPARE(model->document(), removeGraphNode(original, 0, 5));
    }
    void wheelZoomsAboutTheCursorAndHomeFramesAll()
    {
        const QPoint cursor(300, 200);
        const QPointF under = view->mapToScene(cursor);
        for (int i = 0; i < 3; ++i) {
            QWheelEvent wheel(cursor, view->viewport()->mapToGlobal(cursor), QPoint(), QPoint(0, 240), Qt::NoButton,
                              Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(view->viewport(), &wheel);
        }
        QVERIFY(view->transform().m11() > 2);
        const QPointF now = view->mapToScene(cursor);
        QVERIFY2(std::abs(now.x() - under.x()) < 1 && std::abs(now.y() - under.y()) < 1, "the point under the cursor moved");
        QVERIFY(!view->viewport()->rect().contains(at(view->portPos(4, false, 0))));  // zoomed in: out is off screen
        QTest::keyClick(view, Qt::Key_Home);
        for (GraphNodeId id : {1u, 2u, 3u, 4u, 5u}) {
            QVERIFY(view->viewport()->rect().contains(at(view->nodePos(id))));
            QVERIFY(view->viewport()->rect().contains(at(view->portPos(id, false, 0))));
        }
        QCOMPARE(model->history().size(), std::size_t(1));
    }
    void theDemoGraphShowsWithoutAnEditAndConnectsLikeTheModel()
    {
        const Document demo = loadKinema(KINEMA_SOURCE_DIR "/resources/demo.kinema");
        const int index = demo.graphIndex("nod_look_recipe");
        QVERIFY(index >= 0);
        model->reset(demo);
        model->setCurrentGraph(model->document().graphs[static_cast<std::size_t>(index)]->id);  // ids are given on reset
        const Document shown = model->document();
        QCOMPARE(model->history().size(), std::size_t(1));
        // Its output's input is fed: a second edge into it is refused.
        const BlendGraph& g = *shown.graphs[static_cast<std::size_t>(index)];
        GraphNodeId out = 0, loose = 0;
        for (const GraphNode& n : g.nodes)
            if (std::holds_alternative<OutputNode>(n.params)) out = n.id;
        QVERIFY(out != 0);
        QVERIFY(g.inputEdge(out, 0));
        for (const GraphNode& n : g.nodes)
            if (n.id != g.inputEdge(out, 0)->fromNode && hasOutput(n.params)) loose = n.id;
        dragPorts(loose, true, 0, out, false, 0);
        QCOMPARE(model->document(), shown);
        QVERIFY(view->lastRefusal().contains("connected already"));
    }
    void unplacedNodesAreLaidOutAndTheFirstMoveStoresWhatIsShown()
    {
        // The same graph as an older file has it: no positions.
        Document doc = original;
        std::vector<GraphNodePosition> origin;
        for (const GraphNode& n : doc.graphs[0]->nodes) origin.push_back({n.id, 0, 0});
        doc = moveGraphNodes(doc, 0, origin);
        model->reset(doc);
        model->setCurrentGraph(doc.graphs[0]->id);
        QCOMPARE(model->history().size(), std::size_t(1));  // showing pushes nothing
        // Depths from the output: walk 3, run 0 (loose), fade 2, slow 1, out 0 (graph_layout.h);
        // run comes before out in the last column.
        QCOMPARE(view->portPos(1, true, 0), QPointF(0, 0) + node_geometry::outputPort());
        QCOMPARE(view->portPos(3, false, 0), QPointF(220, 0) + node_geometry::inputPort(0));
        QCOMPARE(view->portPos(2, true, 0), QPointF(660, 0) + node_geometry::outputPort());
        QCOMPARE(view->portPos(4, false, 0), QPointF(660, 120) + node_geometry::inputPort(0));
        const QPoint from = at(view->nodePos(3));
        drag(from, from + QPoint(0, 200));
        const double dy = 200 / view->transform().m22();
        QCOMPARE(model->document(),
                 moveGraphNodes(doc, 0, {{1, 0, 0}, {2, 660, 0}, {3, 220, dy}, {4, 660, 120}, {5, 440, 0}}));
    }
    void aBoxSelectsTheNodesItTouchesAndCtrlAdds()
    {
        drag(at({0, 130}), at({200, 300}));  // empty space between walk and run, over run
        QCOMPARE(view->selectedNodes(), (std::set<GraphNodeId>{2}));
        QTest::mousePress(view->viewport(), Qt::LeftButton, Qt::ControlModifier, at({250, 40}));
        QTest::mouseMove(view->viewport(), at({280, 60}));
        QTest::mouseMove(view->viewport(), at({300, 70}));
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, Qt::ControlModifier, at({300, 70}));
        QCOMPARE(view->selectedNodes(), (std::set<GraphNodeId>{2, 3}));
        QCOMPARE(model->history().size(), std::size_t(1));
    }
    void copyPasteKeepsTheInternalEdgesWithNewIdsInThisAndAnotherGraph()
    {
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->nodePos(1)));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::ControlModifier, at(view->nodePos(3)));
        QTest::keyClick(view, Qt::Key_C, Qt::ControlModifier);
        const QPoint cursor(500, 400);
        QTest::mouseMove(view->viewport(), cursor);
        QTest::keyClick(view, Qt::Key_V, Qt::ControlModifier);
        // walk's corner goes to the cursor, the fade keeps its offset (+250, +50); the edge
        // walk -> fade a is copied between the new ids 6 and 7, fade -> slow (to a node left
        // behind) is not.
        const QPointF p = view->mapToScene(cursor);
        Document expected = addGraphNode(original, 0, placed(0, clipNode("walk"), p.x(), p.y()));
        expected = addGraphNode(expected, 0, placed(0, CrossfadeNode{}, p.x() + 250, p.y() + 50));
        expected = kinema::connect(expected, 0, {6, 0, 7, 0});
        QCOMPARE(model->document(), expected);
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(view->selectedNodes(), (std::set<GraphNodeId>{6, 7}));
        // Into another graph: ids from its own numbering.
        BlendGraph other;
        other.name = "other";
        other.nodes = {placed(1, OutputNode{}, 600, 50)};
        model->push(addGraph(model->document(), other), "Add graph");
        const Document before = model->document();
        model->setCurrentGraph(before.graphs[1]->id);
        QTest::mouseMove(view->viewport(), cursor);
        QTest::keyClick(view, Qt::Key_V, Qt::ControlModifier);
        Document there = addGraphNode(before, 1, placed(0, clipNode("walk"), p.x(), p.y()));
        there = addGraphNode(there, 1, placed(0, CrossfadeNode{}, p.x() + 250, p.y() + 50));
        there = kinema::connect(there, 1, {2, 0, 3, 0});
        QCOMPARE(model->document(), there);
    }
    void duplicateAndCutAreOneStepEach()
    {
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->nodePos(1)));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::ControlModifier, at(view->nodePos(3)));
        QTest::keyClick(view, Qt::Key_D, Qt::ControlModifier);
        Document expected = addGraphNode(original, 0, placed(0, clipNode("walk"), 40, 40));
        expected = addGraphNode(expected, 0, placed(0, CrossfadeNode{}, 290, 90));
        expected = kinema::connect(expected, 0, {6, 0, 7, 0});
        QCOMPARE(model->document(), expected);
        QCOMPARE(model->history().size(), std::size_t(2));
        QVERIFY(model->undo());
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->nodePos(3)));
        QTest::keyClick(view, Qt::Key_X, Qt::ControlModifier);
        QCOMPARE(model->document(), removeGraphNode(original, 0, 3));
        QCOMPARE(model->history().label(model->history().index()), std::string("Cut graph nodes"));
    }
    void aLooseNodeDroppedOnAWireGoesIntoIt()
    {
        model->push(addGraphNode(original, 0, placed(0, TimeScaleNode{}, 300, 400)), "Add");  // node 6
        const Document added = model->document();
        const QPoint from = at(view->nodePos(6));
        drag(from, from + (at({640, 90}) - at({300, 400})));  // its body over the wire slow -> out
        const GraphNode& moved = *model->document().graphs[0]->find(6);
        Document expected = moveGraphNodes(added, 0, {{6, moved.x, moved.y}});
        QVERIFY(std::abs(moved.x - 640) < 2 && std::abs(moved.y - 90) < 2);
        expected = kinema::disconnect(expected, 0, {5, 0, 4, 0});
        expected = kinema::connect(expected, 0, {5, 0, 6, 0});
        expected = kinema::connect(expected, 0, {6, 0, 4, 0});
        QCOMPARE(model->document(), expected);
        QCOMPARE(model->history().size(), std::size_t(3));  // the add, then move + insert as one
        QVERIFY(model->undo());
        QCOMPARE(model->document(), added);
    }
    void aWireDraggedIntoEmptySpaceAddsAFittingNodeConnected()
    {
        const QPointF empty(120, 420);
        dragPorts(3, false, 1, 3, false, 1);  // a click on a port: nothing
        drag(at(view->portPos(3, false, 1)), at(empty));
        QVERIFY(view->palette());
        const QStringList fits = view->paletteEntries({});
        QVERIFY(!fits.contains(QStringLiteral("Output")));  // an input needs a node with an output
        QVERIFY(fits.contains(QStringLiteral("Clip: run")));
        auto* filter = view->palette()->findChild<QLineEdit*>();
        QTest::keyClicks(filter, QStringLiteral("run"));
        QTest::keyClick(filter, Qt::Key_Return);
        const QPointF p = view->mapToScene(at(empty));
        Document expected = addGraphNode(original, 0, placed(0, clipNode("run"), p.x(), p.y()));
        expected = kinema::connect(expected, 0, {6, 0, 3, 1});
        QCOMPARE(model->document(), expected);
        QCOMPARE(model->history().size(), std::size_t(2));
        // From an output, only kinds with an input fit: no clips.
        drag(at(view->portPos(2, true, 0)), at({120, 560}));
        QVERIFY(view->palette());
        const QStringList fromOutput = view->paletteEntries({});
        QVERIFY(fromOutput.contains(QStringLiteral("Output")));
        QVERIFY(!fromOutput.filter(QStringLiteral("Clip")).size());
    }
    void aClipDraggedFromTheOutlinerAddsAClipNode()
    {
        Outliner outliner(*model);
        const ClipId run = model->document().clips[1]->id;
        QTreeWidgetItem* item = outliner.itemFor(Outliner::ClipItem, run);
        QVERIFY(item);
        QTreeWidget* tree = outliner.tree();
        const QModelIndex section = tree->model()->index(tree->indexOfTopLevelItem(item->parent()), 0);
        const QModelIndex index = tree->model()->index(item->parent()->indexOfChild(item), 0, section);
        std::unique_ptr<QMimeData> mime(tree->model()->mimeData({index}));
        QVERIFY(mime && mime->hasFormat(QString::fromLatin1(kClipIdMime)));
        const QPoint drop(200, 450);
        QDragEnterEvent enter(drop, Qt::CopyAction, mime.get(), Qt::LeftButton, {});
        QApplication::sendEvent(view->viewport(), &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent dropEvent(QPointF(drop), Qt::CopyAction, mime.get(), Qt::LeftButton, {});
        QApplication::sendEvent(view->viewport(), &dropEvent);
        const QPointF p = view->mapToScene(drop);
        QCOMPARE(model->document(), addGraphNode(original, 0, placed(0, clipNode("run"), p.x(), p.y())));
    }
    void fFramesTheSelectionAndLLaysTheGraphOut()
    {
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->nodePos(1)));
        QTest::keyClick(view, Qt::Key_F);
        QVERIFY(view->transform().m11() > 1.5);
        QVERIFY(view->viewport()->rect().contains(at(view->portPos(1, true, 0))));
        QVERIFY(!view->viewport()->rect().contains(at(view->portPos(4, false, 0))));
        QCOMPARE(model->history().size(), std::size_t(1));
        QTest::keyClick(view, Qt::Key_L);
        std::vector<GraphNodePosition> laid;
        for (const LaidOutNode& l : layeredLayout(*original.graphs[0])) laid.push_back({l.node, l.x + 40, l.y + 40});
        QCOMPARE(model->document(), moveGraphNodes(original, 0, laid));
        QCOMPARE(model->history().size(), std::size_t(2));
    }
    void aWeightSliderDragIsOneStep()
    {
        // The fade's parameter row spans scene x 266 .. 424 (node at 260, 6 in, 158 wide).
        const QPoint from = at({266 + 158 * 0.25, 94}), to = at({266 + 158 * 0.8, 94});
        drag(from, to);
        const double fraction = (view->mapToScene(to).x() - 266) / 158;
        CrossfadeNode expected;
        expected.weight = std::round(fraction * 100) / 100;
        QCOMPARE(expected.weight, 0.8);
        QCOMPARE(model->document(), setGraphNodeParams(original, 0, 3, expected));
        QCOMPARE(model->history().size(), std::size_t(2));
        // A clip's speed: 0.01 per scene unit dragged.
        const QPoint speedFrom = at({60, 44 + 10});
        drag(speedFrom, speedFrom + (at({110, 54}) - at({60, 54})));
        ClipNode faster = clipNode("walk");
        faster.speed = 1.5;
        QCOMPARE(model->document(), setGraphNodeParams(setGraphNodeParams(original, 0, 3, expected), 0, 1, faster));
        QCOMPARE(model->history().size(), std::size_t(3));
    }
    void theMinimapShowsWhenNodesAreOutOfViewAndAClickGoesThere()
    {
        QVERIFY(view->minimapRect().isEmpty());  // 1100 x 600 shows the whole graph at 1:1
        for (int i = 0; i < 3; ++i) {
            const QPoint c(100, 100);
            QWheelEvent wheel(c, view->viewport()->mapToGlobal(c), QPoint(), QPoint(0, 240), Qt::NoButton, Qt::NoModifier,
                              Qt::NoScrollPhase, false);
            QApplication::sendEvent(view->viewport(), &wheel);
        }
        QVERIFY(!view->viewport()->rect().contains(at(view->nodePos(4))));
        const QRectF map = view->minimapRect();
        QVERIFY(!map.isEmpty());
        QVERIFY(QRectF(view->viewport()->rect()).contains(map));
        // The map spans the nodes' bounds (walk's corner to out's far corner, each item
        // 6 units bigger for its ports): out's title centre lies at that fraction of it.
        const QRectF all(QPointF(10 - 6, 10 - 6), QPointF(740 + 170 + 6, 160 + 88 + 6));
        const QPointF out = view->nodePos(4);
        const QPoint click(static_cast<int>(map.left() + map.width() * (out.x() - all.left()) / all.width()),
                           static_cast<int>(map.top() + map.height() * (out.y() - all.top()) / all.height()));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, click);
        const QPoint now = at(out);
        const QPoint centre = view->viewport()->rect().center();
        QVERIFY2(std::abs(now.x() - centre.x()) < 30 && std::abs(now.y() - centre.y()) < 30, "out is not centred");
        QCOMPARE(model->history().size(), std::size_t(1));
        QCOMPARE(view->selectedNodes(), std::set<GraphNodeId>{});
    }
    void aLinkIsCheckedWhileDragging()
    {
        // Over fade's input b (free): green, no reason; over its input a (taken): red, why.
        const QPoint from = at(view->portPos(5, true, 0));
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, from);
        QTest::mouseMove(view->viewport(), from + QPoint(20, 20));
        QTest::mouseMove(view->viewport(), at(view->portPos(3, false, 1)));  // slow feeds... a cycle
        QVERIFY2(view->wireHint().contains("cycle"), qPrintable(view->wireHint()));
        QCOMPARE(view->draggedWirePen().color(), QColor(240, 70, 70));
        QTest::mouseMove(view->viewport(), at({600, 450}));
        QCOMPARE(view->wireHint(), QString());
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, at(view->portPos(3, false, 1)));
        expectRefused("cycle");
        const QPoint run = at(view->portPos(2, true, 0));
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, run);
        QTest::mouseMove(view->viewport(), run + QPoint(20, 0));
        QTest::mouseMove(view->viewport(), at(view->portPos(3, false, 0)));
        QVERIFY2(view->wireHint().contains("connected already"), qPrintable(view->wireHint()));
        QTest::mouseMove(view->viewport(), at(view->portPos(3, false, 1)));
        QCOMPARE(view->wireHint(), QString());
        QCOMPARE(view->draggedWirePen().color(), QColor(90, 220, 120));
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, at(view->portPos(3, false, 1)));
        QCOMPARE(model->document(), kinema::connect(original, 0, {2, 0, 3, 1}));
    }
};

QTEST_MAIN(GraphViewTest)
#include "graph_view_test.moc"
