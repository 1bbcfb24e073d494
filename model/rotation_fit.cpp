#include "model/rotation_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

namespace kinema {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRampSeconds = 1e-3;  // how long a step among cubic segments ramps

Quat axisQuat(int axis, double angle)
{
    Quat q{0, 0, 0, std::cos(angle / 2)};
    (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = std::sin(angle / 2);
    return q;
}

Quat axisQuatDerivative(int axis, double angle)
{
    Quat q{0, 0, 0, -std::sin(angle / 2) / 2};
    (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = std::cos(angle / 2) / 2;
    return q;
}

std::array<int, 3> axesOf(EulerOrder order)
{
    const std::string_view s = toString(order);
    return {s[0] - 'X', s[1] - 'X', s[2] - 'X'};
}
}  // namespace

Probe probe(const Curve& curve, double t, double rest)
{
    const auto& keys = curve.keys;
    Probe p;
    if (keys.empty()) {
        p.value = p.leftValue = rest;
        return p;
    }
    p.value = evaluate(curve, t);
    p.leftValue = p.value;
    const std::size_t n = keys.size();
    if (n < 2) return p;
    if (t >= keys.front().time && t < keys.back().time) p.right = segmentSlope(keys, segmentAt(keys, t), t);
    if (t > keys.front().time && t <= keys.back().time) {
        // The segment that ends at or contains t from the left.
        auto it = std::lower_bound(keys.begin(), keys.end(), t, [](const Key& k, double time) { return k.time < time; });
        const std::size_t k = static_cast<std::size_t>(it - keys.begin()) - 1;
        p.left = segmentSlope(keys, k, t);
        if (keys[k].interpolation == Interpolation::Constant) p.leftValue = keys[k].value;
    }
    return p;
}

std::vector<double> mergedKeyTimes(const Track& track)
{
    // A sorted vector, not a std::set: export calls this for every track and the set's
    // inserts were a large share of its time (docs/PERFORMANCE.md).
    std::vector<double> times;
    for (const auto& c : track.curves)
        for (const Key& k : c->keys) times.push_back(k.time);
    for (const QuatKey& k : track.rotation->keys) times.push_back(k.time);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
}

bool allSegments(const Track& track, Interpolation interpolation)
{
    for (const auto& c : track.curves)
        for (std::size_t k = 0; k + 1 < c->keys.size(); ++k)
            if (c->keys[k].interpolation != interpolation) return false;
    return true;
}

Timeline withRamps(const Track& track, const std::vector<double>& rest, std::vector<double> times, std::vector<std::string>& notes)
{
    Timeline tl;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const double t = times[i];
        bool steps = false;
        for (std::size_t c = 0; c < track.curves.size(); ++c) {
            const Probe p = probe(*track.curves[c], t, rest[c]);
            if (p.leftValue != p.value) steps = true;
        }
        if (steps && i > 0) {
            const double previous = tl.times.back();
            // A float32 time, as a file stores it, so that the ramp's first key (the curve's
            // value and slopes there) sits where the curve has them.
            const double start = static_cast<double>(static_cast<float>(t - std::min(kRampSeconds, (t - previous) / 4)));
            if (start > previous && start < t) {
                tl.times.push_back(start);
                tl.rampEnd.push_back(0);
                notes.push_back("a step at " + std::to_string(t) + " s cannot be written exactly; it ramps over the " +
                                std::to_string(t - start) + " s before it");
            }
            tl.times.push_back(t);
            tl.rampEnd.push_back(1);
            continue;
        }
        tl.times.push_back(t);
        tl.rampEnd.push_back(0);
    }
    return tl;
}

Quat eulerQuatDerivative(const glm::dvec3& e, const glm::dvec3& de, EulerOrder order)
{
    const auto ax = axesOf(order);
    Quat q[3], d[3];
    for (std::size_t i = 0; i < 3; ++i) {
        const int a = ax[i];
        q[i] = axisQuat(a, e[a]);
        d[i] = axisQuatDerivative(a, e[a]) * de[a];
    }
    return multiply(multiply(d[0], q[1]), q[2]) + multiply(multiply(q[0], d[1]), q[2]) + multiply(multiply(q[0], q[1]), d[2]);
}

Quat hermiteQuat(const Quat& a, const Quat& outA, const Quat& b, const Quat& inB, double td, double s)
{
    return normalize(Quat{hermite(a.x, outA.x, b.x, inB.x, td, s), hermite(a.y, outA.y, b.y, inB.y, td, s),
                          hermite(a.z, outA.z, b.z, inB.z, td, s), hermite(a.w, outA.w, b.w, inB.w, td, s)});
}

int hemisphere(std::vector<RotKey>& keys)
{
    int flips = 0;
    for (std::size_t i = 1; i < keys.size(); ++i)
        if (dot(keys[i - 1].q, keys[i].q) < 0) {
            keys[i].q = -keys[i].q;
            keys[i].in = -keys[i].in;
            keys[i].out = -keys[i].out;
            ++flips;
        }
    return flips;
}

std::vector<RotKey> densify(std::vector<RotKey> keys, const std::function<Quat(double)>& exact, double maxStep,
                            const std::vector<char>& breakBefore, int& added)
{
    std::vector<RotKey> out;
    std::function<void(const RotKey&, const RotKey&, int)> split = [&](const RotKey& a, const RotKey& b, int depth) {
        if (depth < 24 && angleBetween(a.q, b.q) > maxStep) {
            const double m = (a.t + b.t) / 2;
            if (m > a.t && m < b.t) {
                RotKey mid{m, exact(m), {}, {}};
                if (dot(mid.q, a.q) < 0) mid.q = -mid.q;
                ++added;
                split(a, mid, depth + 1);
                out.push_back(mid);
                split(mid, b, depth + 1);
                return;
            }
        }
    };
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (i > 0 && !(i < breakBefore.size() && breakBefore[i])) split(out.back(), keys[i], 0);
        out.push_back(keys[i]);
    }
    return out;
}

std::vector<RotKey> refineCubic(const std::vector<RotKey>& keys, const std::function<RotKey(double)>& key,
                                const std::function<Quat(double)>& exact, double tolerance, double maxStep,
                                const std::vector<char>& breakBefore, int& added)
{
    std::vector<RotKey> refined;
    std::function<void(const RotKey&, const RotKey&, int)> refine = [&](const RotKey& a, const RotKey& b, int depth) {
        const double td = b.t - a.t;
        double worst = 0;
        Quat bq = b.q, bin = b.in;
        if (dot(a.q, bq) < 0) {
            bq = -bq;
            bin = -bin;
        }
        for (int s = 1; s < 32; ++s) {
            const double t = a.t + td * s / 32;
            worst = std::max(worst, angleBetween(exact(t), hermiteQuat(a.q, a.out, bq, bin, td, s / 32.0)));
        }
        // Half the tolerance here leaves room for float32 rounding and for samples between these.
        if (depth < 24 && (worst > tolerance / 2 || angleBetween(a.q, b.q) > maxStep)) {
            const double m = (a.t + b.t) / 2;
            if (m > a.t && m < b.t) {
                RotKey mid = key(m);
                ++added;
                refine(a, mid, depth + 1);
                refined.push_back(mid);
                refine(mid, b, depth + 1);
            }
        }
    };
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (i > 0 && !(i < breakBefore.size() && breakBefore[i])) refine(refined.back(), keys[i], 0);
        refined.push_back(keys[i]);
    }
    return refined;
}

EulerFit fitEulerCubic(const Track& track, const std::vector<double>& rest, double toleranceDegrees, double maxStep)
{
    EulerFit fit;
    const std::vector<double> times = mergedKeyTimes(track);
    if (times.empty()) return fit;
    auto angles = [&](double t) {
        return glm::dvec3(probe(*track.curves[0], t, rest[0]).value, probe(*track.curves[1], t, rest[1]).value,
                          probe(*track.curves[2], t, rest[2]).value);
    };
    auto exact = [&](double t) { return quatFromEuler(angles(t), track.order); };
    const Timeline tl = withRamps(track, rest, times, fit.notes);
    auto key = [&](double t) {
        glm::dvec3 e, left, right;
        for (int c = 0; c < 3; ++c) {
            const Probe p = probe(*track.curves[static_cast<std::size_t>(c)], t, rest[static_cast<std::size_t>(c)]);
            e[c] = p.value;
            left[c] = p.left;
            right[c] = p.right;
        }
        return RotKey{t, quatFromEuler(e, track.order), eulerQuatDerivative(e, left, track.order),
                      eulerQuatDerivative(e, right, track.order)};
    };
    std::vector<RotKey> keys;
    for (double t : tl.times) keys.push_back(key(t));
    // A ramp is a straight chord between its two keys (same hemisphere first).
    for (std::size_t i = 1; i < keys.size(); ++i) {
        if (!tl.rampEnd[i]) continue;
        if (dot(keys[i - 1].q, keys[i].q) < 0) {
            keys[i].q = -keys[i].q;
            keys[i].in = -keys[i].in;
            keys[i].out = -keys[i].out;
        }
        const double td = keys[i].t - keys[i - 1].t;
        const Quat chord = (keys[i].q + -keys[i - 1].q) * (1 / td);
        keys[i - 1].out = chord;
        keys[i].in = chord;
    }
    int added = 0;
    fit.keys = refineCubic(keys, key, exact, toleranceDegrees * kPi / 180, maxStep, tl.rampEnd, added);
    if (added)
        fit.notes.push_back(std::to_string(added) + " keys added so the quaternion curve follows the Euler motion within " +
                            std::to_string(toleranceDegrees) + " degrees");
    hemisphere(fit.keys);
    // Which of the refined keys end a ramp: the timeline's ramp ends, by time.
    fit.rampEnd.assign(fit.keys.size(), 0);
    std::size_t j = 0;
    for (std::size_t i = 0; i < fit.keys.size(); ++i) {
        while (j < tl.times.size() && tl.times[j] < fit.keys[i].t) ++j;
        if (j < tl.times.size() && tl.times[j] == fit.keys[i].t) fit.rampEnd[i] = tl.rampEnd[j];
    }
    return fit;
}

double preciseAngle(const Quat& a, const Quat& b)
{
    const Quat na = normalize(a), nb = normalize(b);
    const Quat d = dot(na, nb) < 0 ? na + nb : na + -nb;
    return 4 * std::asin(std::min(1.0, norm(d) / 2));
}

}  // namespace kinema
