// The curve editor's plain classes, without a widget: the view transform, handle
// positions and their inverse, drag offsets, and the key drag's translation into model
// edits. Expected values are hand calculations.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "editor/channels.h"
#include "editor/curve_edits.h"
#include "editor/curve_geometry.h"
#include "editor/view_transform.h"
#include "model/edits.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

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
    clip.name = "c";
    clip.duration = 4;
    Track rotation = makeTrack(1, TrackKind::EulerRotation);
    Curve x;
    for (double t : {0.0, 1.0, 3.0}) {
        Key k;
        k.time = t;
        k.value = t == 1 ? 0.5 : 0;
        k.inSlope = -2;
        k.outSlope = 1.5;
        k.tangentMode = TangentMode::Broken;
        x.keys.push_back(k);
    }
    rotation.curves[0] = x;
    clip.tracks = {rotation};
    Track q = makeTrack(1, TrackKind::QuatRotation);
    QuatCurve qc;
    qc.keys = {QuatKey{0, Quat{0, 0, 0, 1}, {}, {}}, QuatKey{1, Quat{0, std::sqrt(0.5), 0, std::sqrt(0.5)}, {}, {}}};
    q.rotation = qc;
    clip.tracks.push_back(q);
    return addClip(doc, clip);
}

}  // namespace

class CurveMathTest : public QObject {
    Q_OBJECT
private slots:
    void transformRoundTripsAndZoomsAboutAPoint()
    {
        ViewTransform v{-1, 2, 150, 40};
        QCOMPARE(v.x(0), 150.0);
        QCOMPARE(v.y(0), 80.0);
        QCOMPARE(v.timeAt(v.x(1.75)), 1.75);
        const QPointF p(333, 121);
        const double t = v.timeAt(p.x()), val = v.valueAt(p.y());
        v.zoomAt(p, 2, 0.5);
        QCOMPARE(v.sx, 300.0);
        QCOMPARE(v.sy, 20.0);
        QVERIFY(std::abs(v.timeAt(p.x()) - t) < 1e-12);
        QVERIFY(std::abs(v.valueAt(p.y()) - val) < 1e-12);
        v.panBy(QPointF(30, -20));  // content follows the mouse
        QVERIFY(std::abs(v.timeAt(p.x() + 30) - t) < 1e-12);
        QVERIFY(std::abs(v.valueAt(p.y() - 20) - val) < 1e-12);
    }

    void channelsShowDegreesAndQuaternionComponents()
    {
        const Document doc = makeDocument();
        const auto channels = buildChannels(doc, 0);
        QCOMPARE(channels.size(), std::size_t(7));  // euler x, y, z and quaternion x, y, z, w
        QCOMPARE(channels[0].toDisplay(std::numbers::pi), 180.0);
        QVERIFY(channels[3].quat);
        QVERIFY(!channels[3].editable());
        QCOMPARE(channels[6].componentName, QStringLiteral("W"));
        QCOMPARE(channels[6].colour, QColor(170, 170, 170));
        // The quaternion component is drawn from the model's evaluation (slerp at 0.5).
        const ChannelKeys y(doc, channels[4]);
        const Quat q = evaluate(trackAt(doc, {0, 1}).rotation.get(), 0.5);
        QCOMPARE(y.evaluate(0.5), q.y);
        QVERIFY(std::abs(q.y - std::sin(std::numbers::pi / 8)) < 1e-12);
    }

    void handlesSitAtAThirdOfTheSegment()
    {
        const Document doc = makeDocument();
        const auto channels = buildChannels(doc, 0);
        const ChannelKeys keys(doc, channels[0]);
        const double deg = 180 / std::numbers::pi;
        // Key 1 at (1, 0.5 rad): out-handle over the next segment (dt = 2), in-handle over
        // the previous one (dt = 1), slopes in degrees per second.
        const auto out = handlePosition(keys, channels[0], 1, KeyPart::OutHandle);
        const auto in = handlePosition(keys, channels[0], 1, KeyPart::InHandle);
        QVERIFY(out && in);
        QCOMPARE(out->x(), 1 + 2.0 / 3);
        QVERIFY(std::abs(out->y() - (0.5 * deg + 1.5 * deg * 2 / 3)) < 1e-12);
        QCOMPARE(in->x(), 1 - 1.0 / 3);
        QVERIFY(std::abs(in->y() - (0.5 * deg + 2 * deg / 3)) < 1e-12);
        // And back: the slope from a handle's position is the key's slope.
        QVERIFY(std::abs(slopeFromHandle(1, 0.5 * deg, *out, KeyPart::OutHandle, 1e-6) - 1.5 * deg) < 1e-9);
        QVERIFY(std::abs(slopeFromHandle(1, 0.5 * deg, *in, KeyPart::InHandle, 1e-6) + 2 * deg) < 1e-9);
        // A point behind the key is clamped to the handle's side.
        QCOMPARE(slopeFromHandle(1, 0, QPointF(0.5, 1), KeyPart::OutHandle, 0.25), 4.0);
        // Quaternion components have no handles.
        QVERIFY(!handlePosition(ChannelKeys(doc, channels[3]), channels[3], 0, KeyPart::OutHandle));
    }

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

QTEST_MAIN(CurveMathTest)
#include "curve_math_test.moc"
