#pragma once
// The mixer's slerp: three.js r187's Quaternion.slerpFlat (model/rotation.h), branch for
// branch, with its acos and sines computed here instead of by libm. The blend graph does
// two or three of them per node per frame (a crossfade's accumulate, an additive layer's
// slerp(I, q, w), the rest-pose fill), and libm's acos and three sines were two thirds of
// a blend's instructions (docs/PERFORMANCE.md, "Blend mixing, third pass").
//
// On the slerp branch (dot c in [0, 0.9995), 0 < t < 1), with theta = acos(c):
//   sin(theta/2) = sqrt((1 - c)/2) = sh, cos(theta/2) = sqrt((1 + c)/2) = ch (exact
//   half-angle identities; 1 - c is exact for c >= 1/2), tan(theta/4) = sh / (1 + ch), so
//   g = theta/4 = atan(tan(theta/4)) with its argument in [0, tan(pi/8)], a short
//   polynomial;
//   centred on the middle, y = (t - 1/2) theta, |y| <= pi/4:
//   sin(t theta) / sin(theta)     = cos y / (2 ch) + sin y / (2 sh),
//   sin((1-t) theta) / sin(theta) = cos y / (2 ch) - sin y / (2 sh).
// Within 1e-15 of slerpFlat with libm (tests/graph/mix_slerp_test.cpp sweeps the angle
// and t; tests/conformance/slerp_test.cpp compares with three.js at 1e-12). t outside
// (0, 1), which the mixer never asks, goes to slerpFlat itself.
#include <cmath>

#include "model/quat.h"
#include "model/rotation.h"

namespace kinema {

namespace detail {

// Two doubles in one SSE register (GCC's vector extension).
typedef double MixDouble2 __attribute__((vector_size(16)));

inline MixDouble2 sqrt2(MixDouble2 v)
{
#if defined(__SSE2__)
    return __builtin_ia32_sqrtpd(v);  // one instruction; std::sqrt would check for errno twice
#else
    return MixDouble2{std::sqrt(v[0]), std::sqrt(v[1])};
#endif
}

// atan(v) for 0 <= v <= tan(pi/8) as v + v^3 R(v^2): R is the degree-10 Chebyshev
// interpolant of (atan(sqrt z) - sqrt z) / z^(3/2) on z in [0, 1.0001 tan^2(pi/8)],
// fitted in 50-digit arithmetic (mpmath); relative error below 1e-17 before rounding.
inline double atanSmall(double v)
{
    const double z = v * v;
    double r = -0.019175404711104935;
    r = r * z + 0.03923044778479309;
    r = r * z - 0.050854078345894844;
    r = r * z + 0.05858140904866328;
    r = r * z - 0.06664510525508936;
    r = r * z + 0.07692183125376892;
    r = r * z - 0.0909090457530649;
    r = r * z + 0.11111111015187018;
    r = r * z - 0.14285714284665682;
    r = r * z + 0.19999999999995516;
    r = r * z - 0.3333333333333333;
    return v + v * z * r;
}

// (sin y, cos y) for |y| <= pi/4 by their Taylor series to y^17 and y^16 (remainders
// below 1e-19 and 3e-18), both in one Horner pass over y^2.
inline MixDouble2 sinCosQuarter(double y)
{
    const double z = y * y;
    const MixDouble2 zz = {z, z};
    MixDouble2 r = {1.0 / 355687428096000, 1.0 / 20922789888000};
    r = r * zz - MixDouble2{1.0 / 1307674368000, 1.0 / 87178291200};
    r = r * zz + MixDouble2{1.0 / 6227020800, 1.0 / 479001600};
    r = r * zz - MixDouble2{1.0 / 39916800, 1.0 / 3628800};
    r = r * zz + MixDouble2{1.0 / 362880, 1.0 / 40320};
    r = r * zz - MixDouble2{1.0 / 5040, 1.0 / 720};
    r = r * zz + MixDouble2{1.0 / 120, 1.0 / 24};
    r = r * zz - MixDouble2{1.0 / 6, 1.0 / 2};
    r = r * zz + MixDouble2{1.0, 1.0};
    return r * MixDouble2{y, 1.0};
}

}  // namespace detail

inline Quat mixSlerp(const Quat& a, const Quat& b, double t)
{
    if (a == b) return a;
    Quat q1 = b;
    double c = dot(a, q1);
    if (c < 0) {
        q1 = -q1;
        c = -c;
    }
    if (t == 1 || t == 0) {
        // slerpFlat's ends (model/rotation.cpp): the end itself, normalised on the lerp branch.
        const Quat& end = t == 1 ? q1 : a;
        if (c < 0.9995) return end;
        const double f = 1 / std::sqrt(end.x * end.x + end.y * end.y + end.z * end.z + end.w * end.w);
        return {end.x * f, end.y * f, end.z * f, end.w * f};
    }
    if (c < 0.9995) {
        if (!(t > 0 && t < 1)) return slerpFlat(a, b, t);
        using detail::MixDouble2;
        const MixDouble2 half = detail::sqrt2(MixDouble2{(1 - c) * 0.5, (1 + c) * 0.5});  // sin, cos of theta / 2
        const double sh = half[0], ch = half[1];
        const double g = detail::atanSmall(sh / (1 + ch));  // theta / 4
        const MixDouble2 sc = detail::sinCosQuarter((t - 0.5) * (4 * g));
        const MixDouble2 k = sc / (half + half);  // sin y / 2 sh, cos y / 2 ch
        const double s = k[1] - k[0];
        const double u = k[1] + k[0];
        return {a.x * s + q1.x * u, a.y * s + q1.y * u, a.z * s + q1.z * u, a.w * s + q1.w * u};
    }
    const double s = 1 - t;
    Quat r{a.x * s + q1.x * t, a.y * s + q1.y * t, a.z * s + q1.z * t, a.w * s + q1.w * t};
    const double f = 1 / std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w);
    return {r.x * f, r.y * f, r.z * f, r.w * f};
}

}  // namespace kinema
