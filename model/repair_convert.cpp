// Rotation repairs that add keys or change a track's representation: densify and the
// Euler <-> quaternion conversions (model/repair.h).
#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "model/evaluate.h"
#include "model/repair.h"
#include "model/repair_driver.h"
#include "model/repair_util.h"
#include "model/rotation_fit.h"

namespace kinema {

using namespace repair_detail;

namespace {

// Indices in `times` of the values in `added`.
std::vector<std::size_t> indicesOf(const std::vector<double>& times, const std::set<double>& added)
{
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < times.size(); ++i)
        if (added.count(times[i])) out.push_back(i);
    return out;
}

// d/dt of the componentwise Hermite of a glTF CUBICSPLINE segment, per second.
double hermiteSlope(double v0, double m0, double v1, double m1, double td, double s)
{
    const double ds = (6 * s * s - 6 * s) * v0 + (3 * s * s - 4 * s + 1) * td * m0 + (-6 * s * s + 6 * s) * v1 + (3 * s * s - 2 * s) * td * m1;
    return ds / td;
}

// --- densify ---

// Euler: the largest range of one angle over the segment [a, b], when it moves there.
double eulerSpan(const Track& track, const std::vector<double>& rest, double a, double b)
{
    double span = 0;
    for (std::size_t c = 0; c < track.curves.size(); ++c) {
        const auto& keys = track.curves[c]->keys;
        if (keys.size() < 2 || a < keys.front().time || a >= keys.back().time) continue;
        if (keys[segmentAt(keys, a)].interpolation == Interpolation::Constant) continue;  // a jump has no path
        double lo = INFINITY, hi = -INFINITY;
        for (int s = 0; s <= 16; ++s) {
            const double v = evaluate(*track.curves[c], s == 16 ? b : a + (b - a) * s / 16, rest[c]);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        span = std::max(span, hi - lo);
    }
    return span;
}

TrackOutcome densifyEuler(const Document& doc, TrackRef ref, const Track& before, double maxStep)
{
    const std::vector<double> rest = restAngles(doc, before);
    // The keys go in with the curve edit that splits a piece exactly (model/edits.h), on a
    // copy of the document the driver's replaces the track of.
    Document scratch = doc;
    std::set<double> added;
    std::function<void(double, double, int)> split = [&](double a, double b, int depth) {
        if (depth >= 20 || eulerSpan(before, rest, a, b) <= maxStep) return;
        const double m = (a + b) / 2;
        if (!(m > a && m < b)) return;
        for (std::size_t c = 0; c < before.curves.size(); ++c) {
            const auto& keys = before.curves[c]->keys;
            // A Hermite (or linear) piece split at m with its value and slope there is the
            // same piece, so the motion does not change.
            if (keys.size() >= 2 && keys.front().time < m && m < keys.back().time) scratch = insertKeyOnCurve(std::move(scratch), {ref.clip, ref.track, c}, m);
        }
        added.insert(m);
        split(a, m, depth + 1);
        split(m, b, depth + 1);
    };
    const std::vector<double> times = mergedKeyTimes(before);
    for (std::size_t i = 0; i + 1 < times.size(); ++i) split(times[i], times[i + 1], 0);
    if (added.empty()) return {};
    const Track& after = trackAt(scratch, ref);
    std::vector<std::size_t> keys = indicesOf(mergedKeyTimes(after), added);
    const std::string message = std::to_string(added.size()) + " keys inserted on the Euler curves so no angle moves more than " +
                                std::to_string(maxStep / kDegree) + " degrees between keys";
    return TrackRepair{after, std::move(keys), added.size(), plainMessage(message)};
}

QuatKey toQuatKey(const RotKey& k) { return {k.t, k.q, k.in, k.out}; }
RotKey toRotKey(const QuatKey& k) { return {k.time, k.value, k.inTangent, k.outTangent}; }

// A key on a CUBICSPLINE quaternion curve at t: the normalised value and its derivative.
RotKey cubicKeyAt(const QuatCurve& curve, double t)
{
    const auto& keys = curve.keys;
    std::size_t k = 0;
    while (k + 2 < keys.size() && keys[k + 1].time <= t) ++k;
    const QuatKey& a = keys[k];
    const QuatKey& b = keys[k + 1];
    const double td = b.time - a.time, s = (t - a.time) / td;
    const Quat h{hermite(a.value.x, a.outTangent.x, b.value.x, b.inTangent.x, td, s), hermite(a.value.y, a.outTangent.y, b.value.y, b.inTangent.y, td, s),
                 hermite(a.value.z, a.outTangent.z, b.value.z, b.inTangent.z, td, s), hermite(a.value.w, a.outTangent.w, b.value.w, b.inTangent.w, td, s)};
    const Quat dh{hermiteSlope(a.value.x, a.outTangent.x, b.value.x, b.inTangent.x, td, s),
                  hermiteSlope(a.value.y, a.outTangent.y, b.value.y, b.inTangent.y, td, s),
                  hermiteSlope(a.value.z, a.outTangent.z, b.value.z, b.inTangent.z, td, s),
                  hermiteSlope(a.value.w, a.outTangent.w, b.value.w, b.inTangent.w, td, s)};
    const double n = norm(h);
    const Quat q = h * (1 / n);
    // d/dt (h / |h|) = (h' - q (q . h')) / |h|
    const Quat dq = (dh + -(q * dot(q, dh))) * (1 / n);
    return {t, q, dq, dq};
}

// The componentwise Hermite of two keys, normalised: what three.js plays between them.
Quat playCubic(const RotKey& a, const RotKey& b, double s)
{
    const double td = b.t - a.t;
    return normalize(Quat{hermite(a.q.x, a.out.x, b.q.x, b.in.x, td, s), hermite(a.q.y, a.out.y, b.q.y, b.in.y, td, s),
                          hermite(a.q.z, a.out.z, b.q.z, b.in.z, td, s), hermite(a.q.w, a.out.w, b.q.w, b.in.w, td, s)});
}

TrackOutcome densifyQuat(const Track& before, double maxStep, double tolerance)
{
    const QuatCurve& curve = *before.rotation;
    if (curve.keys.size() < 2 || curve.interpolation == Interpolation::Constant) return {};
    std::vector<RotKey> keys;
    for (const QuatKey& k : curve.keys) keys.push_back(toRotKey(k));
    std::vector<RotKey> out;
    int added = 0;
    if (curve.interpolation == Interpolation::Linear) {
        // Slerp between slerp points of one segment runs along the same arc at the same
        // speed: the played motion does not change.
        out = densify(keys, [&](double t) { return evaluate(curve, t); }, maxStep, {}, added);
        for (RotKey& k : out)
            if (std::none_of(curve.keys.begin(), curve.keys.end(), [&](const QuatKey& q) { return q.time == k.t; })) k.in = k.out = {0, 0, 0, 0};
    } else {
        // Keys on the cubic, with its derivative, until within tolerance of it.
        std::function<void(const RotKey&, const RotKey&, int, bool)> refine = [&](const RotKey& a, const RotKey& b, int depth, bool original) {
            double worst = 0;
            if (!original)
                for (int s = 1; s < 32; ++s) worst = std::max(worst, angleBetween(evaluate(curve, a.t + (b.t - a.t) * s / 32), playCubic(a, b, s / 32.0)));
            if (depth >= 12 || (worst <= tolerance / 2 && angleBetween(a.q, b.q) <= maxStep)) return;
            const double m = (a.t + b.t) / 2;
            if (!(m > a.t && m < b.t)) return;
            const RotKey mid = cubicKeyAt(curve, m);
            ++added;
            refine(a, mid, depth + 1, false);
            out.push_back(mid);
            refine(mid, b, depth + 1, false);
        };
        for (std::size_t i = 0; i < keys.size(); ++i) {
            if (i > 0) refine(out.back(), keys[i], 0, true);
            out.push_back(keys[i]);
        }
    }
    if (!added) return {};
    Track track = before;
    QuatCurve result = curve;
    result.keys.clear();
    std::set<double> original, addedTimes;
    for (const QuatKey& k : curve.keys) original.insert(k.time);
    std::vector<double> times;
    for (const RotKey& k : out) {
        result.keys.push_back(toQuatKey(k));
        times.push_back(k.t);
        if (!original.count(k.t)) addedTimes.insert(k.t);
    }
    track.rotation = std::move(result);
    const std::string message = std::to_string(added) + " keys inserted where keys were more than " + std::to_string(maxStep / kDegree) +
                                " degrees apart, on the path the track plays";
    return TrackRepair{std::move(track), indicesOf(times, addedTimes), static_cast<std::size_t>(added), plainMessage(message)};
}

// --- Euler from any rotation track ---

// Whether the track holds still (steps) over the segment starting at t.
bool stepsAt(const Track& track, double t)
{
    if (track.kind == TrackKind::QuatRotation) return track.rotation->interpolation == Interpolation::Constant;
    for (const auto& c : track.curves) {
        const auto& keys = c->keys;
        if (keys.size() < 2 || t < keys.front().time || t >= keys.back().time) continue;
        if (keys[segmentAt(keys, t)].interpolation != Interpolation::Constant) return false;
    }
    return true;
}

struct EulerKey {
    double t = 0;
    glm::dvec3 e{0.0}, in{0.0}, out{0.0};
    bool step = false;
};

Track fitEuler(const Track& source, const Quat& rest, EulerOrder order, double tolerance, std::size_t& added)
{
    // Normalised: a file's keys may be a little off unit length, and slerpFlat keeps that.
    const auto exact = [&](double t) { return normalize(rotationAt(source, t, rest)); };
    const auto near = [&](double t, const glm::dvec3& previous) { return closestEuler(eulerFromQuat(exact(t), order), previous, order); };
    // Following the rotation in small steps keeps whole turns between keys.
    const auto march = [&](double from, const glm::dvec3& e0, double to) {
        glm::dvec3 e = e0;
        for (int s = 1; s <= 32; ++s) e = near(s == 32 ? to : from + (to - from) * s / 32, e);
        return e;
    };
    const auto slopes = [&](EulerKey& k, double h) {
        const glm::dvec3 r1 = near(k.t + h, k.e), r2 = near(k.t + 2 * h, r1);
        const glm::dvec3 l1 = near(k.t - h, k.e), l2 = near(k.t - 2 * h, l1);
        k.out = (k.e * -3.0 + r1 * 4.0 - r2) / (2 * h);
        k.in = (k.e * 3.0 - l1 * 4.0 + l2) / (2 * h);
    };
    const std::vector<double> times = mergedKeyTimes(source);
    std::vector<EulerKey> keys;
    for (std::size_t i = 0; i < times.size(); ++i) {
        EulerKey k;
        k.t = times[i];
        k.step = i + 1 < times.size() && stepsAt(source, times[i]);
        if (i == 0)
            k.e = eulerFromQuat(exact(k.t), order);
        else
            k.e = keys.back().step ? near(k.t, keys.back().e) : march(keys.back().t, keys.back().e, k.t);
        keys.push_back(k);
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const double left = i > 0 ? keys[i].t - keys[i - 1].t : INFINITY, right = i + 1 < keys.size() ? keys[i + 1].t - keys[i].t : INFINITY;
        const double h = std::min(left, right) < INFINITY ? std::min(left, right) * 1e-4 : 1e-4;
        slopes(keys[i], h);
        if (i == 0 || keys[i - 1].step) keys[i].in = glm::dvec3(0.0);
        if (i + 1 == keys.size() || keys[i].step) keys[i].out = glm::dvec3(0.0);
    }
    std::vector<EulerKey> refined;
    std::function<void(const EulerKey&, const EulerKey&, int)> refine = [&](const EulerKey& a, const EulerKey& b, int depth) {
        if (a.step || depth >= 12 || added >= 100000) return;
        const double td = b.t - a.t;
        double worst = 0;
        for (int s = 1; s < 32; ++s) {
            const double u = s / 32.0;
            glm::dvec3 e;
            for (int c = 0; c < 3; ++c) e[c] = hermite(a.e[c], a.out[c], b.e[c], b.in[c], td, u);
            worst = std::max(worst, preciseAngle(exact(a.t + td * u), quatFromEuler(e, order)));
        }
        if (worst <= tolerance / 2) return;
        const double m = (a.t + b.t) / 2;
        if (!(m > a.t && m < b.t)) return;
        EulerKey mid;
        mid.t = m;
        mid.e = march(a.t, a.e, m);
        slopes(mid, td * 1e-4);
        ++added;
        refine(a, mid, depth + 1);
        refined.push_back(mid);
        refine(mid, b, depth + 1);
    };
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (i > 0) refine(refined.back(), keys[i], 0);
        refined.push_back(keys[i]);
    }
    Track track = makeTrack(source.node, TrackKind::EulerRotation);
    track.name = source.name;
    track.order = order;
    for (int c = 0; c < 3; ++c) {
        Curve curve;
        for (const EulerKey& k : refined) {
            Key key;
            key.time = k.t;
            key.value = k.e[c];
            key.inSlope = k.in[c];
            key.outSlope = k.out[c];
            key.interpolation = k.step ? Interpolation::Constant : Interpolation::Cubic;
            key.tangentMode = TangentMode::Broken;
            curve.keys.push_back(key);
        }
        track.curves[static_cast<std::size_t>(c)] = std::move(curve);
    }
    return track;
}

// The transform of to-euler and change-order.
TrackTransform toEuler(EulerOrder order, double tolerance)
{
    return [order, tolerance](const Document& doc, TrackRef, const Track& before) -> TrackOutcome {
        if (mergedKeyTimes(before).empty()) return {};
        std::size_t added = 0;
        Track track = fitEuler(before, restRotation(doc, before), order, tolerance, added);
        std::vector<std::size_t> keys;
        for (std::size_t k = 0; k < track.curves[0]->keys.size(); ++k) keys.push_back(k);
        const std::string what = std::string(before.kind == TrackKind::QuatRotation ? "quaternion" : "Euler " + std::string(toString(before.order))) +
                                 " track rewritten as Euler " + std::string(toString(order)) + " cubic curves (" + std::to_string(added) +
                                 " keys added), within ";
        return TrackRepair{std::move(track), std::move(keys), added, [what](double deviation) { return what + std::to_string(deviation) + " degrees"; }};
    };
}

}  // namespace

RepairResult densifyRotations(Document doc, const RepairOptions& options)
{
    const auto applies = [](const Track& t) { return t.kind == TrackKind::EulerRotation || t.kind == TrackKind::QuatRotation; };
    const double maxStep = options.maxStepDegrees * kDegree, tolerance = options.toleranceDegrees * kDegree;
    return runTrackRepair(std::move(doc), {"densify", options.tracks, applies}, [=](const Document& d, TrackRef ref, const Track& before) {
        return before.kind == TrackKind::EulerRotation ? densifyEuler(d, ref, before, maxStep) : densifyQuat(before, maxStep, tolerance);
    });
}

RepairResult eulerToQuaternion(Document doc, const RepairOptions& options)
{
    const auto applies = [](const Track& t) { return t.kind == TrackKind::EulerRotation; };
    return runTrackRepair(std::move(doc), {"to-quaternion", options.tracks, applies}, [&options](const Document& d, TrackRef, const Track& before) -> TrackOutcome {
        const std::vector<double> times = mergedKeyTimes(before);
        if (times.empty()) return {};
        const std::vector<double> rest = restAngles(d, before);
        QuatCurve curve;
        std::vector<std::string> notes;
        if (times.size() == 1 || allSegments(before, Interpolation::Constant)) {
            curve.interpolation = Interpolation::Constant;
            std::vector<RotKey> keys;
            for (double t : times) keys.push_back({t, quatFromEuler(eulerAt(before, rest, t), before.order), {0, 0, 0, 0}, {0, 0, 0, 0}});
            hemisphere(keys);
            for (const RotKey& k : keys) curve.keys.push_back(toQuatKey(k));
        } else {
            curve.interpolation = Interpolation::Cubic;
            EulerFit fit = fitEulerCubic(before, rest, options.toleranceDegrees, options.maxStepDegrees * kDegree);
            for (const RotKey& k : fit.keys) curve.keys.push_back(toQuatKey(k));
            curve.keys.front().inTangent = curve.keys.back().outTangent = {0, 0, 0, 0};
            notes = std::move(fit.notes);
        }
        Track track = makeTrack(before.node, TrackKind::QuatRotation);
        track.name = before.name;
        const std::size_t keyCount = curve.keys.size();
        track.rotation = std::move(curve);
        std::vector<std::size_t> keys;
        for (std::size_t k = 0; k < keyCount; ++k) keys.push_back(k);
        const std::string what = "Euler " + std::string(toString(before.order)) + " track rewritten as " + std::to_string(keyCount) + " quaternion keys, within ";
        return TrackRepair{std::move(track), std::move(keys), keyCount > times.size() ? keyCount - times.size() : 0, [what, notes](double deviation) {
                               std::string message = what + std::to_string(deviation) + " degrees";
                               for (const std::string& n : notes) message += "; " + n;
                               return message;
                           }};
    });
}

RepairResult quaternionToEuler(Document doc, EulerOrder order, const RepairOptions& options)
{
    const auto applies = [](const Track& t) { return t.kind == TrackKind::QuatRotation; };
    return runTrackRepair(std::move(doc), {"to-euler", options.tracks, applies}, toEuler(order, options.toleranceDegrees * kDegree));
}

RepairResult changeEulerOrder(Document doc, EulerOrder order, const RepairOptions& options)
{
    // Every Euler track not in `order` already; a named track is refitted even in its own order.
    const auto applies = [&](const Track& t) { return t.kind == TrackKind::EulerRotation && (!options.tracks.empty() || t.order != order); };
    return runTrackRepair(std::move(doc), {"change-order", options.tracks, applies}, toEuler(order, options.toleranceDegrees * kDegree));
}

}  // namespace kinema
