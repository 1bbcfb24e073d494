// The viewport's pose following edits (editor/viewport_pose.h, docs/VIEWPORT.md "Following
// edits"): after an edit of some tracks the PoseSource keeps the clip's runtime form and
// overlays those tracks. At many times (forward, backward, outside the clip) its pose must
// equal a PoseSource built fresh on the edited document (the runtime alone) and model/
// evaluate's sampleClip (an independent path: no runtime form at all), within 1e-9. Each
// edit is checked to change the pose somewhere by far more than that, so a PoseSource that
// ignored it (kept the stale pose) fails; and overlaidTracks() says the overlay, not a
// rebuild, served it, so the test cannot pass by rebuilding every time.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <string>

#include "editor/viewport_pose.h"
#include "io/document_file.h"
#include "model/edits.h"
#include "model/evaluate.h"
#include "model/history.h"
#include "model/rotation.h"
#include "model/tangents.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

Document asset(const char* file) { return openDocumentFile(std::string(KINEMA_SHARED_DIR) + "/assets/" + file).doc; }

// The largest difference between two poses, over every value they hold; infinite when
// they do not hold the same values (a weight or property missing from one).
double difference(const Pose& a, const Pose& b)
{
    if (a.nodes.size() != b.nodes.size()) return INFINITY;
    double d = 0;
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
        const NodePose& p = a.nodes[i];
        const NodePose& q = b.nodes[i];
        for (int c = 0; c < 3; ++c) d = std::max({d, std::abs(p.translation[c] - q.translation[c]), std::abs(p.scale[c] - q.scale[c])});
        d = std::max({d, std::abs(p.rotation.x - q.rotation.x), std::abs(p.rotation.y - q.rotation.y),
                      std::abs(p.rotation.z - q.rotation.z), std::abs(p.rotation.w - q.rotation.w)});
        if (p.weights.size() != q.weights.size() || p.properties.size() != q.properties.size()) return INFINITY;
        for (std::size_t w = 0; w < p.weights.size(); ++w) d = std::max(d, std::abs(p.weights[w] - q.weights[w]));
        for (const auto& [name, value] : p.properties) {
            auto it = std::find_if(q.properties.begin(), q.properties.end(), [&](const auto& e) { return e.first == name; });
            if (it == q.properties.end()) return INFINITY;
            d = std::max(d, std::abs(value - it->second));
        }
    }
    return d;
}

// Times over the clip and past both ends, forward then backward (the runtime's cursors
// take both paths), then jumping.
std::vector<double> times(double duration)
{
    std::vector<double> ts;
    const int n = 120;
    for (int i = 0; i <= n; ++i) ts.push_back(-0.1 + (duration + 0.2) * i / n);
    for (int i = n; i >= 0; --i) ts.push_back(-0.05 + (duration + 0.1) * i / n);
    for (int i = 0; i < 40; ++i) ts.push_back(duration * ((i * 17) % 40) / 39.0);
    return ts;
}

// `shown` (which followed the edits) against a fresh PoseSource and sampleClip on `doc`.
void checkPoses(const PoseSource& shown, const Document& doc, int clip)
{
    PoseSource fresh;
    fresh.setContent(doc, clip, -1);
    QCOMPARE(fresh.overlaidTracks(), std::size_t{0});
    QCOMPARE(shown.end(), fresh.end());
    const Clip& c = *doc.clips[static_cast<std::size_t>(clip)];
    for (double t : times(c.duration)) {
        const Pose p = shown.at(t);
        const double runtime = difference(p, fresh.at(t));
        const double evaluate = difference(p, sampleClip(*doc.scene, c, t));
        if (!(runtime <= 1e-9) || !(evaluate <= 1e-9))
            QFAIL(qPrintable(QStringLiteral("at t = %1: %2 from a fresh PoseSource, %3 from sampleClip").arg(t).arg(runtime).arg(evaluate)));
    }
}

// The edit changed the pose: a PoseSource still showing `before` is off somewhere by more
// than 1e-6, so the checks above can tell a skipped overlay.
void checkChanged(const Document& before, const Document& after, int clip)
{
    PoseSource stale;
    stale.setContent(before, clip, -1);
    double most = 0;
    for (double t : times(after.clips[static_cast<std::size_t>(clip)]->duration))
        most = std::max(most, difference(stale.at(t), sampleClip(*after.scene, *after.clips[static_cast<std::size_t>(clip)], t)));
    QVERIFY2(most > 1e-6, qPrintable(QStringLiteral("the edit changes the pose by only %1").arg(most)));
}

// The first track of `kind` in clip 0 from `from` on.
std::size_t trackOf(const Document& doc, TrackKind kind, std::size_t from = 0)
{
    const Clip& clip = *doc.clips[0];
    for (std::size_t i = from; i < clip.tracks.size(); ++i)
        if (clip.tracks[i]->kind == kind) return i;
    throw std::runtime_error("no such track");
}

// A PoseSource built on `start` and then shown `edited` (clip 0) follows it with `overlaid`
// tracks overlaid, and gives edited's poses, which differ from start's.
void expectFollowed(const Document& start, const Document& edited, std::size_t overlaid)
{
    PoseSource shown;
    shown.setContent(start, 0, -1);
    shown.setContent(edited, 0, -1);
    QCOMPARE(shown.overlaidTracks(), overlaid);
    checkChanged(start, edited, 0);
    checkPoses(shown, edited, 0);
}

Document moveKey(const Document& doc, std::size_t track, std::size_t curve, double dv)
{
    const Curve& c = curveAt(doc, {0, track, curve});
    return moveKeys(doc, {0, track, curve}, {c.keys.size() / 2}, 0, dv).doc;
}

Document turnQuatKey(const Document& doc, std::size_t track, double angle)
{
    const QuatCurve& q = *trackAt(doc, {0, track}).rotation;
    const std::size_t k = q.keys.size() / 2;
    QuatKey key = q.keys[k];
    key.value = normalize(multiply(quatFromEuler({angle, 0.5 * angle, 0}, EulerOrder::XYZ), key.value));
    return setQuatKey(doc, {0, track}, k, key);
}

Curve keys(std::initializer_list<std::pair<double, double>> tv)
{
    Curve c;
    for (auto [t, v] : tv) {
        Key k;
        k.time = t;
        k.value = v;
        c.keys.push_back(k);
    }
    updateTangents(c);
    return c;
}

// Three nodes; clip "hand": node 1 translation (cubic), node 2 Euler ZYX with its y curve
// keyless (the rest angle), node 3 a ".material.opacity" property, node 3 scale, node 2
// a scale track without any key; clip "other": node 1 translation only.
Document handMade()
{
    Document doc;
    Scene scene;
    scene.nodes.push_back({1, "a", kNoNode, {0.5, 1, 0}, {}, {1, 1, 1}, {}});
    scene.nodes.push_back({2, "b", 1, {0, 1, 0}, normalize(Quat{0.1, 0.2, 0.3, 0.9}), {1, 1, 1}, {}});
    scene.nodes.push_back({3, "c", 2, {0, 1, 0}, {}, {2, 2, 2}, {}});
    doc.scene = scene;
    Clip hand;
    hand.name = "hand";
    hand.duration = 2;
    Track t = makeTrack(1, TrackKind::Translation);
    t.curves[0] = keys({{0, 0}, {0.7, 1}, {1.3, -0.5}, {2, 0.25}});
    t.curves[1] = keys({{0, 1}, {1, 2}, {2, 1}});
    t.curves[2] = keys({{0.5, 0}, {1.5, 3}});
    hand.tracks.emplace_back(t);
    Track e = makeTrack(2, TrackKind::EulerRotation);
    e.order = EulerOrder::ZYX;
    e.curves[0] = keys({{0, 0}, {1, 1.2}, {2, -0.4}});
    e.curves[2] = keys({{0, 0.3}, {0.5, -0.9}, {2, 0.6}});
    hand.tracks.emplace_back(e);
    Track p = makeTrack(3, TrackKind::Property);
    p.property = ".material.opacity";
    p.curves[0] = keys({{0, 1}, {1, 0.2}, {2, 0.9}});
    hand.tracks.emplace_back(p);
    Track s = makeTrack(3, TrackKind::Scale);
    s.curves[0] = keys({{0, 1}, {2, 3}});
    s.curves[1] = keys({{0, 1}, {1, 0.5}});
    s.curves[2] = keys({{0, 2}});
    hand.tracks.emplace_back(s);
    hand.tracks.emplace_back(makeTrack(2, TrackKind::Scale));
    doc = addClip(doc, hand);
    Clip other;
    other.name = "other";
    other.duration = 1;
    Track o = makeTrack(1, TrackKind::Translation);
    o.curves[1] = keys({{0, 5}, {1, 6}});
    other.tracks.emplace_back(o);
    return addClip(doc, other);
}

}  // namespace

class ViewportPoseTest : public QObject {
    Q_OBJECT

private slots:
    // rigged_figure.glb (a 19-joint skin, 57 LINEAR channels): one translation key, one
    // rotation quaternion key, one scale key, each alone, then all three together.
    void riggedFigureTracks()
    {
        const Document start = asset("khronos-samples/rigged_figure.glb");
        QVERIFY(!start.clips.empty());
        const std::size_t tr = trackOf(start, TrackKind::Translation);
        const std::size_t rot = trackOf(start, TrackKind::QuatRotation);
        const std::size_t sc = trackOf(start, TrackKind::Scale);
        const Document edits[] = {moveKey(start, tr, 1, 0.3), turnQuatKey(start, rot, 0.6), moveKey(start, sc, 0, 0.4)};
        for (const Document& edited : edits) expectFollowed(start, edited, 1);
        PoseSource shown;
        shown.setContent(start, 0, -1);
        Document all = moveKey(start, tr, 1, 0.3);
        shown.setContent(all, 0, -1);
        all = turnQuatKey(all, rot, 0.6);
        shown.setContent(all, 0, -1);
        all = moveKey(all, sc, 0, 0.4);
        shown.setContent(all, 0, -1);
        QCOMPARE(shown.overlaidTracks(), std::size_t{3});  // changes since the build accumulate
        checkChanged(start, all, 0);
        checkPoses(shown, all, 0);
    }

    // A drag: every move applies the total offset to the drag's start (as KeyDrag does), so
    // the same track is overlaid each time; the pose follows each move, and undo back to
    // the start leaves no overlay.
    void dragThenUndo()
    {
        const Document start = asset("khronos-samples/rigged_figure.glb");
        const std::size_t tr = trackOf(start, TrackKind::Translation);
        History history(start);
        PoseSource shown;
        shown.setContent(history.current(), 0, -1);
        for (int move = 1; move <= 5; ++move) {
            history.push(moveKey(start, tr, 1, 0.1 * move), "Move key", "drag", move == 5);
            shown.setContent(history.current(), 0, -1);
            QCOMPARE(shown.overlaidTracks(), std::size_t{1});
            checkPoses(shown, history.current(), 0);
        }
        QVERIFY(history.undo());
        QVERIFY(history.current() == start);
        shown.setContent(history.current(), 0, -1);
        QCOMPARE(shown.overlaidTracks(), std::size_t{0});
        checkPoses(shown, start, 0);
        QVERIFY(history.redo());
        shown.setContent(history.current(), 0, -1);
        QCOMPARE(shown.overlaidTracks(), std::size_t{1});
        checkPoses(shown, history.current(), 0);
    }

    // AnimatedMorphCube.glb: its weights track, one key of one target's curve.
    void morphWeights()
    {
        const Document start = asset("khronos-samples/AnimatedMorphCube.glb");
        const std::size_t w = trackOf(start, TrackKind::Weights);
        const Document edited = moveKey(start, w, 0, 0.35);
        expectFollowed(start, edited, 1);
    }

    // CUBICSPLINE rotations exported by Blender: a cubic quaternion key.
    void cubicRotation()
    {
        const Document start = asset("blender-io-roundtrip/01_cs_rotate/01_cs_rotate.gltf");
        const std::size_t rot = trackOf(start, TrackKind::QuatRotation);
        const Document edited = turnQuatKey(start, rot, 0.4);
        expectFollowed(start, edited, 1);
    }

    // The hand-made clip: an Euler track with a keyless curve (the rest angle in ZYX), a
    // property, a partly keyed scale, edited one by one and all together.
    void handMadeTracks()
    {
        const Document start = handMade();
        // The last: a first key on the Euler track's keyless curve (the track had keys).
        const Document edits[] = {moveKey(start, 0, 0, 0.5), moveKey(start, 1, 2, -0.7), moveKey(start, 2, 0, -0.3),
                                  moveKey(start, 3, 1, 0.8), insertKey(start, {0, 1, 1}, Key{1, 0.4})};
        for (const Document& edited : edits) expectFollowed(start, edited, 1);
        PoseSource shown;
        shown.setContent(start, 0, -1);
        Document all = start;
        for (std::size_t track = 0; track < 4; ++track) all = moveKey(all, track, 0, 0.25);
        shown.setContent(all, 0, -1);
        QCOMPARE(shown.overlaidTracks(), std::size_t{4});
        checkChanged(start, all, 0);
        checkPoses(shown, all, 0);
        // settle() rebuilds from the edited document: no overlay, the same pose.
        QVERIFY(shown.settle());
        QCOMPARE(shown.overlaidTracks(), std::size_t{0});
        QVERIFY(!shown.settle());
        checkPoses(shown, all, 0);
    }

    // What the overlay cannot follow rebuilds: a track added or removed, the scene's rest
    // pose, the clip's duration, a track's node or Euler order, a first key on a track
    // without any.
    void structuralEditsRebuild()
    {
        const Document start = handMade();
        const Document edited = moveKey(start, 0, 0, 0.5);
        Track extra = makeTrack(2, TrackKind::Scale);
        extra.curves[0] = keys({{0, 1}, {2, 4}});
        Track moved = *start.clips[0]->tracks[0];
        moved.node = 3;
        Document retargeted = start;
        retargeted.clips[0].edit().tracks[0] = moved;
        Document euler = start;
        {
            Track e = *start.clips[0]->tracks[1];
            e.order = EulerOrder::XYZ;
            euler.clips[0].edit().tracks[1] = e;
        }
        const Document rebuilds[] = {addTrack(edited, 0, extra), removeTrack(edited, {0, 2}),
                                     setNodeRest(edited, 3, {0, 2, 0}, {}, {1, 1, 1}), setClipDuration(edited, 0, 3),
                                     retargeted, euler, insertKey(start, {0, 4, 0}, Key{1, 0.4})};
        for (const Document& next : rebuilds) {
            PoseSource shown;
            shown.setContent(start, 0, -1);
            shown.setContent(edited, 0, -1);
            QCOMPARE(shown.overlaidTracks(), std::size_t{1});
            shown.setContent(next, 0, -1);
            QCOMPARE(shown.overlaidTracks(), std::size_t{0});
            checkChanged(start, next, 0);
            checkPoses(shown, next, 0);
        }
    }

    // Two tracks on one node's translation: which one wins is the runtime's rule, so an
    // edit of either rebuilds.
    void sharedTargetRebuilds()
    {
        Document start = handMade();
        Track second = makeTrack(1, TrackKind::Translation);
        second.curves[0] = keys({{0, -1}, {2, 1}});
        second.curves[1] = keys({{0, 2}, {1, 1}});
        second.curves[2] = keys({{0, 4}, {2, 5}});
        start = addTrack(start, 0, second);
        for (std::size_t track : {std::size_t{0}, std::size_t{5}}) {
            const Document edited = moveKey(start, track, 2, 0.5);
            PoseSource shown;
            shown.setContent(start, 0, -1);
            shown.setContent(edited, 0, -1);
            QCOMPARE(shown.overlaidTracks(), std::size_t{0});
            checkPoses(shown, edited, 0);
        }
    }

    // Switching clips builds the other clip; switching back builds the edited one.
    void switchingClips()
    {
        const Document start = handMade();
        const Document edited = moveKey(start, 1, 0, 0.6);
        PoseSource shown;
        shown.setContent(start, 0, -1);
        shown.setContent(edited, 0, -1);
        QCOMPARE(shown.overlaidTracks(), std::size_t{1});
        shown.setContent(edited, 1, -1);
        QCOMPARE(shown.overlaidTracks(), std::size_t{0});
        checkPoses(shown, edited, 1);
        shown.setContent(edited, 0, -1);
        checkPoses(shown, edited, 0);
        // An edit of the other clip leaves the shown clip's form as it is.
        Document both = edited;
        both.clips[1] = moveKeys(edited, {1, 0, 1}, {0}, 0, 0.5).doc.clips[1];
        shown.setContent(both, 0, -1);
        QCOMPARE(shown.overlaidTracks(), std::size_t{0});
        checkPoses(shown, both, 0);
    }

    // settle() in steps, as the viewport runs it off the GUI thread: a build of what was
    // wanted is refused after a later edit (the overlay stays, still right) and taken when
    // nothing changed since.
    void rebuildAdoptedOnlyIfCurrent()
    {
        const Document start = handMade();
        PoseSource shown;
        shown.setContent(start, 0, -1);
        QVERIFY(!shown.rebuildWanted());
        const Document once = moveKey(start, 0, 1, 0.4);
        shown.setContent(once, 0, -1);
        const auto wanted = shown.rebuildWanted();
        QVERIFY(wanted);
        const Document twice = moveKey(once, 2, 0, 0.2);
        shown.setContent(twice, 0, -1);
        QCOMPARE(shown.overlaidTracks(), std::size_t{2});
        QVERIFY(!shown.adopt(*wanted, PoseSource::buildPlayback(*wanted)));
        QCOMPARE(shown.overlaidTracks(), std::size_t{2});
        checkPoses(shown, twice, 0);
        const auto current = shown.rebuildWanted();
        QVERIFY(current);
        QVERIFY(shown.adopt(*current, PoseSource::buildPlayback(*current)));
        QCOMPARE(shown.overlaidTracks(), std::size_t{0});
        checkPoses(shown, twice, 0);
        // Followed again from the adopted form.
        const Document thrice = moveKey(twice, 3, 0, -0.3);
        shown.setContent(thrice, 0, -1);
        QCOMPARE(shown.overlaidTracks(), std::size_t{1});
        checkChanged(twice, thrice, 0);
        checkPoses(shown, thrice, 0);
    }

    // A removed clip: the same index now names another clip, which is built.
    void removedClipRebuilds()
    {
        const Document start = handMade();
        PoseSource shown;
        shown.setContent(start, 0, -1);
        shown.setContent(moveKey(start, 0, 0, 0.3), 0, -1);
        QCOMPARE(shown.overlaidTracks(), std::size_t{1});
        const Document removed = removeClip(start, 0);
        shown.setContent(removed, 0, -1);
        QCOMPARE(shown.overlaidTracks(), std::size_t{0});
        QCOMPARE(shown.end(), 1.0);
        checkPoses(shown, removed, 0);
    }

    // The bound: up to kMaxOverlayTracks changed tracks are overlaid, one more rebuilds.
    void overlayBound()
    {
        constexpr std::size_t n = PoseSource::kMaxOverlayTracks + 1;
        Document start;
        Scene scene;
        for (NodeId id = 1; id <= n; ++id) scene.nodes.push_back({id, "n" + std::to_string(id), kNoNode, {}, {}, {1, 1, 1}, {}});
        start.scene = scene;
        Clip clip;
        clip.name = "many";
        clip.duration = 1;
        for (NodeId id = 1; id <= n; ++id) {
            Track t = makeTrack(id, TrackKind::Translation);
            t.curves[0] = keys({{0, 0}, {0.5, static_cast<double>(id)}, {1, 0}});
            clip.tracks.emplace_back(t);
        }
        start = addClip(start, clip);
        PoseSource shown;
        shown.setContent(start, 0, -1);
        Document doc = start;
        for (std::size_t i = 0; i < n; ++i) {
            doc = moveKey(doc, i, 0, 0.5);
            shown.setContent(doc, 0, -1);
            QCOMPARE(shown.overlaidTracks(), i + 1 < n ? i + 1 : std::size_t{0});
        }
        checkChanged(start, doc, 0);
        checkPoses(shown, doc, 0);
    }
};

QTEST_GUILESS_MAIN(ViewportPoseTest)
#include "viewport_pose_test.moc"
