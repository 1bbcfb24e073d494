// editor/curve_geometry.h: handles at 1/3 of the segment, and back from a handle to a slope.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "editor/channels.h"
#include "editor/curve_geometry.h"
#include "tests/editor/curve_test_document.h"

using namespace kinema;
using namespace kinema::editor;
using kinema::editor::test::makeDocument;

class CurveGeometryTest : public QObject {
    Q_OBJECT
private slots:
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
};

QTEST_MAIN(CurveGeometryTest)
#include "curve_geometry_test.moc"
