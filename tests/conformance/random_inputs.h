#pragma once
// Reproducible random inputs for the conformance tests. The distributions are written out
// here (not std::uniform_real_distribution, whose algorithm is up to the standard library)
// so a seed gives the same inputs with every compiler.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "model/quat.h"

namespace kinema::conformance {

using Rng = std::mt19937_64;

// Uniform in [0, 1) with 53 random bits.
inline double uniform01(Rng& rng)
{
    return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}
inline double uniform(Rng& rng, double lo, double hi)
{
    return lo + (hi - lo) * uniform01(rng);
}
inline bool coin(Rng& rng)
{
    return (rng() >> 63) != 0;
}

// log10-uniform in [10^lo, 10^hi): spreads samples over many orders of magnitude.
inline double logUniform(Rng& rng, double lo, double hi)
{
    return std::pow(10.0, uniform(rng, lo, hi));
}

// Standard normal (Box-Muller).
inline double normal(Rng& rng)
{
    const double u = 1.0 - uniform01(rng);  // (0, 1]
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2 * std::numbers::pi * uniform01(rng));
}

// Uniformly distributed rotation (normalised 4-D Gaussian), either sign of w.
inline Quat randomUnitQuat(Rng& rng)
{
    const Quat q{normal(rng), normal(rng), normal(rng), normal(rng)};
    return normalize(q);
}

// Rotation by `angle` radians about a uniformly random axis.
inline Quat randomRotationBy(Rng& rng, double angle)
{
    double x = normal(rng), y = normal(rng), z = normal(rng);
    const double n = std::sqrt(x * x + y * y + z * z);
    const double s = std::sin(angle / 2) / n;
    return {x * s, y * s, z * s, std::cos(angle / 2)};
}

// three.js keeps keyframe data as float32 (KeyframeTrack's Float32Array), so inputs meant
// for keyframes are rounded here and both sides see the same numbers.
inline double f32(double v)
{
    return static_cast<double>(static_cast<float>(v));
}
inline Quat f32(const Quat& q)
{
    return {f32(q.x), f32(q.y), f32(q.z), f32(q.w)};
}

}  // namespace kinema::conformance
