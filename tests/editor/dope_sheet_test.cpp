// The dope sheet driven by real mouse and key events (QTest, offscreen), with assertions
// on the document. Expected documents are built by hand (Free keys, whose slopes no edit
// recomputes, so a moved key is the same Key with another time) or by calling the model's
// own edits (model/edits.h moveKeys, deleteKeys, insertKey) on the original document.
#include <QApplication>
#include <QInputDialog>
#include <QMenu>
#include <QTimer>
#include <QWheelEvent>
#include <QtTest>

#include <cmath>

#include "editor/document_model.h"
#include "editor/dope_painter.h"
#include "editor/dope_sheet.h"
#include "model/edits.h"
#include "model/ids.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

Key key(double t, double v, TangentMode mode = TangentMode::Free)
{
    Key k;
    k.time = t;
    k.value = v;
    k.tangentMode = mode;
    if (mode == TangentMode::Free) k.inSlope = k.outSlope = 0.5;
    return k;
}

QuatKey quatKey(double t, double angle)
{
    return QuatKey{t, Quat{std::sin(angle / 2), 0, 0, std::cos(angle / 2)}, {0, 0, 0, 0}, {0, 0, 0, 0}};
}

// Track ids, deliberately not their indices (0..3 in the clip).
constexpr TrackId kMove = 11, kTurn = 12, kHeadRot = 13, kHeadScale = 14;

// Two nodes at 24 fps. lower_arm: a translation (x: Free keys at 0, 0.5, 1; y: Free keys at
// 0.5, 1.5) and an Euler rotation (x: AutoClamped keys at 0.5, 1, 1.5). upper_arm: a
// quaternion rotation (keys at 0, 0.5, 1.5) and a scale (x: Free keys at 0.25, 1).
Document makeDocument()
{
    Document doc;
    Scene scene;
    Node a;
    a.id = 1;
    a.name = "lower_arm";
    Node b;
    b.id = 2;
    b.name = "upper_arm";
    b.parent = 1;
    scene.nodes = {a, b};
    doc.scene = scene;
    Clip clip;
    clip.name = "wave";
    clip.duration = 2;
    clip.fps = 24;
    Track move = makeTrack(1, TrackKind::Translation);
    move.id = kMove;
    move.curves[0] = Curve{{key(0, 0), key(0.5, 1), key(1, 2)}};
    move.curves[1] = Curve{{key(0.5, 3), key(1.5, 4)}};
    Track turn = makeTrack(1, TrackKind::EulerRotation);
    turn.id = kTurn;
    turn.curves[0] = Curve{{key(0.5, 0.2, TangentMode::AutoClamped), key(1, -0.3, TangentMode::AutoClamped),
                            key(1.5, 0.1, TangentMode::AutoClamped)}};
    Track head = makeTrack(2, TrackKind::QuatRotation);
    head.id = kHeadRot;
    head.rotation = QuatCurve{Interpolation::Linear, {quatKey(0, 0), quatKey(0.5, 0.4), quatKey(1.5, -0.2)}};
    Track size = makeTrack(2, TrackKind::Scale);
    size.id = kHeadScale;
    size.curves[0] = Curve{{key(0.25, 1), key(1, 1.5)}};
    clip.tracks = {move, turn, head, size};
    return addClip(doc, clip);
}

const CurveRef kMoveX{0, 0, 0}, kMoveY{0, 0, 1}, kTurnX{0, 1, 0}, kSizeX{0, 3, 0};
const TrackRef kHead{0, 2};

// 200 px per second with t = 0 at x = 250 (right of the 200 px label column).
ViewTransform testTransform() { return ViewTransform{-1.25, 0, 200, 1}; }

Key& keyOf(Document& doc, CurveRef ref, std::size_t k)
{
    return doc.clips[ref.clip].edit().tracks[ref.track].edit().curves[ref.curve].edit().keys[k];
}

}  // namespace

class DopeSheetTest : public QObject {
    Q_OBJECT

    DocumentModel* model = nullptr;
    DopeSheet* sheet = nullptr;
    Document original;

    QPoint at(std::size_t row, double t) const
    {
        return QPoint(static_cast<int>(std::lround(sheet->xOfTime(t))), static_cast<int>(std::lround(sheet->yOfRow(row))));
    }
    std::size_t trackRow(TrackId track) const { return static_cast<std::size_t>(sheet->rowOfTrack(track)); }
    std::size_t nodeRow(NodeId node) const { return static_cast<std::size_t>(sheet->rowOfNode(node)); }

    void drag(QPoint from, QPoint to, Qt::KeyboardModifiers mods = Qt::NoModifier, Qt::MouseButton button = Qt::LeftButton)
    {
        QTest::mousePress(sheet, button, mods, from);
        // Several moves, as a hand makes them: still one undo entry.
        for (int i = 1; i <= 4; ++i) QTest::mouseMove(sheet, from + (to - from) * i / 4);
        QTest::mouseRelease(sheet, button, mods, to);
    }

    // Pixels for `frames` frames at the view's 200 px/s and the clip's 24 fps.
    static int framesPx(int frames) { return static_cast<int>(std::lround(frames / 24.0 * 200)); }

private slots:
    void init()
    {
        original = makeDocument();
        assignMissingIds(original);
        model = new DocumentModel;
        model->reset(original);
        sheet = new DopeSheet(*model);
        sheet->resize(900, 300);
        sheet->show();
        QVERIFY(QTest::qWaitForWindowExposed(sheet));
        sheet->setViewTransform(testTransform());
    }

    void cleanup()
    {
        delete sheet;
        delete model;
    }

    void rowsAreNodeSummariesThenTracks()
    {
        QVERIFY(original.clips[0]->tracks[0]->id == kMove);  // the ids survived
        QCOMPARE(sheet->clip(), original.clips[0]->id);
        const auto& rows = sheet->rows();
        QCOMPARE(rows.size(), std::size_t(6));
        QCOMPARE(rows[0].kind, DopeRow::Kind::Node);
        QCOMPARE(rows[0].label, QStringLiteral("lower_arm"));
        QCOMPARE(rows[1].label, QStringLiteral("lower_arm · translation"));
        QCOMPARE(rows[2].label, QStringLiteral("lower_arm · euler"));
        QCOMPARE(rows[3].label, QStringLiteral("upper_arm"));
        QCOMPARE(rows[4].track, kHeadRot);
        // A vector track's marks are the union of its curves' key times, a node's the union
        // of its tracks'.
        QCOMPARE(rows[1].times, (std::vector<double>{0, 0.5, 1, 1.5}));  // x: 0, 0.5, 1; y: 0.5, 1.5
        QCOMPARE(rows[0].times, (std::vector<double>{0, 0.5, 1, 1.5}));
        QCOMPARE(rows[3].times, (std::vector<double>{0, 0.25, 0.5, 1, 1.5}));
        QCOMPARE(rows[4].times, (std::vector<double>{0, 0.5, 1.5}));
    }

    void dragMovesOneTracksKeysByWholeFrames()
    {
        // 6 frames at 24 fps = 0.25 s; 3 px more than that snaps back to 6 frames.
        drag(at(trackRow(kMove), 0.5), at(trackRow(kMove), 0.5) + QPoint(framesPx(6) + 3, 0));
        Document expected = original;
        keyOf(expected, kMoveX, 1).time = 0.75;  // both curves' keys at 0.5, nothing else
        keyOf(expected, kMoveY, 0).time = 0.75;
        QVERIFY(model->document() == expected);
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().undoLabel(), std::string("Retime keys"));
        QCOMPARE(sheet->selection(), (MarkSet{{kMove, 0.75}}));  // the selection followed
        QVERIFY(model->undo());
        QVERIFY(model->document() == original);
        QVERIFY(model->redo());
        QVERIFY(model->document() == expected);
    }

    void nodeRowDragMovesEveryTrackOfTheNode()
    {
        drag(at(nodeRow(1), 1), at(nodeRow(1), 1) + QPoint(framesPx(6), 0));
        const Document& d = model->document();
        QCOMPARE(curveAt(d, kMoveX).keys[2].time, 1.25);
        QCOMPARE(curveAt(d, kTurnX).keys[1].time, 1.25);
        QCOMPARE(curveAt(d, kSizeX).keys[1].time, 1.0);  // upper_arm's key at 1 stays
        const Document expected =
            moveKeys(moveKeys(original, kMoveX, {2}, 0.25, 0).doc, kTurnX, {1}, 0.25, 0).doc;
        QVERIFY(d == expected);
        QCOMPARE(model->history().size(), std::size_t(2));
    }

    void draggingPastANeighbourMatchesMoveKeys()
    {
        // Euler x key at 0.5 to 1.25 (18 frames), past the key at 1: auto tangents recompute.
        drag(at(trackRow(kTurn), 0.5), at(trackRow(kTurn), 0.5) + QPoint(framesPx(18), 0));
        QVERIFY(model->document() == moveKeys(original, kTurnX, {0}, 0.75, 0).doc);
        const auto& keys = curveAt(model->document(), kTurnX).keys;
        QCOMPARE(keys[0].time, 1.0);
        QCOMPARE(keys[1].time, 1.25);
        QCOMPARE(keys[1].value, 0.2);
        QVERIFY(model->undo());
        // Onto the neighbour at 1 (12 frames): the moved key replaces it.
        drag(at(trackRow(kTurn), 0.5), at(trackRow(kTurn), 0.5) + QPoint(framesPx(12), 0));
        QVERIFY(model->document() == moveKeys(original, kTurnX, {0}, 0.5, 0).doc);
        QCOMPARE(curveAt(model->document(), kTurnX).keys.size(), std::size_t(2));
        QCOMPARE(curveAt(model->document(), kTurnX).keys[0].value, 0.2);
    }

    void quaternionKeysRetimeAndReorder()
    {
        // The key at 0.5 to 1.75 (30 frames), past the key at 1.5.
        drag(at(trackRow(kHeadRot), 0.5), at(trackRow(kHeadRot), 0.5) + QPoint(framesPx(30), 0));
        const auto& keys = trackAt(model->document(), kHead).rotation->keys;
        const auto& before = trackAt(original, kHead).rotation->keys;
        QCOMPARE(keys.size(), std::size_t(3));
        QVERIFY(keys[0] == before[0]);
        QVERIFY(keys[1] == before[2]);
        QuatKey moved = before[1];
        moved.time = 1.75;
        QVERIFY(keys[2] == moved);
    }

    void snappingCanBeTurnedOff()
    {
        sheet->setSnap(false);
        drag(at(trackRow(kHeadScale), 0.25), at(trackRow(kHeadScale), 0.25) + QPoint(30, 0));
        // 30 px / 200 px/s = 0.15 s, not a whole frame (3.6 frames).
        QVERIFY(std::abs(curveAt(model->document(), kSizeX).keys[0].time - 0.4) < 1e-12);
        sheet->setSnap(true);
        drag(at(trackRow(kHeadScale), 1), at(trackRow(kHeadScale), 1) + QPoint(30, 0), Qt::AltModifier);
        QVERIFY(std::abs(curveAt(model->document(), kSizeX).keys[1].time - 1.15) < 1e-12);
        QCOMPARE(model->history().size(), std::size_t(3));  // two drags, two undo steps
    }

    void clickShiftCtrlAndBoxSelect()
    {
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::NoModifier, at(trackRow(kMove), 0.5));
        QCOMPARE(sheet->selection(), (MarkSet{{kMove, 0.5}}));
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::ShiftModifier, at(trackRow(kTurn), 1));
        QCOMPARE(sheet->selection(), (MarkSet{{kMove, 0.5}, {kTurn, 1}}));
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::ControlModifier, at(trackRow(kMove), 0.5));
        QCOMPARE(sheet->selection(), (MarkSet{{kTurn, 1}}));
        // A node mark stands for every track key at its time: ctrl adds those not selected...
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::ControlModifier, at(nodeRow(1), 1));
        QCOMPARE(sheet->selection(), (MarkSet{{kMove, 1}, {kTurn, 1}}));
        // ... and takes them all out when all are.
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::ControlModifier, at(nodeRow(1), 1));
        QVERIFY(sheet->selection().empty());
        // A box from empty space over both lower_arm track rows, 0.375 s to 1.125 s.
        const QPoint from = at(trackRow(kMove), 0.375) - QPoint(0, 8), to = at(trackRow(kTurn), 1.125) + QPoint(0, 8);
        drag(from, to);
        QCOMPARE(sheet->selection(), (MarkSet{{kMove, 0.5}, {kMove, 1}, {kTurn, 0.5}, {kTurn, 1}}));
        // Shift adds a box over upper_arm's summary row around 0.25: the scale key there.
        drag(at(nodeRow(2), 0.125) - QPoint(0, 8), at(nodeRow(2), 0.375) + QPoint(0, 8), Qt::ShiftModifier);
        QCOMPARE(sheet->selection(),
                 (MarkSet{{kMove, 0.5}, {kMove, 1}, {kTurn, 0.5}, {kTurn, 1}, {kHeadScale, 0.25}}));
        // Ctrl toggles what a box holds.
        drag(from, at(trackRow(kTurn), 0.75) + QPoint(0, 8), Qt::ControlModifier);
        QCOMPARE(sheet->selection(), (MarkSet{{kMove, 1}, {kTurn, 1}, {kHeadScale, 0.25}}));
        // A plain click in empty space selects nothing.
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::NoModifier, at(trackRow(kMove), 1.75));
        QVERIFY(sheet->selection().empty());
        QCOMPARE(model->history().size(), std::size_t(1));  // selecting is not an edit
    }

    void clickingALabelSelectsItsRow()
    {
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::NoModifier, QPoint(100, at(trackRow(kTurn), 0).y()));
        QCOMPARE(sheet->selection(), (MarkSet{{kTurn, 0.5}, {kTurn, 1}, {kTurn, 1.5}}));
        // Past the triangle a node label selects the node's keys and does not collapse it.
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::ShiftModifier, QPoint(100, at(nodeRow(2), 0).y()));
        QVERIFY(!sheet->isCollapsed(2));
        QCOMPARE(sheet->selection(), (MarkSet{{kTurn, 0.5}, {kTurn, 1}, {kTurn, 1.5}, {kHeadRot, 0}, {kHeadRot, 0.5},
                                              {kHeadRot, 1.5}, {kHeadScale, 0.25}, {kHeadScale, 1}}));
    }

    void selectedMarksDrawHighlighted()
    {
        sheet->setSelection({{kMove, 1}});
        const auto& rows = sheet->rows();
        QVERIFY(markSelected(rows[trackRow(kMove)], 1, sheet->selection()));
        QVERIFY(!markSelected(rows[nodeRow(1)], 1, sheet->selection()));  // the rotation key at 1 is not
        const QImage image = sheet->grab().toImage();
        QCOMPARE(image.pixelColor(at(trackRow(kMove), 1)), QColor(255, 160, 40));
        QVERIFY(image.pixelColor(at(trackRow(kMove), 0.5)) != QColor(255, 160, 40));
    }

    void collapsingANodeHidesItsTracks()
    {
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::NoModifier, QPoint(kDopeTriangleWidth / 2, at(nodeRow(1), 0).y()));
        QVERIFY(sheet->isCollapsed(1));
        QCOMPARE(sheet->rows().size(), std::size_t(4));
        QCOMPARE(sheet->rowOfTrack(kMove), -1);
        QCOMPARE(sheet->rowOfNode(2), 1);
        // The collapsed summary still moves every key of the node.
        drag(at(nodeRow(1), 0.5), at(nodeRow(1), 0.5) + QPoint(framesPx(6), 0));
        Document expected = moveKeys(original, kMoveX, {1}, 0.25, 0).doc;
        expected = moveKeys(expected, kMoveY, {0}, 0.25, 0).doc;
        expected = moveKeys(expected, kTurnX, {0}, 0.25, 0).doc;
        QVERIFY(model->document() == expected);
    }

    void scaleAboutThePlayhead()
    {
        model->setTime(1);
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::NoModifier, at(trackRow(kMove), 0.5));
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::ShiftModifier, at(trackRow(kMove), 1.5));
        sheet->scaleSelection(2);
        // t -> 1 + 2 (t - 1): 0.5 -> 0, 1.5 -> 2, slopes (0.5 per second) halved. On x the key
        // from 0.5 replaces the key at 0; the key at 1 was not selected.
        const auto halved = [](Key k) {
            k.inSlope = k.outSlope = 0.25;
            return k;
        };
        Document expected = original;
        Track& move = expected.clips[0].edit().tracks[0].edit();
        move.curves[0] = Curve{{halved(key(0, 1)), key(1, 2)}};
        move.curves[1] = Curve{{halved(key(0, 3)), halved(key(2, 4))}};
        QVERIFY(model->document() == expected);
        QCOMPARE(sheet->selection(), (MarkSet{{kMove, 0}, {kMove, 2}}));
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().undoLabel(), std::string("Scale keys"));
        QVERIFY(model->undo());
        QVERIFY(model->document() == original);
    }

    void scaleFromTheContextMenu()
    {
        model->setTime(1);
        sheet->setSelection({{kHeadScale, 0.25}});
        bool picked = false;
        // The menu and the dialog are modal: answer each as soon as it shows.
        QTimer::singleShot(0, [&picked] {
            auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
            if (!menu) return;
            for (QAction* a : menu->actions())
                if (a->text() == QStringLiteral("Scale about playhead…")) {
                    QTimer::singleShot(0, [&picked] {
                        auto* dialog = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
                        if (!dialog) return;
                        dialog->setDoubleValue(0.5);
                        dialog->accept();
                        picked = true;
                    });
                    menu->close();
                    a->trigger();
                }
        });
        const QPoint p = at(trackRow(kHeadScale), 1.75);
        QContextMenuEvent event(QContextMenuEvent::Mouse, p, sheet->mapToGlobal(p));
        QApplication::sendEvent(sheet, &event);
        QVERIFY(picked);
        // 1 + 0.5 (0.25 - 1) = 0.625; the slopes (0.5 per second) double.
        Document expected = original;
        keyOf(expected, kSizeX, 0).time = 0.625;
        keyOf(expected, kSizeX, 0).inSlope = keyOf(expected, kSizeX, 0).outSlope = 1;
        QVERIFY(model->document() == expected);
        QCOMPARE(model->history().size(), std::size_t(2));
    }

    void rightClickOnAMarkSelectsItForTheMenu()
    {
        sheet->setSelection({{kMove, 0}});
        bool picked = false;
        QTimer::singleShot(0, [&picked] {
            auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
            if (!menu) return;
            for (QAction* a : menu->actions())
                if (a->text() == QStringLiteral("Delete keys") && a->isEnabled()) {
                    a->trigger();
                    picked = true;
                }
            menu->close();
        });
        const QPoint p = at(trackRow(kHeadScale), 1);
        QContextMenuEvent event(QContextMenuEvent::Mouse, p, sheet->mapToGlobal(p));
        QApplication::sendEvent(sheet, &event);
        QVERIFY(picked);
        // The key under the mouse went, not the one selected before.
        QVERIFY(model->document() == deleteKeys(original, kSizeX, {1}));
    }

    void deleteRemovesOnlyTheSelectedKeys()
    {
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::NoModifier, at(trackRow(kHeadScale), 1));
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::ShiftModifier, at(nodeRow(2), 0.5));  // the quaternion key
        QTest::keyClick(sheet, Qt::Key_Delete);
        const Document expected = deleteQuatKeys(deleteKeys(original, kSizeX, {1}), kHead, {1});
        QVERIFY(model->document() == expected);
        QVERIFY(sheet->selection().empty());
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().undoLabel(), std::string("Delete keys"));
    }

    void copyPastesAtThePlayhead()
    {
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::NoModifier, at(trackRow(kMove), 0.5));
        QTest::keyClick(sheet, Qt::Key_C, Qt::ControlModifier);
        QCOMPARE(model->history().size(), std::size_t(1));  // copying is not an edit
        model->setTime(1.25);
        QTest::keyClick(sheet, Qt::Key_V, Qt::ControlModifier);
        Key x = curveAt(original, kMoveX).keys[1], y = curveAt(original, kMoveY).keys[0];
        x.time = y.time = 1.25;
        QVERIFY(model->document() == insertKey(insertKey(original, kMoveX, x), kMoveY, y));
        QCOMPARE(sheet->selection(), (MarkSet{{kMove, 1.25}}));
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().undoLabel(), std::string("Paste keys"));
    }

    void duplicatePlacesTheCopyOneFrameAfter()
    {
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::NoModifier, at(trackRow(kHeadRot), 1.5));
        QTest::keyClick(sheet, Qt::Key_D, Qt::ControlModifier);
        QuatKey copy = trackAt(original, kHead).rotation->keys[2];
        copy.time = 1.5 + 1.0 / 24;
        QVERIFY(model->document() == insertQuatKey(original, kHead, copy));
        QCOMPARE(sheet->selection(), (MarkSet{{kHeadRot, 1.5 + 1.0 / 24}}));
        QCOMPARE(model->history().undoLabel(), std::string("Duplicate keys"));
        QCOMPARE(model->history().size(), std::size_t(2));
    }

    void rulerClickSetsTheTimeOnAFrame()
    {
        // 1 s + 2 px = 1.01 s = frame 24.24: frame 24.
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::NoModifier,
                          QPoint(static_cast<int>(sheet->xOfTime(1)) + 2, kDopeRulerHeight / 2));
        QCOMPARE(model->time(), 1.0);
        QCOMPARE(model->history().size(), std::size_t(1));
    }

    void wheelZoomsAboutTheMouseAndMiddleDragPans()
    {
        const QPoint p(500, 100);
        const double t = sheet->timeAtX(p.x());
        QWheelEvent e(QPointF(p), QPointF(sheet->mapToGlobal(p)), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(sheet, &e);
        QVERIFY(std::abs(sheet->viewTransform().sx - 200 * std::pow(1.0015, 120)) < 1e-9);
        QVERIFY(std::abs(sheet->timeAtX(p.x()) - t) < 1e-12);
        drag(p, p + QPoint(60, 0), Qt::NoModifier, Qt::MiddleButton);
        QVERIFY(std::abs(sheet->timeAtX(p.x() + 60) - t) < 1e-12);
        QCOMPARE(model->history().size(), std::size_t(1));
    }

    void wheelOverTheLabelsScrollsTheRows()
    {
        sheet->resize(900, 120);  // 6 rows of 20 px below a 24 px ruler: 24 px hidden
        QCOMPARE(sheet->height(), 120);
        const ViewTransform before = sheet->viewTransform();
        const QPoint p(kDopeLabelWidth / 2, 60);
        QWheelEvent down(QPointF(p), QPointF(sheet->mapToGlobal(p)), QPoint(), QPoint(0, -120), Qt::NoButton,
                         Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(sheet, &down);
        // Three rows (60 px) asked for, 24 px possible.
        QCOMPARE(sheet->yOfRow(0), kDopeRulerHeight + kDopeRowHeight / 2.0 - 24);
        QCOMPARE(sheet->viewTransform().sx, before.sx);
        // The marks follow: a click on the last row's mark, now in view, selects it.
        QTest::mouseClick(sheet, Qt::LeftButton, Qt::NoModifier, at(trackRow(kHeadScale), 1));
        QCOMPARE(sheet->selection(), (MarkSet{{kHeadScale, 1}}));
    }

    void homeFramesTheClip()
    {
        QTest::keyClick(sheet, Qt::Key_Home);
        // [0, 2] s between the label column plus a 24 px margin and the right edge less one.
        QVERIFY(std::abs(sheet->xOfTime(0) - (kDopeLabelWidth + 24)) < 1e-9);
        QVERIFY(std::abs(sheet->xOfTime(2) - (sheet->width() - 24)) < 1e-9);
    }

    void undoElsewhereDropsStaleSelection()
    {
        drag(at(trackRow(kMove), 0.5), at(trackRow(kMove), 0.5) + QPoint(framesPx(6), 0));
        QCOMPARE(sheet->selection(), (MarkSet{{kMove, 0.75}}));
        QVERIFY(model->undo());
        QVERIFY(sheet->selection().empty());  // no key at 0.75 any more
    }
};

QTEST_MAIN(DopeSheetTest)
#include "dope_sheet_test.moc"
