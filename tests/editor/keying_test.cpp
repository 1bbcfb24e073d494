// Keying on the demo document: I keys every track of the active node on the value the
// clip shows at the playhead, and Add track starts a track on the node's value. Values
// before the edit come from the model's evaluation of the original document; the rest
// values are the demo file's, written out by hand.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QTimer>
#include <QtTest>

#include <cmath>

#include "demo_document.h"
#include "editor/add_track_dialog.h"
#include "editor/document_model.h"
#include "editor/keying.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "model/edits.h"
#include "model/evaluate.h"
#include "model/ids.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

Document demo() { return test::demoDocument(); }

std::size_t clipIndex(const Document& doc, const std::string& name) { return static_cast<std::size_t>(doc.clipIndex(name)); }

// The rotation a clip gives node `node` (an id) at t.
Quat rotationOf(const Document& doc, std::size_t clip, NodeId node, double t)
{
    return sampleClip(*doc.scene, *doc.clips[clip], t).nodes[static_cast<std::size_t>(doc.scene->indexOf(node))].rotation;
}

// Distance of two rotations, q and -q equal.
double gap(const Quat& a, const Quat& b) { return std::min(norm(a + -b), norm(a + b)); }

}  // namespace

class KeyingTest : public QObject {
    Q_OBJECT

    DocumentModel* model = nullptr;
    QWidget* host = nullptr;
    Keying* keying = nullptr;
    Document original;

    void show(const std::string& clip, NodeId node, double t)
    {
        model->setCurrentClip(original.clips[clipIndex(original, clip)]->id);
        model->setSelectedNodes({node});
        model->setTime(t);
    }

private slots:
    void init()
    {
        original = demo();
        model = new DocumentModel;
        model->reset(original);
        host = new QWidget;
        keying = new Keying(*model, host);
        host->addAction(keying->insertKeyAction());  // as the main window's menus do
        host->resize(200, 200);
        host->show();
        QVERIFY(QTest::qWaitForWindowActive(host));
    }

    void cleanup()
    {
        delete host;  // owns keying
        delete model;
    }

    void actionsNeedANodeAndAClip()
    {
        model->setSelectedNodes({});
        QVERIFY(!keying->insertKeyAction()->isEnabled());
        QVERIFY(!keying->addTrackAction()->isEnabled());
        model->setSelectedNodes({3});
        model->setTime(0.35);  // "nod" keys upper_arm at 0: there I would change nothing
        QVERIFY(keying->insertKeyAction()->isEnabled());
        QTest::keyClick(host, Qt::Key_I);
        QCOMPARE(model->history().size(), std::size_t(2));
    }

    void pressingIKeysEveryCurveAndKeepsItsShape()
    {
        // upper_arm (node 3) in "nod": an Euler XYZ track, x keyed cubic at 0, 0.6, 1.2, ...
        const std::size_t nod = clipIndex(original, "nod");
        const double t = 0.35;
        show("nod", 3, t);
        QTest::keyClick(host, Qt::Key_I);
        const Document& after = model->document();
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().label(1), std::string("Insert key"));
        const Track& before = *original.clips[nod]->tracks[1];
        const Track& keyed = *after.clips[nod]->tracks[1];
        QCOMPARE(keyed.node, NodeId(3));
        for (std::size_t c = 0; c < 3; ++c) {
            const Curve& old = *before.curves[c];
            const Curve& now = *keyed.curves[c];
            QCOMPARE(now.keys.size(), old.keys.size() + 1);
            const auto at = std::find_if(now.keys.begin(), now.keys.end(), [&](const Key& k) { return k.time == t; });
            QVERIFY(at != now.keys.end());
            QCOMPARE(at->value, evaluate(old, t));
            // The shape elsewhere: the Hermite split is exact (model/edits.h insertKeyOnCurve).
            for (double u : {0.0, 0.1, 0.3, 0.34, 0.36, 0.5, 0.6, 0.9, 1.5, 2.0})
                QVERIFY2(std::abs(evaluate(now, u) - evaluate(old, u)) < 1e-12, qPrintable(QString::number(u)));
        }
        for (double u : {0.0, 0.2, t, 0.7, 1.9})
            QVERIFY(gap(rotationOf(after, nod, 3, u), rotationOf(original, nod, 3, u)) < 1e-12);
        // The other nodes' tracks are untouched.
        QCOMPARE(after.clips[nod]->tracks[0], original.clips[nod]->tracks[0]);
        QCOMPARE(after.clips[nod]->tracks[2], original.clips[nod]->tracks[2]);
        QVERIFY(model->undo());
        QCOMPARE(model->document(), original);
    }

    void aLinearQuaternionTrackKeepsItsSlerp()
    {
        // head (node 4) in "nod": a linear quaternion track.
        const std::size_t nod = clipIndex(original, "nod");
        const Track& before = *original.clips[nod]->tracks[2];
        QVERIFY(before.kind == TrackKind::QuatRotation);
        QVERIFY(before.rotation->interpolation == Interpolation::Linear);
        const double t = 0.8;
        show("nod", 4, t);
        QTest::keyClick(host, Qt::Key_I);
        const QuatCurve& now = *model->document().clips[nod]->tracks[2]->rotation;
        QCOMPARE(now.keys.size(), before.rotation->keys.size() + 1);
        const Quat expected = evaluate(*before.rotation, t);
        QVERIFY(gap(evaluate(now, t), expected) < 1e-12);
        // slerp restricted to a sub-arc is the slerp of its ends; three.js's lerp branch for
        // nearly equal keys is not, by at most the cube of their small angle.
        for (double u : {0.0, 0.3, 0.79, 0.81, 1.1, 1.6, 2.0})
            QVERIFY2(gap(evaluate(now, u), evaluate(*before.rotation, u)) < 1e-6, qPrintable(QString::number(u)));
    }

    void aCubicQuaternionTrackKeepsItsValueAtTheKey()
    {
        // head (node 4) in "look_around": a cubic quaternion track.
        const std::size_t look = clipIndex(original, "look_around");
        const QuatCurve& before = *original.clips[look]->tracks[1]->rotation;
        QVERIFY(before.interpolation == Interpolation::Cubic);
        const double t = 1.1;
        show("look_around", 4, t);
        QVERIFY(keying->insertKey());
        const QuatCurve& now = *model->document().clips[look]->tracks[1]->rotation;
        QCOMPARE(now.keys.size(), before.keys.size() + 1);
        QVERIFY(gap(evaluate(now, t), evaluate(before, t)) < 1e-12);
        // Near the key the motion is the same to first order: the error grows like dt^2.
        for (double dt : {1e-3, -1e-3})
            QVERIFY2(gap(evaluate(now, t + dt), evaluate(before, t + dt)) < 1e-5, qPrintable(QString::number(dt)));
    }

    void keyingTwiceAtOneTimeChangesNothing()
    {
        show("nod", 3, 0.35);
        QVERIFY(keying->insertKey());
        const Document once = model->document();
        QVERIFY(!keying->insertKey());
        QCOMPARE(model->document(), once);
        QCOMPARE(model->history().size(), std::size_t(2));
    }

    void aNodeWithoutTracksIsReported()
    {
        show("nod", 6, 0.5);  // bulb: nothing in "nod"
        QSignalSpy reported(keying, &Keying::reported);
        QVERIFY(!keying->insertKey());
        QCOMPARE(reported.size(), 1);
        QCOMPARE(model->document(), original);
    }

    void addTrackStartsOnTheRestValue()
    {
        // shade (node 5) rests at translation (0, 0, 0.08); "nod" does not animate it.
        const std::size_t nod = clipIndex(original, "nod");
        show("nod", 5, 0.7);
        QVERIFY(keying->addTrack({TrackKind::Translation, EulerOrder::XYZ}));
        const Clip& clip = *model->document().clips[nod];
        QCOMPARE(clip.tracks.size(), std::size_t(4));
        const Track& added = *clip.tracks[3];
        QVERIFY(added.kind == TrackKind::Translation);
        QCOMPARE(added.node, NodeId(5));
        const double rest[3] = {0, 0, 0.08};
        for (std::size_t c = 0; c < 3; ++c) {
            QCOMPARE(added.curves[c]->keys.size(), std::size_t(1));
            QCOMPARE(added.curves[c]->keys[0].time, 0.7);
            QCOMPARE(evaluate(*added.curves[c], 0.7), rest[c]);
        }
        QCOMPARE(model->history().size(), std::size_t(2));
        QVERIFY(model->undo());
        QCOMPARE(model->document(), original);
    }

    void addedRotationTracksShowTheRestRotation()
    {
        // lower_arm (node 2) rests at (-0.149438132474, 0, 0, 0.988771077936); "switch_on"
        // does not rotate it.
        const Quat rest{-0.149438132474, 0, 0, 0.988771077936};
        const std::size_t on = clipIndex(original, "switch_on");
        show("switch_on", 2, 0.4);
        QVERIFY(keying->addTrack({TrackKind::EulerRotation, EulerOrder::ZYX}));
        const Track& euler = *model->document().clips[on]->tracks.back();
        QVERIFY(euler.kind == TrackKind::EulerRotation);
        QVERIFY(euler.order == EulerOrder::ZYX);
        QVERIFY(gap(rotationAt(euler, 0.4, {}), rest) < 1e-12);
        // A second rotation track on the node is refused, of either kind.
        QVERIFY(!keying->addTrack({TrackKind::QuatRotation, EulerOrder::XYZ}));
        QVERIFY(model->undo());
        QVERIFY(keying->addTrack({TrackKind::QuatRotation, EulerOrder::XYZ}));
        const Track& quat = *model->document().clips[on]->tracks.back();
        QCOMPARE(quat.rotation->keys.size(), std::size_t(1));
        QCOMPARE(quat.rotation->keys[0].value, rest);
        QCOMPARE(quat.rotation->keys[0].time, 0.4);
        // No morph targets: no weights track.
        QVERIFY(!keying->addTrack({TrackKind::Weights, EulerOrder::XYZ}));
        QCOMPARE(model->history().size(), std::size_t(2));
    }

    void addTrackOnAnAnimatedNodeStartsOnItsAnimatedValue()
    {
        // head (node 4) in "nod": rotation animated, so a scale track starts at rest scale
        // (1, 1, 1), and the rotation value the clip shows is kept by Insert key.
        const std::size_t nod = clipIndex(original, "nod");
        show("nod", 4, 0.5);
        QVERIFY(keying->addTrack({TrackKind::Scale, EulerOrder::XYZ}));
        const Track& scale = *model->document().clips[nod]->tracks.back();
        for (std::size_t c = 0; c < 3; ++c) QCOMPARE(scale.curves[c]->keys[0].value, 1.0);
    }

    void morphWeightsAreKeyedAndAddedPerTarget()
    {
        // AnimatedMorphCube.glb: node 0 with a mesh of 2 morph targets, mesh.weights [0, 0],
        // and one animation of its weights.
        Document cube = importGltf("/work/shared/assets/khronos-samples/AnimatedMorphCube.glb").doc;
        model->reset(cube);
        cube = model->document();
        QCOMPARE(cube.scene->nodes[0].weights, (std::vector<double>{0, 0}));
        model->setSelectedNodes({1});
        model->setTime(0.37);
        const Track& before = *cube.clips[0]->tracks[0];
        QVERIFY(before.kind == TrackKind::Weights);
        QVERIFY(keying->insertKey());
        const Track& keyed = *model->document().clips[0]->tracks[0];
        for (std::size_t c = 0; c < 2; ++c)
            for (double u : {0.0, 0.2, 0.37, 0.5, 1.0})
                QVERIFY(std::abs(evaluate(*keyed.curves[c], u) - evaluate(*before.curves[c], u)) < 1e-12);
        QVERIFY(!keying->addTrack({TrackKind::Weights, EulerOrder::XYZ}));  // it has one
        // A clip of its own: the new weights track starts on the rest weights, one curve each.
        Clip other;
        other.name = "still";
        other.duration = 1;
        model->push(addClip(model->document(), other), "add a clip");
        model->setCurrentClip(model->document().clips.back()->id);
        QVERIFY(keying->addTrack({TrackKind::Weights, EulerOrder::XYZ}));
        const Track& added = *model->document().clips.back()->tracks.back();
        QCOMPARE(added.curves.size(), std::size_t(2));
        for (const auto& curve : added.curves) QCOMPARE(evaluate(*curve, 0.37), 0.0);
    }

    void theDialogAddsTheChosenKind()
    {
        const std::size_t on = clipIndex(original, "switch_on");
        show("switch_on", 3, 0.25);
        QTimer::singleShot(0, this, [] {
            auto* dialog = qobject_cast<AddTrackDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            QVERIFY(!dialog->orderBox()->isEnabled());
            dialog->kindBox()->setCurrentIndex(dialog->kindBox()->findText(QStringLiteral("Rotation (Euler)")));
            QVERIFY(dialog->orderBox()->isEnabled());
            dialog->orderBox()->setCurrentIndex(dialog->orderBox()->findText(QStringLiteral("YXZ")));
            dialog->accept();
        });
        keying->addTrackAction()->trigger();
        const Track& added = *model->document().clips[on]->tracks.back();
        QVERIFY(added.kind == TrackKind::EulerRotation);
        QVERIFY(added.order == EulerOrder::YXZ);
        QCOMPARE(added.node, NodeId(3));
        // upper_arm's rest rotation from the demo file, about X only.
        const Quat rest{0.434965534111, 0, 0, 0.900447102353};
        QVERIFY(gap(rotationAt(added, 0.25, {}), rest) < 1e-12);
    }
};

QTEST_MAIN(KeyingTest)
#include "keying_test.moc"
