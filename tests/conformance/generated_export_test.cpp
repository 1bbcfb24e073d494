// Generated documents, exported in every mode, played by three.js r187 (GLTFLoader +
// AnimationMixer, sample_gltf.mjs) and checked against Kinema's evaluation of the source:
// random scalar curves in every tangent mode and interpolation, Euler tracks in all six
// orders with steps over 180 degrees, quaternion tracks with sign flips, several clips,
// nested nodes with rest TRS, clips longer than their keys, empty component curves, and
// morph weights on an imported mesh. Each document is built in C++ from a fixed seed, so
// a failure names a case that reproduces exactly.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <future>
#include <ostream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "model/clip.h"
#include "model/curve.h"
#include "model/edits.h"
#include "model/evaluate.h"
#include "model/quat_curve.h"
#include "model/rotation.h"
#include "model/tangents.h"
#include "model/validate.h"
#include "model/track.h"
#include "run_json.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
constexpr double kToleranceDegrees = 0.01;  // kinema-cli export's default --tolerance

// --- deterministic random numbers (std distributions differ between standard libraries) ---
class Rng {
public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}
    double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    std::size_t index(std::size_t n) { return static_cast<std::size_t>(engine_() % n); }
    bool chance(double p) { return uniform(0, 1) < p; }
    double normal()
    {
        const double u = uniform(1e-12, 1), v = uniform(0, 1);
        return std::sqrt(-2 * std::log(u)) * std::cos(2 * kPi * v);
    }
    template <class T>
    void shuffle(std::vector<T>& v)
    {
        for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[index(i)]);
    }

private:
    std::mt19937_64 engine_;
};

constexpr std::array<TangentMode, 6> kModes = {TangentMode::Auto, TangentMode::AutoClamped, TangentMode::Flat,
                                               TangentMode::Linear, TangentMode::Free, TangentMode::Broken};
constexpr std::array<Interpolation, 3> kInterpolations = {Interpolation::Constant, Interpolation::Linear, Interpolation::Cubic};

// Key times as a document saved from glTF would hold them: exactly representable in
// float32, so that the file's times are the document's (FrameTimes covers the others).
double floatTime(double t) { return static_cast<double>(static_cast<float>(t)); }

std::vector<double> randomTimes(Rng& rng, std::size_t n, double t0, double t1, bool snap = true)
{
    // n - 1 random gaps of at least 5% of the mean gap, scaled to fill [t0, t1].
    std::vector<double> gaps(n > 1 ? n - 1 : 0);
    double sum = 0;
    for (double& g : gaps) sum += g = rng.uniform(0.05, 1.0);
    std::vector<double> times{snap ? floatTime(t0) : t0};
    double t = t0;
    for (double g : gaps) {
        t += (t1 - t0) * g / sum;
        times.push_back(snap ? floatTime(t) : t);
    }
    return times;
}

struct CurveSpec {
    std::size_t keys = 8;
    double t0 = 0, t1 = 2;
    double lo = -2, hi = 2;       // value range
    double maxStep = 0;           // > 0: values are a walk with steps up to this (Euler angles)
    double slope = 4;             // |Free / Broken slopes| up to this
    std::vector<Interpolation> interpolations{kInterpolations.begin(), kInterpolations.end()};
    std::vector<TangentMode> modes{kModes.begin(), kModes.end()};
    bool snapTimes = true;
};

// Every tangent mode in `spec.modes` on some key and every interpolation on some segment
// (when there are enough keys), in random order, mixed within the one curve.
Curve randomCurve(Rng& rng, const CurveSpec& spec)
{
    Curve curve;
    const std::vector<double> times = randomTimes(rng, spec.keys, spec.t0, spec.t1, spec.snapTimes);
    std::vector<TangentMode> modes;
    while (modes.size() < spec.keys) modes.insert(modes.end(), spec.modes.begin(), spec.modes.end());
    modes.resize(spec.keys);
    rng.shuffle(modes);
    std::vector<Interpolation> interps;
    while (interps.size() < spec.keys) interps.insert(interps.end(), spec.interpolations.begin(), spec.interpolations.end());
    interps.resize(spec.keys);
    rng.shuffle(interps);
    double value = rng.uniform(spec.lo, spec.hi);
    for (std::size_t k = 0; k < spec.keys; ++k) {
        Key key;
        key.time = times[k];
        if (spec.maxStep > 0) {
            if (k > 0) value += rng.uniform(-spec.maxStep, spec.maxStep);
        } else {
            value = rng.uniform(spec.lo, spec.hi);
        }
        key.value = value;
        key.tangentMode = modes[k];
        key.interpolation = interps[k];
        key.inSlope = key.outSlope = rng.uniform(-spec.slope, spec.slope);
        if (key.tangentMode == TangentMode::Broken) key.inSlope = rng.uniform(-spec.slope, spec.slope);
        curve.keys.push_back(key);
    }
    updateTangents(curve);
    return curve;
}

Curve keys2(double t0, double v0, double t1, double v1, TangentMode mode = TangentMode::AutoClamped,
            Interpolation interpolation = Interpolation::Cubic, double slope = 0)
{
    Curve c;
    c.keys.push_back({t0, v0, slope, slope, interpolation, mode});
    c.keys.push_back({t1, v1, slope, slope, interpolation, mode});
    updateTangents(c);
    return c;
}

Quat randomQuat(Rng& rng)
{
    return normalize(Quat{rng.normal(), rng.normal(), rng.normal(), rng.normal()});
}

Quat axisAngle(const glm::dvec3& axis, double angle)
{
    const glm::dvec3 a = axis / std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    const double s = std::sin(angle / 2);
    return {a.x * s, a.y * s, a.z * s, std::cos(angle / 2)};
}

// Keys on one hemisphere, each within `maxAngle` of the last; then `flips` of them (after
// the first) negated, tangents with them, so consecutive dot products change sign.
QuatCurve randomQuatCurve(Rng& rng, Interpolation interpolation, std::size_t n, double t0, double t1, double maxAngle,
                          double flipChance)
{
    QuatCurve curve;
    curve.interpolation = interpolation;
    const std::vector<double> times = randomTimes(rng, n, t0, t1);
    Quat q = randomQuat(rng);
    for (std::size_t k = 0; k < n; ++k) {
        if (k > 0) q = normalize(multiply(q, axisAngle({rng.normal(), rng.normal(), rng.normal()}, rng.uniform(0.1, maxAngle))));
        curve.keys.push_back({times[k], q, {0, 0, 0, 0}, {0, 0, 0, 0}});
    }
    // Catmull-Rom-like tangents (per second) with some noise, before any flip.
    for (std::size_t k = 0; k < n && interpolation == Interpolation::Cubic; ++k) {
        const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, n - 1);
        if (a == b) continue;
        const double dt = curve.keys[b].time - curve.keys[a].time;
        Quat m = (curve.keys[b].value + -curve.keys[a].value) * (1 / dt);
        Quat noise{rng.normal(), rng.normal(), rng.normal(), rng.normal()};
        curve.keys[k].inTangent = m + noise * 0.2;
        curve.keys[k].outTangent = rng.chance(0.5) ? curve.keys[k].inTangent : m + noise * -0.2;
    }
    for (std::size_t k = 1; k < n; ++k)
        if (rng.chance(flipChance)) {
            QuatKey& key = curve.keys[k];
            key.value = -key.value;
            key.inTangent = -key.inTangent;
            key.outTangent = -key.outTangent;
        }
    return curve;
}

Node makeNode(NodeId id, std::string name, NodeId parent = kNoNode)
{
    Node n;
    n.id = id;
    n.name = std::move(name);
    n.parent = parent;
    return n;
}

Node restNode(Rng& rng, NodeId id, std::string name, NodeId parent = kNoNode)
{
    Node n = makeNode(id, std::move(name), parent);
    n.translation = {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
    n.rotation = randomQuat(rng);
    n.scale = {rng.uniform(0.5, 2), rng.uniform(0.5, 2), rng.uniform(0.5, 2)};
    return n;
}

Track vectorTrack(NodeId node, TrackKind kind, Curve x, Curve y, Curve z)
{
    Track t = makeTrack(node, kind);
    t.curves = {std::move(x), std::move(y), std::move(z)};
    return t;
}

Track eulerTrack(NodeId node, EulerOrder order, Curve x, Curve y, Curve z)
{
    Track t = vectorTrack(node, TrackKind::EulerRotation, std::move(x), std::move(y), std::move(z));
    t.order = order;
    return t;
}

Track quatTrack(NodeId node, QuatCurve curve)
{
    Track t = makeTrack(node, TrackKind::QuatRotation);
    t.rotation = std::move(curve);
    return t;
}

Clip makeClip(std::string name, double duration, std::vector<Track> tracks)
{
    Clip c;
    c.name = std::move(name);
    c.duration = duration;
    for (auto& t : tracks) c.tracks.emplace_back(std::move(t));
    return c;
}

Document makeDocument(std::vector<Node> nodes, std::vector<Clip> clips)
{
    Document doc;
    Scene scene;
    scene.nodes = std::move(nodes);
    doc.scene = std::move(scene);
    for (auto& c : clips) doc = addClip(std::move(doc), std::move(c));  // validates
    return doc;
}

// --- the cases ---
CurveSpec translationSpec(double t1 = 2) { CurveSpec s; s.t1 = t1; return s; }
CurveSpec scaleSpec(double t1 = 2)
{
    CurveSpec s;
    s.t1 = t1;
    s.lo = 0.2;
    s.hi = 2.5;
    s.slope = 3;
    return s;
}
// Euler angles: a walk with steps of up to 1.4 pi, so many exceed 180 degrees.
CurveSpec eulerSpec(double t1 = 2, std::size_t keys = 7)
{
    CurveSpec s;
    s.t1 = t1;
    s.keys = keys;
    s.lo = -kPi;
    s.hi = kPi;
    s.maxStep = 1.4 * kPi;
    s.slope = 6;
    return s;
}

Document randomCurves(std::uint64_t seed)
{
    Rng rng(seed);
    std::vector<Node> nodes;
    for (NodeId i = 1; i <= 3; ++i) nodes.push_back(restNode(rng, i, "n" + std::to_string(i)));
    std::vector<Track> tracks;
    for (NodeId i = 1; i <= 3; ++i) {
        CurveSpec t = translationSpec(), s = scaleSpec();
        t.keys = s.keys = 6 + rng.index(8);
        tracks.push_back(vectorTrack(i, TrackKind::Translation, randomCurve(rng, t), randomCurve(rng, t), randomCurve(rng, t)));
        tracks.push_back(vectorTrack(i, TrackKind::Scale, randomCurve(rng, s), randomCurve(rng, s), randomCurve(rng, s)));
    }
    return makeDocument(std::move(nodes), {makeClip("random", 2, std::move(tracks))});
}

// Curves with one interpolation only: LINEAR and STEP samplers in cubic mode, a single key.
Document uniformInterpolations()
{
    Rng rng(101);
    std::vector<Node> nodes;
    for (NodeId i = 1; i <= 3; ++i) nodes.push_back(restNode(rng, i, "u" + std::to_string(i)));
    CurveSpec linear = translationSpec(), constant = translationSpec(), cubic = scaleSpec();
    linear.interpolations = {Interpolation::Linear};
    constant.interpolations = {Interpolation::Constant};
    cubic.interpolations = {Interpolation::Cubic};
    Curve single;
    single.keys.push_back({0.5, 1.25, 0, 0, Interpolation::Cubic, TangentMode::Auto});
    std::vector<Track> tracks;
    tracks.push_back(vectorTrack(1, TrackKind::Translation, randomCurve(rng, linear), randomCurve(rng, linear), randomCurve(rng, linear)));
    tracks.push_back(vectorTrack(2, TrackKind::Translation, randomCurve(rng, constant), randomCurve(rng, constant), randomCurve(rng, constant)));
    tracks.push_back(vectorTrack(3, TrackKind::Scale, randomCurve(rng, cubic), randomCurve(rng, cubic), randomCurve(rng, cubic)));
    tracks.push_back(vectorTrack(3, TrackKind::Translation, single, single, single));
    return makeDocument(std::move(nodes), {makeClip("uniform", 2, std::move(tracks))});
}

// Random Euler curves in one order, with steps over 180 degrees between keys; one node
// with mixed interpolations (ramps at steps), one cubic only (exact).
Document eulerOrder(EulerOrder order, std::uint64_t seed)
{
    Rng rng(seed);
    std::vector<Node> nodes{restNode(rng, 1, "mixed"), restNode(rng, 2, "cubic"), restNode(rng, 3, "linear")};
    CurveSpec mixed = eulerSpec(), cubic = eulerSpec(2, 5), linear = eulerSpec(2, 5);
    cubic.interpolations = {Interpolation::Cubic};
    linear.interpolations = {Interpolation::Linear};
    std::vector<Track> tracks;
    tracks.push_back(eulerTrack(1, order, randomCurve(rng, mixed), randomCurve(rng, mixed), randomCurve(rng, mixed)));
    tracks.push_back(eulerTrack(2, order, randomCurve(rng, cubic), randomCurve(rng, cubic), randomCurve(rng, cubic)));
    tracks.push_back(eulerTrack(3, order, randomCurve(rng, linear), randomCurve(rng, linear), randomCurve(rng, linear)));
    return makeDocument(std::move(nodes), {makeClip(std::string("euler_") + std::string(toString(order)), 2, std::move(tracks))});
}

// Single-axis spins of several turns in two keys: three.js must play every turn.
struct Spin {
    NodeId node;
    EulerOrder order;
    int axis;
};
const Spin kSpins[] = {{1, EulerOrder::XYZ, 2}, {2, EulerOrder::ZYX, 0}, {3, EulerOrder::YXZ, 1}, {4, EulerOrder::XZY, 2}};

Document eulerSpins()
{
    std::vector<Node> nodes;
    for (const Spin& s : kSpins) nodes.push_back(makeNode(s.node, "spin" + std::to_string(s.node)));
    auto track = [](const Spin& s, Curve spin) {
        Curve c[3] = {keys2(0.25, 0, 1.75, 0), keys2(0.25, 0, 1.75, 0), keys2(0.25, 0, 1.75, 0)};
        c[s.axis] = std::move(spin);
        return eulerTrack(s.node, s.order, c[0], c[1], c[2]);
    };
    std::vector<Track> tracks;
    // 720 degrees about Z in two cubic keys (auto-clamped: easing in and out).
    tracks.push_back(track(kSpins[0], keys2(0.25, 0, 1.75, 4 * kPi)));
    // -540 degrees about X at constant speed (cubic with linear tangents).
    tracks.push_back(track(kSpins[1], keys2(0.25, 0.5, 1.75, 0.5 - 3 * kPi, TangentMode::Linear)));
    // 450 degrees about Y with free slopes that overshoot.
    tracks.push_back(track(kSpins[2], keys2(0.25, -1, 1.75, -1 + 2.5 * kPi, TangentMode::Free, Interpolation::Cubic, 9)));
    // 1080 degrees about Z on a linear segment.
    tracks.push_back(track(kSpins[3], keys2(0.25, 0, 1.75, -6 * kPi, TangentMode::Auto, Interpolation::Linear)));
    return makeDocument(std::move(nodes), {makeClip("spins", 2, std::move(tracks))});
}

// The middle angle of every order sweeping through +-90 degrees (gimbal lock).
Document eulerGimbal()
{
    Rng rng(202);
    std::vector<Node> nodes;
    std::vector<Track> tracks;
    NodeId id = 1;
    for (EulerOrder order : kAllEulerOrders) {
        nodes.push_back(restNode(rng, id, std::string("gimbal_") + std::string(toString(order))));
        const int middle = toString(order)[1] - 'X';
        Curve c[3];
        for (int a = 0; a < 3; ++a) {
            CurveSpec s = eulerSpec(2, 4);
            s.interpolations = {Interpolation::Cubic};
            c[a] = randomCurve(rng, s);
        }
        c[middle] = keys2(0, kPi / 2 - 0.6, 2, kPi / 2 + 0.6, TangentMode::Linear);
        if (id % 2 == 0) c[middle] = keys2(0, -kPi / 2 + 0.5, 2, -kPi / 2 - 0.7, TangentMode::Auto);
        tracks.push_back(eulerTrack(id, order, c[0], c[1], c[2]));
        ++id;
    }
    return makeDocument(std::move(nodes), {makeClip("gimbal", 2, std::move(tracks))});
}

// LINEAR and STEP quaternion tracks whose consecutive keys change sign: slerp plays them
// the short way whatever the sign, so the export must play identically.
Document quatLinearFlips()
{
    Rng rng(303);
    std::vector<Node> nodes{restNode(rng, 1, "linear"), restNode(rng, 2, "step"), restNode(rng, 3, "linear_far")};
    std::vector<Track> tracks;
    tracks.push_back(quatTrack(1, randomQuatCurve(rng, Interpolation::Linear, 12, 0, 2, 2.0, 0.5)));
    tracks.push_back(quatTrack(2, randomQuatCurve(rng, Interpolation::Constant, 9, 0, 2, 3.0, 0.5)));
    tracks.push_back(quatTrack(3, randomQuatCurve(rng, Interpolation::Linear, 6, 0, 2, 3.0, 0.5)));
    return makeDocument(std::move(nodes), {makeClip("quat_linear", 2, std::move(tracks))});
}

// CUBICSPLINE quaternion tracks: one with sign flips (the export's hemisphere fix changes
// the motion and must say so), one without (exact).
Document quatCubicFlips()
{
    Rng rng(404);
    std::vector<Node> nodes{restNode(rng, 1, "flipped"), restNode(rng, 2, "unflipped")};
    std::vector<Track> tracks;
    tracks.push_back(quatTrack(1, randomQuatCurve(rng, Interpolation::Cubic, 10, 0, 2, 1.2, 0.5)));
    tracks.push_back(quatTrack(2, randomQuatCurve(rng, Interpolation::Cubic, 10, 0, 2, 1.2, 0.0)));
    return makeDocument(std::move(nodes), {makeClip("quat_cubic", 2, std::move(tracks))});
}

// Several clips over the same nodes, with different durations and kinds of track.
Document multiClip()
{
    Rng rng(505);
    std::vector<Node> nodes;
    for (NodeId i = 1; i <= 4; ++i) nodes.push_back(restNode(rng, i, "m" + std::to_string(i)));
    std::vector<Clip> clips;
    {
        std::vector<Track> tracks;
        tracks.push_back(vectorTrack(1, TrackKind::Translation, randomCurve(rng, translationSpec(1)), randomCurve(rng, translationSpec(1)),
                                     randomCurve(rng, translationSpec(1))));
        tracks.push_back(eulerTrack(2, EulerOrder::YZX, randomCurve(rng, eulerSpec(1)), randomCurve(rng, eulerSpec(1)), randomCurve(rng, eulerSpec(1))));
        clips.push_back(makeClip("walk", 1, std::move(tracks)));
    }
    {
        std::vector<Track> tracks;
        tracks.push_back(quatTrack(1, randomQuatCurve(rng, Interpolation::Linear, 8, 0, 3, 1.5, 0.3)));
        tracks.push_back(vectorTrack(3, TrackKind::Scale, randomCurve(rng, scaleSpec(3)), randomCurve(rng, scaleSpec(3)), randomCurve(rng, scaleSpec(3))));
        tracks.push_back(vectorTrack(4, TrackKind::Translation, randomCurve(rng, translationSpec(3)), randomCurve(rng, translationSpec(3)),
                                     randomCurve(rng, translationSpec(3))));
        clips.push_back(makeClip("run", 3, std::move(tracks)));
    }
    {
        std::vector<Track> tracks;
        tracks.push_back(eulerTrack(4, EulerOrder::ZXY, randomCurve(rng, eulerSpec(1.5)), randomCurve(rng, eulerSpec(1.5)), randomCurve(rng, eulerSpec(1.5))));
        tracks.push_back(quatTrack(2, randomQuatCurve(rng, Interpolation::Cubic, 6, 0.25, 1.5, 1.0, 0.0)));
        tracks.push_back(vectorTrack(2, TrackKind::Scale, randomCurve(rng, scaleSpec(1.5)), randomCurve(rng, scaleSpec(1.5)), randomCurve(rng, scaleSpec(1.5))));
        clips.push_back(makeClip("jump", 1.5, std::move(tracks)));
    }
    return makeDocument(std::move(nodes), std::move(clips));
}

// A hierarchy four deep plus siblings, every node with a rest TRS, names that three.js
// would sanitise or de-duplicate, tracks at every level.
Document hierarchy()
{
    Rng rng(606);
    std::vector<Node> nodes{restNode(rng, 1, "root"),        restNode(rng, 2, "spine", 1), restNode(rng, 3, "arm.L", 2),
                            restNode(rng, 4, "hand L", 3),   restNode(rng, 5, "a", 2),     restNode(rng, 6, "a", 5),
                            restNode(rng, 7, "a_1", 1),      restNode(rng, 8, "leaf", 4),  restNode(rng, 9, "other root")};
    std::vector<Track> tracks;
    for (NodeId id : {1u, 3u, 6u, 8u})
        tracks.push_back(vectorTrack(id, TrackKind::Translation, randomCurve(rng, translationSpec()), randomCurve(rng, translationSpec()),
                                     randomCurve(rng, translationSpec())));
    for (NodeId id : {2u, 4u, 7u})
        tracks.push_back(eulerTrack(id, kAllEulerOrders[id % 6], randomCurve(rng, eulerSpec()), randomCurve(rng, eulerSpec()),
                                    randomCurve(rng, eulerSpec())));
    tracks.push_back(quatTrack(5, randomQuatCurve(rng, Interpolation::Linear, 7, 0, 2, 2.0, 0.4)));
    tracks.push_back(vectorTrack(8, TrackKind::Scale, randomCurve(rng, scaleSpec()), randomCurve(rng, scaleSpec()), randomCurve(rng, scaleSpec())));
    tracks.push_back(vectorTrack(9, TrackKind::Scale, randomCurve(rng, scaleSpec()), randomCurve(rng, scaleSpec()), randomCurve(rng, scaleSpec())));
    return makeDocument(std::move(nodes), {makeClip("rig", 2, std::move(tracks))});
}

// Clips that last longer than their last key, whatever kind of track comes first.
Document longDuration()
{
    Rng rng(707);
    std::vector<Node> nodes{restNode(rng, 1, "l1"), restNode(rng, 2, "l2"), restNode(rng, 3, "l3")};
    std::vector<Clip> clips;
    clips.push_back(makeClip("translation_first", 5,
                             {vectorTrack(1, TrackKind::Translation, randomCurve(rng, translationSpec(3)), randomCurve(rng, translationSpec(3)),
                                          randomCurve(rng, translationSpec(3))),
                              quatTrack(2, randomQuatCurve(rng, Interpolation::Cubic, 5, 0, 2.5, 1.0, 0.0))}));
    clips.push_back(makeClip("quat_first", 4.5,
                             {quatTrack(2, randomQuatCurve(rng, Interpolation::Cubic, 5, 0.5, 3.5, 1.0, 0.0)),
                              vectorTrack(3, TrackKind::Scale, randomCurve(rng, scaleSpec(2)), randomCurve(rng, scaleSpec(2)), randomCurve(rng, scaleSpec(2)))}));
    clips.push_back(makeClip("euler_first", 3.75,
                             {eulerTrack(3, EulerOrder::XZY, randomCurve(rng, eulerSpec(2.5)), randomCurve(rng, eulerSpec(2.5)), randomCurve(rng, eulerSpec(2.5))),
                              quatTrack(1, randomQuatCurve(rng, Interpolation::Linear, 4, 0, 1, 2.0, 0.5))}));
    CurveSpec steps = translationSpec(2);
    steps.interpolations = {Interpolation::Constant};
    clips.push_back(makeClip("step_first", 2.6, {vectorTrack(2, TrackKind::Translation, randomCurve(rng, steps), randomCurve(rng, steps), randomCurve(rng, steps))}));
    clips.push_back(makeClip("linear_quat_first", 3.1, {quatTrack(3, randomQuatCurve(rng, Interpolation::Linear, 4, 0, 1, 2.0, 0.5))}));
    return makeDocument(std::move(nodes), std::move(clips));
}

// Tracks with empty component curves: the rest value is held for those.
Document emptyCurves()
{
    Rng rng(808);
    std::vector<Node> nodes{restNode(rng, 1, "e1"), restNode(rng, 2, "e2"), restNode(rng, 3, "e3"), restNode(rng, 4, "e4")};
    std::vector<Track> tracks;
    tracks.push_back(vectorTrack(1, TrackKind::Translation, Curve{}, randomCurve(rng, translationSpec()), Curve{}));
    tracks.push_back(vectorTrack(1, TrackKind::Scale, randomCurve(rng, scaleSpec()), Curve{}, randomCurve(rng, scaleSpec())));
    tracks.push_back(eulerTrack(2, EulerOrder::ZYX, Curve{}, randomCurve(rng, eulerSpec()), Curve{}));
    tracks.push_back(eulerTrack(3, EulerOrder::YZX, randomCurve(rng, eulerSpec()), randomCurve(rng, eulerSpec()), Curve{}));
    tracks.push_back(vectorTrack(4, TrackKind::Translation, Curve{}, Curve{}, Curve{}));  // no keys: not written
    tracks.push_back(vectorTrack(4, TrackKind::Scale, Curve{}, Curve{}, randomCurve(rng, scaleSpec())));
    return makeDocument(std::move(nodes), {makeClip("sparse", 2, std::move(tracks))});
}

// Keys on 30 fps frames (not float32 values) and values and slopes far from 1.
Document frameTimes()
{
    Rng rng(909);
    std::vector<Node> nodes{restNode(rng, 1, "f1"), restNode(rng, 2, "f2")};
    auto frames = [&](std::size_t n, double lo, double hi, std::vector<Interpolation> interps) {
        Curve c;
        long frame = 0;
        for (std::size_t k = 0; k < n; ++k) {
            frame += 1 + static_cast<long>(rng.index(12));
            Key key;
            key.time = static_cast<double>(frame) / 30;
            key.value = rng.uniform(lo, hi);
            key.tangentMode = kModes[rng.index(kModes.size())];
            key.interpolation = interps[rng.index(interps.size())];
            key.inSlope = key.outSlope = rng.uniform(-20, 20);
            if (key.tangentMode == TangentMode::Broken) key.inSlope = rng.uniform(-20, 20);
            c.keys.push_back(key);
        }
        updateTangents(c);
        return c;
    };
    const std::vector<Interpolation> all{kInterpolations.begin(), kInterpolations.end()}, cubic{Interpolation::Cubic};
    std::vector<Track> tracks;
    tracks.push_back(vectorTrack(1, TrackKind::Translation, frames(14, -50, 50, cubic), frames(10, -5, 5, cubic), frames(12, 100, 120, cubic)));
    tracks.push_back(vectorTrack(2, TrackKind::Translation, frames(14, -50, 50, all), frames(10, -5, 5, all), frames(12, 100, 120, all)));
    tracks.push_back(eulerTrack(1, EulerOrder::XYZ, frames(8, -6, 6, cubic), frames(9, -6, 6, cubic), frames(7, -6, 6, cubic)));
    double duration = 0;
    for (const auto& t : tracks)
        for (const auto& c : t.curves) duration = std::max(duration, c->keys.back().time);
    return makeDocument(std::move(nodes), {makeClip("frames", duration, std::move(tracks))});
}

// Many keys on one curve, and narrow gaps (1 ms) between some.
Document denseKeys()
{
    Rng rng(1010);
    std::vector<Node> nodes{restNode(rng, 1, "dense")};
    CurveSpec s = translationSpec(4);
    s.keys = 300;
    Curve x = randomCurve(rng, s), y = randomCurve(rng, s);
    Curve z;
    for (int k = 0; k < 40; ++k) {
        const double t = floatTime(k * 0.1 + (k % 2) * 0.099);
        z.keys.push_back({t, rng.uniform(-1, 1), rng.uniform(-3, 3), rng.uniform(-3, 3), kInterpolations[static_cast<std::size_t>(k) % 3],
                          kModes[static_cast<std::size_t>(k) % 6]});
    }
    updateTangents(z);
    CurveSpec e = eulerSpec(4, 40);
    std::vector<Track> tracks;
    tracks.push_back(vectorTrack(1, TrackKind::Translation, x, y, z));
    tracks.push_back(eulerTrack(1, EulerOrder::YXZ, randomCurve(rng, e), randomCurve(rng, e), randomCurve(rng, e)));
    return makeDocument(std::move(nodes), {makeClip("dense", 4, std::move(tracks))});
}

// Morph weights need a mesh with morph targets: AnimatedMorphCube, its weights track's
// curves replaced with random ones through model edits, plus a clip longer than its keys.
Document morphWeights()
{
    Rng rng(1111);
    Document doc = importGltf(std::string(KINEMA_SHARED_DIR) + "/assets/khronos-samples/AnimatedMorphCube.glb").doc;
    std::size_t track = 0;
    for (; track < clipAt(doc, 0).tracks.size(); ++track)
        if (trackAt(doc, {0, track}).kind == TrackKind::Weights) break;
    const std::size_t curves = trackAt(doc, {0, track}).curves.size();
    for (std::size_t c = 0; c < curves; ++c) {
        const CurveRef ref{0, track, c};
        std::vector<std::size_t> all(curveAt(doc, ref).keys.size());
        for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
        doc = deleteKeys(std::move(doc), ref, all);
        CurveSpec s;
        s.keys = 9;
        s.t1 = 4;
        s.lo = -0.5;
        s.hi = 1.5;
        for (const Key& k : randomCurve(rng, s).keys) {
            doc = insertKey(std::move(doc), ref, k);
            const std::size_t index = curveAt(doc, ref).keys.size() - 1;
            doc = setTangentMode(std::move(doc), ref, index, k.tangentMode);
            if (k.tangentMode == TangentMode::Free || k.tangentMode == TangentMode::Broken)
                doc = setKeySlopes(std::move(doc), ref, index, k.inSlope, k.outSlope);
            doc = setInterpolation(std::move(doc), ref, index, k.interpolation);
        }
    }
    doc = setClipDuration(std::move(doc), 0, 4.5);
    const NodeId node = trackAt(doc, {0, track}).node;
    doc = addTrack(std::move(doc), 0, eulerTrack(node, EulerOrder::ZXY, randomCurve(rng, eulerSpec(4)), randomCurve(rng, eulerSpec(4)),
                                                 randomCurve(rng, eulerSpec(4))));
    return doc;
}

struct Mode {
    const char* name;
    const char* args;
    double fps = 0;  // linear modes
};
const Mode kModesUnderTest[] = {
    {"cubic", "--mode cubic"}, {"linear30", "--mode linear --fps 30", 30}, {"linear60", "--mode linear --fps 60", 60}, {"step", "--mode step"}};

// What one case checks beyond the common checks: (document, Kinema's samples, three.js's
// samples, export report, mode).
using ExtraCheck = std::function<void(const Document&, const json&, const json&, const json&, const Mode&)>;

void checkSpins(const Document&, const json&, const json&, const json&, const Mode&);
void checkWeights(const Document&, const json&, const json&, const json&, const Mode&);
void checkQuatCubicFlips(const Document&, const json&, const json&, const json&, const Mode&);
void checkQuatLinearFlips(const Document&, const json&, const json&, const json&, const Mode&);

struct Case {
    const char* name;
    std::function<Document()> build;
    ExtraCheck extra = nullptr;
    bool floatTimes = true;  // key times and values are float32 numbers
};

const std::vector<Case>& cases()
{
    static const std::vector<Case> all = [] {
        std::vector<Case> c;
        for (std::uint64_t i = 0; i < 4; ++i) c.push_back({nullptr, [i] { return randomCurves(1 + i); }});
        c[0].name = "RandomCurves0";
        c[1].name = "RandomCurves1";
        c[2].name = "RandomCurves2";
        c[3].name = "RandomCurves3";
        c.push_back({"UniformInterpolations", uniformInterpolations});
        const char* names[] = {"EulerXYZ", "EulerYZX", "EulerZXY", "EulerXZY", "EulerYXZ", "EulerZYX"};
        for (std::size_t i = 0; i < 6; ++i) c.push_back({names[i], [i] { return eulerOrder(kAllEulerOrders[i], 20 + i); }});
        c.push_back({"EulerSpins", eulerSpins, checkSpins});
        c.push_back({"EulerGimbal", eulerGimbal});
        c.push_back({"QuatLinearFlips", quatLinearFlips, checkQuatLinearFlips});
        c.push_back({"QuatCubicFlips", quatCubicFlips, checkQuatCubicFlips});
        c.push_back({"MultiClip", multiClip});
        c.push_back({"Hierarchy", hierarchy});
        c.push_back({"LongDuration", longDuration});
        c.push_back({"EmptyCurves", emptyCurves});
        c.push_back({"FrameTimes", frameTimes, nullptr, false});
        c.push_back({"DenseKeys", denseKeys});
        c.push_back({"MorphWeights", morphWeights, checkWeights});
        return c;
    }();
    return all;
}

// --- sampling and comparing ---

std::string number(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

double longestDuration(const Document& doc)
{
    double d = 0;
    for (const auto& c : doc.clips) d = std::max(d, c->duration);
    return d;
}

// Evenly over the longest clip, at every key time, just before and after each key (inside
// the millisecond a step ramps over), before 0 and after the end.
std::vector<double> sampleTimes(const Document& doc)
{
    std::set<double> times;
    const double longest = longestDuration(doc);
    const int n = 241;
    for (int i = 0; i < n; ++i) times.insert(longest * i / (n - 1));
    auto key = [&](double t) {
        times.insert(t);
        times.insert(t - 2e-4);
        times.insert(t + 2e-4);
    };
    for (const auto& clip : doc.clips)
        for (const auto& track : clip->tracks) {
            for (const auto& c : track->curves)
                for (const Key& k : c->keys) key(k.time);
            for (const QuatKey& k : track->rotation->keys) key(k.time);
        }
    times.insert(-0.25);
    times.insert(longest + 0.5);
    return {times.begin(), times.end()};
}

std::string joined(const std::vector<double>& times)
{
    std::string s;
    for (double t : times) s += (s.empty() ? "" : ",") + number(t);
    return s;
}

std::string report(const SampleDiff& d)
{
    std::string s = "max " + std::to_string(d.units) + " units, " + std::to_string(d.degrees) + " deg over " + std::to_string(d.compared) + " values";
    for (const auto& f : d.failures) s += "\n  " + f;
    return s;
}

const json* findClip(const json& samples, const std::string& name)
{
    for (const auto& c : samples["clips"])
        if (c["name"] == name) return &c;
    return nullptr;
}

const json* findNode(const json& clip, int index)
{
    for (const auto& n : clip["nodes"])
        if (n["index"] == index) return &n;
    return nullptr;
}

// Angle between two rotations in degrees (q and -q agree), precise for small angles.
double angleDegrees(const json& a, const json& b)
{
    Quat qa{a[0].get<double>(), a[1].get<double>(), a[2].get<double>(), a[3].get<double>()};
    Quat qb{b[0].get<double>(), b[1].get<double>(), b[2].get<double>(), b[3].get<double>()};
    qa = normalize(qa);
    qb = normalize(qb);
    const Quat d = dot(qa, qb) < 0 ? qa + qb : qa + -qb;
    return 4 * std::asin(std::min(1.0, norm(d) / 2)) * 180 / kPi;
}

// The largest difference of one property of one node between two samplings, and where.
struct PropertyDiff {
    double worst = 0;
    std::string where;
    bool found = false;
};

PropertyDiff propertyDiff(const json& kinema, const json& three, const std::string& clip, int node, const std::string& property,
                          const std::function<bool(double)>& at = nullptr)
{
    PropertyDiff d;
    const json* kc = findClip(kinema, clip);
    const json* tc = findClip(three, clip);
    if (!kc || !tc) return d;
    const json* kn = findNode(*kc, node);
    const json* tn = findNode(*tc, node);
    if (!kn || !tn || !kn->contains(property) || !tn->contains(property)) return d;
    d.found = true;
    const json& times = (*kc)["times"];
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (at && !at(times[i].get<double>())) continue;
        const json& a = (*kn)[property][i];
        const json& b = (*tn)[property][i];
        double diff = 0;
        if (property == "rotation") {
            diff = angleDegrees(a, b);
        } else {
            if (a.size() != b.size()) diff = INFINITY;
            for (std::size_t c = 0; c < std::min(a.size(), b.size()); ++c) diff = std::max(diff, std::abs(a[c].get<double>() - b[c].get<double>()));
        }
        if (!(diff <= d.worst)) {
            d.worst = diff;
            d.where = "t=" + number(times[i].get<double>()) + ": Kinema " + a.dump() + ", three.js " + b.dump();
        }
    }
    return d;
}

const char* pathOf(TrackKind kind)
{
    switch (kind) {
    case TrackKind::Translation: return "translation";
    case TrackKind::EulerRotation:
    case TrackKind::QuatRotation: return "rotation";
    case TrackKind::Scale: return "scale";
    case TrackKind::Weights: return "weights";
    case TrackKind::Property: break;
    }
    return "";
}

// The document's track a report entry is about (one per clip, node and property here).
const Track* documentTrack(const Document& doc, const std::string& clip, int node, const std::string& property)
{
    const int c = doc.clipIndex(clip);
    if (c < 0) return nullptr;
    for (const auto& t : doc.clips[static_cast<std::size_t>(c)]->tracks)
        if (doc.scene->indexOf(t->node) == node && property == pathOf(t->kind)) return &*t;
    return nullptr;
}

// Within the 1.1 ms before one of the track's keys, where a step may ramp.
bool justBeforeKey(const Track& track, double t)
{
    auto near = [&](double key) { return t > key - 1.1e-3 && t < key; };
    for (const auto& c : track.curves)
        for (const Key& k : c->keys)
            if (near(k.time)) return true;
    for (const QuatKey& k : track.rotation->keys)
        if (near(k.time)) return true;
    return false;
}

// How far float32 rounding of key times, values and tangents can move a vector track:
// twice (|value| + 2 |slope| t) times float32's relative precision, at worst over the track.
double float32Bound(const Track& track)
{
    double worst = 0;
    for (const auto& c : track.curves) {
        if (c->keys.empty()) continue;
        const double t0 = c->keys.front().time, t1 = c->keys.back().time;
        for (int i = 0; i <= 4000; ++i) {
            const double t = t0 + (t1 - t0) * i / 4000;
            worst = std::max(worst, std::abs(evaluate(*c, t)) + 2 * std::abs(slopeAt(*c, t)) * std::abs(t1));
        }
        for (const Key& k : c->keys) worst = std::max(worst, std::abs(k.value) + 2 * std::max(std::abs(k.inSlope), std::abs(k.outSlope)) * std::abs(t1));
    }
    return 2 * worst * 0x1.0p-24;
}

// In a cubic quaternion segment whose keys have a negative dot product (the document's
// Hermite swings the long way there).
bool acrossFlip(const Track& track, double t)
{
    const auto& keys = track.rotation->keys;
    for (std::size_t k = 0; k + 1 < keys.size(); ++k)
        if (keys[k].time <= t && t < keys[k + 1].time) return dot(keys[k].value, keys[k + 1].value) < 0;
    return false;
}

// A report entry for a failure message, with at most three of its notes.
std::string brief(json track)
{
    json& notes = track["notes"];
    if (notes.size() > 3) {
        const std::size_t more = notes.size() - 3;
        notes.erase(notes.begin() + 3, notes.end());
        notes.push_back("... and " + std::to_string(more) + " more");
    }
    return track.dump();
}

// The largest |f''| of the track's curves: on a cubic segment f'' is linear in time, so
// its largest size is at one end; linear and constant segments have none.
double maxSecondDerivative(const Track& track)
{
    double worst = 0;
    for (const auto& c : track.curves)
        for (std::size_t k = 0; k + 1 < c->keys.size(); ++k) {
            const Key &a = c->keys[k], &b = c->keys[k + 1];
            if (a.interpolation != Interpolation::Cubic) continue;
            const double td = b.time - a.time;
            for (double s : {0.0, 1.0}) {
                const double f2 = ((12 * s - 6) * a.value + (6 * s - 4) * td * a.outSlope + (6 - 12 * s) * b.value + (6 * s - 2) * td * b.inSlope) / (td * td);
                worst = std::max(worst, std::abs(f2));
            }
        }
    return worst;
}

bool mentions(const json& track, const char* word)
{
    for (const auto& n : track["notes"])
        if (n.get<std::string>().find(word) != std::string::npos) return true;
    return false;
}

// How many degrees three.js turns a spinning node about `axis` at each time: its rotation
// about that axis, unwrapped from sample to sample (the samples are a few degrees apart),
// starting from the Euler angle at the first time.
std::vector<double> unwrappedSpin(const json& rotations, int axis, double start)
{
    std::vector<double> out;
    for (const auto& q : rotations) {
        const double angle = 2 * std::atan2(q[static_cast<std::size_t>(axis)].get<double>(), q[3].get<double>());
        const double reference = out.empty() ? start : out.back();
        out.push_back(angle + 2 * kPi * std::round((reference - angle) / (2 * kPi)));
    }
    return out;
}

const json* reportTrack(const json& exportReport, int node)
{
    for (const auto& t : exportReport["tracks"])
        if (t["node"] == node) return &t;
    return nullptr;
}

// Two, one and a half, and three full turns in two keys: three.js must turn as far, at
// every sampled time within the tolerance of the Euler motion (cubic; linear within the
// reported deviation), not take the short way between the keys.
void checkSpins(const Document& doc, const json& kinema, const json& three, const json& exportReport, const Mode& mode)
{
    if (std::string(mode.name) == "step") return;  // STEP jumps between keys by design
    const Clip& clip = *doc.clips[0];
    const json* tc = findClip(three, clip.name);
    const json* kc = findClip(kinema, clip.name);
    ASSERT_TRUE(tc && kc);
    const json& times = (*kc)["times"];
    for (const Spin& spin : kSpins) {
        SCOPED_TRACE("spin of node " + std::to_string(spin.node));
        const Curve* curve = nullptr;
        for (const auto& t : clip.tracks)
            if (t->node == spin.node) curve = &*t->curves[static_cast<std::size_t>(spin.axis)];
        ASSERT_TRUE(curve);
        const int index = static_cast<int>(spin.node) - 1;
        const json* tn = findNode(*tc, index);
        const json* t = reportTrack(exportReport, index);
        ASSERT_TRUE(tn && t);
        const double allowed = std::string(mode.name) == "cubic" ? kToleranceDegrees : 1e-3 + 1.01 * (*t)["deviation"].get<double>();
        const std::vector<double> played = unwrappedSpin((*tn)["rotation"], spin.axis, evaluate(*curve, times[0].get<double>()));
        std::size_t during = 0;
        double worst = 0;
        for (std::size_t i = 0; i < times.size(); ++i) {
            const double time = times[i].get<double>();
            const double authored = evaluate(*curve, time);
            worst = std::max(worst, std::abs(played[i] - authored) * 180 / kPi);
            EXPECT_LE(std::abs(played[i] - authored) * 180 / kPi, allowed) << "t=" << time << ": three.js at " << played[i] * 180 / kPi
                                                                          << " deg, the Euler curve at " << authored * 180 / kPi;
            during += time > curve->keys.front().time && time < curve->keys.back().time;
        }
        EXPECT_GE(during, 100u);
        const double turned = (played.back() - played.front()) * 180 / kPi;
        const double authored = (curve->keys.back().value - curve->keys.front().value) * 180 / kPi;
        EXPECT_NEAR(turned, authored, allowed) << "three.js turned " << turned << " deg in all";
        std::printf("[ spin node %u %s ] three.js turns %.6f deg (authored %.6f), worst %.3g deg\n", spin.node, mode.name, turned, authored, worst);
    }
}

// CUBICSPLINE across a sign flip swings the long way in the document, and the export plays
// it so too (docs/EXPORT.md: CUBICSPLINE keys are never negated): both tracks are exact,
// and the flips are a warning naming the repair.
void checkQuatCubicFlips(const Document& doc, const json&, const json&, const json& exportReport, const Mode& mode)
{
    if (std::string(mode.name) != "cubic") return;
    const json* flipped = reportTrack(exportReport, 0);
    const json* unflipped = reportTrack(exportReport, 1);
    ASSERT_TRUE(flipped && unflipped);
    const auto& keys = doc.clips[0]->tracks[0]->rotation->keys;
    int flips = 0;
    for (std::size_t k = 1; k < keys.size(); ++k) flips += dot(keys[k - 1].value, keys[k].value) < 0;
    EXPECT_GT(flips, 0);
    for (const json* t : {flipped, unflipped}) {
        EXPECT_FALSE(mentions(*t, "negated")) << t->dump();
        EXPECT_LE((*t)["deviation"].get<double>(), 1e-4) << "cubic export changed the motion: " << t->dump();
        EXPECT_EQ((*t)["interpolation"], "CUBICSPLINE");
    }
    bool warned = false;
    for (const auto& w : exportReport["warnings"])
        warned |= w.get<std::string>().find("track 0 (rotation): quaternion-sign-flip") != std::string::npos &&
                  w.get<std::string>().find("fix --only hemisphere") != std::string::npos;
    EXPECT_TRUE(warned) << exportReport["warnings"].dump(1);
}

// LINEAR (and STEP) play the same whichever sign a key has: nothing to negate or report.
void checkQuatLinearFlips(const Document&, const json&, const json&, const json& exportReport, const Mode& mode)
{
    if (std::string(mode.name) != "cubic") return;
    for (const auto& t : exportReport["tracks"]) {
        EXPECT_FALSE(mentions(t, "negated")) << t.dump();
        EXPECT_LE(t["deviation"].get<double>(), 1e-4) << t.dump();
    }
}

// The weights track is written (the node has a mesh with as many morph targets) and
// three.js plays weights for it.
void checkWeights(const Document& doc, const json&, const json& three, const json& exportReport, const Mode&)
{
    bool written = false;
    for (const auto& t : exportReport["tracks"])
        if (t["property"] == "weights") {
            EXPECT_FALSE(t["skipped"].get<bool>()) << brief(t);
            written = !t["skipped"].get<bool>();
            const json* tc = findClip(three, doc.clips[0]->name);
            ASSERT_TRUE(tc);
            const json* tn = findNode(*tc, t["node"]);
            ASSERT_TRUE(tn && tn->contains("weights"));
            EXPECT_EQ((*tn)["weights"][0].size(), 2u);
        }
    EXPECT_TRUE(written);
}

// Where a curve of the track steps (a constant segment ending in a different value).
std::vector<double> stepTimes(const Track& track)
{
    std::vector<double> steps;
    for (const auto& c : track.curves)
        for (std::size_t k = 1; k < c->keys.size(); ++k)
            if (c->keys[k - 1].interpolation == Interpolation::Constant && c->keys[k - 1].value != c->keys[k].value) steps.push_back(c->keys[k].time);
    return steps;
}

// Cubic mode writes an Euler track's quaternion keys with the exact derivative of the
// Euler motion as tangents (one-sided where the curves have a corner): read the export
// back and compare every tangent with a finite difference of Kinema's Euler rotation,
// except the chords of step ramps and the zero tangents at the ends. (The playback checks
// alone cannot see a wrong derivative: the export would add keys until the motion is
// within the tolerance anyway.)
void checkEulerTangents(const Document& doc, const std::string& exported)
{
    const Document back = importGltf(exported).doc;
    double worst = 0;
    std::size_t checked = 0;
    for (const auto& clip : doc.clips) {
        const int bc = back.clipIndex(clip->name);
        ASSERT_GE(bc, 0) << clip->name;
        for (const auto& track : clip->tracks) {
            if (track->kind != TrackKind::EulerRotation) continue;
            const int node = doc.scene->indexOf(track->node);
            const Quat rest = doc.scene->nodes[static_cast<std::size_t>(node)].rotation;
            const Track* written = nullptr;
            for (const auto& t : back.clips[static_cast<std::size_t>(bc)]->tracks)
                if (t->kind == TrackKind::QuatRotation && back.scene->indexOf(t->node) == node) written = &*t;
            ASSERT_TRUE(written) << "clip " << clip->name << ", node " << node;
            if (written->rotation->interpolation != Interpolation::Cubic) continue;
            std::set<double> docTimes;
            for (const auto& c : track->curves)
                for (const Key& k : c->keys) docTimes.insert(k.time);
            if (docTimes.empty()) continue;
            const std::vector<double> steps = stepTimes(*track);
            auto stepIn = [&](double a, double b) {  // a step in (a, b]
                return std::any_of(steps.begin(), steps.end(), [&](double s) { return s > a && s <= b; });
            };
            auto q = [&](double t) { return rotationAt(*track, t, rest); };
            const auto& keys = written->rotation->keys;
            for (std::size_t i = 0; i < keys.size(); ++i) {
                double t = keys[i].time;
                if (t < *docTimes.begin() || t > *docTimes.rbegin()) continue;  // a held key at the clip's end
                // At a document key, its own time (the file's is float32).
                auto nearest = docTimes.lower_bound(t - 1e-6);
                if (nearest != docTimes.end() && std::abs(*nearest - t) < 1e-6) t = *nearest;
                const Quat value = q(t);
                const double sign = dot(value, keys[i].value) < 0 ? -1 : 1;
                const double h = 1e-5;
                auto compare = [&](const Quat& tangent, const Quat& exact, const char* which) {
                    const double d = norm(tangent + exact * -sign);
                    ++checked;
                    worst = std::max(worst, d / (1 + norm(exact)));
                    EXPECT_LE(d, 2e-4 * (1 + norm(exact))) << "clip " << clip->name << ", node " << node << ", key " << i << " at t=" << number(t)
                                                           << ": " << which << "-tangent (" << tangent.x << ", " << tangent.y << ", " << tangent.z
                                                           << ", " << tangent.w << "), the Euler motion's derivative " << sign << " * (" << exact.x
                                                           << ", " << exact.y << ", " << exact.z << ", " << exact.w << ")";
                };
                if (i > 0 && !stepIn(t - 1.1e-3, t) && t - h > *docTimes.begin())  // backward difference
                    compare(keys[i].inTangent, (value * 3 + q(t - h) * -4 + q(t - 2 * h)) * (1 / (2 * h)), "in");
                if (i + 1 < keys.size() && !stepIn(t, t + 1.1e-3) && t < *docTimes.rbegin())  // forward difference
                    compare(keys[i].outTangent, (value * -3 + q(t + h) * 4 + q(t + 2 * h) * -1) * (1 / (2 * h)), "out");
            }
        }
    }
    if (checked) std::printf("[ Euler tangents ] %zu compared, largest |tangent - derivative| / (1 + |derivative|): %.3g\n", checked, worst);
}

// --- the tests ---
struct Param {
    std::size_t caseIndex;
    std::size_t mode;
};

void PrintTo(const Param& p, std::ostream* os) { *os << cases()[p.caseIndex].name << ", " << kModesUnderTest[p.mode].args; }

class GeneratedExport : public ::testing::TestWithParam<Param> {};

TEST_P(GeneratedExport, PlaysInThreeJsAsKinemaShowsTheSourceAndValidates)
{
    const Case& c = cases()[GetParam().caseIndex];
    const Mode& mode = kModesUnderTest[GetParam().mode];
    const bool cubic = std::string(mode.name) == "cubic";
    const Document doc = c.build();
    const std::string base = ::testing::TempDir() + "/generated-" + std::to_string(::getpid()) + "-" + c.name + "-" + mode.name;
    const std::string source = base + ".kinema", out = base + ".glb";
    saveKinema(doc, source);
    const std::vector<double> timeList = sampleTimes(doc);
    const std::string times = joined(timeList);

    const json kinema = runJson(kinemaCli("sample " + shellQuote(source) + " --times " + times + " --json"));
    const json exportReport = runJson(kinemaCli("export " + shellQuote(source) + " -o " + shellQuote(out) + " " + mode.args + " --json"));
    // The two Node runs take most of the time: run them side by side.
    auto validating = std::async(std::launch::async, [&] { return runJson(nodeScript("validate.mjs", shellQuote(out))); });
    const json three = runJson(nodeScript("sample_gltf.mjs", shellQuote(out) + " --times " + times));
    const json validation = validating.get();
    if (cubic) checkEulerTangents(doc, out);
    if (!std::getenv("KINEMA_KEEP_GENERATED")) {  // set it to look at the files of a failure
        std::remove(source.c_str());
        std::remove(out.c_str());
    }

    // (a) The whole document, within the largest deviation the export reports.
    SampleTolerance tol;
    tol.units += 1.01 * exportReport["maxDeviation"].get<double>();
    tol.degrees += 1.01 * exportReport["maxDeviationDegrees"].get<double>();
    const SampleDiff d = compareSamples(kinema, three, tol);
    EXPECT_GT(d.compared, 0u);
    EXPECT_TRUE(d.failures.empty()) << "three.js playing the " << mode.name << " export vs Kinema's source, within the reported deviation ("
                                    << tol.units << " units, " << tol.degrees << " deg): " << report(d);

    // ... and each track within its own reported deviation. In cubic mode exactly (Euler:
    // within the tolerance), where the report explains nothing; and for every track but a
    // negated one, exactly away from the millisecond a step ramps over.
    std::size_t written = 0;
    double awayUnits = 0, awayDegrees = 0, tightest = 0, linearSlack = 0;  // for the summary line
    for (const auto& t : exportReport["tracks"]) {
        if (t["skipped"].get<bool>()) continue;
        ++written;
        const bool rotation = t["unit"] == "deg";
        const bool euler = mentions(t, "Euler");
        const Track* track = documentTrack(doc, t["clip"], t["node"], t["property"]);
        ASSERT_TRUE(track) << "the report names a track the document does not have: " << brief(t);
        const PropertyDiff p = propertyDiff(kinema, three, t["clip"], t["node"], t["property"]);
        ASSERT_TRUE(p.found) << "no samples for " << brief(t);
        const double deviation = t["deviation"].get<double>();
        const double allowed = (rotation ? 1e-3 : 1e-5) + 1.01 * deviation;
        EXPECT_LE(p.worst, allowed) << "three.js vs source beyond this track's reported deviation, " << p.where << "\n" << brief(t);
        if (deviation > 0) tightest = std::max(tightest, p.worst / deviation);
        if (mode.fps > 0 && !rotation) {
            // Linear at N fps: between samples at most 1/N apart, a straight line is within
            // (1/N)^2 / 8 * max|f''| of the curve (away from steps, which ramp).
            const double h = 1 / mode.fps;
            const double bound = h * h / 8 * maxSecondDerivative(*track) + 1e-5 + (c.floatTimes ? 0.0 : float32Bound(*track));
            const PropertyDiff away = propertyDiff(kinema, three, t["clip"], t["node"], t["property"], [&](double time) { return !justBeforeKey(*track, time); });
            EXPECT_LE(away.worst, bound) << "three.js plays the " << mode.name << " export further from the source than sampling at " << mode.fps
                                         << " fps can explain (outside step ramps), " << away.where << "\n" << brief(t);
            awayUnits = std::max(awayUnits, away.worst);
            linearSlack = std::max(linearSlack, away.worst / bound);
        }
        if (!cubic) continue;
        if (mentions(t, "negated")) {
            // Only segments across a sign flip change: between two keys that were both
            // negated (or both kept) the curve is the document's, q and -q alike.
            const PropertyDiff same = propertyDiff(kinema, three, t["clip"], t["node"], t["property"], [&](double time) { return !acrossFlip(*track, time); });
            EXPECT_LE(same.worst, 1e-3) << "three.js plays a negated track away from the source between keys that did not flip, " << same.where
                                        << "\n" << brief(t);
            awayDegrees = std::max(awayDegrees, same.worst);
            continue;
        }
        // Float32 key times and values: exact only up to their rounding, unless (as in
        // most cases here) the document's times and values are float32 already.
        const double rounding = rotation || c.floatTimes ? 0.0 : float32Bound(*track);
        if (!mentions(t, "ramps")) {
            const double exact = (!rotation ? 1e-6 : euler ? kToleranceDegrees : 1e-4) + rounding;
            EXPECT_LE(deviation, exact) << "cubic export reports a deviation it does not explain: " << brief(t);
        }
        const double played = (!rotation ? 1e-5 : euler ? kToleranceDegrees : 1e-3) + rounding;
        const PropertyDiff away = propertyDiff(kinema, three, t["clip"], t["node"], t["property"], [&](double time) { return !justBeforeKey(*track, time); });
        EXPECT_LE(away.worst, played) << "three.js plays the cubic export away from the source (outside step ramps), " << away.where << "\n"
                                      << brief(t);
        (rotation ? awayDegrees : awayUnits) = std::max(rotation ? awayDegrees : awayUnits, away.worst);
    }
    std::printf("[ %s %s ] three.js vs source: %.3g units, %.3g deg (reported %.3g units, %.3g deg); largest track diff / its deviation %.4f",
                c.name, mode.name, d.units, d.degrees, exportReport["maxDeviation"].get<double>(), exportReport["maxDeviationDegrees"].get<double>(),
                tightest);
    if (cubic) std::printf("; outside step ramps %.3g units, %.3g deg", awayUnits, awayDegrees);
    if (mode.fps > 0 && linearSlack > 0) std::printf("; vectors outside step ramps %.3g units, %.3f of the sampling bound", awayUnits, linearSlack);
    std::printf("\n");
    EXPECT_GT(written, 0u);

    // three.js's clips last as long as the document's, also where that is past the last key.
    for (const auto& clip : doc.clips) {
        const json* tc = findClip(three, clip->name);
        ASSERT_TRUE(tc) << "clip " << clip->name << " missing in three.js";
        EXPECT_NEAR((*tc)["duration"].get<double>(), clip->duration, 1e-6 * std::max(1.0, clip->duration)) << "clip " << clip->name;
    }
    EXPECT_EQ(three["clips"].size(), doc.clips.size());

    // (b) The Khronos validator: no errors and no warnings.
    EXPECT_EQ(validation["numErrors"], 0) << validation.dump(1);
    EXPECT_EQ(validation["numWarnings"], 0) << validation.dump(1);
    // Infos and hints: a Kinema-authored document has no meshes, so its nodes are empty
    // (NODE_EMPTY) and nothing else may be said; an imported file keeps what the validator
    // says about its meshes, but nothing about animations.
    for (const auto& m : validation["messages"]) {
        const std::string pointer = m["pointer"].get<std::string>();
        if (doc.source->empty()) {
            EXPECT_EQ(m["code"], "NODE_EMPTY") << "validator: " << m.dump();
        }
        EXPECT_NE(pointer.rfind("/animations", 0), 0u) << "validator, about animations: " << m.dump();
    }

    if (c.extra) c.extra(doc, kinema, three, exportReport, mode);
}

// The cases hold what they are meant to cover (so a change to a generator cannot quietly
// drop a kind of input).
TEST(GeneratedExportCases, CoverEveryKindOfInput)
{
    std::set<TangentMode> modes;
    std::set<Interpolation> interpolations;
    std::set<EulerOrder> bigSteps;
    bool fullyMixedCurve = false, linearFlip = false, cubicFlip = false, severalClips = false, longClip = false, emptyCurve = false;
    bool weights = false;
    int depth = 0;
    for (const Case& c : cases()) {
        const Document doc = c.build();
        EXPECT_TRUE(validate(doc).empty()) << c.name;
        severalClips |= doc.clips.size() >= 3;
        const Scene& scene = *doc.scene;
        for (const Node& n : scene.nodes) {
            int d = 0;
            for (NodeId p = n.id; p != kNoNode; p = scene.nodes[static_cast<std::size_t>(scene.indexOf(p))].parent) ++d;
            if (!(n.rotation == Quat{}) && n.translation != glm::dvec3(0.0)) depth = std::max(depth, d);
        }
        for (const auto& clip : doc.clips) {
            longClip |= clip->duration > lastKeyTime(*clip) + 0.5;
            for (const auto& track : clip->tracks) {
                bool someEmpty = false, someKeyed = false;
                for (const auto& curve : track->curves) {
                    const auto& keys = curve->keys;
                    (keys.empty() ? someEmpty : someKeyed) = true;
                    std::set<TangentMode> m;
                    std::set<Interpolation> i;
                    for (std::size_t k = 0; k < keys.size(); ++k) {
                        m.insert(keys[k].tangentMode);
                        if (k + 1 < keys.size()) i.insert(keys[k].interpolation);
                        if (k > 0 && track->kind == TrackKind::EulerRotation && std::abs(keys[k].value - keys[k - 1].value) > kPi)
                            bigSteps.insert(track->order);
                    }
                    modes.insert(m.begin(), m.end());
                    interpolations.insert(i.begin(), i.end());
                    fullyMixedCurve |= m.size() == kModes.size() && i.size() == kInterpolations.size();
                }
                emptyCurve |= someEmpty && someKeyed;
                weights |= track->kind == TrackKind::Weights && someKeyed && !doc.source->empty();
                const auto& q = track->rotation->keys;
                for (std::size_t k = 1; k < q.size(); ++k)
                    if (dot(q[k - 1].value, q[k].value) < 0) (track->rotation->interpolation == Interpolation::Cubic ? cubicFlip : linearFlip) = true;
            }
        }
    }
    EXPECT_GE(cases().size(), 20u);
    EXPECT_EQ(modes.size(), kModes.size());
    EXPECT_EQ(interpolations.size(), kInterpolations.size());
    EXPECT_TRUE(fullyMixedCurve) << "a curve with every tangent mode and every interpolation";
    EXPECT_EQ(bigSteps.size(), kAllEulerOrders.size()) << "Euler steps over 180 degrees in every order";
    EXPECT_TRUE(linearFlip && cubicFlip) << "quaternion sign flips, LINEAR and CUBICSPLINE";
    EXPECT_TRUE(severalClips);
    EXPECT_GE(depth, 4) << "a hierarchy four deep with rest TRS";
    EXPECT_TRUE(longClip) << "a clip longer than its last key";
    EXPECT_TRUE(emptyCurve) << "a track with empty component curves";
    EXPECT_TRUE(weights) << "morph weights on an imported mesh";
}

INSTANTIATE_TEST_SUITE_P(Generated, GeneratedExport, ::testing::ValuesIn([] {
                             std::vector<Param> params;
                             for (std::size_t c = 0; c < cases().size(); ++c)
                                 for (std::size_t m = 0; m < std::size(kModesUnderTest); ++m) params.push_back({c, m});
                             return params;
                         }()),
                         [](const ::testing::TestParamInfo<Param>& p) {
                             return std::string(cases()[p.param.caseIndex].name) + "_" + kModesUnderTest[p.param.mode].name;
                         });

}  // namespace
}  // namespace kinema::conformance
