// The curve editor's preview of a blend graph's output (editor/graph_output_preview.h):
// with a graph current the curve view shows, read only, the curves graph/ evaluates. The
// samples are checked against GraphEvaluator at the sample times, against a hand mix of
// the crossfade, and, for a graph that is one clip or while a Clip node is watched, against
// that clip sampled directly by model/evaluate (sampleClip) at the hand-computed clip time:
// sources independent of the preview's own code.
#include <QtTest>

#include <algorithm>
#include <cmath>

#include "editor/curve_editor.h"
#include "editor/curve_view.h"
#include "editor/document_model.h"
#include "graph/branch.h"
#include "graph/evaluate_graph.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"
#include "model/evaluate.h"
#include "model/rotation.h"
#include "graph_test_document.h"

using namespace kinema;
using namespace kinema::editor;
using namespace kinema::editor::test;

namespace {

Key key(double t, double v, Interpolation interpolation = Interpolation::Linear)
{
    Key k;
    k.time = t;
    k.value = v;
    k.interpolation = interpolation;
    k.tangentMode = interpolation == Interpolation::Linear ? TangentMode::Linear : TangentMode::Free;
    return k;
}

// Node "hip" (id 1). walk: hip.x from 0 to 2 over 2 s (linear); run: hip.x = 10. Graph
// "main": walk (node 1, start 0.25, speed 2, once) and run (node 2) crossfaded 0.5 (node 3)
// into the output (4). Graph "solo": a Clip node of "turn" (once) into an output; turn, 24
// fps, 1.5 s, has a cubic hip.y and a linear quaternion rotation about a tilted axis.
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
        t.curves[0].edit().keys = {key(0, values[i][0]), key(2, values[i][1])};
        clip.tracks.emplace_back(t);
        doc = addClip(doc, clip);
    }
    Clip turn;
    turn.name = "turn";
    turn.duration = 1.5;
    turn.fps = 24;
    Track move = makeTrack(1, TrackKind::Translation);
    Key a = key(0, 0, Interpolation::Cubic), b = key(1.5, 3, Interpolation::Cubic);
    a.outSlope = 4;
    b.inSlope = -1;
    move.curves[1].edit().keys = {a, b};
    turn.tracks.emplace_back(move);
    Track spin = makeTrack(1, TrackKind::QuatRotation);
    QuatKey q0, q1;
    q0.time = 0;
    q0.value = quatFromEuler({0.2, 0.1, 0}, EulerOrder::XYZ);
    q1.time = 1.5;
    q1.value = quatFromEuler({0.3, 1.9, -0.7}, EulerOrder::XYZ);
    spin.rotation.edit().keys = {q0, q1};
    turn.tracks.emplace_back(spin);
    doc = addClip(doc, turn);

    ClipNode walk = clipNode("walk");
    walk.start = 0.25;
    walk.speed = 2;
    walk.loop = LoopMode::Once;
    BlendGraph g;
    g.name = "main";
    g.nodes = {placed(1, walk, 10, 10), placed(2, clipNode("run"), 10, 160), placed(3, CrossfadeNode{}, 260, 60),
               placed(4, OutputNode{}, 500, 60)};
    g.edges = {{1, 0, 3, 0}, {2, 0, 3, 1}, {3, 0, 4, 0}};
    doc = addGraph(doc, g);
    ClipNode once = clipNode("turn");
    once.loop = LoopMode::Once;
    BlendGraph solo;
    solo.name = "solo";
    solo.nodes = {placed(1, once, 10, 10), placed(2, OutputNode{}, 260, 10)};
    solo.edges = {{1, 0, 2, 0}};
    return addGraph(doc, solo);
}

// The shown channel of `track` ("translation", "rotation (quaternion)") and component.
const Channel* find(const std::vector<Channel>& channels, const char* track, const char* component)
{
    for (const Channel& c : channels)
        if (c.trackName == QLatin1String(track) && c.componentName == QLatin1String(component)) return &c;
    return nullptr;
}

}  // namespace

class GraphOutputPreviewTest : public QObject {
    Q_OBJECT

    DocumentModel* model = nullptr;
    CurveEditor* editor = nullptr;
    Document original;

    CurveView* view() const { return editor->view(); }
    void showGraph(int g) { model->setCurrentGraph(model->document().graphs[static_cast<std::size_t>(g)]->id); }

private slots:
    void init()
    {
        model = new DocumentModel;
        model->reset(makeDocument());
        original = model->document();
        editor = new CurveEditor(*model);
        editor->resize(1200, 600);
        editor->show();
        QVERIFY(QTest::qWaitForWindowExposed(editor));
    }
    void cleanup()
    {
        delete editor;
        delete model;
    }

    void aCurrentGraphShowsItsEvaluatedOutput()
    {
        QVERIFY(!view()->showsGraphOutput());  // the first clip, walk, with its keys
        showGraph(0);
        QVERIFY(view()->showsGraphOutput());
        const auto& channels = view()->channels();
        QCOMPARE(channels.size(), std::size_t(3));  // hip translation X, Y, Z
        const Channel* x = find(channels, "translation", "X");
        QVERIFY(x && x->sampled);
        QCOMPARE(x->nodeName, QStringLiteral("hip"));
        QCOMPARE(view()->graphOutput().title(), QStringLiteral("Graph output: main (read only)"));
        // The natural duration: walk's first play ends at 0.25 + 2 / 2; run's at 2.
        QCOMPARE(view()->graphOutput().duration(), 2.0);
        const std::vector<double>& times = x->sampled->times;
        QCOMPARE(times.size(), std::size_t(2 * 30 * 4 + 1));  // 4 per frame at walk's 30 fps, and the end
        const GraphEvaluator graph(model->document(), *model->document().graphs[0]);
        for (std::size_t i : {std::size_t(0), std::size_t(17), std::size_t(30), std::size_t(61), std::size_t(144), times.size() - 1}) {
            const double t = times[i];
            const double walkX = std::min(2.0, 2 * std::max(0.0, t - 0.25));  // clip time = hip.x on walk
            const double hand = 0.5 * walkX + 0.5 * 10;
            QVERIFY2(std::abs(x->sampled->values[i] - hand) < 1e-12, qPrintable(QString("t %1: %2 vs %3").arg(t).arg(x->sampled->values[i]).arg(hand)));
            QCOMPARE(x->sampled->values[i], graph.evaluate(t).nodes[0].translation.x);
        }
        // Between samples the drawn curve is the straight line between them.
        QVERIFY(std::abs(ChannelKeys(model->document(), *x).evaluate(0.8) - (0.5 * 1.1 + 5)) < 1e-12);
    }

    void theOutputIsReadOnly()
    {
        showGraph(0);
        QTest::keyClick(view(), Qt::Key_A);  // select all: there are no keys to select
        QVERIFY(view()->selection().empty());
        // Ctrl+click on the drawn curve would insert a key on a clip's curve.
        const Channel* x = find(view()->channels(), "translation", "X");
        QVERIFY(x);
        const QPointF onCurve = view()->viewTransform().toPixel(1.0, x->toDisplay(x->sampled->at(1.0)));
        QTest::mouseClick(view(), Qt::LeftButton, Qt::ControlModifier, onCurve.toPoint());
        QTest::keyClick(view(), Qt::Key_Delete);
        QTest::keyClick(view(), Qt::Key_V, Qt::ControlModifier);
        QVERIFY(model->document() == original);
        QCOMPARE(model->history().size(), std::size_t(1));
        QCOMPARE(editor->currentTrack(), -1);  // the Rotation menu has no track to act on
    }

    void watchingAClipNodeShowsThatClipSampledDirectly()
    {
        showGraph(0);
        const std::size_t before = view()->graphOutput().samplings();
        model->setWatchedGraphNode(1);
        QCOMPARE(view()->graphOutput().samplings(), before + 1);
        QCOMPARE(view()->graphOutput().title(), QStringLiteral("Watching Clip \"walk\" in main (read only)"));
        const Channel* x = find(view()->channels(), "translation", "X");
        QVERIFY(x && x->sampled);
        QCOMPARE(view()->graphOutput().duration(), 1.25);  // the branch's own: 0.25 + 2 / 2
        const Clip& walk = *model->document().clips[0];
        for (std::size_t i = 0; i < x->sampled->times.size(); i += 7) {
            const double t = x->sampled->times[i];
            const double clipTime = std::min(2.0, 2 * std::max(0.0, t - 0.25));
            const double direct = sampleClip(*model->document().scene, walk, clipTime).nodes[0].translation.x;
            QVERIFY2(std::abs(x->sampled->values[i] - direct) < 1e-12, qPrintable(QString("t %1").arg(t)));
        }
        // Another node: run alone, hip.x = 10 throughout.
        model->setWatchedGraphNode(2);
        x = find(view()->channels(), "translation", "X");
        QVERIFY(x && x->sampled);
        QVERIFY(std::all_of(x->sampled->values.begin(), x->sampled->values.end(), [](double v) { return v == 10; }));
        // Back to the output: the crossfade again (0.5 * 0 + 0.5 * 10 at t = 0).
        model->setWatchedGraphNode(0);
        QCOMPARE(find(view()->channels(), "translation", "X")->sampled->values.front(), 5.0);
        QCOMPARE(model->history().size(), std::size_t(1));  // watching is no edit
    }

    void aOneClipGraphIsItsClip()
    {
        showGraph(1);
        const auto& channels = view()->channels();
        QCOMPARE(channels.size(), std::size_t(7));  // translation X Y Z, rotation X Y Z W
        const Clip& turn = *model->document().clips[2];
        QCOMPARE(view()->graphOutput().fps(), 24.0);
        const Channel* y = find(channels, "translation", "Y");
        QVERIFY(y);
        const char* xyzw[] = {"X", "Y", "Z", "W"};
        for (std::size_t i = 0; i < y->sampled->times.size(); i += 5) {
            const double t = y->sampled->times[i];
            const Pose direct = sampleClip(*model->document().scene, turn, t);
            QVERIFY(std::abs(y->sampled->values[i] - direct.nodes[0].translation.y) < 1e-12);
            const Quat& q = direct.nodes[0].rotation;
            const double components[] = {q.x, q.y, q.z, q.w};
            for (int c = 0; c < 4; ++c) {
                const Channel* r = find(channels, "rotation (quaternion)", xyzw[c]);
                QVERIFY(r);
                QVERIFY2(std::abs(r->sampled->values[i] - components[c]) < 1e-12,
                         qPrintable(QString("t %1 %2: %3 vs %4").arg(t).arg(xyzw[c]).arg(r->sampled->values[i]).arg(components[c])));
            }
        }
        QCOMPARE(y->sampled->times.back(), 1.5);
        QCOMPARE(y->sampled->times[4], 1.0 / 24);  // frame times are exact
    }

    void samplesAreKeptUntilTheDocumentChanges()
    {
        showGraph(0);
        const std::size_t n = view()->graphOutput().samplings();
        model->setTime(0.7);
        model->setSelectedNodes({1});
        view()->repaint();
        QCOMPARE(view()->graphOutput().samplings(), n);
        // An edit of the graph: the crossfade's weight to 1, run alone.
        const BlendGraph& g = *model->document().graphs[0];
        CrossfadeNode fade = std::get<CrossfadeNode>(g.find(3)->params);
        fade.weight = 1;
        model->push(setGraphNodeParams(model->document(), 0, 3, fade), "Set weight");
        QCOMPARE(view()->graphOutput().samplings(), n + 1);
        QCOMPARE(find(view()->channels(), "translation", "X")->sampled->values.front(), 10.0);
        model->undo();
        QCOMPARE(find(view()->channels(), "translation", "X")->sampled->values.front(), 5.0);
    }

    void aGraphWithProblemsShowsWhyAndNoCurves()
    {
        showGraph(0);
        model->push(kinema::disconnect(model->document(), 0, Edge{2, 0, 3, 1}), "Disconnect");
        QVERIFY(view()->channels().empty());
        QVERIFY2(view()->graphOutput().title().startsWith(QStringLiteral("Graph output: main: ")), qPrintable(view()->graphOutput().title()));
        view()->repaint();  // draws the title, no curve
    }

    void choosingAClipShowsItsCurvesAgain()
    {
        showGraph(0);
        model->setCurrentClip(original.clips[1]->id);
        QCOMPARE(model->currentGraph(), GraphId(0));
        QVERIFY(!view()->showsGraphOutput());
        QVERIFY(!view()->channels().empty());
        QVERIFY(!view()->channels().front().sampled);
        QCOMPARE(view()->channels().front().clip, original.clips[1]->id);
    }
};

QTEST_MAIN(GraphOutputPreviewTest)
#include "graph_output_preview_test.moc"
