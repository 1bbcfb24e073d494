// The properties panel on the demo document, edited by typing into its fields (QTest,
// offscreen). Each expectation is the model's own edit applied to the original document
// with the typed number, so a panel that rounds, converts wrongly or edits something else
// fails; the degrees of the key section are converted by hand.
#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QtTest>

#include <cmath>
#include <numbers>

#include "demo_document.h"
#include "editor/curve_view.h"
#include "editor/document_model.h"
#include "editor/number_field.h"
#include "editor/properties_panel.h"
#include "editor/graph_node_properties.h"
#include "model/blend_graph_edits.h"
#include "model/repair_plan.h"
#include "io/kinema_file.h"
#include "model/edits.h"
#include "model/ids.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

Document demo() { return test::demoDocument(); }

void type(QLineEdit* field, const QString& text)
{
    field->setFocus();
    field->selectAll();
    QTest::keyClicks(field, text);
    QTest::keyClick(field, Qt::Key_Return);
}

}  // namespace

class PropertiesPanelTest : public QObject {
    Q_OBJECT

    DocumentModel* model = nullptr;
    PropertiesPanel* panel = nullptr;
    Document original;

private slots:
    void init()
    {
        original = demo();
        model = new DocumentModel;
        model->reset(original);  // "nod" is current
        panel = new PropertiesPanel(*model);
        panel->resize(400, 800);
        panel->show();
        QVERIFY(QTest::qWaitForWindowActive(panel));
    }

    void cleanup()
    {
        delete panel;
        delete model;
    }

    void showsTheCurrentClip()
    {
        QCOMPARE(panel->clipName()->text(), QStringLiteral("nod"));
        QCOMPARE(panel->duration()->text(), QStringLiteral("2"));
        QCOMPARE(panel->fps()->text(), QStringLiteral("24"));  // the demo's "nod" is 24 fps
        QVERIFY(!panel->nodeGroup()->isEnabled());  // no node selected
    }

    void editingTheDurationIsOneUndoStep()
    {
        type(panel->duration(), QStringLiteral("2.375"));
        QCOMPARE(model->document(), setClipDuration(original, 0, 2.375));
        QCOMPARE(model->document().clips[0]->duration, 2.375);
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().label(1), std::string("Set clip duration"));
        // Committing the same text again (Return, focus out) is no edit.
        QTest::keyClick(panel->duration(), Qt::Key_Return);
        panel->fps()->setFocus();
        QCOMPARE(model->history().size(), std::size_t(2));
        QVERIFY(model->undo());
        QCOMPARE(model->document(), original);
        QCOMPARE(panel->duration()->text(), QStringLiteral("2"));
    }

    void aRefusedDurationChangesNothing()
    {
        type(panel->duration(), QStringLiteral("-1"));
        QCOMPARE(model->document(), original);
        QCOMPARE(model->history().size(), std::size_t(1));
        QVERIFY(panel->status()->text().contains(QStringLiteral("negative")));
        QCOMPARE(panel->duration()->text(), QStringLiteral("2"));
        type(panel->duration(), QStringLiteral("soon"));  // not a number: put back
        QCOMPARE(model->document(), original);
        QCOMPARE(panel->duration()->text(), QStringLiteral("2"));
    }

    void clipNameAndFps()
    {
        type(panel->fps(), QStringLiteral("30"));
        QCOMPARE(model->document(), setClipFps(original, 0, 30));
        type(panel->clipName(), QStringLiteral("switch_on"));  // taken
        QCOMPARE(model->document(), setClipFps(original, 0, 30));
        QVERIFY(panel->status()->text().contains(QStringLiteral("exists already")));
        QCOMPARE(panel->clipName()->text(), QStringLiteral("nod"));
    }

    void editingANodesRestTranslation()
    {
        // shade (node 5) rests at (0, 0, 0.08).
        model->setSelectedNodes({5});
        QVERIFY(panel->nodeGroup()->isEnabled());
        QCOMPARE(panel->nodeName()->text(), QStringLiteral("shade"));
        QCOMPARE(panel->translation(2)->text(), QStringLiteral("0.08"));
        type(panel->translation(1), QStringLiteral("0.25"));
        const Node& rest = original.scene->nodes[4];
        QCOMPARE(model->document(), setNodeRest(original, 5, {0, 0.25, 0.08}, rest.rotation, rest.scale));
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().label(1), std::string("Set node translation"));
    }

    void editingANodesRotationInDegrees()
    {
        // lower_arm (node 2) rests at -0.149438132474 about X: 2 asin(0.1494...) = -17.19 degrees.
        model->setSelectedNodes({2});
        const double x = panel->rotation(0)->value();
        QVERIFY(std::abs(x - 2 * std::asin(-0.149438132474) * 180 / std::numbers::pi) < 1e-9);
        type(panel->rotation(0), QStringLiteral("90"));
        const Quat q = model->document().scene->nodes[1].rotation;
        // 90 degrees about X: (sin 45°, 0, 0, cos 45°).
        QVERIFY(std::abs(q.x - std::sqrt(0.5)) < 1e-12);
        QVERIFY(std::abs(q.y) < 1e-12 && std::abs(q.z) < 1e-12);
        QVERIFY(std::abs(q.w - std::sqrt(0.5)) < 1e-12);
        QCOMPARE(model->document().scene->nodes[1].translation, original.scene->nodes[1].translation);
    }

    void editingTheSelectedKeysValue()
    {
        CurveView view(*model);
        panel->setKeySource(&view);
        QVERIFY(!panel->keyGroup()->isEnabled());
        // nod, track 0 (lower_arm Euler XYZ), curve x, key 1: (0.5 s, -0.05 rad), Auto.
        Selection selection;
        selection.add({0, 1, KeyPart::Key});
        view.setSelection(selection);
        QVERIFY(panel->keyGroup()->isEnabled());
        QCOMPARE(panel->keyTime()->text(), QStringLiteral("0.5"));
        QVERIFY(std::abs(panel->keyValue()->value() - (-0.05 * 180 / std::numbers::pi)) < 1e-12);  // degrees
        type(panel->keyValue(), QStringLiteral("10"));
        const CurveRef ref{0, 0, 0};
        const double stored = curveAt(model->document(), ref).keys[1].value;
        QVERIFY(std::abs(stored - 10 * std::numbers::pi / 180) < 1e-15);
        QCOMPARE(model->document(), setKeyValue(original, ref, 1, stored));
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().label(1), std::string("Set key value"));

        // Interpolation, chosen by the user: Cubic -> Linear is one step up.
        QCOMPARE(panel->interpolation()->currentIndex(), int(Interpolation::Cubic));
        panel->interpolation()->setFocus();
        QTest::keyClick(panel->interpolation(), Qt::Key_Up);
        QCOMPARE(model->document(), setInterpolation(setKeyValue(original, ref, 1, stored), ref, 1, Interpolation::Linear));
        QCOMPARE(model->history().size(), std::size_t(3));

        // The key's time, past its neighbour at 1.0: the key moves and stays selected.
        type(panel->keyTime(), QStringLiteral("1.25"));
        const auto& keys = curveAt(model->document(), ref).keys;
        QCOMPARE(keys[2].time, 1.25);
        QCOMPARE(keys[1].time, 1.0);
        QVERIFY(view.selection().contains({0, 2, KeyPart::Key}));
        QCOMPARE(panel->keyTime()->text(), QStringLiteral("1.25"));
        panel->setKeySource(nullptr);
    }

    void theSelectedKeysTrackShowsItsKindNodeAndOrder()
    {
        CurveView view(*model);
        panel->setKeySource(&view);
        QVERIFY(!panel->trackGroup()->isEnabled());
        Selection selection;
        selection.add({0, 1, KeyPart::Key});  // nod, track 0: lower_arm, Euler XYZ
        view.setSelection(selection);
        QVERIFY(panel->trackGroup()->isEnabled());
        QCOMPARE(panel->trackKind()->text(), QStringLiteral("euler"));
        QCOMPARE(panel->trackNode()->text(), QStringLiteral("lower_arm"));
        QCOMPARE(panel->eulerOrder()->currentText(), QStringLiteral("XYZ"));
        // Renaming the track is one undo step, as renameTrack on the original.
        type(panel->trackName(), QStringLiteral("elbow"));
        QCOMPARE(model->document(), renameTrack(original, {0, 0}, "elbow"));
        // Choosing another order keeps the motion: exactly Change Euler order on that track.
        panel->eulerOrder()->setFocus();
        QTest::keyClick(panel->eulerOrder(), Qt::Key_Down);  // XYZ -> YZX
        RepairOptions only;
        only.tracks = {{0, 0}};
        const Document expected = runRepairOperation("change-order", renameTrack(original, {0, 0}, "elbow"), only, EulerOrder::YZX).doc;
        QCOMPARE(model->document(), expected);
        QCOMPARE(model->history().label(2), std::string("Change Euler order YZX"));
        QCOMPARE(model->history().size(), std::size_t(3));
        panel->setKeySource(nullptr);
    }

    void aGraphNodesParametersAreEditedOneStepEach()
    {
        GraphNodeProperties* group = panel->graphNodeGroup();
        QVERIFY(!group->isVisible());  // a clip is current, not a graph
        // lamp_performance: node 3 "nod to look" is a timed crossfade at 1 s over 1 s, warped.
        model->setCurrentGraph(original.graphs[0]->id);
        QVERIFY(group->isVisible());
        model->setCurrentGraphNode(3);
        QCOMPARE(group->nodeBox()->currentData().toUInt(), 3u);
        QVERIFY(group->durationField()->isVisible() && !group->speedField()->isVisible());
        QCOMPARE(group->durationField()->value(), 1.0);
        type(group->durationField(), QStringLiteral("0.75"));
        CrossfadeNode fade = std::get<CrossfadeNode>(original.graphs[0]->find(3)->params);
        fade.duration = 0.75;
        const Document afterDuration = setGraphNodeParams(original, 0, 3, fade);
        QCOMPARE(model->document(), afterDuration);
        QCOMPARE(model->history().size(), std::size_t(2));
        // graph/'s rule: a timed crossfade's duration is > 0; refused, nothing pushed.
        type(group->durationField(), QStringLiteral("0"));
        QCOMPARE(model->document(), afterDuration);
        QVERIFY(!group->status()->text().isEmpty());
        // A clip node (node 6 "steady base": nod at speed 0.5, ping-pong): its speed.
        group->nodeBox()->setCurrentIndex(group->nodeBox()->findData(6u));
        model->setCurrentGraphNode(6);
        QVERIFY(group->speedField()->isVisible() && !group->durationField()->isVisible());
        type(group->speedField(), QStringLiteral("2"));
        ClipNode steady = std::get<ClipNode>(original.graphs[0]->find(6)->params);
        steady.speed = 2;
        QCOMPARE(model->document(), setGraphNodeParams(afterDuration, 0, 6, steady));
        QCOMPARE(model->history().size(), std::size_t(3));
        QCOMPARE(model->history().label(2), std::string("Set speed"));
    }

    void aWeightCurveKeyIsShownAndEditedOneStepEach()
    {
        // lamp_performance's node 3 made a Curve-mode crossfade with three keys, its weight
        // curve opened in the curve view ("Edit weight curve"), its middle key clicked.
        CrossfadeNode fade;
        fade.mode = CrossfadeMode::Curve;
        Key k0, k1, k2;
        k0.time = 0;
        k0.value = 0.2;
        k1.time = 1;
        k1.value = 0.8;
        k1.inSlope = 0.5;
        k1.outSlope = -0.25;
        k1.tangentMode = TangentMode::Broken;
        k2.time = 2;
        k2.value = 0.4;
        fade.curve.keys = {k0, k1, k2};
        const Document start = setGraphNodeParams(original, 0, 3, fade);
        model->reset(start);
        model->setCurrentGraph(start.graphs[0]->id);
        model->setWeightCurve({start.graphs[0]->id, 3});
        CurveView view(*model);
        view.resize(800, 400);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        panel->setKeySource(&view);
        QCOMPARE(view.channels().size(), std::size_t(1));
        QVERIFY(!panel->keyGroup()->isEnabled());
        QTest::mouseClick(&view, Qt::LeftButton, {}, view.viewTransform().toPixel(1.0, 0.8).toPoint());
        QVERIFY(view.selection().contains({0, 1, KeyPart::Key}));
        QVERIFY(panel->keyGroup()->isEnabled());
        QVERIFY(!panel->trackGroup()->isEnabled());  // a crossfade's curve has no track
        QVERIFY(panel->keyChannel()->text().contains(QStringLiteral("weight of b")));
        QCOMPARE(panel->keyTime()->value(), 1.0);
        QCOMPARE(panel->keyValue()->value(), 0.8);
        QCOMPARE(panel->keyInSlope()->value(), 0.5);
        QCOMPARE(panel->keyOutSlope()->value(), -0.25);
        QCOMPARE(panel->tangentMode()->currentIndex(), int(TangentMode::Broken));
        QCOMPARE(panel->interpolation()->currentIndex(), int(Interpolation::Cubic));

        const CurveRef ref = CurveRef::weightCurve(0, 3);
        type(panel->keyValue(), QStringLiteral("0.6"));
        QCOMPARE(curveAt(model->document(), ref).keys[1].value, 0.6);
        const Document afterValue = setKeyValue(start, ref, 1, 0.6);
        QCOMPARE(model->document(), afterValue);
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().label(1), std::string("Set key value"));
        // graph/'s rule: a weight outside [0, 1] is refused, nothing pushed.
        type(panel->keyValue(), QStringLiteral("1.5"));
        QCOMPARE(model->document(), afterValue);
        QVERIFY(!panel->status()->text().isEmpty());
        QCOMPARE(panel->keyValue()->value(), 0.6);  // the field shows the document again
        type(panel->keyOutSlope(), QStringLiteral("1.75"));
        QCOMPARE(curveAt(model->document(), ref).keys[1].outSlope, 1.75);
        const Document afterSlope = setKeySlopes(afterValue, ref, 1, 0.5, 1.75);
        QCOMPARE(model->document(), afterSlope);
        // Interpolation and tangent mode, chosen by the user: one step each.
        panel->interpolation()->setFocus();
        QTest::keyClick(panel->interpolation(), Qt::Key_Up);  // Cubic -> Linear
        const Document afterInterpolation = setInterpolation(afterSlope, ref, 1, Interpolation::Linear);
        QCOMPARE(model->document(), afterInterpolation);
        panel->tangentMode()->setFocus();
        QTest::keyClick(panel->tangentMode(), Qt::Key_Up);  // Broken -> Free
        QCOMPARE(model->document(), setTangentMode(afterInterpolation, ref, 1, TangentMode::Free));
        QCOMPARE(model->history().size(), std::size_t(5));
        // The key's time: it stays selected where it went.
        type(panel->keyTime(), QStringLiteral("1.5"));
        QCOMPARE(curveAt(model->document(), ref).keys[1].time, 1.5);
        QCOMPARE(model->history().size(), std::size_t(6));
        while (model->undo()) {}
        QCOMPARE(model->document(), start);  // undo gives back the curve exactly
        panel->setKeySource(nullptr);
    }

    void aKeyWhoseTrackWentIsNoLongerShown()
    {
        // The panel hears of the change before the view (connected first), so for a moment
        // the view's channels name a track the document no longer has.
        CurveView view(*model);
        panel->setKeySource(&view);
        Selection selection;
        selection.add({6, 0, KeyPart::Key});  // head's quaternion x, track 2 of "nod"
        view.setSelection(selection);
        QVERIFY(panel->keyChannel()->text().contains(QStringLiteral("head")));
        QVERIFY(!panel->keyGroup()->isEnabled());  // quaternion components are shown, not edited
        model->push(removeTrack(model->document(), {0, 2}), "remove head's rotation");
        QCOMPARE(panel->keyChannel()->text(), QStringLiteral("No key selected"));
        QVERIFY(model->undo());
        panel->setKeySource(nullptr);
    }

    void slopesAreInDisplayUnitsPerSecond()
    {
        CurveView view(*model);
        panel->setKeySource(&view);
        Selection selection;
        selection.add({0, 1, KeyPart::Key});
        view.setSelection(selection);
        type(panel->keyOutSlope(), QStringLiteral("45"));  // degrees per second
        const Key& k = curveAt(model->document(), {0, 0, 0}).keys[1];
        QVERIFY(std::abs(k.outSlope - std::numbers::pi / 4) < 1e-15);
        QCOMPARE(k.inSlope, curveAt(original, {0, 0, 0}).keys[1].inSlope);
        QVERIFY(k.tangentMode == TangentMode::Broken);
        panel->setKeySource(nullptr);
    }
};

QTEST_MAIN(PropertiesPanelTest)
#include "properties_panel_test.moc"
