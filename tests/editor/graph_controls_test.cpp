// The controls on graph nodes (loop chip, a timed crossfade's start, duration and warp)
// and "Edit weight curve", driven by real mouse events (QTest, offscreen) and checked
// against the document: expected documents come from the model's own edits applied to the
// original with the values worked out by hand from the drag distance.
#include <QtTest>

#include <cmath>

#include "editor/channels.h"
#include "editor/curve_view.h"
#include "editor/document_model.h"
#include "editor/graph_items.h"
#include "editor/graph_view.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"
#include "graph_test_document.h"

using namespace kinema;
using namespace kinema::editor;
using namespace kinema::editor::test;

namespace {

CrossfadeNode timed()
{
    CrossfadeNode f;
    f.mode = CrossfadeMode::Timed;
    f.start = 1;
    f.duration = 0.5;
    return f;
}

CrossfadeNode curved()
{
    CrossfadeNode f;
    f.mode = CrossfadeMode::Curve;
    Key a, b;
    a.time = 0;
    a.value = 0;
    b.time = 1;
    b.value = 0.25;
    a.interpolation = b.interpolation = Interpolation::Linear;
    a.tangentMode = b.tangentMode = TangentMode::Linear;
    f.curve.keys = {a, b};
    return f;
}

// walk (1), run (2) -> timed fade (3) -> curve fade (5, b: run) -> out (4).
Document makeDocument()
{
    Document doc;
    for (const char* name : {"walk", "run"}) {
        Clip clip;
        clip.name = name;
        clip.duration = 1;
        doc = addClip(doc, clip);
    }
    BlendGraph g;
    g.name = "main";
    g.nodes = {placed(1, clipNode("walk"), 10, 10), placed(2, clipNode("run"), 10, 200), placed(3, timed(), 260, 60),
               placed(4, OutputNode{}, 760, 60), placed(5, curved(), 500, 60)};
    g.edges = {{1, 0, 3, 0}, {2, 0, 3, 1}, {3, 0, 5, 0}, {2, 0, 5, 1}, {5, 0, 4, 0}};
    return addGraph(doc, g);
}

}  // namespace

class GraphControlsTest : public QObject, GraphViewSlots {
    Q_OBJECT

    QPoint at(QPointF scenePos) const { return view->mapFromScene(scenePos); }
    void drag(QWidget* w, QPoint from, QPoint to)
    {
        QTest::mousePress(w, Qt::LeftButton, {}, from);
        for (int i = 1; i <= 4; ++i) QTest::mouseMove(w, from + (to - from) * i / 4);
        QTest::mouseRelease(w, Qt::LeftButton, {}, to);
    }
    QPoint control(GraphNodeId node, int c) const { return at(view->controlPos(node, c)); }

private slots:
    void init() { open(makeDocument()); }
    void cleanup() { close(); }

    void theLoopChipCyclesRepeatPingPongOnceOneStepEach()
    {
        const LoopMode expected[] = {LoopMode::PingPong, LoopMode::Once, LoopMode::Repeat};
        Document doc = original;
        for (int i = 0; i < 3; ++i) {
            QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, control(1, node_geometry::kLoop));
            ClipNode walk = clipNode("walk");
            walk.loop = expected[i];
            doc = setGraphNodeParams(doc, 0, 1, walk);
            QCOMPARE(model->document(), doc);
            QCOMPARE(model->history().size(), std::size_t(i + 2));
            QCOMPARE(model->history().label(static_cast<std::size_t>(i + 1)), std::string("Set loop mode"));
        }
    }
    void aTimedFadesStartAndDurationAreDraggedAndWarpClicked()
    {
        // 0.01 s per scene unit dragged: +40 units moves the start from 1 to 1.4.
        const QPoint start = control(3, node_geometry::kFadeStart);
        drag(view->viewport(), start, start + (at({40, 0}) - at({0, 0})));
        CrossfadeNode f = timed();
        f.start = 1.4;
        Document doc = setGraphNodeParams(original, 0, 3, f);
        QCOMPARE(model->document(), doc);
        QCOMPARE(model->history().size(), std::size_t(2));
        // -20 units: the duration from 0.5 to 0.3; far left it stops at 0.01 (it must be > 0).
        const QPoint duration = control(3, node_geometry::kFadeDuration);
        drag(view->viewport(), duration, duration - (at({20, 0}) - at({0, 0})));
        f.duration = 0.3;
        doc = setGraphNodeParams(doc, 0, 3, f);
        QCOMPARE(model->document(), doc);
        drag(view->viewport(), duration, duration - (at({500, 0}) - at({0, 0})));
        f.duration = 0.01;
        doc = setGraphNodeParams(doc, 0, 3, f);
        QCOMPARE(model->document(), doc);
        QCOMPARE(model->history().size(), std::size_t(4));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, control(3, node_geometry::kFadeWarp));
        f.warp = true;
        QCOMPARE(model->document(), setGraphNodeParams(doc, 0, 3, f));
        QCOMPARE(model->history().size(), std::size_t(5));
        QVERIFY(model->undo());
        QCOMPARE(model->document(), doc);
    }
    void doubleClickOpensTheWeightCurveAndACurveDragEditsTheGraph()
    {
        CurveView curves(*model);
        curves.resize(900, 500);
        curves.show();
        QVERIFY(QTest::qWaitForWindowExposed(&curves));
        // A timed fade has no curve: refused, nothing shown.
        QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, at(view->nodePos(3)));
        QCOMPARE(model->weightCurve().node, GraphNodeId(0));
        QVERIFY(view->lastRefusal().contains("Curve"));
        QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, at(view->nodePos(5)));
        QCOMPARE(model->weightCurve(), (DocumentModel::WeightCurve{original.graphs[0]->id, 5}));
        QCOMPARE(curves.channels().size(), std::size_t(1));
        QCOMPARE(curves.channels()[0].ref, CurveRef::weightCurve(0, 5));
        QCOMPARE(model->document(), original);  // opening it is no edit
        // Drag the key (1, 0.25) up by 0.5: 200 px per second, 100 px per unit.
        curves.setViewTransform(ViewTransform{-0.5, 2, 200, 100});
        const QPoint key(300, 175);
        drag(&curves, key, key - QPoint(0, 50));
        const auto& keys = std::get<CrossfadeNode>(model->document().graphs[0]->find(5)->params).curve.keys;
        QCOMPARE(keys.size(), std::size_t(2));
        QCOMPARE(keys[1].time, 1.0);
        QVERIFY2(std::abs(keys[1].value - 0.75) < 1e-9, qPrintable(QString::number(keys[1].value)));
        QCOMPARE(keys[0].time, 0.0);
        QCOMPARE(keys[0].value, 0.0);
        // Linear tangents follow the moved key: the secant (0.75 - 0) / 1.
        QVERIFY(std::abs(keys[0].outSlope - 0.75) < 1e-9);
        QVERIFY(model->document().clips[0].sharesWith(original.clips[0]));
        QCOMPARE(model->history().size(), std::size_t(2));
        // Above 1 is not a weight: the drag stops at the last value the graph accepts.
        drag(&curves, QPoint(300, 125), QPoint(300, 25));
        QVERIFY(std::get<CrossfadeNode>(model->document().graphs[0]->find(5)->params).curve.keys[1].value <= 1);
        while (model->undo()) {
        }
        QCOMPARE(model->document(), original);
        // Choosing a clip shows clips again.
        model->setCurrentClip(original.clips[0]->id);
        QCOMPARE(model->weightCurve().node, GraphNodeId(0));
        QCOMPARE(curves.channels().size(), std::size_t(0));
    }
};

QTEST_MAIN(GraphControlsTest)
#include "graph_controls_test.moc"
