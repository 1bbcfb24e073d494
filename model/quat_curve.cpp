#include "model/quat_curve.h"

#include <algorithm>

#include "model/rotation.h"

namespace kinema {

namespace {
std::size_t quatSegmentAt(const std::vector<QuatKey>& keys, double t)
{
    auto next = std::upper_bound(keys.begin() + 1, keys.end() - 1, t,
                                 [](double time, const QuatKey& key) { return time < key.time; });
    return static_cast<std::size_t>(next - keys.begin()) - 1;
}
}  // namespace

Quat evaluate(const QuatCurve& curve, double t, const Quat& fallback)
{
    const auto& keys = curve.keys;
    if (keys.empty()) return fallback;
    if (!(t >= keys.front().time)) return keys.front().value;  // before the first key, or NaN
    if (t >= keys.back().time) return keys.back().value;
    const std::size_t k = quatSegmentAt(keys, t);
    const QuatKey& a = keys[k];
    const QuatKey& b = keys[k + 1];
    const double td = b.time - a.time;
    const double s = (t - a.time) / td;
    switch (curve.interpolation) {
    case Interpolation::Constant: return a.value;
    case Interpolation::Linear: return slerpFlat(a.value, b.value, s);
    case Interpolation::Cubic: {
        // GLTFCubicSplineQuaternionInterpolant: Hermite per component, then normalise.
        const Quat q{hermite(a.value.x, a.outTangent.x, b.value.x, b.inTangent.x, td, s),
                     hermite(a.value.y, a.outTangent.y, b.value.y, b.inTangent.y, td, s),
                     hermite(a.value.z, a.outTangent.z, b.value.z, b.inTangent.z, td, s),
                     hermite(a.value.w, a.outTangent.w, b.value.w, b.inTangent.w, td, s)};
        return normalize(q);
    }
    }
    return a.value;
}

}  // namespace kinema
