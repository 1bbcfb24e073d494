// The timeline panel driven by real key and mouse events (QTest, offscreen), with
// assertions on the document model's time. Expected times are hand calculations: frames
// at k / fps, the clip's duration, the elapsed real time measured here.
#include <QAction>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QtTest>

#include <cmath>

#include "editor/document_model.h"
#include "editor/timeline.h"
#include "editor/timeline_bar.h"
#include "io/kinema_file.h"
#include "timeline_test_document.h"

using namespace kinema;
using namespace kinema::editor;

class TimelineTest : public QObject {
    Q_OBJECT

    DocumentModel* model = nullptr;
    Timeline* timeline = nullptr;

    void showClip(const std::string& name)
    {
        const int i = model->document().clipIndex(name);
        QVERIFY(i >= 0);
        model->setCurrentClip(model->document().clips[static_cast<std::size_t>(i)]->id);
    }

    QPoint barPoint(double t) const
    {
        return QPoint(static_cast<int>(std::lround(timeline->bar()->xOf(t))), timeline->bar()->height() / 2);
    }

    void type(const char* field, const QString& text)
    {
        auto* edit = timeline->findChild<QLineEdit*>(QString::fromLatin1(field));
        QVERIFY(edit);
        edit->setFocus();
        edit->selectAll();
        QTest::keyClicks(edit, text);
        QTest::keyClick(edit, Qt::Key_Return);
    }

    // Keys go to the scrub bar, where the panel's shortcuts apply.
    void key(Qt::Key k, Qt::KeyboardModifiers mods = Qt::NoModifier)
    {
        timeline->bar()->setFocus();
        QTest::keyClick(timeline->bar(), k, mods);
    }

private slots:
    void init()
    {
        model = new DocumentModel;
        model->reset(loadKinema(KINEMA_SOURCE_DIR "/resources/demo.kinema"));
        timeline = new Timeline(*model);
        timeline->resize(900, 120);
        timeline->show();
        timeline->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(timeline));
        showClip("look_around");  // 30 fps, 3 s
    }

    void cleanup()
    {
        delete timeline;
        delete model;
    }

    void defaultsComeFromTheClip()
    {
        QCOMPARE(timeline->fps(), 30.0);
        QCOMPARE(timeline->playRange(), (PlayRange{0, 3}));
        showClip("nod");  // 24 fps, 2 s
        QCOMPARE(timeline->fps(), 24.0);
        QCOMPARE(timeline->playRange(), (PlayRange{0, 2}));
        QCOMPARE(timeline->findChild<QLineEdit*>(QStringLiteral("fpsField"))->text(), QStringLiteral("24"));
    }

    void spacePlaysInRealTimeAndPauses()
    {
        QElapsedTimer clock;
        clock.start();
        key(Qt::Key_Space);
        QVERIFY(timeline->isPlaying());
        QVERIFY(timeline->playAction()->isChecked());
        QTest::qWait(200);
        const double t = model->time();
        const double elapsed = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
        // Play began at 0 after our clock started, and the last tick came before we read it:
        // the time is at most the elapsed time, and lags it by no more than a late tick.
        // (Counting 16 ms ticks as frames would give about twice the elapsed time.)
        QVERIFY2(t <= elapsed + 1e-3, qPrintable(QStringLiteral("t %1 elapsed %2").arg(t).arg(elapsed)));
        QVERIFY2(t >= elapsed - 0.12, qPrintable(QStringLiteral("t %1 elapsed %2").arg(t).arg(elapsed)));
        key(Qt::Key_Space);
        QVERIFY(!timeline->isPlaying());
        const double paused = model->time();
        QTest::qWait(60);
        QCOMPARE(model->time(), paused);
    }

    void arrowsStepOneFrame()
    {
        key(Qt::Key_Right);
        QCOMPARE(model->time(), 1.0 / 30);
        key(Qt::Key_Right);
        QCOMPARE(model->time(), 2.0 / 30);
        key(Qt::Key_Left);
        QCOMPARE(model->time(), 1.0 / 30);
        key(Qt::Key_Left);
        key(Qt::Key_Left);  // at the start of the play range: stays
        QCOMPARE(model->time(), 0.0);
        showClip("nod");
        key(Qt::Key_Right);
        QCOMPARE(model->time(), 1.0 / 24);
    }

    void shiftArrowsGoToTheEnds()
    {
        key(Qt::Key_Right, Qt::ShiftModifier);
        QCOMPARE(model->time(), 3.0);
        key(Qt::Key_Right);  // past the end: stays
        QCOMPARE(model->time(), 3.0);
        key(Qt::Key_Left, Qt::ShiftModifier);
        QCOMPARE(model->time(), 0.0);
        timeline->setPlayRange({0.5, 2});
        key(Qt::Key_End, Qt::ControlModifier);
        QCOMPARE(model->time(), 2.0);
        key(Qt::Key_Home, Qt::ControlModifier);
        QCOMPARE(model->time(), 0.5);
    }

    void loopWrapsInsideThePlayRange()
    {
        timeline->setPlayRange({1.0, 1.1});
        timeline->setLooping(true);
        model->setTime(1.0);
        key(Qt::Key_Space);
        QTest::qWait(300);  // three times the range's length
        QVERIFY(timeline->isPlaying());
        const double t = model->time();
        QVERIFY2(t >= 1.0 && t < 1.1, qPrintable(QString::number(t)));
    }

    void withoutLoopPlaybackStopsAtTheEnd()
    {
        timeline->setPlayRange({1.0, 1.1});
        timeline->setLooping(false);
        model->setTime(1.0);
        key(Qt::Key_Space);
        QTRY_VERIFY_WITH_TIMEOUT(!timeline->isPlaying(), 2000);
        QCOMPARE(model->time(), 1.1);
        QVERIFY(!timeline->playAction()->isChecked());
        // Play at the end plays the range again.
        key(Qt::Key_Space);
        QVERIFY(timeline->isPlaying());
        QVERIFY(model->time() < 1.1);
    }

    void clickingTheBarScrubsToTheNearestFrame()
    {
        TimelineBar* bar = timeline->bar();
        QVERIFY(bar->xOf(3) - bar->xOf(0) > 600);  // about 6 px per frame: a pixel is well inside a frame
        QTest::mouseClick(bar, Qt::LeftButton, {}, barPoint(1.234));
        QCOMPARE(model->time(), 37.0 / 30);  // 1.234 s is 37.02 frames
        QTest::mouseClick(bar, Qt::LeftButton, {}, barPoint(2.49));
        QCOMPARE(model->time(), 75.0 / 30);  // 74.7 frames
        // Outside the span: its ends.
        QTest::mouseClick(bar, Qt::LeftButton, {}, QPoint(1, bar->height() / 2));
        QCOMPARE(model->time(), 0.0);
        QTest::mouseClick(bar, Qt::LeftButton, {}, QPoint(bar->width() - 1, bar->height() / 2));
        QCOMPARE(model->time(), 3.0);
    }

    void draggingTheBarFollowsTheMouse()
    {
        TimelineBar* bar = timeline->bar();
        QTest::mousePress(bar, Qt::LeftButton, {}, barPoint(0.5));
        QCOMPARE(model->time(), 0.5);
        QTest::mouseMove(bar, barPoint(1.0));
        QCOMPARE(model->time(), 1.0);
        QTest::mouseMove(bar, barPoint(2.0));
        QTest::mouseRelease(bar, Qt::LeftButton, {}, barPoint(2.0));
        QCOMPARE(model->time(), 2.0);
    }

    void typingAFrameOrATimeMovesTheTime()
    {
        type("frameField", QStringLiteral("45"));
        QCOMPARE(model->time(), 1.5);  // 45 / 30
        type("timeField", QStringLiteral("2.25"));
        QCOMPARE(model->time(), 2.25);
        QCOMPARE(timeline->findChild<QLineEdit*>(QStringLiteral("frameField"))->text(), QStringLiteral("67"));  // 67.5 frames
        type("fpsField", QStringLiteral("24"));
        QCOMPARE(timeline->fps(), 24.0);
        type("frameField", QStringLiteral("12"));
        QCOMPARE(model->time(), 0.5);  // 12 / 24
    }

    void typingTheRangeSetsIt()
    {
        type("rangeStartField", QStringLiteral("0.5"));
        type("rangeEndField", QStringLiteral("2"));
        QCOMPARE(timeline->playRange(), (PlayRange{0.5, 2}));
        type("rangeEndField", QStringLiteral("9"));  // clamped to the clip
        QCOMPARE(timeline->playRange(), (PlayRange{0.5, 3}));
        QCOMPARE(timeline->bar()->play(), (PlayRange{0.5, 3}));
    }

    void keyTicksAreTheSelectedNodesKeys()
    {
        // Key times written by hand in timeline_test_document.h.
        model->reset(test::makeTimelineDocument());
        QCOMPARE(timeline->bar()->keyTicks(), (std::vector<double>{0, 0.25, 0.5, 1, 1.5, 2}));
        model->setSelectedNodes({2});
        QCOMPARE(timeline->bar()->keyTicks(), (std::vector<double>{0.25, 1.5}));
        model->setSelectedNodes({1});
        QCOMPARE(timeline->bar()->keyTicks(), (std::vector<double>{0, 0.5, 1, 2}));
    }

    void aGraphPlaysItsNaturalDuration()
    {
        model->reset(test::makeTimelineDocument());
        model->setCurrentGraph(model->document().graphs[0]->id);
        QCOMPARE(timeline->shownRange(), (PlayRange{0, 1.5}));  // 0.5 + 2 s at speed 2
        QCOMPARE(timeline->playRange(), (PlayRange{0, 1.5}));
        QVERIFY(timeline->bar()->keyTicks().empty());
        key(Qt::Key_Right, Qt::ShiftModifier);
        QCOMPARE(model->time(), 1.5);
        model->setCurrentGraph(0);
        QCOMPARE(timeline->shownRange(), (PlayRange{0, 2}));
    }

    void anEditThatShortensTheClipShortensTheWholeRange()
    {
        model->reset(test::makeTimelineDocument());
        Document doc = model->document();
        Clip& walk = doc.clips[0].edit();
        walk.duration = 1;
        walk.tracks[0].edit().curves[0].edit().keys.pop_back();  // the x key at 2
        model->push(doc, "Shorten");
        // The last key left is at 1.5 (the head's rotation): three.js plays to it.
        QCOMPARE(timeline->playRange(), (PlayRange{0, 1.5}));
    }
};

QTEST_MAIN(TimelineTest)
#include "timeline_test.moc"
