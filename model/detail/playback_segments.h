#pragma once
// The coefficients of one segment as the playback runtime keeps it, shared by the clip
// builder (model/playback_build.cpp) and the one-curve form (model/playback_curve.cpp).
#include "model/quat.h"

#include <cmath>

namespace kinema::detail {

// glTF 2.0 Appendix C's Hermite expanded in s = (t - t_k) / t_d (the tangents scale by
// t_d), into r[0..3]: c0 + c1 s + c2 s^2 + c3 s^3.
inline void hermiteCoefficients(double v0, double outSlope, double v1, double inSlope, double td, double* r)
{
    const double m0 = outSlope * td, m1 = inSlope * td;
    r[0] = v0;
    r[1] = m0;
    r[2] = 3 * (v1 - v0) - 2 * m0 - m1;
    r[3] = 2 * (v0 - v1) + m0 + m1;
}

inline void putQuat(const Quat& q, double* r)
{
    r[0] = q.x;
    r[1] = q.y;
    r[2] = q.z;
    r[3] = q.w;
}

// three.js slerpFlat(a, b, s), the shortest way, centred on s = 1/2 (model/detail/
// playback_data.h's Slerp record), into r[0..9]: m (4), n (4), theta, lerp.
// - slerp(s) = a cos(s theta) + c sin(s theta), c the unit direction from a towards b on
//   a's hemisphere; centred, m = slerp(1/2) and n its direction of travel, so slerp(s) =
//   m cos y + n sin y with y = (s - 1/2) theta.
// - At a dot of 0.9995 or more, slerpFlat's lerp-and-normalise: m = a, n = b - a, lerp 1.
// - a == b: slerpFlat returns a (m = a, the rest 0).
inline void centredSlerp(const Quat& a, const Quat& b, double* r)
{
    if (a == b) {
        putQuat(a, r);
        putQuat({0, 0, 0, 0}, r + 4);
        r[8] = r[9] = 0;
        return;
    }
    Quat q1 = b;
    double cosine = dot(a, q1);
    if (cosine < 0) {
        q1 = -q1;
        cosine = -cosine;
    }
    if (cosine < 0.9995) {
        const double theta = std::acos(cosine);
        const Quat c = (q1 + a * -cosine) * (1 / std::sin(theta));
        const double ch = std::cos(theta / 2), sh = std::sin(theta / 2);
        putQuat(a * ch + c * sh, r);
        putQuat(c * ch + a * -sh, r + 4);
        r[8] = theta;
        r[9] = 0;
        return;
    }
    putQuat(a, r);
    putQuat(q1 + -a, r + 4);
    r[8] = 0;
    r[9] = 1;
}

}  // namespace kinema::detail
