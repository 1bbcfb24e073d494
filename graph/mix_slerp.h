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
#include <cstddef>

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

// Both lanes of a constant, as one 16-byte operand (a scalar would be loaded and
// broadcast at each use).
inline constexpr MixDouble2 k2(double c) { return MixDouble2{c, c}; }

// Each function below works on two independent values side by side (two nodes' slerps,
// or one slerp in both lanes), so a pair costs the instructions of one.

// The polynomials' coefficients, both lanes alike, lowest power first (defined and
// derived in graph/mix_slerp.cpp). Out of line on purpose: GCC builds an inline uniform
// vector constant from a scalar load and a broadcast, two instructions per use; these
// are read as one 16-byte operand.
extern const MixDouble2 kAtanEven[6], kAtanOdd[5], kSinSeries[7], kCosSeries[8];

// A constant in every lane of V: for two lanes the 16-byte constant itself, for wider
// vectors (graph/mix_batch.cpp) its value broadcast.
template <class V>
[[gnu::always_inline]] inline V lanes(const MixDouble2& k)
{
    if constexpr (sizeof(V) == sizeof(MixDouble2)) return k;
    else return V{} + k[0];
}

// The kernels below are written once for any vector of doubles V (two lanes here, four
// and eight in graph/mix_batch.cpp's AVX and AVX-512 loops), with the same operations in
// the same order in each lane, so every width gives the same bits. Always inlined: a
// wider V is only ever used inside a function compiled for it.
//
// The polynomials are evaluated in Estrin's form (pairs a_k + a_k+1 x, then pairs of
// those with x^2, then with x^4) rather than Horner's: the same number of operations
// within one or two, but chains of dependent operations a third as long. The batched
// slerps were bound by those chains, which the processor can overlap only so far
// (docs/PERFORMANCE.md, "Blend mixing, sixth pass").

// a[K] + a[K+1] x, or a[K] alone when it is the last.
template <std::size_t K, std::size_t N, class V>
[[gnu::always_inline]] inline V estrinPair(const MixDouble2 (&a)[N], V x)
{
    if constexpr (K + 1 < N) return lanes<V>(a[K]) + lanes<V>(a[K + 1]) * x;
    else return lanes<V>(a[K]);
}

// a[0] + a[1] x + ... + a[N-1] x^(N-1), N = 5 .. 8, in Estrin's form from x, x^2 and x^4.
template <std::size_t N, class V>
[[gnu::always_inline]] inline V estrin(const MixDouble2 (&a)[N], V x, V x2, V x4)
{
    static_assert(N >= 5 && N <= 8);
    const V low = estrinPair<0>(a, x) + estrinPair<2>(a, x) * x2;
    if constexpr (N > 6) return low + (estrinPair<4>(a, x) + estrinPair<6>(a, x) * x2) * x4;
    else return low + estrinPair<4>(a, x) * x4;
}

// atan(v) for 0 <= v <= tan(pi/8) as v + v^3 R(v^2), R(z) = E(z^2) + z O(z^2): the even
// and odd powers are two independent polynomials in w = z^2.
template <class V>
[[gnu::always_inline]] inline V atanSmall(V v)
{
    const V z = v * v, w = z * z, w2 = w * w, w4 = w2 * w2;
    const V e = estrin(kAtanEven, w, w2, w4);
    const V o = estrin(kAtanOdd, w, w2, w4);
    return v + v * z * (e + z * o);
}

// sin y and cos y for |y| <= pi/4: y S(y^2) and C(y^2), S and C polynomials of degree 6
// and 7.
template <class V>
struct SinCosOf {
    V sin, cos;
};
template <class V>
[[gnu::always_inline]] inline SinCosOf<V> sinCosQuarter(V y)
{
    const V z = y * y, z2 = z * z, z4 = z2 * z2;
    return {estrin(kSinSeries, z, z2, z4) * y, estrin(kCosSeries, z, z2, z4)};
}

// slerpFlat's weights sin((1-t) theta) / sin(theta) and sin(t theta) / sin(theta) for
// theta = acos(c), 0 <= c < 0.9995 and 0 < t < 1 (the derivation is at the top), in each
// lane, from sh = sin(theta/2) = sqrt((1 - c)/2) and ch = cos(theta/2) = sqrt((1 + c)/2),
// which the caller takes with its own width's square root. The reciprocals are taken
// early, off the polynomials' critical path.
template <class V>
struct WeightsOf {
    V s, t;
};
template <class V>
[[gnu::always_inline]] inline WeightsOf<V> slerpWeightsOfHalves(V sh, V ch, V t)
{
    const V one = lanes<V>(k2(1)), half = lanes<V>(k2(0.5));
    const V g = atanSmall(sh / (one + ch));  // theta / 4
    const V rs = half / sh, rc = half / ch;
    const SinCosOf<V> y = sinCosQuarter((t - half) * (lanes<V>(k2(4)) * g));
    const V ks = y.sin * rs, kc = y.cos * rc;  // sin y / 2 sh, cos y / 2 ch
    return {kc - ks, kc + ks};
}

// The squares of the half angle's sine and cosine in each lane: (1 -+ c) * 0.5.
template <class V>
[[gnu::always_inline]] inline V halfAngleSineSquared(V c)
{
    return (lanes<V>(k2(1)) - c) * lanes<V>(k2(0.5));
}
template <class V>
[[gnu::always_inline]] inline V halfAngleCosineSquared(V c)
{
    return (lanes<V>(k2(1)) + c) * lanes<V>(k2(0.5));
}

using SlerpWeights2 = WeightsOf<MixDouble2>;
inline SlerpWeights2 slerpWeights(MixDouble2 c, MixDouble2 t)
{
    return slerpWeightsOfHalves(sqrt2(halfAngleSineSquared(c)), sqrt2(halfAngleCosineSquared(c)), t);
}

struct SlerpWeights {
    double s, t;
};
inline SlerpWeights slerpWeights(double c, double t)
{
    const SlerpWeights2 k = slerpWeights(MixDouble2{c, c}, MixDouble2{t, t});
    return {k.s[0], k.t[0]};
}

inline Quat normalised(const Quat& q)
{
    const double f = 1 / std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    return {q.x * f, q.y * f, q.z * f, q.w * f};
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
        return c < 0.9995 ? end : detail::normalised(end);
    }
    if (c < 0.9995) {
        if (!(t > 0 && t < 1)) return slerpFlat(a, b, t);
        const auto [s, u] = detail::slerpWeights(c, t);
        return {a.x * s + q1.x * u, a.y * s + q1.y * u, a.z * s + q1.z * u, a.w * s + q1.w * u};
    }
    const double s = 1 - t;
    return detail::normalised({a.x * s + q1.x * t, a.y * s + q1.y * t, a.z * s + q1.z * t, a.w * s + q1.w * t});
}

// mixSlerp(a, b, 1), as an additive layer applies its sum: base * add (PropertyMixer
// _slerpAdditive at t = 1): b on the shortest path, normalised on the lerp branch.
inline Quat mixSlerpToEnd(const Quat& a, const Quat& b)
{
    if (a == b) return a;
    const double c = dot(a, b);
    const Quat q1 = c < 0 ? -b : b;
    return (c < 0 ? -c : c) < 0.9995 ? q1 : detail::normalised(q1);
}

// mixSlerp(identity, q, t), an additive layer's first contribution slerp(I, I * q, w),
// with the identity's zero products left out: equal to it but for the sign of a zero.
inline Quat mixSlerpFromIdentity(const Quat& q, double t)
{
    if (q == Quat{} || t == 0) return {};
    Quat q1 = q;
    double c = q.w;  // dot(I, q)
    if (c < 0) {
        q1 = -q1;
        c = -c;
    }
    if (t == 1) return c < 0.9995 ? q1 : detail::normalised(q1);
    if (c < 0.9995) {
        if (!(t > 0 && t < 1)) return slerpFlat(Quat{}, q, t);
        const auto [s, u] = detail::slerpWeights(c, t);
        return {q1.x * u, q1.y * u, q1.z * u, s + q1.w * u};
    }
    const double s = 1 - t;
    return detail::normalised({q1.x * t, q1.y * t, q1.z * t, s + q1.w * t});
}

// Two independent slerps, a0 -> b0 at t0 into r0 and a1 -> b1 at t1 into r1: equal to
// two mixSlerp calls to the bit (the lanes do the scalar path's operations). When both
// are on the slerp branch, one SlerpWeights2 serves both.
inline void mixSlerp2(const Quat& a0, const Quat& b0, double t0, const Quat& a1, const Quat& b1, double t1, Quat& r0,
                      Quat& r1)
{
    const double c0 = dot(a0, b0), c1 = dot(a1, b1);
    const double d0 = c0 < 0 ? -c0 : c0, d1 = c1 < 0 ? -c1 : c1;
    if (!(d0 < 0.9995 && d1 < 0.9995 && t0 > 0 && t0 < 1 && t1 > 0 && t1 < 1) || a0 == b0 || a1 == b1) {
        r0 = mixSlerp(a0, b0, t0);
        r1 = mixSlerp(a1, b1, t1);
        return;
    }
    const Quat q0 = c0 < 0 ? -b0 : b0, q1 = c1 < 0 ? -b1 : b1;
    const detail::SlerpWeights2 k = detail::slerpWeights(detail::MixDouble2{d0, d1}, detail::MixDouble2{t0, t1});
    const double s0 = k.s[0], u0 = k.t[0], s1 = k.s[1], u1 = k.t[1];
    r0 = {a0.x * s0 + q0.x * u0, a0.y * s0 + q0.y * u0, a0.z * s0 + q0.z * u0, a0.w * s0 + q0.w * u0};
    r1 = {a1.x * s1 + q1.x * u1, a1.y * s1 + q1.y * u1, a1.z * s1 + q1.z * u1, a1.w * s1 + q1.w * u1};
}

// Two mixSlerpFromIdentity at the same t, likewise.
inline void mixSlerpFromIdentity2(const Quat& q0, const Quat& q1, double t, Quat& r0, Quat& r1)
{
    const double d0 = q0.w < 0 ? -q0.w : q0.w, d1 = q1.w < 0 ? -q1.w : q1.w;
    if (!(d0 < 0.9995 && d1 < 0.9995 && t > 0 && t < 1) || q0 == Quat{} || q1 == Quat{}) {
        r0 = mixSlerpFromIdentity(q0, t);
        r1 = mixSlerpFromIdentity(q1, t);
        return;
    }
    const Quat p0 = q0.w < 0 ? -q0 : q0, p1 = q1.w < 0 ? -q1 : q1;
    const detail::SlerpWeights2 k = detail::slerpWeights(detail::MixDouble2{d0, d1}, detail::MixDouble2{t, t});
    const double s0 = k.s[0], u0 = k.t[0], s1 = k.s[1], u1 = k.t[1];
    r0 = {p0.x * u0, p0.y * u0, p0.z * u0, s0 + p0.w * u0};
    r1 = {p1.x * u1, p1.y * u1, p1.z * u1, s1 + p1.w * u1};
}

}  // namespace kinema
