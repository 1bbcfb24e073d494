// editor/channels.h: channels of a clip, display units (degrees), quaternion components.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "editor/channels.h"
#include "model/edits.h"
#include "tests/editor/curve_test_document.h"

using namespace kinema;
using namespace kinema::editor;
using kinema::editor::test::makeDocument;

class ChannelsTest : public QObject {
    Q_OBJECT
private slots:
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

    void soloAndFilterDecideWhatIsShown()
    {
        auto channels = buildChannels(makeDocument(), 0);
        channels[1].visible = false;
        auto shown = shownChannels(channels);
        QCOMPARE(std::count(shown.begin(), shown.end(), 1), 6);
        QVERIFY(!shown[1]);
        channels[4].solo = true;
        channels[5].solo = true;
        channels[5].filtered = true;  // a filtered-out solo shows nothing
        shown = shownChannels(channels);
        QCOMPARE(std::count(shown.begin(), shown.end(), 1), 1);
        QVERIFY(shown[4]);
    }

    void togglesSurviveARebuild()
    {
        const Document doc = makeDocument();
        auto old = buildChannels(doc, 0);
        old[2].locked = true;
        old[6].visible = false;
        auto fresh = buildChannels(doc, 0);
        keepToggles(fresh, old);
        QVERIFY(fresh[2].locked);
        QVERIFY(!fresh[6].visible);
        QVERIFY(fresh[0].visible && !fresh[0].locked);
    }

    void normalisedMapsKeyValuesToMinusOneOne()
    {
        const Document doc = makeDocument();
        auto channels = buildChannels(doc, 0);
        normalise(channels, doc, true);
        // Euler x keys are 0, 0.5 and 0 rad: 0 -> -1, 0.5 -> 1, whatever the degrees.
        QVERIFY(std::abs(channels[0].toDisplay(0) + 1) < 1e-12);
        QVERIFY(std::abs(channels[0].toDisplay(0.5) - 1) < 1e-12);
        QVERIFY(std::abs(channels[0].toStored(0) - 0.25) < 1e-12);
        // An empty curve keeps its own scale.
        QCOMPARE(channels[1].scale(), 180 / std::numbers::pi);
        normalise(channels, doc, false);
        QCOMPARE(channels[0].toDisplay(0.5), 0.5 * 180 / std::numbers::pi);
    }
};

QTEST_MAIN(ChannelsTest)
#include "channels_test.moc"
