// The curve view driven by real mouse, wheel and key events (QTest, offscreen), with
// assertions on the document. Expected values are hand calculations from the view's
// scale (pixel delta / pixels per unit) or the model's own evaluation of an unchanged
// copy of the curve.
#include <QApplication>
#include <QMenu>
#include <QTimer>
#include <QWheelEvent>
#include <QtTest>

#include <cmath>
#include <numbers>

#include "editor/curve_geometry.h"
#include "editor/curve_painter.h"
#include "editor/curve_view.h"
#include "editor/document_model.h"
#include "editor/transport.h"
#include "model/edits.h"
#include "model/ids.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

Key key(double t, double v, TangentMode mode = TangentMode::AutoClamped, Interpolation i = Interpolation::Cubic)
{
    Key k;
    k.time = t;
    k.value = v;
    k.tangentMode = mode;
    k.interpolation = i;
    return k;
}

// One node; clip 0 holds a translation track (x: keys at 0, 1, 2, 3; y, z empty) and an
// Euler rotation track whose x curve has keys at 0 and 2 (radians).
Document makeDocument()
{
    Document doc;
    Scene scene;
    Node node;
    node.id = 1;
    node.name = "arm";
    scene.nodes.push_back(node);
    doc.scene = scene;
    Clip clip;
    clip.name = "wave";
    clip.duration = 3;
    clip.fps = 30;
    Track translation = makeTrack(1, TrackKind::Translation);
    Curve x;
    x.keys = {key(0, 0), key(1, 0.5, TangentMode::Auto), key(2, -0.5, TangentMode::Auto), key(3, 0.25)};
    translation.curves[0] = x;
    Track rotation = makeTrack(1, TrackKind::EulerRotation);
    Curve rx;
    rx.keys = {key(0, 0.5), key(2, -0.25)};
    rotation.curves[0] = rx;
    clip.tracks = {translation, rotation};
    return addClip(doc, clip);
}

// The view: 200 px per second, 100 px per unit, world (-0.5, 2) at the top-left, so the
// key (1, 0.5) is at pixel (300, 150).
ViewTransform testTransform() { return ViewTransform{-0.5, 2, 200, 100}; }

QPoint px(const ViewTransform& v, double t, double value)
{
    const QPointF p = v.toPixel(t, value);
    return QPoint(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

void sendWheel(QWidget* w, QPoint pos, int delta, Qt::KeyboardModifiers mods = Qt::NoModifier)
{
    QWheelEvent e(QPointF(pos), QPointF(w->mapToGlobal(pos)), QPoint(), QPoint(0, delta), Qt::NoButton, mods,
                  Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &e);
}

void drag(QWidget* w, QPoint from, QPoint to, Qt::KeyboardModifiers mods = Qt::NoModifier,
          Qt::MouseButton button = Qt::LeftButton)
{
    QTest::mousePress(w, button, mods, from);
    // Several moves, as a hand would make: the drag must still be one undo entry.
    for (int i = 1; i <= 4; ++i) QTest::mouseMove(w, from + (to - from) * i / 4);
    QTest::mouseRelease(w, button, mods, to);
}

const CurveRef kX{0, 0, 0};
const CurveRef kRotX{0, 1, 0};

}  // namespace

class CurveViewTest : public QObject {
    Q_OBJECT

    DocumentModel* model = nullptr;
    CurveView* view = nullptr;
    Document original;

private slots:
    void playheadTagShowsTheTimelinesFrame()
    {
        // 1.4 s at 24 fps is 33.6 frames: the playhead is in frame 33, as the timeline's
        // frame field says; the tag rounded to 34 before.
        QCOMPARE(playheadLabel(1.4, 24), QStringLiteral("33"));
        QCOMPARE(playheadLabel(34.0 / 24, 24), QStringLiteral("34"));
        QCOMPARE(playheadLabel(7.0 / 30, 30), QStringLiteral("7"));  // 7 / 30 * 30 is not exactly 7
        QCOMPARE(playheadLabel(1.0, 0), QString());
        for (int i = 0; i <= 1000; ++i) {
            const double t = i * 0.0137;
            QCOMPARE(playheadLabel(t, 24), QString::number(frameAt(t, 24)));
        }
    }

    void init()
    {
        original = makeDocument();
        assignMissingIds(original);  // as the document model does, so undo can be compared with it
        model = new DocumentModel;
        model->reset(original);
        view = new CurveView(*model);
        view->resize(900, 500);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view));
        model->setCurrentClip(original.clips[0]->id);
        view->setViewTransform(testTransform());
    }

    void cleanup()
    {
        delete view;
        delete model;
    }

    void showsOneChannelPerComponent()
    {
        // translation x, y, z and rotation x, y, z; Euler rotations in degrees.
        QCOMPARE(view->channels().size(), std::size_t(6));
        QCOMPARE(view->channels()[3].componentName, QStringLiteral("X"));
        QCOMPARE(view->channels()[3].unit, 180 / std::numbers::pi);
        QCOMPARE(view->channels()[0].colour, QColor(232, 80, 80));  // X red
        QCOMPARE(view->channels()[1].colour, QColor(110, 200, 90));  // Y green
    }

    void dragMovesKeyByPixelDeltaOverScale()
    {
        const ViewTransform v = testTransform();
        drag(view, px(v, 1, 0.5), px(v, 1, 0.5) + QPoint(40, -30));
        const Key& k = curveAt(model->document(), kX).keys[1];
        // 40 px / 200 px/s = 0.2 s; 30 px up / 100 px/unit = +0.3.
        QCOMPARE(k.time, 1.2);
        QVERIFY(std::abs(k.value - 0.8) < 1e-12);
        QCOMPARE(model->history().size(), std::size_t(2));
    }

    void dragOnARotationMovesDegrees()
    {
        // The rotation key (0, 0.5 rad) shows at 28.65 degrees: make that visible.
        ViewTransform v{-0.5, 40, 200, 10};
        view->setViewTransform(v);
        const double deg = 0.5 * 180 / std::numbers::pi;
        const QPoint at = px(v, 0, deg);
        drag(view, at, at + QPoint(0, 50), Qt::ShiftModifier);
        const Key& k = curveAt(model->document(), kRotX).keys[0];
        // 50 px down at 10 px per degree: -5 degrees, plus the rounding of the press pixel.
        const double pressDeg = v.valueAt(at.y());
        const double expected = (pressDeg - 5 - (pressDeg - deg)) * std::numbers::pi / 180;
        QVERIFY2(std::abs(k.value - expected) < 1e-12, qPrintable(QString::number(k.value, 'g', 17)));
        QCOMPARE(k.time, 0.0);
    }

    void shiftConstrainsToOneAxis()
    {
        const ViewTransform v = testTransform();
        const QPoint at = px(v, 1, 0.5);
        drag(view, at, at + QPoint(40, -10), Qt::ShiftModifier);  // mostly horizontal: time only
        Key k = curveAt(model->document(), kX).keys[1];
        QCOMPARE(k.time, 1.2);
        QCOMPARE(k.value, 0.5);
        const QPoint at2 = px(v, 1.2, 0.5);
        drag(view, at2, at2 + QPoint(6, -30), Qt::ShiftModifier);  // mostly vertical: value only
        k = curveAt(model->document(), kX).keys[1];
        QCOMPARE(k.time, 1.2);
        QVERIFY(std::abs(k.value - 0.8) < 1e-12);
    }

    void snapsToFramesAndValueSteps()
    {
        view->snap().time = true;
        view->snap().value = true;
        view->snap().valueStep = 0.25;
        const ViewTransform v = testTransform();
        const QPoint at = px(v, 1, 0.5);
        drag(view, at, at + QPoint(37, -33));
        const Key& k = curveAt(model->document(), kX).keys[1];
        // 1 + 37/200 = 1.185 s = frame 35.55 -> frame 36 at 30 fps; 0.5 + 0.33 -> 0.75.
        QVERIFY(std::abs(k.time - 36.0 / 30) < 1e-12);
        QVERIFY(std::abs(k.value - 0.75) < 1e-12);
    }

    void movingPastANeighbourReordersAsTheModelDoes()
    {
        const ViewTransform v = testTransform();
        const QPoint at = px(v, 1, 0.5);
        drag(view, at, at + QPoint(300, 0));  // to t = 2.5, past the key at 2
        const auto& keys = curveAt(model->document(), kX).keys;
        QCOMPARE(keys.size(), std::size_t(4));
        QCOMPARE(keys[1].time, 2.0);
        QCOMPARE(keys[2].time, 2.5);
        QCOMPARE(keys[2].value, 0.5);
        // The selection follows the key to its new index.
        QVERIFY(view->selection().contains({0, 2, KeyPart::Key}));
    }

    void clickShiftAndCtrlSelect()
    {
        const ViewTransform v = testTransform();
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, px(v, 1, 0.5));
        QTest::mouseClick(view, Qt::LeftButton, Qt::ShiftModifier, px(v, 2, -0.5));
        QCOMPARE(view->selection().size(), std::size_t(2));
        QTest::mouseClick(view, Qt::LeftButton, Qt::ControlModifier, px(v, 1, 0.5));
        QCOMPARE(view->selection().size(), std::size_t(1));
        QVERIFY(view->selection().contains({0, 2, KeyPart::Key}));
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, px(v, 1, 0.5));
        QCOMPARE(view->selection().size(), std::size_t(1));
        QVERIFY(view->selection().contains({0, 1, KeyPart::Key}));
        // A plain click on one of several selected keys selects only it.
        QTest::mouseClick(view, Qt::LeftButton, Qt::ShiftModifier, px(v, 2, -0.5));
        QCOMPARE(view->selection().size(), std::size_t(2));
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, px(v, 2, -0.5));
        QCOMPARE(view->selection().size(), std::size_t(1));
        QVERIFY(view->selection().contains({0, 2, KeyPart::Key}));
        QTest::keyClick(view, Qt::Key_A);
        // 4 translation keys and 2 rotation keys (the rotation curve is off screen but shown).
        QCOMPARE(view->selection().size(), std::size_t(6));
        QTest::keyClick(view, Qt::Key_A, Qt::AltModifier);
        QVERIFY(view->selection().empty());
        QCOMPARE(model->history().size(), std::size_t(1));  // selecting is not an edit
    }

    void boxSelectsTheKeysInside()
    {
        const ViewTransform v = testTransform();
        // A box around (1, 0.5) and (2, -0.5), not (0, 0) or (3, 0.25).
        drag(view, px(v, 0.7, 0.8), px(v, 2.3, -0.8));
        Selection expected;
        expected.set({{0, 1, KeyPart::Key}, {0, 2, KeyPart::Key}});
        QCOMPARE(view->selection().items(), expected.items());
        // Shift adds, ctrl toggles.
        drag(view, px(v, 2.8, 0.4), px(v, 3.2, 0.1), Qt::ShiftModifier);
        QCOMPARE(view->selection().size(), std::size_t(3));
        drag(view, px(v, 0.7, 0.8), px(v, 1.3, 0.2), Qt::ControlModifier);
        QCOMPARE(view->selection().size(), std::size_t(2));
        QVERIFY(!view->selection().contains({0, 1, KeyPart::Key}));
        QCOMPARE(model->history().size(), std::size_t(1));
    }

    void handleDragSetsTheExpectedSlope()
    {
        const ViewTransform v = testTransform();
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, px(v, 1, 0.5));
        const Key before = curveAt(model->document(), kX).keys[1];
        // Out-handle at 1/3 of the next segment (dt = 1): (1 + 1/3, 0.5 + m/3).
        const double ht = 1 + 1.0 / 3, hv = 0.5 + before.outSlope / 3;
        const QPoint hp = px(v, ht, hv);
        // Drag straight up by 30 px: the handle's value rises by 0.3 at the same time.
        drag(view, hp, hp + QPoint(0, -30));
        QVERIFY(view->selection().contains({0, 1, KeyPart::OutHandle}));  // handles are selectable
        const Key& k = curveAt(model->document(), kX).keys[1];
        const double pressT = v.timeAt(hp.x()), pressV = v.valueAt(hp.y()) + 0.3;
        const double expected = (pressV - 0.5) / (pressT - 1);
        QVERIFY2(std::abs(k.outSlope - expected) < 1e-9, qPrintable(QString::number(k.outSlope)));
        QCOMPARE(k.inSlope, k.outSlope);  // mirrored
        QCOMPARE(k.tangentMode, TangentMode::Free);
        QCOMPARE(model->history().size(), std::size_t(2));
    }

    void ctrlHandleDragBreaksTheTangent()
    {
        const ViewTransform v = testTransform();
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, px(v, 1, 0.5));
        const Key before = curveAt(model->document(), kX).keys[1];
        const QPoint hp = px(v, 1 + 1.0 / 3, 0.5 + before.outSlope / 3);
        drag(view, hp, hp + QPoint(0, 40), Qt::ControlModifier);
        const Key& k = curveAt(model->document(), kX).keys[1];
        QCOMPARE(k.inSlope, before.inSlope);  // the other side keeps its slope
        const double expected = (v.valueAt(hp.y()) - 0.4 - 0.5) / (v.timeAt(hp.x()) - 1);
        QVERIFY(std::abs(k.outSlope - expected) < 1e-9);
        QCOMPARE(k.tangentMode, TangentMode::Broken);
    }

    void ctrlClickInsertsAKeyThatKeepsTheShape()
    {
        const ViewTransform v = testTransform();
        const Curve before = curveAt(original, kX);
        const double t = v.timeAt(400);  // 1.5 s
        const QPoint at(400, static_cast<int>(std::lround(v.y(evaluate(before, t)))));
        QTest::mouseClick(view, Qt::LeftButton, Qt::ControlModifier, at);
        const Curve& after = curveAt(model->document(), kX);
        QCOMPARE(after.keys.size(), before.keys.size() + 1);
        QCOMPARE(after.keys[2].time, t);
        double worst = 0;
        for (int i = 0; i <= 600; ++i) {
            const double s = -0.5 + 4.0 * i / 600;
            worst = std::max(worst, std::abs(evaluate(after, s) - evaluate(before, s)));
        }
        QVERIFY2(worst <= 1e-9, qPrintable(QString::number(worst)));
        QCOMPARE(model->history().size(), std::size_t(2));
        QVERIFY(view->selection().contains({0, 2, KeyPart::Key}));
    }

    void undoRestoresExactly()
    {
        const ViewTransform v = testTransform();
        drag(view, px(v, 1, 0.5), px(v, 1, 0.5) + QPoint(130, 70));
        QVERIFY(!(model->document() == original));
        QVERIFY(model->undo());
        QVERIFY(model->document() == original);
        QVERIFY(model->redo());
        QCOMPARE(curveAt(model->document(), kX).keys[1].time, 1.65);
    }

    void twoDragsAreTwoUndoEntries()
    {
        const ViewTransform v = testTransform();
        drag(view, px(v, 1, 0.5), px(v, 1, 0.5) + QPoint(20, 0));
        const Document afterFirst = model->document();
        drag(view, px(v, 1.1, 0.5), px(v, 1.1, 0.5) + QPoint(20, 0));
        QCOMPARE(model->history().size(), std::size_t(3));
        QCOMPARE(curveAt(model->document(), kX).keys[1].time, 1.2);
        QVERIFY(model->undo());
        QVERIFY(model->document() == afterFirst);
        QVERIFY(model->undo());
        QVERIFY(model->document() == original);
    }

    void deleteCopyPasteAndModes()
    {
        const ViewTransform v = testTransform();
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, px(v, 1, 0.5));
        QTest::keyClick(view, Qt::Key_3);  // flat
        QCOMPARE(curveAt(model->document(), kX).keys[1].tangentMode, TangentMode::Flat);
        QCOMPARE(curveAt(model->document(), kX).keys[1].outSlope, 0.0);
        QTest::keyClick(view, Qt::Key_1, Qt::AltModifier);  // constant
        QCOMPARE(curveAt(model->document(), kX).keys[1].interpolation, Interpolation::Constant);
        QTest::keyClick(view, Qt::Key_C, Qt::ControlModifier);
        view->setPlayhead(2.5);
        QTest::keyClick(view, Qt::Key_V, Qt::ControlModifier);
        const auto& keys = curveAt(model->document(), kX).keys;
        QCOMPARE(keys.size(), std::size_t(5));
        QCOMPARE(keys[3].time, 2.5);
        QCOMPARE(keys[3].value, 0.5);
        QCOMPARE(keys[3].interpolation, Interpolation::Constant);
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, px(v, 2.5, 0.5));
        QTest::keyClick(view, Qt::Key_Delete);
        QCOMPARE(curveAt(model->document(), kX).keys.size(), std::size_t(4));
        QCOMPARE(model->history().size(), std::size_t(5));  // flat, constant, paste, delete
        for (int i = 0; i < 4; ++i) QVERIFY(model->undo());
        QVERIFY(model->document() == original);
    }

    void numericEntrySetsTheSelectedKey()
    {
        const ViewTransform v = testTransform();
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, px(v, 1, 0.5));
        KeyFields f;
        f.time = 1.25;
        f.value = -0.125;
        view->setFields(f, QStringLiteral("Set key"));
        KeyFields s;
        s.inSlope = 2;
        s.outSlope = -1;
        view->setFields(s, QStringLiteral("Set slopes"));
        const Key& k = curveAt(model->document(), kX).keys[1];
        QCOMPARE(k.time, 1.25);
        QCOMPARE(k.value, -0.125);
        QCOMPARE(k.inSlope, 2.0);
        QCOMPARE(k.outSlope, -1.0);
        QCOMPARE(k.tangentMode, TangentMode::Broken);
        QCOMPARE(model->history().size(), std::size_t(3));
    }

    void wheelZoomKeepsThePointUnderTheCursor()
    {
        const QPoint at(420, 260);
        const ViewTransform v0 = view->viewTransform();
        const double t = v0.timeAt(at.x()), val = v0.valueAt(at.y());
        sendWheel(view, at, 120);
        const ViewTransform v1 = view->viewTransform();
        QVERIFY(std::abs(v1.timeAt(at.x()) - t) < 1e-9);
        QVERIFY(std::abs(v1.valueAt(at.y()) - val) < 1e-9);
        QVERIFY(std::abs(v1.sx / v0.sx - std::pow(1.0015, 120)) < 1e-12);
        QVERIFY(std::abs(v1.sy / v0.sy - std::pow(1.0015, 120)) < 1e-12);
        // Ctrl zooms time only, shift values only.
        sendWheel(view, at, -240, Qt::ControlModifier);
        const ViewTransform v2 = view->viewTransform();
        QCOMPARE(v2.sy, v1.sy);
        QVERIFY(std::abs(v2.sx / v1.sx - std::pow(1.0015, -240)) < 1e-12);
        QVERIFY(std::abs(v2.timeAt(at.x()) - t) < 1e-9);
        sendWheel(view, at, 120, Qt::ShiftModifier);
        QCOMPARE(view->viewTransform().sx, v2.sx);
        QVERIFY(std::abs(view->viewTransform().valueAt(at.y()) - val) < 1e-9);
    }

    void middleAndAltDragPan()
    {
        const ViewTransform v0 = view->viewTransform();
        const QPoint from(500, 300), to(560, 280);
        const double t = v0.timeAt(from.x()), val = v0.valueAt(from.y());
        drag(view, from, to, Qt::NoModifier, Qt::MiddleButton);
        QVERIFY(std::abs(view->viewTransform().timeAt(to.x()) - t) < 1e-9);
        QVERIFY(std::abs(view->viewTransform().valueAt(to.y()) - val) < 1e-9);
        drag(view, to, from, Qt::AltModifier);
        QVERIFY(std::abs(view->viewTransform().timeAt(from.x()) - t) < 1e-9);
        QVERIFY(std::abs(view->viewTransform().valueAt(from.y()) - val) < 1e-9);
        QCOMPARE(model->history().size(), std::size_t(1));
    }

    void zoomDragFollowsTheChosenNavigation()
    {
        // Blender: Ctrl+middle drag zooms about the press point, 1.01 per pixel (hand formula).
        const ViewTransform v0 = view->viewTransform();
        const QPoint from(400, 250);
        drag(view, from, from + QPoint(50, -20), Qt::ControlModifier, Qt::MiddleButton);
        QVERIFY(std::abs(view->viewTransform().sx - v0.sx * std::pow(1.01, 50)) < 1e-9);
        QVERIFY(std::abs(view->viewTransform().sy - v0.sy * std::pow(1.01, 20)) < 1e-9);
        QVERIFY(std::abs(view->viewTransform().timeAt(from.x()) - v0.timeAt(from.x())) < 1e-9);  // the press point stays
        // Maya: Alt+right drag zooms, Alt+middle pans; Blender's Alt+left no longer pans.
        view->setNavigation(Navigation::Maya);
        view->setViewTransform(v0);
        drag(view, from, from + QPoint(-30, 0), Qt::AltModifier, Qt::RightButton);
        QVERIFY(std::abs(view->viewTransform().sx - v0.sx * std::pow(1.01, -30)) < 1e-9);
        QCOMPARE(view->viewTransform().sy, v0.sy);
        view->setViewTransform(v0);
        drag(view, from, from + QPoint(60, 0), Qt::AltModifier, Qt::MiddleButton);
        QVERIFY(std::abs(view->viewTransform().timeAt(from.x() + 60) - v0.timeAt(from.x())) < 1e-9);
        QCOMPARE(model->history().size(), std::size_t(1));  // navigation is never an edit
    }

    void radiansShowEulerRotationsInTheirStoredUnit()
    {
        const auto unitOf = [&] {
            for (const Channel& ch : view->channels())
                if (ch.ref.track == kRotX.track && ch.ref.curve == kRotX.curve) return ch.unit;
            return 0.0;
        };
        QCOMPARE(unitOf(), 180 / std::numbers::pi);
        view->setEulerInDegrees(false);
        QCOMPARE(unitOf(), 1.0);
        // A drag of 30 px up at 100 px/unit now adds 0.3 rad, not 0.3 degrees.
        const ViewTransform v = testTransform();
        view->setViewTransform(v);
        const double before = curveAt(model->document(), kRotX).keys[0].value;
        drag(view, px(v, 0, before), px(v, 0, before) + QPoint(0, -30), Qt::ShiftModifier);
        QVERIFY(std::abs(curveAt(model->document(), kRotX).keys[0].value - (before + 0.3)) < 1e-12);
    }

    void homeAndFFrame()
    {
        // Only the translation x channel, so the extremes are known: t in [0, 3], v in [-0.5, 0.5].
        for (std::size_t c = 1; c < view->channels().size(); ++c) view->channels()[c].visible = false;
        view->channelsChanged();
        QTest::keyClick(view, Qt::Key_Home);
        const ViewTransform v = view->viewTransform();
        const QRectF area = view->plotArea();
        // Inside the rulers, with a margin.
        QVERIFY(area.left() > kValueRulerWidth && area.top() > kTimeRulerHeight);
        QVERIFY(area.right() < view->width() && area.bottom() < view->height());
        QVERIFY(std::abs(v.x(0) - area.left()) < 1e-9);
        QVERIFY(std::abs(v.x(3) - area.right()) < 1e-9);
        QVERIFY(std::abs(v.y(0.5) - area.top()) < 1e-9);
        QVERIFY(std::abs(v.y(-0.5) - area.bottom()) < 1e-9);
        // F with keys (1, 0.5) and (2, -0.5) selected puts them at the area's corners.
        Selection s;
        s.set({{0, 1, KeyPart::Key}, {0, 2, KeyPart::Key}});
        view->setSelection(s);
        QTest::keyClick(view, Qt::Key_F);
        const ViewTransform f = view->viewTransform();
        QVERIFY(std::abs(f.x(1) - area.left()) < 1e-9);
        QVERIFY(std::abs(f.x(2) - area.right()) < 1e-9);
        QVERIFY(std::abs(f.y(0.5) - area.top()) < 1e-9);
        QVERIFY(std::abs(f.y(-0.5) - area.bottom()) < 1e-9);
    }

    void normalisedModeScalesEachCurveToMinusOneOne()
    {
        view->setNormalised(true);
        const Channel& x = view->channels()[0];
        QVERIFY(std::abs(x.toDisplay(0.5) - 1) < 1e-12);
        QVERIFY(std::abs(x.toDisplay(-0.5) + 1) < 1e-12);
        const Channel& r = view->channels()[3];
        QVERIFY(std::abs(r.toDisplay(0.5) - 1) < 1e-12);
        QVERIFY(std::abs(r.toDisplay(-0.25) + 1) < 1e-12);
        // A drag of 0.1 display units on x (range 1) moves the stored value by 0.05.
        view->setViewTransform(testTransform());
        const QPoint at = px(testTransform(), 1, 1);
        drag(view, at, at + QPoint(0, -10));
        QVERIFY(std::abs(curveAt(model->document(), kX).keys[1].value - 0.55) < 1e-12);
    }

    void scrubbingTheRulerMovesThePlayheadToFrames()
    {
        const ViewTransform v = testTransform();
        drag(view, QPoint(static_cast<int>(v.x(1)) + 3, 10), QPoint(static_cast<int>(v.x(2)) + 2, 12));
        QCOMPARE(view->playhead(), 60.0 / 30);
        QCOMPARE(model->history().size(), std::size_t(1));
    }

    void lockedChannelsDoNotMove()
    {
        view->channels()[0].locked = true;
        view->channelsChanged();
        const ViewTransform v = testTransform();
        drag(view, px(v, 1, 0.5), px(v, 1, 0.5) + QPoint(40, -30));
        QVERIFY(model->document() == original);
        QCOMPARE(model->history().size(), std::size_t(1));
    }

    void lockedHandlesDoNotMove()
    {
        const ViewTransform v = testTransform();
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, px(v, 1, 0.5));
        view->channels()[0].locked = true;
        view->channelsChanged();
        const Key before = curveAt(model->document(), kX).keys[1];
        const QPoint hp = px(v, 1 + 1.0 / 3, 0.5 + before.outSlope / 3);
        drag(view, hp, hp + QPoint(0, -30));
        QVERIFY(model->document() == original);
        QCOMPARE(model->history().size(), std::size_t(1));
    }

    void contextMenuSetsTheTangentMode()
    {
        const ViewTransform v = testTransform();
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, px(v, 2, -0.5));
        // The menu is modal: pick "Tangent mode > Linear" as soon as it shows.
        bool picked = false;
        QTimer::singleShot(0, [&picked] {
            auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
            if (!menu) return;
            for (QAction* a : menu->actions())
                if (a->menu() && a->text() == QStringLiteral("Tangent mode"))
                    for (QAction* m : a->menu()->actions())
                        if (m->text() == QStringLiteral("Linear")) {
                            m->trigger();
                            picked = true;
                        }
            menu->close();
        });
        const QPoint at = px(v, 2, -0.5);
        QContextMenuEvent event(QContextMenuEvent::Mouse, at, view->mapToGlobal(at));
        QApplication::sendEvent(view, &event);
        QVERIFY(picked);
        const Key& k = curveAt(model->document(), kX).keys[2];
        QCOMPARE(k.tangentMode, TangentMode::Linear);
        // Linear tangents: the secants of the two segments, (-0.5 - 0.5) / 1 and (0.25 + 0.5) / 1.
        QCOMPARE(k.inSlope, -1.0);
        QCOMPARE(k.outSlope, 0.75);
        QCOMPARE(model->history().size(), std::size_t(2));
    }

    void soloShowsOnlySoloedChannels()
    {
        view->channels()[3].solo = true;
        view->channelsChanged();
        const ViewTransform v = testTransform();
        // The translation key is no longer hit: the click starts a box and selects nothing.
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, px(v, 1, 0.5));
        QVERIFY(view->selection().empty());
        QTest::keyClick(view, Qt::Key_A);
        QCOMPARE(view->selection().size(), std::size_t(2));  // the rotation x keys only
    }
};

QTEST_MAIN(CurveViewTest)
#include "curve_view_test.moc"
