// editor/timeline_content.h: the span the timeline plays and the key ticks it draws, against
// the key times written by hand in timeline_test_document.h.
#include <QtTest>

#include "editor/timeline_content.h"
#include "timeline_test_document.h"

using namespace kinema;
using namespace kinema::editor;

class TimelineContentTest : public QObject {
    Q_OBJECT

    Document doc = test::makeTimelineDocument();
    ClipId walk() const { return doc.clips[0]->id; }
    ClipId run() const { return doc.clips[1]->id; }
    GraphId graph() const { return doc.graphs[0]->id; }

private slots:
    void keyTimesOfOneNode()
    {
        QCOMPARE(keyTimes(doc, walk(), {1}), (std::vector<double>{0, 0.5, 1, 2}));
        QCOMPARE(keyTimes(doc, walk(), {2}), (std::vector<double>{0.25, 1.5}));
    }

    void keyTimesOfSeveralNodesAreMergedOnce()
    {
        const std::vector<double> all{0, 0.25, 0.5, 1, 1.5, 2};
        QCOMPARE(keyTimes(doc, walk(), {2, 1}), all);
        // None selected: all keys of the clip.
        QCOMPARE(keyTimes(doc, walk(), {}), all);
    }

    void keyTimesOfNothing()
    {
        QCOMPARE(keyTimes(doc, run(), {}), std::vector<double>{});
        QCOMPARE(keyTimes(doc, walk(), {7}), std::vector<double>{});  // a node without tracks
        QCOMPARE(keyTimes(doc, 0, {}), std::vector<double>{});
        QCOMPARE(keyTimes(doc, 99, {1}), std::vector<double>{});  // no such clip
    }

    void shownRangeOfAClip()
    {
        QCOMPARE(shownRange(doc, walk(), 0), (PlayRange{0, 2}));
        QCOMPARE(shownRange(doc, run(), 0), (PlayRange{0, 1}));
        QCOMPARE(shownRange(doc, 0, 0), (PlayRange{0, 0}));
    }

    void aKeyPastTheDurationExtendsTheClip()
    {
        Document longer = doc;
        Clip& c = longer.clips[0].edit();
        c.duration = 1;  // the x key at 2 is later: three.js plays to it
        QCOMPARE(shownRange(longer, walk(), 0), (PlayRange{0, 2}));
    }

    void shownRangeOfAGraphIsItsNaturalDuration()
    {
        // The Clip node starts at 0.5 and plays the 2 s clip at speed 2: 0.5 + 1 = 1.5.
        QCOMPARE(shownRange(doc, walk(), graph()), (PlayRange{0, 1.5}));
        QCOMPARE(shownRange(doc, walk(), 99), (PlayRange{0, 0}));
    }

    void anInvalidGraphShowsNothing()
    {
        Document broken = doc;
        broken.graphs[0].edit().edges.clear();  // the Output's input is not connected
        QCOMPARE(shownRange(broken, walk(), graph()), (PlayRange{0, 0}));
    }
};

QTEST_MAIN(TimelineContentTest)
#include "timeline_content_test.moc"
