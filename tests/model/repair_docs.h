#pragma once
// Small documents for the rotation repair and diagnose tests: one node, one clip.
#include <cmath>
#include <string>
#include <vector>

#include "model/document.h"
#include "model/rotation.h"
#include "model/tangents.h"
#include "model/track.h"

namespace kinema::test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

inline Key key(double t, double v, Interpolation interpolation = Interpolation::Cubic, TangentMode mode = TangentMode::Broken,
               double in = 0, double out = 0)
{
    Key k;
    k.time = t;
    k.value = v;
    k.inSlope = in;
    k.outSlope = out;
    k.interpolation = interpolation;
    k.tangentMode = mode;
    return k;
}

inline Quat aboutAxis(int axis, double angle)
{
    Quat q{0, 0, 0, std::cos(angle / 2)};
    (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = std::sin(angle / 2);
    return q;
}
inline Quat aboutZ(double angle) { return aboutAxis(2, angle); }

inline QuatKey qkey(double t, Quat q, Quat in = {0, 0, 0, 0}, Quat out = {0, 0, 0, 0}) { return {t, q, in, out}; }

inline Track quatTrack(Interpolation interpolation, std::vector<QuatKey> keys, NodeId node = 1)
{
    Track t = makeTrack(node, TrackKind::QuatRotation);
    QuatCurve c;
    c.interpolation = interpolation;
    c.keys = std::move(keys);
    t.rotation = std::move(c);
    return t;
}

inline Track eulerTrack(EulerOrder order, std::vector<Key> x, std::vector<Key> y, std::vector<Key> z)
{
    Track t = makeTrack(1, TrackKind::EulerRotation);
    t.order = order;
    std::vector<Key>* parts[] = {&x, &y, &z};
    for (std::size_t c = 0; c < 3; ++c) {
        Curve curve;
        curve.keys = *parts[c];
        updateTangents(curve);
        t.curves[c] = std::move(curve);
    }
    return t;
}

inline Document docWith(std::vector<Track> tracks)
{
    Document doc;
    Scene scene;
    for (NodeId id = 1; id <= 3; ++id) {
        Node node;
        node.id = id;
        node.name = "thing" + std::to_string(id);
        scene.nodes.push_back(node);
    }
    doc.scene = std::move(scene);
    Clip clip;
    clip.name = "clip";
    for (Track& t : tracks) clip.tracks.push_back(std::move(t));
    clip.duration = lastKeyTime(clip);
    doc.clips.push_back(std::move(clip));
    return doc;
}

// The angle in radians between two rotations, from the chord (q and -q agree).
inline double angle(const Quat& a, const Quat& b)
{
    const Quat na = normalize(a), nb = normalize(b);
    const Quat d = dot(na, nb) < 0 ? na + nb : na + -nb;
    return 4 * std::asin(std::min(1.0, norm(d) / 2));
}

}  // namespace kinema::test
