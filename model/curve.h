#pragma once
// A scalar curve: keys sorted by strictly increasing time.
//
// Conventions (DESIGN.md, docs/MODEL.md):
// - A segment [t_k, t_k+1) is owned by the key at its start: keys[k].interpolation says
//   how it is interpolated. The last key's interpolation is unused.
// - Slopes are in value units per second. A cubic segment is the cubic Hermite of glTF
//   CUBICSPLINE with out-tangent b_k = keys[k].outSlope and in-tangent a_k+1 =
//   keys[k+1].inSlope (glTF 2.0 Appendix C scales both by t_d = t_k+1 - t_k).
// - Before the first key and from the last key on, the curve holds the end value.
#include <cstddef>
#include <vector>

namespace kinema {

enum class Interpolation : unsigned char { Constant, Linear, Cubic };

// How a key's slopes are chosen (model/tangents.h has the rules). Auto, AutoClamped,
// Flat and Linear derive both slopes from the neighbouring keys, so they follow when a
// neighbour moves; Free keeps in == out as set; Broken keeps in and out independent.
enum class TangentMode : unsigned char { Auto, AutoClamped, Flat, Linear, Free, Broken };

struct Key {
    double time = 0;
    double value = 0;
    double inSlope = 0;
    double outSlope = 0;
    Interpolation interpolation = Interpolation::Cubic;
    TangentMode tangentMode = TangentMode::AutoClamped;
    bool operator==(const Key&) const = default;
};

struct Curve {
    std::vector<Key> keys;
    bool operator==(const Curve&) const = default;
};

// Index k of the segment that holds t: keys[k].time <= t < keys[k+1].time. Requires at
// least two keys and keys[0].time <= t < keys.back().time.
std::size_t segmentAt(const std::vector<Key>& keys, double t);

// The curve's value at t. An empty curve evaluates to `fallback`.
double evaluate(const Curve& curve, double t, double fallback = 0.0);

// The curve's slope d/dt at t (per second): the Hermite derivative on a cubic segment,
// the secant on a linear one, 0 on a constant segment and outside the keys.
double slopeAt(const Curve& curve, double t);

// d/dt of segment k (keys[k] to keys[k+1]) at t, also at its ends: at t = keys[k+1].time
// a cubic segment gives keys[k+1].inSlope, its left-hand slope there.
double segmentSlope(const std::vector<Key>& keys, std::size_t k, double t);

// Cubic Hermite with glTF's parameterisation: s in [0, 1], td the segment duration and
// the slopes per second. Same operation order as three.js GLTFCubicSplineInterpolant.
inline double hermite(double v0, double outSlope0, double v1, double inSlope1, double td, double s)
{
    const double ss = s * s, sss = ss * s;
    const double h2 = -2 * sss + 3 * ss;
    const double h3 = sss - ss;
    const double h0 = 1 - h2;
    const double h1 = h3 - ss + s;
    return h0 * v0 + h1 * (outSlope0 * td) + h2 * v1 + h3 * (inSlope1 * td);
}

}  // namespace kinema
