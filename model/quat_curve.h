#pragma once
// A quaternion rotation curve: unit-quaternion keys with shared times and 4-vector
// tangents (per second, like Curve slopes), one interpolation for the whole curve as in a
// glTF sampler. Evaluation matches three.js r187 playing a glTF file:
// - Constant (STEP): the key at the segment's start;
// - Linear: Quaternion.slerpFlat (shortest path);
// - Cubic (CUBICSPLINE): componentwise Hermite, then normalised (no sign handling);
// - before t_0, and from t_n on: the stored key, not renormalised; exactly at t_0 the first
//   segment with s = 0 (so Cubic gives normalize(v_0)), as three.js's Interpolant does.
#include <vector>

#include "model/curve.h"
#include "model/quat.h"

namespace kinema {

struct QuatKey {
    double time = 0;
    Quat value;
    Quat inTangent{0, 0, 0, 0};
    Quat outTangent{0, 0, 0, 0};
    bool operator==(const QuatKey&) const = default;
};

struct QuatCurve {
    Interpolation interpolation = Interpolation::Linear;
    std::vector<QuatKey> keys;
    bool operator==(const QuatCurve&) const = default;
};

// An empty curve evaluates to `fallback`.
Quat evaluate(const QuatCurve& curve, double t, const Quat& fallback = {});

}  // namespace kinema
