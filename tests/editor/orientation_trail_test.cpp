// The orientation trail's data (editor/orientation_trail.h), without GL, against hand
// calculations: a spin about Y past 180 degrees, a flip in one frame, a rotated parent,
// and that the parent's motion does not move the trail.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "editor/orientation_trail.h"
#include "model/evaluate.h"

using namespace kinema;
using kinema::editor::OrientationTrail;
using kinema::editor::orientationTrail;

namespace {
constexpr double kPi = std::numbers::pi;

Quat aboutY(double degrees)
{
    const double h = degrees * kPi / 360;
    return {0, std::sin(h), 0, std::cos(h)};
}

// Node 1 "child" (under node 2 "parent" when `parented`), one clip of fps 10 whose only
// track is a LINEAR quaternion track with `keys` (time, rotation).
Document document(const std::vector<std::pair<double, Quat>>& keys, double duration, bool parented, Quat parentRotation = {})
{
    Scene scene;
    Node child;
    child.id = 1;
    child.name = "child";
    child.translation = {0, 0, 0};
    Node parent;
    parent.id = 2;
    parent.name = "parent";
    parent.translation = {0, 2, 0};
    parent.rotation = parentRotation;
    if (parented) child.parent = 2;
    scene.nodes = {parent, child};
    Track track = makeTrack(1, TrackKind::QuatRotation);
    QuatCurve curve;
    curve.interpolation = Interpolation::Linear;
    for (const auto& [t, q] : keys) curve.keys.push_back(QuatKey{t, q, {0, 0, 0, 0}, {0, 0, 0, 0}});
    track.rotation = curve;
    Clip clip;
    clip.name = "spin";
    clip.duration = duration;
    clip.fps = 10;
    clip.tracks.emplace_back(track);
    Document doc;
    doc.scene = scene;
    doc.clips = {clip};
    return doc;
}
}  // namespace

class OrientationTrailTest : public QObject {
    Q_OBJECT
private slots:
    void aSpinPastHalfATurnSweepsTheTipsRoundTheOrigin()
    {
        // 0, 90, 180, 270 degrees about Y at 0, 1, 2, 3 s: slerp between keys 90 degrees
        // apart is unambiguous, so the angle at t is 90 t degrees.
        const Document doc = document({{0, aboutY(0)}, {1, aboutY(90)}, {2, aboutY(180)}, {3, aboutY(270)}}, 3, false);
        const OrientationTrail trail = orientationTrail(doc, TrackRef{0, 0});
        QCOMPARE(trail.node, 1);
        QCOMPARE(trail.times.size(), std::size_t(31));  // 0, 0.1, ..., 3 at 10 fps
        const auto tips = editor::trailTips(trail, glm::dmat4(1), glm::dvec3(0), 2);
        for (std::size_t k = 0; k < trail.times.size(); ++k) {
            const double a = 90 * trail.times[k] * kPi / 180;
            // A turn by a about Y takes X to (cos a, 0, -sin a) and Z to (sin a, 0, cos a).
            const glm::dvec3 x = tips[k][0], y = tips[k][1], z = tips[k][2];
            QVERIFY2(std::abs(x.x - 2 * std::cos(a)) < 1e-9 && std::abs(x.y) < 1e-9 && std::abs(x.z + 2 * std::sin(a)) < 1e-9,
                     qPrintable(QStringLiteral("t=%1: x tip %2 %3 %4").arg(trail.times[k]).arg(x.x).arg(x.y).arg(x.z)));
            QVERIFY(std::abs(y.x) < 1e-9 && std::abs(y.y - 2) < 1e-9 && std::abs(y.z) < 1e-9);
            QVERIFY(std::abs(z.x - 2 * std::sin(a)) < 1e-9 && std::abs(z.z - 2 * std::cos(a)) < 1e-9);
        }
        QVERIFY2(std::abs(trail.sweptDegrees - 270) < 1e-6, qPrintable(QString::number(trail.sweptDegrees)));
        QVERIFY(trail.jumps.empty());  // 9 degrees a frame
    }

    void aFlipInOneFrameIsMarkedWhereItHappens()
    {
        // Still until 0.5 s, then 170 degrees about Y by 0.6 s (one frame at 10 fps).
        const Document doc = document({{0, aboutY(0)}, {0.5, aboutY(0)}, {0.6, aboutY(170)}, {1, aboutY(170)}}, 1, false);
        const OrientationTrail trail = orientationTrail(doc, TrackRef{0, 0});
        QCOMPARE(trail.jumps, std::vector<std::size_t>{6});
        QVERIFY(std::abs(trail.sweptDegrees - 170) < 1e-6);
        std::vector<editor::LineVertex> lines;
        editor::addOrientationTrail(lines, trail, glm::dmat4(1), glm::dvec3(0), 1, 0.1);
        QVERIFY(!lines.empty());
    }

    void theTrailIsInTheParentsFrameAndOnlyTheTrackMovesIt()
    {
        // The parent turned 90 degrees about Z and moved to (0, 2, 0) takes local X to world Y.
        const double h = kPi / 4;
        Document doc = document({{0, aboutY(0)}, {1, aboutY(90)}}, 1, true, Quat{0, 0, std::sin(h), std::cos(h)});
        // The parent also moves during the clip: the trail ignores that motion.
        Track move = makeTrack(2, TrackKind::Translation);
        Curve x;
        x.keys = {Key{}, Key{}};
        x.keys[0].time = 0;
        x.keys[1].time = 1;
        x.keys[1].value = 5;
        move.curves[0] = x;
        doc.clips[0].edit().tracks.emplace_back(move);
        const OrientationTrail trail = orientationTrail(doc, TrackRef{0, 0});
        const glm::dmat4 parentWorld = glm::dmat4(glm::dvec4(0, 1, 0, 0), glm::dvec4(-1, 0, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(0, 2, 0, 1));
        const glm::dvec3 origin(0, 2, 0);
        const auto tips = editor::trailTips(trail, parentWorld, origin, 1);
        const glm::dvec3 x0 = tips[0][0] - origin;
        QVERIFY2(std::abs(x0.x) < 1e-9 && std::abs(x0.y - 1) < 1e-9 && std::abs(x0.z) < 1e-9, qPrintable(QStringLiteral("%1 %2 %3").arg(x0.x).arg(x0.y).arg(x0.z)));
        // At 1 s the child turned 90 about its Y: local X -> -Z in the parent, which the parent keeps at -Z.
        const glm::dvec3 x1 = tips.back()[0] - origin;
        QVERIFY2(std::abs(x1.x) < 1e-9 && std::abs(x1.y) < 1e-9 && std::abs(x1.z + 1) < 1e-9, qPrintable(QStringLiteral("%1 %2 %3").arg(x1.x).arg(x1.y).arg(x1.z)));
    }

    void notARotationTrackGivesNoTrail()
    {
        Document doc = document({{0, aboutY(0)}}, 1, false);
        doc.clips[0].edit().tracks.emplace_back(makeTrack(1, TrackKind::Translation));
        QCOMPARE(orientationTrail(doc, TrackRef{0, 1}).node, -1);
        QCOMPARE(orientationTrail(doc, TrackRef{0, 5}).node, -1);
        QCOMPARE(orientationTrail(doc, TrackRef{3, 0}).node, -1);
    }
};

QTEST_MAIN(OrientationTrailTest)
#include "orientation_trail_test.moc"
