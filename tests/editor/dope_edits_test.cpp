// The dope sheet's edits as pure functions, including the invalid inputs. Expected
// documents come from the model's own edits on the original (moveKeys, insertKey) or are
// written out by hand.
#include <QtTest>

#include <array>
#include <cmath>
#include <limits>

#include "editor/dope_edits.h"
#include "model/ids.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

Key key(double t, double v)
{
    Key k;
    k.time = t;
    k.value = v;
    k.tangentMode = TangentMode::Free;  // slopes stay as set, so hand-written keys compare
    return k;
}

// A quaternion key with zero tangents (Quat{} is the identity, not zero).
QuatKey qkey(double t, Quat value = {}) { return QuatKey{t, value, {0, 0, 0, 0}, {0, 0, 0, 0}}; }

constexpr ClipId kClip = 7, kOther = 8;
constexpr TrackId kMove = 3, kTurn = 4;

// Node 1 in clip 7: a translation (x: 0.5 a, 1.5 b; y: 1.5 c) and a quaternion rotation
// (keys at 0.5 and 1). Clip 8 animates the node's translation too, under another track id.
Document makeDocument()
{
    Document doc;
    Scene scene;
    Node n;
    n.id = 1;
    n.name = "arm";
    scene.nodes = {n};
    doc.scene = scene;
    Clip clip;
    clip.id = kClip;
    clip.name = "a";
    clip.duration = 2;
    Track move = makeTrack(1, TrackKind::Translation);
    move.id = kMove;
    move.curves[0] = Curve{{key(0.5, 10), key(1.5, 20)}};
    move.curves[1] = Curve{{key(1.5, 30)}};
    Track turn = makeTrack(1, TrackKind::QuatRotation);
    turn.id = kTurn;
    turn.rotation = QuatCurve{Interpolation::Linear, {qkey(0.5), qkey(1, {0, 1, 0, 0})}};
    clip.tracks = {move, turn};
    doc = addClip(doc, clip);
    Clip other;
    other.id = kOther;
    other.name = "b";
    Track otherMove = makeTrack(1, TrackKind::Translation);
    otherMove.id = 1;
    other.tracks = {otherMove};
    return addClip(doc, other);
}

const CurveRef kX{0, 0, 0}, kY{0, 0, 1};
const TrackRef kQuat{0, 1};

const std::vector<Key>& keys(const Document& doc, CurveRef ref) { return curveAt(doc, ref).keys; }

}  // namespace

class DopeEditsTest : public QObject {
    Q_OBJECT

    Document original = makeDocument();

private slots:
    void retimeIsMoveKeysOnEveryCurve()
    {
        const MarkEdit r = retimeMarks(original, kClip, {{kMove, 1.5}}, -1.25);  // past the key at 0.5
        const Document expected = moveKeys(moveKeys(original, kX, {1}, -1.25, 0).doc, kY, {0}, -1.25, 0).doc;
        QVERIFY(r.doc == expected);
        QCOMPARE(keys(r.doc, kX)[0], key(0.25, 20));
        QCOMPARE(r.marks, (MarkSet{{kMove, 0.25}}));
    }

    void retimeMovesQuaternionKeysPastNeighbours()
    {
        const MarkEdit r = retimeMarks(original, kClip, {{kTurn, 0.5}}, 1);
        const auto& q = trackAt(r.doc, kQuat).rotation->keys;
        QCOMPARE(q.size(), std::size_t(2));
        QCOMPARE(q[0], (qkey(1, {0, 1, 0, 0})));
        QCOMPARE(q[1], (qkey(1.5)));
        // Onto the key at 1: the moved key replaces it.
        const MarkEdit onto = retimeMarks(original, kClip, {{kTurn, 0.5}}, 0.5);
        QCOMPARE(trackAt(onto.doc, kQuat).rotation->keys, (std::vector<QuatKey>{qkey(1)}));
    }

    void invalidRetimesThrowAndChangeNothing()
    {
        QVERIFY_THROWS_EXCEPTION(EditError, retimeMarks(original, 99, {{kMove, 0.5}}, 1));
        QVERIFY_THROWS_EXCEPTION(EditError, retimeMarks(original, 0, {{kMove, 0.5}}, 1));
        QVERIFY_THROWS_EXCEPTION(EditError,
                                 retimeMarks(original, kClip, {{kMove, 0.5}}, std::numeric_limits<double>::infinity()));
        // Marks with no key (a stale time, a missing track) move nothing and come back empty.
        const MarkEdit r = retimeMarks(original, kClip, {{kMove, 0.75}, {99, 0.5}}, 1);
        QVERIFY(r.doc == original);
        QVERIFY(r.marks.empty());
    }

    void scaleAboutAPivot()
    {
        // t -> 1 + 2 (t - 1): 0.5 -> 0, 1.5 -> 2 on x and y; the quaternion key at 1 stays.
        const MarkEdit r = scaleMarks(original, kClip, {{kMove, 0.5}, {kMove, 1.5}, {kTurn, 1}}, 1, 2);
        QCOMPARE(keys(r.doc, kX), (std::vector<Key>{key(0, 10), key(2, 20)}));
        QCOMPARE(keys(r.doc, kY), (std::vector<Key>{key(2, 30)}));
        QCOMPARE(trackAt(r.doc, kQuat).rotation->keys, trackAt(original, kQuat).rotation->keys);
        QCOMPARE(r.marks, (MarkSet{{kMove, 0}, {kMove, 2}, {kTurn, 1}}));
    }

    void aNegativeFactorMirrors()
    {
        // About 1 by -1: 0.5 and 1.5 trade places, so the values swap.
        const MarkEdit r = scaleMarks(original, kClip, {{kMove, 0.5}, {kMove, 1.5}}, 1, -1);
        QCOMPARE(keys(r.doc, kX), (std::vector<Key>{key(0.5, 20), key(1.5, 10)}));
        QCOMPARE(keys(r.doc, kY), (std::vector<Key>{key(0.5, 30)}));
    }

    void scalingAWholeCurveStretchesItInTime()
    {
        // Cubic Free and Broken keys with slopes: scaled by 2 about 0.5, the new curve at
        // 0.5 + 2 (t - 0.5) must be the old one at t (the model's evaluate on both).
        Document doc = original;
        Curve c;
        for (auto [t, v, in, out] : {std::array{0.5, 10.0, 1.0, 1.0}, std::array{1.0, 12.0, -3.0, 2.0},
                                     std::array{1.5, 20.0, 4.0, 4.0}}) {
            Key k = key(t, v);
            k.inSlope = in;
            k.outSlope = out;
            k.tangentMode = in == out ? TangentMode::Free : TangentMode::Broken;
            c.keys.push_back(k);
        }
        doc.clips[0].edit().tracks[0].edit().curves[2] = c;  // z
        const Document scaled = scaleMarks(doc, kClip, {{kMove, 0.5}, {kMove, 1}, {kMove, 1.5}}, 0.5, 2).doc;
        const CurveRef z{0, 0, 2};
        double worst = 0;
        for (int i = 0; i <= 100; ++i) {
            const double t = 0.5 + i / 100.0;
            worst = std::max(worst, std::abs(evaluate(curveAt(scaled, z), 0.5 + 2 * (t - 0.5)) - evaluate(c, t)));
        }
        QVERIFY2(worst < 1e-12, qPrintable(QString::number(worst)));
        QCOMPARE(curveAt(scaled, z).keys[1].inSlope, -1.5);
        QCOMPARE(curveAt(scaled, z).keys[1].outSlope, 1.0);
        // Mirrored (-1 about 1), the key from 1 stays at 1 with its sides swapped and negated.
        const Key& m = curveAt(scaleMarks(doc, kClip, {{kMove, 1}}, 1, -1).doc, z).keys[1];
        QCOMPARE(m.time, 1.0);
        QCOMPARE(m.inSlope, -2.0);
        QCOMPARE(m.outSlope, 3.0);
    }

    void invalidScalesThrow()
    {
        QVERIFY_THROWS_EXCEPTION(EditError, scaleMarks(original, kClip, {{kMove, 0.5}}, 1, 0));
        QVERIFY_THROWS_EXCEPTION(EditError,
                                 scaleMarks(original, kClip, {{kMove, 0.5}}, 1, std::numeric_limits<double>::quiet_NaN()));
        QVERIFY_THROWS_EXCEPTION(EditError,
                                 scaleMarks(original, kClip, {{kMove, 0.5}}, std::numeric_limits<double>::infinity(), 2));
        QVERIFY(scaleMarks(original, kClip, {{kMove, 0.5}}, 1, 1).doc == original);
    }

    void deleteRemovesEveryCurvesKeyAtTheTime()
    {
        const Document d = deleteMarks(original, kClip, {{kMove, 1.5}, {kTurn, 0.5}});
        QCOMPARE(keys(d, kX), (std::vector<Key>{key(0.5, 10)}));
        QVERIFY(keys(d, kY).empty());
        QCOMPARE(trackAt(d, kQuat).rotation->keys, (std::vector<QuatKey>{qkey(1, {0, 1, 0, 0})}));
        QVERIFY(deleteMarks(original, kClip, {{kMove, 0.75}}) == original);
        QVERIFY_THROWS_EXCEPTION(EditError, deleteMarks(original, 99, {{kMove, 0.5}}));
    }

    void copyAndPasteKeepRelativeTimes()
    {
        const CopiedMarks copied = copyMarks(original, kClip, {{kMove, 0.5}, {kMove, 1.5}, {kTurn, 1}});
        const MarkEdit r = pasteMarks(original, kClip, copied, 3);
        // Earliest (0.5) at 3: 1.5 -> 4, the quaternion key at 1 -> 3.5.
        Document expected = insertKey(insertKey(insertKey(original, kX, key(3, 10)), kX, key(4, 20)), kY, key(4, 30));
        expected = insertQuatKey(expected, kQuat, qkey(3.5, {0, 1, 0, 0}));
        QVERIFY(r.doc == expected);
        QCOMPARE(r.marks, (MarkSet{{kMove, 3}, {kMove, 4}, {kTurn, 3.5}}));
    }

    void pasteIntoAnotherClipFindsTheSameProperty()
    {
        const CopiedMarks copied = copyMarks(original, kClip, {{kMove, 1.5}, {kTurn, 1}});
        const MarkEdit r = pasteMarks(original, kOther, copied, 0.25);
        // The earliest copied key is the rotation's at 1, so the translation's (at 1.5) lands
        // at 0.75, in clip 8's translation (track id 1); clip 8 has no rotation to take its key.
        QCOMPARE(r.doc.clips[1]->tracks[0]->curves[0]->keys, (std::vector<Key>{key(0.75, 20)}));
        QCOMPARE(r.doc.clips[1]->tracks[0]->curves[1]->keys, (std::vector<Key>{key(0.75, 30)}));
        QCOMPARE(r.marks, (MarkSet{{1, 0.75}}));
        QVERIFY(r.doc.clips[0] == original.clips[0]);
    }

    void duplicateLandsAGapAfterTheLastMark()
    {
        const MarkEdit r = duplicateMarks(original, kClip, {{kMove, 0.5}, {kMove, 1.5}}, 0.125);
        // Copies of 0.5 and 1.5 at 1.625 and 2.625.
        QCOMPARE(keys(r.doc, kX), (std::vector<Key>{key(0.5, 10), key(1.5, 20), key(1.625, 10), key(2.625, 20)}));
        QCOMPARE(keys(r.doc, kY), (std::vector<Key>{key(1.5, 30), key(2.625, 30)}));
        QCOMPARE(r.marks, (MarkSet{{kMove, 1.625}, {kMove, 2.625}}));
        QVERIFY(duplicateMarks(original, kClip, {}, 0.125).doc == original);
    }
};

QTEST_MAIN(DopeEditsTest)
#include "dope_edits_test.moc"
