// The dope sheet's rows as a pure function of the document: order, labels, the union of
// key times, collapsing, and which selected marks survive an edit. Expected values are
// written out by hand from the document each test builds.
#include <QtTest>

#include "editor/dope_rows.h"
#include "model/edits.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

Curve curve(std::vector<double> times)
{
    Curve c;
    for (double t : times) {
        Key k;
        k.time = t;
        c.keys.push_back(k);
    }
    return c;
}

// Scene: hip (1), knee (2). The clip lists the knee's track first, then the hip's two, then a
// track of node 9, which the scene does not have (an imported file can do that).
Document makeDocument()
{
    Document doc;
    Scene scene;
    Node hip;
    hip.id = 1;
    hip.name = "hip";
    Node knee;
    knee.id = 2;
    knee.name = "knee";
    scene.nodes = {hip, knee};
    doc.scene = scene;
    Clip clip;
    clip.id = 5;
    clip.name = "walk";
    Track kneeTurn = makeTrack(2, TrackKind::EulerRotation);
    kneeTurn.id = 30;
    kneeTurn.curves[1] = curve({0.5, 1});  // keys on y only
    Track hipMove = makeTrack(1, TrackKind::Translation);
    hipMove.id = 10;
    hipMove.curves[0] = curve({0, 1});
    hipMove.curves[2] = curve({0.5, 1});
    Track hipGlow = makeTrack(1, TrackKind::Property);
    hipGlow.id = 20;
    hipGlow.property = ".material.opacity";
    hipGlow.curves[0] = curve({2});
    Track lost = makeTrack(9, TrackKind::Scale);
    lost.id = 40;
    lost.name = "old scale";
    lost.curves[0] = curve({0.25});
    clip.tracks = {kneeTurn, hipMove, hipGlow, lost};
    doc.clips.push_back(clip);  // not addClip: it would refuse the track of a missing node
    return doc;
}

}  // namespace

class DopeRowsTest : public QObject {
    Q_OBJECT

private slots:
    void nodesInSceneOrderThenMissingOnes()
    {
        const auto rows = buildRows(makeDocument(), 5, {});
        QCOMPARE(rows.size(), std::size_t(7));
        QCOMPARE(rows[0].label, QStringLiteral("hip"));
        QCOMPARE(rows[1].label, QStringLiteral("hip · translation"));
        QCOMPARE(rows[2].label, QStringLiteral("hip · .material.opacity"));  // a property shows its path
        QCOMPARE(rows[3].label, QStringLiteral("knee"));
        QCOMPARE(rows[4].label, QStringLiteral("knee · euler"));
        QCOMPARE(rows[5].label, QStringLiteral("(missing node 9)"));
        QCOMPARE(rows[6].label, QStringLiteral("(missing node 9) · old scale"));  // the user's name
        QCOMPARE(rows[0].kind, DopeRow::Kind::Node);
        QCOMPARE(rows[1].kind, DopeRow::Kind::Track);
        QCOMPARE(rows[1].track, TrackId(10));
        QCOMPARE(rows[1].node, NodeId(1));
    }

    void marksAreTheUnionOfKeyTimes()
    {
        const auto rows = buildRows(makeDocument(), 5, {});
        QCOMPARE(rows[1].times, (std::vector<double>{0, 0.5, 1}));  // x: 0, 1; z: 0.5, 1
        QCOMPARE(rows[0].times, (std::vector<double>{0, 0.5, 1, 2}));
        QCOMPARE(rows[4].times, (std::vector<double>{0.5, 1}));
        // The node's mark at 1 stands for the translation's keys there, not the property's.
        QCOMPARE(marksAt(rows[0], 1), (std::vector<KeyMark>{{10, 1}}));
        QCOMPARE(marksAt(rows[0], 2), (std::vector<KeyMark>{{20, 2}}));
        QVERIFY(marksAt(rows[0], 0.75).empty());
    }

    void aQuaternionTrackShowsItsKeys()
    {
        Document doc = makeDocument();
        Track q = makeTrack(2, TrackKind::QuatRotation);
        q.id = 50;
        q.rotation = QuatCurve{Interpolation::Linear, {QuatKey{0.125, {}, {}, {}}, QuatKey{3, {}, {}, {}}}};
        doc.clips[0].edit().tracks.push_back(q);
        const auto rows = buildRows(doc, 5, {});
        QCOMPARE(rows[5].track, TrackId(50));
        QCOMPARE(rows[5].times, (std::vector<double>{0.125, 3}));
        QCOMPARE(rows[3].times, (std::vector<double>{0.125, 0.5, 1, 3}));
    }

    void collapsedNodesKeepTheirSummary()
    {
        const auto rows = buildRows(makeDocument(), 5, {1});
        QCOMPARE(rows.size(), std::size_t(5));
        QVERIFY(rows[0].collapsed);
        QCOMPARE(rows[1].label, QStringLiteral("knee"));
        QVERIFY(!rows[1].collapsed);
        // Collapsed, the summary still stands for every key of the node.
        QCOMPARE(rows[0].marks, (std::vector<KeyMark>{{10, 0}, {10, 0.5}, {10, 1}, {20, 2}}));
    }

    void noClipNoRows()
    {
        QVERIFY(buildRows(makeDocument(), 0, {}).empty());
        QVERIFY(buildRows(makeDocument(), 6, {}).empty());
    }

    void existingMarksDropsWhatIsGone()
    {
        const MarkSet selection{{10, 0.5}, {10, 0.75}, {20, 2}, {99, 0}};
        // 0.75 has no key, track 99 does not exist.
        QCOMPARE(existingMarks(makeDocument(), 5, selection), (MarkSet{{10, 0.5}, {20, 2}}));
        QVERIFY(existingMarks(makeDocument(), 6, selection).empty());
    }
};

QTEST_MAIN(DopeRowsTest)
#include "dope_rows_test.moc"
