#include "model/reduce.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/detail/reduce_fit.h"
#include "model/evaluate.h"
#include "model/rotation.h"

namespace kinema {

namespace {

using detail::FitInput;
using detail::FitModel;

// Measured points inside each interval between key times: an odd count, so the middle is
// one of them, where a cubic departs most from the line a LINEAR bake plays between two
// keys (with 4, three.js measured 2% over the tolerance at the midpoints).
constexpr int kInside = 7;
// The fit aims at this share of the tolerance on the measured points: between them a
// cubic segment can depart a little more from the input (three.js measured 0.7% more at
// 31 points per interval than at the 7 measured, on a fit that used all the tolerance).
constexpr double kAim = 0.98;

double euclidean(const double* a, const double* b, std::size_t d)
{
    double sum = 0;
    for (std::size_t c = 0; c < d; ++c) sum += (a[c] - b[c]) * (a[c] - b[c]);
    return std::sqrt(sum);
}

// The angle between two rotations, well conditioned near 0 (three.js's angleTo,
// 2 acos |dot|, reads 3e-4 rad between a key and itself when the key's norm is off by
// 1e-8, as float files' keys are). For unit a, b on one hemisphere |a - b| = 2 sin(phi/4)
// and |a + b| = 2 cos(phi/4), phi the rotation angle: phi = 4 atan2(|a - b|, |a + b|).
double rotationDistance(Quat a, Quat b)
{
    a = normalize(a);
    b = normalize(b);
    if (dot(a, b) < 0) b = -b;
    const Quat d = a + -b, s = a + b;
    return 4 * std::atan2(norm(d), norm(s));
}

double quatAngle(const double* a, const double* b)
{
    return rotationDistance({a[0], a[1], a[2], a[3]}, {b[0], b[1], b[2], b[3]});
}

double eulerAngle(const double* a, const double* b, EulerOrder order)
{
    return rotationDistance(quatFromEuler({a[0], a[1], a[2]}, order), quatFromEuler({b[0], b[1], b[2]}, order));
}

// Key times, then kInside points inside each interval; `anchors` are the key times' indices.
std::vector<double> measuredTimes(std::vector<double> keys, std::vector<std::size_t>& anchors)
{
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    std::vector<double> t;
    for (std::size_t k = 0; k < keys.size(); ++k) {
        anchors.push_back(t.size());
        t.push_back(keys[k]);
        if (k + 1 == keys.size()) break;
        for (int q = 1; q <= kInside; ++q) t.push_back(keys[k] + (keys[k + 1] - keys[k]) * q / (kInside + 1));
    }
    return t;
}

// Central differences of the measured values (one-sided at the ends).
std::vector<double> slopes(const std::vector<double>& t, const std::vector<double>& v, std::size_t d)
{
    std::vector<double> s(v.size(), 0.0);
    const std::size_t n = t.size();
    for (std::size_t m = 0; m < n; ++m) {
        const std::size_t a = m == 0 ? 0 : m - 1, b = m + 1 == n ? m : m + 1;
        if (a == b) continue;
        for (std::size_t c = 0; c < d; ++c) s[m * d + c] = (v[b * d + c] - v[a * d + c]) / (t[b] - t[a]);
    }
    return s;
}

double toleranceFor(const Track& track, const ReduceOptions& o)
{
    switch (track.kind) {
    case TrackKind::Translation: return o.positionTolerance;
    case TrackKind::Scale: return o.scaleTolerance;
    case TrackKind::EulerRotation:
    case TrackKind::QuatRotation: return o.rotationToleranceDeg * std::numbers::pi / 180;
    case TrackKind::Weights:
    case TrackKind::Property: return o.scalarTolerance;
    }
    return o.scalarTolerance;
}

// Segment k of `keys` that holds the interval starting at t (t at or after the first key
// and before the last), or none outside the keys.
long segmentFrom(const std::vector<Key>& keys, double t)
{
    if (keys.size() < 2 || t < keys.front().time || t >= keys.back().time) return -1;
    return static_cast<long>(segmentAt(keys, t));
}

// A scalar-curve track (vector, Euler, weights, property) reduced on shared key times.
Track reduceCurves(const Track& track, const ReduceOptions& o, TrackReduction& report)
{
    std::vector<std::size_t> used;  // curves with keys
    std::vector<double> keyTimes;
    for (std::size_t c = 0; c < track.curves.size(); ++c) {
        if (track.curves[c]->keys.empty()) continue;
        used.push_back(c);
        for (const Key& k : track.curves[c]->keys) keyTimes.push_back(k.time);
    }
    FitInput in;
    in.t = measuredTimes(keyTimes, in.anchors);
    report.keysBefore = in.anchors.size();
    report.keysAfter = report.keysBefore;
    const bool euler = track.kind == TrackKind::EulerRotation;
    if (in.anchors.size() < 3 || (euler && used.size() != 3)) return track;
    in.dim = used.size();
    for (double t : in.t)
        for (std::size_t c : used) in.v.push_back(evaluate(*track.curves[c], t));
    in.slope = slopes(in.t, in.v, in.dim);
    in.model = o.mode == ReduceOptions::Mode::Cubic ? FitModel::Hermite : FitModel::Lerp;
    in.tolerance = report.tolerance * kAim;
    const EulerOrder order = track.order;
    const std::size_t d = in.dim;
    in.distance = euler ? std::function<double(const double*, const double*)>([order](const double* a, const double* b) { return eulerAngle(a, b, order); })
                        : [d](const double* a, const double* b) { return euclidean(a, b, d); };

    Track out = track;
    // Stepped curves (glTF STEP) are not fitted: a curve or a line cannot jump, and the
    // export could not write a step inside a cubic. Only keys within the tolerance of the
    // last kept key's value go (the step then holds that value: Blender's STEP bakes
    // repeat 1 as 0.99999994 and 1 in turn); the last key stays, for the clip's length.
    auto stepped = [&](std::size_t c) {
        const auto& keys = track.curves[c]->keys;
        return std::all_of(keys.begin(), keys.end() - 1, [](const Key& k) { return k.interpolation == Interpolation::Constant; });
    };
    const std::size_t steppedCurves = static_cast<std::size_t>(std::count_if(used.begin(), used.end(), stepped));
    if (steppedCurves > 0) {
        if (steppedCurves != used.size() || euler) return track;  // a mix is left as it is
        std::vector<std::size_t> keep{0};
        for (std::size_t a = 1; a < in.anchors.size(); ++a) {
            const double* here = in.v.data() + in.anchors[a] * d;
            const double* kept = in.v.data() + in.anchors[keep.back()] * d;
            if (a + 1 == in.anchors.size() || !(euclidean(here, kept, d) <= in.tolerance)) keep.push_back(a);
        }
        if (keep.size() == in.anchors.size()) return track;
        for (std::size_t i = 0; i < used.size(); ++i) {
            Curve curve;
            for (std::size_t a : keep) {
                Key k;
                k.time = in.t[in.anchors[a]];
                k.value = in.v[in.anchors[a] * d + i];
                k.interpolation = Interpolation::Constant;
                k.tangentMode = TangentMode::Flat;
                curve.keys.push_back(k);
            }
            out.curves[used[i]] = std::move(curve);
        }
        report.keysAfter = keep.size();
        return out;
    }
    bool constant = true;
    for (std::size_t m = 1; m < in.t.size() && constant; ++m) constant = in.distance(in.v.data(), in.v.data() + m * d) <= in.tolerance;
    if (constant) {
        for (std::size_t i = 0; i < used.size(); ++i) {
            Key k;
            k.time = in.t[0];
            k.value = in.v[i];
            k.interpolation = Interpolation::Linear;
            k.tangentMode = TangentMode::Flat;
            out.curves[used[i]] = Curve{{k}};
        }
        report.keysAfter = 1;
        return out;
    }
    const detail::FitResult fit = detail::fitGreedy(in);
    if (fit.keys.size() == in.anchors.size()) return track;  // no key could go
    for (std::size_t i = 0; i < used.size(); ++i) {
        const auto& src = track.curves[used[i]]->keys;
        Curve curve;
        for (std::size_t s = 0; s < fit.keys.size(); ++s) {
            const std::size_t m = fit.keys[s];
            Key k;
            k.time = in.t[m];
            k.value = in.v[m * d + i];
            k.tangentMode = TangentMode::Broken;
            if (s > 0) {  // the end of the segment before: its in slope
                const std::size_t a = fit.keys[s - 1];
                if (fit.kept[s - 1]) {
                    const long seg = segmentFrom(src, in.t[a]);
                    k.inSlope = seg < 0 ? 0.0 : segmentSlope(src, static_cast<std::size_t>(seg), k.time);
                } else {
                    k.inSlope = o.mode == ReduceOptions::Mode::Cubic ? fit.endSlope[(s - 1) * d + i] : 0.0;
                }
            }
            if (s + 1 < fit.keys.size()) {
                if (fit.kept[s]) {  // the input's own interval, exactly
                    const long seg = segmentFrom(src, k.time);
                    k.interpolation = seg < 0 ? Interpolation::Constant : src[static_cast<std::size_t>(seg)].interpolation;
                    k.outSlope = seg < 0 ? 0.0 : segmentSlope(src, static_cast<std::size_t>(seg), k.time);
                } else if (o.mode == ReduceOptions::Mode::Cubic) {
                    k.interpolation = Interpolation::Cubic;
                    k.outSlope = fit.startSlope[s * d + i];
                } else {
                    k.interpolation = Interpolation::Linear;
                }
            } else {
                k.interpolation = Interpolation::Linear;
            }
            curve.keys.push_back(k);
        }
        out.curves[used[i]] = std::move(curve);
    }
    report.keysAfter = fit.keys.size();
    return out;
}

Track reduceQuats(const Track& track, const ReduceOptions& o, TrackReduction& report)
{
    const QuatCurve& src = *track.rotation;
    std::vector<double> keyTimes;
    for (const QuatKey& k : src.keys) keyTimes.push_back(k.time);
    FitInput in;
    std::vector<std::size_t> keyIndices;
    in.t = measuredTimes(keyTimes, keyIndices);
    report.keysBefore = keyIndices.size();
    report.keysAfter = report.keysBefore;
    if (keyIndices.size() < 3) return track;
    in.dim = 4;
    Quat previous;
    for (std::size_t m = 0; m < in.t.size(); ++m) {
        Quat q = evaluate(src, in.t[m]);
        if (m > 0 && dot(q, previous) < 0) q = -q;  // one hemisphere, so that the Hermite fit is continuous
        in.v.insert(in.v.end(), {q.x, q.y, q.z, q.w});
        previous = q;
    }
    in.slope = slopes(in.t, in.v, 4);
    in.anchors = keyIndices;
    in.model = o.mode == ReduceOptions::Mode::Cubic ? FitModel::NormalisedHermite : FitModel::Slerp;
    in.tolerance = report.tolerance * kAim;
    in.distance = quatAngle;
    if (src.interpolation == Interpolation::Constant) {  // steps: as in reduceCurves
        std::vector<std::size_t> keep{0};
        for (std::size_t a = 1; a < keyIndices.size(); ++a)
            if (a + 1 == keyIndices.size() || !(quatAngle(in.v.data() + 4 * keyIndices[a], in.v.data() + 4 * keyIndices[keep.back()]) <= in.tolerance))
                keep.push_back(a);
        if (keep.size() == keyIndices.size()) return track;
        Track out = track;
        QuatCurve steps;
        steps.interpolation = Interpolation::Constant;
        for (std::size_t a : keep) steps.keys.push_back(src.keys[a]);
        out.rotation = steps;
        report.keysAfter = keep.size();
        return out;
    }

    Track out = track;
    QuatCurve curve;
    curve.interpolation = o.mode == ReduceOptions::Mode::Cubic ? Interpolation::Cubic : Interpolation::Linear;
    auto keyAt = [&](std::size_t m) {
        QuatKey k;
        k.time = in.t[m];
        k.value = {in.v[4 * m], in.v[4 * m + 1], in.v[4 * m + 2], in.v[4 * m + 3]};
        return k;
    };
    bool constant = true;
    for (std::size_t m = 1; m < in.t.size() && constant; ++m) constant = quatAngle(in.v.data(), in.v.data() + 4 * m) <= in.tolerance;
    if (constant) {
        curve.interpolation = Interpolation::Linear;
        curve.keys.push_back(keyAt(0));
        out.rotation = curve;
        report.keysAfter = 1;
        return out;
    }
    detail::FitResult fit = detail::fitGreedy(in);
    auto keeps = [](const detail::FitResult& f) { return std::find(f.kept.begin(), f.kept.end(), 1) != f.kept.end(); };
    if (keeps(fit)) {
        // An interval no fit holds is only kept exactly in the input's own interpolation:
        // slerp reproduces a LINEAR input between its keys; anything else stays as it is.
        if (src.interpolation != Interpolation::Linear) return track;
        if (in.model != FitModel::Slerp) {
            in.model = FitModel::Slerp;
            curve.interpolation = Interpolation::Linear;
            fit = detail::fitGreedy(in);
        }
    }
    if (fit.keys.size() == in.anchors.size()) return track;  // no key could go
    const std::size_t segments = fit.keys.size() - 1;
    for (std::size_t s = 0; s < fit.keys.size(); ++s) {
        QuatKey k = keyAt(fit.keys[s]);
        if (curve.interpolation == Interpolation::Cubic) {
            // Each segment's own fitted end slopes (tangents broken at the keys); the
            // first key's in-tangent and the last's out-tangent, which nothing plays,
            // repeat the other side.
            auto slope = [](const std::vector<double>& v, std::size_t seg) { return Quat{v[4 * seg], v[4 * seg + 1], v[4 * seg + 2], v[4 * seg + 3]}; };
            k.outTangent = slope(fit.startSlope, std::min(s, segments - 1));
            k.inTangent = s > 0 ? slope(fit.endSlope, s - 1) : k.outTangent;
            if (s == segments) k.outTangent = k.inTangent;
        }
        curve.keys.push_back(k);
    }
    out.rotation = curve;
    report.keysAfter = fit.keys.size();
    return out;
}

// The largest deviation of `reduced` from `track`, measured at the same points as the fit.
double measuredError(const Track& track, const Track& reduced)
{
    std::vector<double> keyTimes;
    if (track.kind == TrackKind::QuatRotation) {
        for (const QuatKey& k : track.rotation->keys) keyTimes.push_back(k.time);
    } else {
        for (const auto& c : track.curves)
            for (const Key& k : c->keys) keyTimes.push_back(k.time);
    }
    std::vector<std::size_t> anchors;
    const std::vector<double> times = measuredTimes(keyTimes, anchors);
    double worst = 0;
    for (double t : times) {
        double e = 0;
        if (track.kind == TrackKind::QuatRotation || track.kind == TrackKind::EulerRotation) {
            e = rotationDistance(rotationAt(track, t, {}), rotationAt(reduced, t, {}));
        } else {
            double sum = 0;
            for (std::size_t c = 0; c < track.curves.size(); ++c) {
                const double x = evaluate(*track.curves[c], t) - evaluate(*reduced.curves[c], t);
                sum += x * x;
            }
            e = std::sqrt(sum);
        }
        worst = std::max(worst, e);
    }
    return worst;
}

}  // namespace

Track reduceTrack(const Track& track, const ReduceOptions& options, TrackReduction& report)
{
    report = {};
    report.track = track.id;
    report.tolerance = toleranceFor(track, options);
    Track out = track.kind == TrackKind::QuatRotation ? reduceQuats(track, options, report) : reduceCurves(track, options, report);
    report.changed = !(out == track);
    report.largestError = report.changed ? measuredError(track, out) : 0.0;
    return out;
}

Document reduceClipTracks(const Document& doc, ClipId clip, const std::vector<TrackId>& tracks,
                          const ReduceOptions& options, ReduceReport& report)
{
    report = {};
    const int ci = doc.clipIndexOf(clip);
    if (ci < 0) return doc;
    Document out = doc;
    Clip edited = *out.clips[static_cast<std::size_t>(ci)];
    for (auto& trackCow : edited.tracks) {
        if (!tracks.empty() && std::find(tracks.begin(), tracks.end(), trackCow->id) == tracks.end()) continue;
        TrackReduction r;
        Track reduced = reduceTrack(*trackCow, options, r);
        if (r.changed) trackCow = std::move(reduced);
        report.keysBefore += r.keysBefore;
        report.keysAfter += r.keysAfter;
        report.tracks.push_back(r);
    }
    out.clips[static_cast<std::size_t>(ci)] = std::move(edited);
    return out;
}

}  // namespace kinema
