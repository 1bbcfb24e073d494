// Watch (solo a branch): clicking a node's eye or pressing W makes what the viewport
// evaluates (editor/shown_pose.h, the viewport's own choice) the watched node's output.
// Checked against the node's clip sampled directly by model/evaluate (sampleClip) at the
// clip time worked out by hand from the node's start, speed and loop, an independent
// source, and against graph/'s evaluation of the branch (graph/branch.h).
#include <QtTest>

#include <algorithm>
#include <cmath>

#include "editor/document_model.h"
#include "editor/graph_items.h"
#include "editor/graph_view.h"
#include "editor/shown_pose.h"
#include "graph/branch.h"
#include "graph/evaluate_graph.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"
#include "model/evaluate.h"
#include "graph_test_document.h"

using namespace kinema;
using namespace kinema::editor;
using namespace kinema::editor::test;

namespace {

Curve line(double t0, double v0, double t1, double v1)
{
    Curve c;
    Key a, b;
    a.time = t0;
    a.value = v0;
    b.time = t1;
    b.value = v1;
    a.interpolation = b.interpolation = Interpolation::Linear;
    a.tangentMode = b.tangentMode = TangentMode::Linear;
    c.keys = {a, b};
    return c;
}

// Node "hip" (id 1). walk: hip.x from 0 to 2 over 2 s; run: hip.x = 10. Graph: walk node (1,
// start 0.25, speed 2, once) and run node (2) crossfaded 0.5 (3) into the output (4).
Document makeDocument()
{
    Document doc;
    Scene scene;
    scene.nodes.push_back({1, "hip", kNoNode, {}, {}, {1, 1, 1}, {}});
    doc.scene = scene;
    const double values[][2] = {{0, 2}, {10, 10}};
    const char* names[] = {"walk", "run"};
    for (int i = 0; i < 2; ++i) {
        Clip clip;
        clip.name = names[i];
        clip.duration = 2;
        Track t = makeTrack(1, TrackKind::Translation);
        t.curves[0] = line(0, values[i][0], 2, values[i][1]);
        clip.tracks.emplace_back(t);
        doc = addClip(doc, clip);
    }
    ClipNode walk;
    walk.clip = "walk";
    walk.start = 0.25;
    walk.speed = 2;
    walk.loop = LoopMode::Once;
    ClipNode run;
    run.clip = "run";
    BlendGraph g;
    g.name = "main";
    g.nodes = {placed(1, walk, 10, 10), placed(2, run, 10, 160), placed(3, CrossfadeNode{}, 260, 60), placed(4, OutputNode{}, 500, 60)};
    g.edges = {{1, 0, 3, 0}, {2, 0, 3, 1}, {3, 0, 4, 0}};
    return addGraph(doc, g);
}

}  // namespace

class GraphWatchTest : public QObject, GraphViewSlots {
    Q_OBJECT

    QPoint at(QPointF scenePos) const { return view->mapFromScene(scenePos); }
    // What the viewport would show at t.
    double shownX(double t) const
    {
        PoseSource poses;
        setShownContent(poses, *model);
        return poses.at(t).nodes[0].translation.x;
    }

private slots:
    void init() { open(makeDocument()); }
    void cleanup() { close(); }

    void clickingTheEyeShowsThatNodesOutputInTheViewport()
    {
        // The graph's output at t = 0.75: walk plays clip time 1 (hip.x 1), run 10, mixed 0.5.
        QCOMPARE(shownX(0.75), 0.5 * 1 + 0.5 * 10);
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->controlPos(1, node_geometry::kWatch)));
        QCOMPARE(model->watchedGraphNode(), GraphNodeId(1));
        const Clip& walk = *model->document().clips[0];
        for (double t : {0.0, 0.5, 0.75, 1.1, 2.0}) {
            const double clipTime = std::min(2.0, 2 * std::max(0.0, t - 0.25));  // start 0.25, speed 2, once
            const double direct = sampleClip(*model->document().scene, walk, clipTime).nodes[0].translation.x;
            QVERIFY2(std::abs(shownX(t) - direct) < 1e-12, qPrintable(QString("t %1: %2 vs %3").arg(t).arg(shownX(t)).arg(direct)));
            const GraphEvaluator branch(model->document(), branchGraph(*model->document().graphs[0], 1));
            QCOMPARE(shownX(t), branch.evaluate(t).nodes[0].translation.x);
        }
        // A view state: no edit, no undo entry.
        QCOMPARE(model->document(), original);
        QCOMPARE(model->history().size(), std::size_t(1));
        // Clicking the eye again shows the graph's output again.
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->controlPos(1, node_geometry::kWatch)));
        QCOMPARE(model->watchedGraphNode(), GraphNodeId(0));
        QCOMPARE(shownX(0.75), 5.5);
    }
    void wWatchesTheSelectedNodeOneAtATime()
    {
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->nodePos(1)));
        QTest::keyClick(view, Qt::Key_W);
        QCOMPARE(model->watchedGraphNode(), GraphNodeId(1));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->nodePos(2)));
        QTest::keyClick(view, Qt::Key_W);
        QCOMPARE(model->watchedGraphNode(), GraphNodeId(2));  // one at a time
        QCOMPARE(shownX(0.75), 10.0);                         // run alone
        QTest::keyClick(view, Qt::Key_W);
        QCOMPARE(model->watchedGraphNode(), GraphNodeId(0));
        QCOMPARE(model->history().size(), std::size_t(1));
    }
    void aDeletedOrLeftGraphEndsTheWatch()
    {
        model->setWatchedGraphNode(1);
        model->push(removeGraphNode(model->document(), 0, 1), "Delete graph nodes");
        QCOMPARE(model->watchedGraphNode(), GraphNodeId(0));
        model->undo();
        model->setWatchedGraphNode(2);
        model->setCurrentGraph(0);
        QCOMPARE(model->watchedGraphNode(), GraphNodeId(0));
    }
};

QTEST_MAIN(GraphWatchTest)
#include "graph_watch_test.moc"
