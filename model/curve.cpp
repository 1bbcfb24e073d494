#include "model/curve.h"

#include <algorithm>

namespace kinema {

std::size_t segmentAt(const std::vector<Key>& keys, double t)
{
    // First key strictly after t, then the one before it: at t == t_k this picks segment k
    // with s = 0, as three.js's Interpolant does.
    auto next = std::upper_bound(keys.begin() + 1, keys.end() - 1, t,
                                 [](double time, const Key& key) { return time < key.time; });
    return static_cast<std::size_t>(next - keys.begin()) - 1;
}

double evaluate(const Curve& curve, double t, double fallback)
{
    const auto& keys = curve.keys;
    if (keys.empty()) return fallback;
    if (!(t >= keys.front().time)) return keys.front().value;  // before the first key, or NaN
    if (t >= keys.back().time) return keys.back().value;
    const std::size_t k = segmentAt(keys, t);
    const Key& a = keys[k];
    const Key& b = keys[k + 1];
    switch (a.interpolation) {
    case Interpolation::Constant: return a.value;
    case Interpolation::Linear: {
        const double s = (t - a.time) / (b.time - a.time);
        return a.value * (1 - s) + b.value * s;  // LinearInterpolant's operation order
    }
    case Interpolation::Cubic: {
        const double td = b.time - a.time;
        return hermite(a.value, a.outSlope, b.value, b.inSlope, td, (t - a.time) / td);
    }
    }
    return a.value;
}

double segmentSlope(const std::vector<Key>& keys, std::size_t k, double t)
{
    const Key& a = keys[k];
    const Key& b = keys[k + 1];
    const double td = b.time - a.time;
    switch (a.interpolation) {
    case Interpolation::Constant: return 0;
    case Interpolation::Linear: return (b.value - a.value) / td;
    case Interpolation::Cubic: {
        const double s = (t - a.time) / td;
        const double d0 = 6 * s * s - 6 * s, d1 = 3 * s * s - 4 * s + 1, d3 = 3 * s * s - 2 * s;
        return (d0 * a.value + d1 * td * a.outSlope - d0 * b.value + d3 * td * b.inSlope) / td;
    }
    }
    return 0;
}

double slopeAt(const Curve& curve, double t)
{
    const auto& keys = curve.keys;
    if (keys.size() < 2 || t < keys.front().time || t >= keys.back().time) return 0;
    return segmentSlope(keys, segmentAt(keys, t), t);
}

}  // namespace kinema
