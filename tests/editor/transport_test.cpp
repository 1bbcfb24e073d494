// editor/transport.h: frame arithmetic, stepping, clamping and playback positions, each
// against a hand calculation.
#include <QtTest>

#include "editor/transport.h"

using namespace kinema::editor;

namespace {
// Exact comparison where the hand calculation gives the same floating-point operation.
bool near(double a, double b) { return std::abs(a - b) < 1e-12; }
}  // namespace

class TransportTest : public QObject {
    Q_OBJECT
private slots:
    void frameAtIsTheFrameWhoseSpanHoldsT()
    {
        QCOMPARE(frameAt(0.5, 30), 15L);
        QCOMPARE(frameAt(0.51, 30), 15L);     // 15.3 frames
        QCOMPARE(frameAt(7.0 / 30, 30), 7L);  // 7 / 30 * 30 is not exactly 7
        QCOMPARE(frameAt(0.0333, 30), 0L);    // 0.999 frames: not yet frame 1
        QCOMPARE(frameAt(1.0, 24), 24L);
        QCOMPARE(frameAt(-0.01, 30), -1L);
        QVERIFY(near(frameTime(45, 30), 1.5));
    }

    void snapGoesToTheNearestFrame()
    {
        QVERIFY(near(snapToFrame(1.234, 30), 37.0 / 30));  // 37.02 frames
        QVERIFY(near(snapToFrame(0.52, 24), 0.5));         // 12.48 frames
        QVERIFY(near(snapToFrame(0.53, 24), 13.0 / 24));   // 12.72 frames
    }

    void stepsGoToTheNextOrPreviousFrame()
    {
        QVERIFY(near(stepFrames(0, 1, 30), 1.0 / 30));
        QVERIFY(near(stepFrames(0.5, 1, 30), 16.0 / 30));
        QVERIFY(near(stepFrames(0.5, -1, 30), 14.0 / 30));
        // From 15.3 frames: forward to 16, back to 15 (the frame it is in).
        QVERIFY(near(stepFrames(0.51, 1, 30), 16.0 / 30));
        QVERIFY(near(stepFrames(0.51, -1, 30), 0.5));
        QVERIFY(near(stepFrames(7.0 / 30, 1, 30), 8.0 / 30));
        QVERIFY(near(stepFrames(7.0 / 30, -1, 30), 6.0 / 30));
        QVERIFY(near(stepFrames(1.0, 3, 24), 27.0 / 24));
        QVERIFY(near(stepFrames(1.0, -3, 24), 21.0 / 24));
    }

    void clampKeepsInsideTheRange()
    {
        QCOMPARE(clampTo(-1, {0, 2}), 0.0);
        QCOMPARE(clampTo(3, {0, 2}), 2.0);
        QCOMPARE(clampTo(1.25, {0, 2}), 1.25);
        QCOMPARE(clampTo(5, {1, 1}), 1.0);
    }

    void playbackAddsElapsedTimeAndStopsAtTheEnd()
    {
        QCOMPARE(playPosition(0.2, 0.3, {0, 2}, false), (PlayPosition{0.5, false}));
        QCOMPARE(playPosition(1.5, 1.0, {0, 2}, false), (PlayPosition{2.0, true}));
        QCOMPARE(playPosition(1.5, 0.5, {0, 2}, false), (PlayPosition{2.0, true}));
    }

    void loopingWrapsIntoTheRange()
    {
        // [0.5, 2] is 1.5 s long. 1.5 + 1.0 = 2.5 is 0.5 s past the end: 0.5 + 0.5 = 1.0.
        QCOMPARE(playPosition(1.5, 1.0, {0.5, 2}, true), (PlayPosition{1.0, false}));
        // 0.5 + 4.0 = 4.5, 4.0 s into the range: 4.0 - 2 * 1.5 = 1.0 past the start.
        QCOMPARE(playPosition(0.5, 4.0, {0.5, 2}, true), (PlayPosition{1.5, false}));
        // Exactly the end is the start again.
        QCOMPARE(playPosition(1.5, 0.5, {0.5, 2}, true), (PlayPosition{0.5, false}));
        QCOMPARE(playPosition(1.0, 0.05, {0.5, 2}, true), (PlayPosition{1.05, false}));
    }

    void anEmptyRangeFinishesAtOnce()
    {
        QCOMPARE(playPosition(1, 0.5, {1, 1}, true), (PlayPosition{1.0, true}));
        QCOMPARE(playPosition(0, 0, {0, 0}, false), (PlayPosition{0.0, true}));
    }

    void playStartsInsideTheRange()
    {
        QCOMPARE(playStart(1.0, {0, 2}), 1.0);
        QCOMPARE(playStart(2.0, {0, 2}), 0.0);  // at the end: play again
        QCOMPARE(playStart(-0.5, {0, 2}), 0.0);
        QCOMPARE(playStart(0.4, {0.5, 2}), 0.5);
        QCOMPARE(playStart(2.5, {0.5, 2}), 0.5);
    }

    void tickStepIsWideEnough()
    {
        QCOMPARE(tickStep(10, 5), 1L);
        QCOMPARE(tickStep(2, 5), 5L);     // 2 frames = 4 px < 5
        QCOMPARE(tickStep(0.3, 5), 20L);  // 10 frames = 3 px, 20 = 6 px
        QCOMPARE(tickStep(0.001, 48), 50000L);
        QCOMPARE(tickStep(0, 5), 1L);
    }
};

QTEST_MAIN(TransportTest)
#include "transport_test.moc"
