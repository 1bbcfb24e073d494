#include "model/tangents.h"

#include <algorithm>
#include <cmath>

namespace kinema {

bool derivesSlopes(TangentMode mode)
{
    return mode != TangentMode::Free && mode != TangentMode::Broken;
}

namespace {

double secant(const Key& a, const Key& b) { return (b.value - a.value) / (b.time - a.time); }

void deriveSlopes(std::vector<Key>& keys, std::size_t k)
{
    Key& key = keys[k];
    const std::size_t n = keys.size();
    if (n < 2 || key.tangentMode == TangentMode::Flat) {
        key.inSlope = key.outSlope = 0;
        return;
    }
    const bool hasPrev = k > 0, hasNext = k + 1 < n;
    const double left = hasPrev ? secant(keys[k - 1], key) : secant(key, keys[k + 1]);
    const double right = hasNext ? secant(key, keys[k + 1]) : left;
    switch (key.tangentMode) {
    case TangentMode::Auto:
        key.inSlope = key.outSlope = 0.5 * (left + right);
        return;
    case TangentMode::Linear:
        key.inSlope = left;
        key.outSlope = right;
        return;
    case TangentMode::AutoClamped: {
        if (!hasPrev || !hasNext || left * right <= 0) {  // an end, or a local extremum
            key.inSlope = key.outSlope = 0;
            return;
        }
        double m = 0.5 * (left + right);
        // A 1/3 handle of slope m moves the value by m*dt/3: keep it within each neighbour.
        const double limit = 3 * std::min(std::abs(left), std::abs(right));
        if (std::abs(m) > limit) m = std::copysign(limit, m);
        key.inSlope = key.outSlope = m;
        return;
    }
    case TangentMode::Flat:
    case TangentMode::Free:
    case TangentMode::Broken: return;
    }
}

}  // namespace

void updateTangents(Curve& curve, std::size_t first, std::size_t last)
{
    auto& keys = curve.keys;
    if (keys.empty()) return;
    last = std::min(last, keys.size() - 1);
    for (std::size_t k = first; k <= last; ++k)
        if (derivesSlopes(keys[k].tangentMode)) deriveSlopes(keys, k);
}

void updateTangents(Curve& curve)
{
    if (!curve.keys.empty()) updateTangents(curve, 0, curve.keys.size() - 1);
}

}  // namespace kinema
