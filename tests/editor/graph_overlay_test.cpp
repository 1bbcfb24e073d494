// The graph editor's overlay: graph/'s validation problems on nodes, ports and in the
// Problems panel; three.js's live-or-bake status per node; and the live weights, driven by the document's time as the timeline sets it and
// read back the way a user reads it: the tooltip shown when hovering a wire or a node
// (a real QHelpEvent at the item's position). The expected figures are worked out by hand
// from the crossfade rule in docs/BLEND-GRAPHS.md (a timed fade from `start` over
// `duration` gives b the weight (t - start) / duration and a the rest).
#include <QApplication>
#include <QHelpEvent>
#include <QToolTip>
#include <QTreeWidget>
#include <QtTest>

#include "editor/document_model.h"
#include "editor/graph_items.h"
#include "editor/graph_view.h"
#include "editor/problems_panel.h"
#include "graph_test_document.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"

using namespace kinema;
using namespace kinema::editor;
using namespace kinema::editor::test;

namespace {

// walk (3 s) -> fade a, run (1.5 s) -> fade b, fade -> out; the fade is timed from 1 s over 2 s.
Document makeDocument()
{
    CrossfadeNode fade;
    fade.mode = CrossfadeMode::Timed;
    fade.start = 1;
    fade.duration = 2;
    ClipNode walk, run;
    walk.clip = "walk";
    run.clip = "run";
    BlendGraph g;
    g.name = "fade";
    g.nodes = {placed(1, walk, 10, 10), placed(2, run, 10, 200), placed(3, fade, 300, 80), placed(4, OutputNode{}, 560, 80)};
    g.edges = {{1, 0, 3, 0}, {2, 0, 3, 1}, {3, 0, 4, 0}};
    return clipsAndGraph({{"walk", 3.0}, {"run", 1.5}}, g);
}

}  // namespace

class GraphOverlayTest : public QObject {
    Q_OBJECT

    DocumentModel* model = nullptr;
    GraphView* view = nullptr;

    // The tooltip a hover at scene point p shows.
    QString hover(QPointF p)
    {
        QToolTip::hideText();
        const QPoint at = view->mapFromScene(p);
        QTest::mouseMove(view->viewport(), at);
        QHelpEvent help(QEvent::ToolTip, at, view->viewport()->mapToGlobal(at));
        QApplication::sendEvent(view->viewport(), &help);
        return QToolTip::isVisible() ? QToolTip::text() : QString();
    }
    QString hoverWire(GraphNodeId from, GraphNodeId to, int port)
    {
        return hover(EdgeItem::wire(view->portPos(from, true, 0), view->portPos(to, false, port)).pointAtPercent(0.5));
    }

private slots:
    void init()
    {
        model = new DocumentModel;
        model->reset(makeDocument());
        view = showGraphView(*model, {900, 500});
        QVERIFY(view->isVisible());
    }
    void cleanup()
    {
        delete view;
        delete model;
    }

    void halfwayThroughALinearCrossfadeBothWiresCarryAHalf()
    {
        model->setTime(2.0);  // (2 - 1) / 2 = 0.5 of the fade
        QCOMPARE(hoverWire(1, 3, 0), QStringLiteral("weight 0.500"));
        QCOMPARE(hoverWire(2, 3, 1), QStringLiteral("weight 0.500"));
        QCOMPARE(hoverWire(3, 4, 0), QStringLiteral("weight 1.000"));
        // Both wires into the fade are drawn alike, thinner than the full one out of it.
        QCOMPARE(view->edgeItem({1, 0, 3, 0})->pen().widthF(), view->edgeItem({2, 0, 3, 1})->pen().widthF());
        QVERIFY(view->edgeItem({1, 0, 3, 0})->pen().widthF() < view->edgeItem({3, 0, 4, 0})->pen().widthF());
        // The fade's progress and each clip's local time: walk plays 2 s of 3, run (1.5 s,
        // repeating) 2 - 1.5 = 0.5 s.
        QVERIFY2(hover(view->nodePos(3)).contains(QStringLiteral("fade 50.0%")), qPrintable(hover(view->nodePos(3))));
        QVERIFY2(hover(view->nodePos(1)).contains(QStringLiteral("clip time 2.000 of 3.000 s, weight 0.500")),
                 qPrintable(hover(view->nodePos(1))));
        QVERIFY2(hover(view->nodePos(2)).contains(QStringLiteral("clip time 0.500 of 1.500 s, weight 0.500")),
                 qPrintable(hover(view->nodePos(2))));
    }
    void theWiresFollowTheTime()
    {
        model->setTime(0.5);  // before the fade: all of a
        QCOMPARE(hoverWire(1, 3, 0), QStringLiteral("weight 1.000"));
        QCOMPARE(hoverWire(2, 3, 1), QStringLiteral("weight 0.000"));
        model->setTime(2.5);  // 0.75 of the fade
        QCOMPARE(hoverWire(1, 3, 0), QStringLiteral("weight 0.250"));
        QCOMPARE(hoverWire(2, 3, 1), QStringLiteral("weight 0.750"));
        model->setTime(4.0);  // after it: all of b
        QCOMPARE(hoverWire(2, 3, 1), QStringLiteral("weight 1.000"));
        QCOMPARE(model->history().size(), std::size_t(1));  // watching edits nothing
    }
    void anEditedFadeShowsItsNewWeightsAtOnce()
    {
        model->setTime(2.0);
        CrossfadeNode constant;
        constant.weight = 0.2;
        model->push(setGraphNodeParams(model->document(), 0, 3, constant), "Set");
        QCOMPARE(hoverWire(1, 3, 0), QStringLiteral("weight 0.800"));
        QCOMPARE(hoverWire(2, 3, 1), QStringLiteral("weight 0.200"));
    }

    void aDisconnectedInputIsMarkedOnItsPortAndListedInProblems()
    {
        ProblemsPanel problems(*model);
        QCOMPARE(problems.graphProblems().size(), std::size_t(0));
        // Click run's wire into the fade and delete it: input b of the fade is then free.
        const QPointF mid = EdgeItem::wire(view->portPos(2, true, 0), view->portPos(3, false, 1)).pointAtPercent(0.5);
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(mid));
        QTest::keyClick(view, Qt::Key_Delete);
        QCOMPARE(model->document().graphs[0]->edges, (std::vector<Edge>{{1, 0, 3, 0}, {3, 0, 4, 0}}));
        QCOMPARE(view->overlay().problemsOn(3, 1), std::vector<std::string>{"not connected"});
        QVERIFY(view->overlay().problemsOn(3, 0).empty());
        QVERIFY(!view->overlay().hasProblem(1));
        QVERIFY2(hover(view->nodePos(3)).contains(QStringLiteral("not connected")), qPrintable(hover(view->nodePos(3))));
        // The graph cannot be evaluated now: no live weights, no three.js status.
        QCOMPARE(view->overlay().threeStatus(1), GraphOverlay::Three::Unknown);
        QCOMPARE(view->edgeItem({1, 0, 3, 0})->toolTip(), QString());
        // The Problems panel lists it after the (no) findings; choosing it selects the node.
        QCOMPARE(problems.graphProblems().size(), std::size_t(1));
        QTreeWidgetItem* row = problems.list()->topLevelItem(0);
        QVERIFY(row);
        QCOMPARE(row->text(ProblemsPanel::kMessage), QStringLiteral("not connected"));
        QCOMPARE(row->text(ProblemsPanel::kTrack), QStringLiteral("input b"));
        QVERIFY(row->text(ProblemsPanel::kNode).startsWith(QStringLiteral("node 3")));
        model->setCurrentGraphNode(0);
        problems.list()->setCurrentItem(row);
        QCOMPARE(model->currentGraphNode(), GraphNodeId(3));
        QCOMPARE(view->selectedNodes(), (std::set<GraphNodeId>{3}));
        // Undo: the problem goes from the view and the panel.
        QVERIFY(model->undo());
        QVERIFY(!view->overlay().hasProblem(3));
        QCOMPARE(problems.list()->topLevelItemCount(), 0);
    }
    void eachNodeSaysWhetherThreeJsPlaysItLive()
    {
        // A timed crossfade of two clips is crossFadeTo: three.js plays every node live.
        for (GraphNodeId id : {1u, 2u, 3u, 4u}) QCOMPARE(view->overlay().threeStatus(id), GraphOverlay::Three::Live);
        QVERIFY(hover(view->nodePos(3)).contains(QStringLiteral("three.js: plays live from the recipe")));
        // A weight curve would need setEffectiveWeight every frame (docs/BLEND-GRAPHS.md): bake.
        CrossfadeNode curve;
        curve.mode = CrossfadeMode::Curve;
        Key key;
        key.value = 0.3;
        curve.curve.keys = {key};
        model->push(setGraphNodeParams(model->document(), 0, 3, curve), "Set");
        QCOMPARE(view->overlay().threeStatus(3), GraphOverlay::Three::BakeNode);
        QCOMPARE(view->overlay().threeStatus(1), GraphOverlay::Three::BakeGraph);
        const QString tip = hover(view->nodePos(3));
        QVERIFY2(tip.contains(QStringLiteral("must be baked")) && tip.contains(QStringLiteral("setEffectiveWeight every frame")),
                 qPrintable(tip));
        QVERIFY(hover(view->nodePos(1)).contains(QStringLiteral("the graph must be baked")));
    }
};

QTEST_MAIN(GraphOverlayTest)
#include "graph_overlay_test.moc"
