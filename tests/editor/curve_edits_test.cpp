// editor/curve_edits.h: drag offsets, the key drag as start + total offset, handle drags. Hand calculations.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "editor/channels.h"
#include "editor/curve_edits.h"
#include "model/edits.h"
#include "tests/editor/curve_test_document.h"

using namespace kinema;
using namespace kinema::editor;
using kinema::editor::test::makeDocument;

class CurveEditsTest : public QObject {
    Q_OBJECT
private slots:
    void dragOffsetConstrainsAndSnaps()
    {
        const ViewTransform v{0, 0, 100, 50};
        DragOffset o = dragOffset(QPointF(25, -10), v, false, {}, 0, 0);
        QCOMPARE(o.dt, 0.25);
        QCOMPARE(o.dv, 0.2);
        o = dragOffset(QPointF(25, -10), v, true, {}, 0, 0);
        QCOMPARE(o.dv, 0.0);
        o = dragOffset(QPointF(5, -10), v, true, {}, 0, 0);
        QCOMPARE(o.dt, 0.0);
        SnapOptions snap{true, 24, true, 0.5};
        o = dragOffset(QPointF(25, -10), v, false, snap, 1.01, 0.1);
        QVERIFY(std::abs(1.01 + o.dt - 30.0 / 24) < 1e-12);  // 1.26 s = frame 30.24 -> 30
        QVERIFY(std::abs(0.1 + o.dv - 0.5) < 1e-12);         // 0.3 -> 0.5
    }

    void keyDragIsStartPlusTotalOffset()
    {
        const Document doc = makeDocument();
        const auto channels = buildChannels(doc, 0);
        Selection sel;
        sel.set({{0, 1, KeyPart::Key}, {0, 1, KeyPart::OutHandle}, {3, 0, KeyPart::Key}});
        const KeyDrag drag(doc, channels, sel);
        Selection moved;
        // Past the key at 3, then back: the second result equals the start.
        const Document far = drag.apply({2.5, 0}, &moved);
        QCOMPARE(curveAt(far, {0, 0, 0}).keys[2].time, 3.5);
        QVERIFY(moved.contains({0, 2, KeyPart::Key}));
        QVERIFY(moved.contains({0, 2, KeyPart::OutHandle}));
        QVERIFY(moved.contains({3, 0, KeyPart::Key}));  // a quaternion key stays selected, unmoved
        QVERIFY(drag.apply({0, 0}, nullptr) == doc);
        // 18 degrees of drag is pi/10 radians.
        const Document up = drag.apply({0, 18}, nullptr);
        QVERIFY(std::abs(curveAt(up, {0, 0, 0}).keys[1].value - (0.5 + std::numbers::pi / 10)) < 1e-12);
        QVERIFY(trackAt(up, {0, 1}) == trackAt(doc, {0, 1}));
    }

    void handleDragMirrorsOrBreaks()
    {
        const Document doc = makeDocument();
        const auto channels = buildChannels(doc, 0);
        const double deg = 180 / std::numbers::pi;
        // Key 1 is Broken: dragging its out-handle changes only the out slope.
        Document d = dragHandle(doc, channels[0], 1, KeyPart::OutHandle, QPointF(2, 0.5 * deg + deg), false, 1e-6);
        Key k = curveAt(d, {0, 0, 0}).keys[1];
        QVERIFY(std::abs(k.outSlope - 1) < 1e-12);
        QCOMPARE(k.inSlope, -2.0);
        // A Free key mirrors.
        Document free = setTangentMode(doc, {0, 0, 0}, 1, TangentMode::Free);
        d = dragHandle(free, channels[0], 1, KeyPart::InHandle, QPointF(0.5, 0.5 * deg - deg), false, 1e-6);
        k = curveAt(d, {0, 0, 0}).keys[1];
        QVERIFY(std::abs(k.inSlope - 2) < 1e-12);
        QCOMPARE(k.outSlope, k.inSlope);
        QCOMPARE(k.tangentMode, TangentMode::Free);
        // Broken on request.
        d = dragHandle(free, channels[0], 1, KeyPart::InHandle, QPointF(0.5, 0.5 * deg - deg), true, 1e-6);
        QCOMPARE(curveAt(d, {0, 0, 0}).keys[1].outSlope, 1.5);
        QCOMPARE(curveAt(d, {0, 0, 0}).keys[1].tangentMode, TangentMode::Broken);
    }
};

QTEST_MAIN(CurveEditsTest)
#include "curve_edits_test.moc"
