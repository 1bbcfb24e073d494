// One curve in the runtime's form (model/playback_curve.h). The segment coefficients and
// the centred slerp are the clip builder's (model/detail/playback_segments.h); the series
// for sin and cos is model/playback_sample.cpp's with more terms (below).
#include "model/playback_curve.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "model/detail/playback_segments.h"

namespace kinema {

namespace {

using detail::centredSlerp;
using detail::hermiteCoefficients;

// Values per segment record: 1 / (t_k+1 - t_k), then the mode's payload.
//   Scalar (and STEP quaternions): c0 c1 c2 c3 of the cubic in s.
//   QuatSlerp: m (4), n (4), theta, lerp (model/detail/playback_data.h's Slerp record).
//   QuatCubic: c0 (4 lanes), c1 (4), c2 (4), c3 (4).
constexpr std::size_t kScalarRecord = 5, kSlerpRecord = 11, kCubicRecord = 17;

std::uint64_t nextBuild()
{
    static std::atomic<std::uint64_t> builds{0};
    return ++builds;
}

double component(const Quat& q, int c) { return c == 0 ? q.x : c == 1 ? q.y : c == 2 ? q.z : q.w; }

// (sin y, cos y) for |y| <= pi/4 by their Taylor series to y^17 and y^16: the runtime's
// series (model/playback_sample.cpp sinCos, to y^11 and y^10, errors up to 1.1e-10) with
// three more terms each, so that the truncation (below 1e-17) is under the rounding and a
// drawn curve stays within 1e-9 px of model/evaluate's slerpFlat at any zoom.
inline void sinCos(double y, double& s, double& c)
{
    const double z = y * y;
    double rs = 1.0 / 355687428096000, rc = 1.0 / 20922789888000;
    rs = rs * z + -1.0 / 1307674368000, rc = rc * z + -1.0 / 87178291200;
    rs = rs * z + 1.0 / 6227020800, rc = rc * z + 1.0 / 479001600;
    rs = rs * z + -1.0 / 39916800, rc = rc * z + -1.0 / 3628800;
    rs = rs * z + 1.0 / 362880, rc = rc * z + 1.0 / 40320;
    rs = rs * z + -1.0 / 5040, rc = rc * z + -1.0 / 720;
    rs = rs * z + 1.0 / 120, rc = rc * z + 1.0 / 24;
    rs = rs * z + -1.0 / 6, rc = rc * z + -1.0 / 2;
    rs = rs * z + 1.0, rc = rc * z + 1.0;
    s = rs * y;
    c = rc;
}

}  // namespace

void PlaybackCurve::assign(const Curve& curve, double fallback)
{
    const std::vector<Key>& keys = curve.keys;
    const std::size_t n = keys.size();
    built_ = nextBuild();
    mode_ = Mode::Scalar;
    component_ = 0;
    fallback_ = fallback;
    times_.resize(n);
    records_.resize(n > 1 ? kScalarRecord * (n - 1) : 0);
    if (n == 0) return;
    first_ = keys.front().value;
    last_ = keys.back().value;
    const Key* key = keys.data();
    double* times = times_.data();
    for (std::size_t k = 0; k < n; ++k) times[k] = key[k].time;
    // One pass, without a branch per key (a drag move rebuilds 100,000 keys' records):
    // every segment's cubic and linear terms are computed, and the interpolation picks.
    double* r = records_.data();
    for (std::size_t k = 0; k + 1 < n; ++k, r += kScalarRecord) {
        const Key& a = key[k];
        const Key& b = key[k + 1];
        const double td = b.time - a.time;
        double h[4];
        hermiteCoefficients(a.value, a.outSlope, b.value, b.inSlope, td, h);
        const bool cubic = a.interpolation == Interpolation::Cubic, linear = a.interpolation == Interpolation::Linear;
        r[0] = 1 / td;
        r[1] = a.value;
        r[2] = cubic ? h[1] : linear ? b.value - a.value : 0.0;
        r[3] = cubic ? h[2] : 0.0;
        r[4] = cubic ? h[3] : 0.0;
    }
}

void PlaybackCurve::assign(const QuatCurve& curve, int c, const Quat& fallback)
{
    const std::vector<QuatKey>& keys = curve.keys;
    const std::size_t n = keys.size();
    built_ = nextBuild();
    component_ = c < 0 ? 0 : c > 3 ? 3 : c;
    fallback_ = component(fallback, component_);
    const Interpolation interpolation = curve.interpolation;
    mode_ = interpolation == Interpolation::Linear ? Mode::QuatSlerp
            : interpolation == Interpolation::Cubic ? Mode::QuatCubic
                                                    : Mode::Scalar;
    const std::size_t size = mode_ == Mode::QuatSlerp ? kSlerpRecord : mode_ == Mode::QuatCubic ? kCubicRecord : kScalarRecord;
    times_.resize(n);
    records_.resize(n > 1 ? size * (n - 1) : 0);
    if (n == 0) return;
    // The end keys as stored, not renormalised (three.js holds them so).
    first_ = component(keys.front().value, component_);
    last_ = component(keys.back().value, component_);
    for (std::size_t k = 0; k < n; ++k) times_[k] = keys[k].time;
    double* r = records_.data();
    for (std::size_t k = 0; k + 1 < n; ++k, r += size) {
        const QuatKey& a = keys[k];
        const QuatKey& b = keys[k + 1];
        const double td = b.time - a.time;
        r[0] = 1 / td;
        if (mode_ == Mode::Scalar) {  // STEP: the key at the segment's start
            r[1] = component(a.value, component_), r[2] = r[3] = r[4] = 0;
        } else if (mode_ == Mode::QuatSlerp) {
            centredSlerp(a.value, b.value, r + 1);
        } else {
            // GLTFCubicSplineQuaternionInterpolant: Hermite per lane, by power.
            for (int l = 0; l < 4; ++l) {
                double h[4];
                hermiteCoefficients(component(a.value, l), component(a.outTangent, l), component(b.value, l),
                                    component(b.inTangent, l), td, h);
                for (int p = 0; p < 4; ++p) r[1 + 4 * p + l] = h[p];
            }
        }
    }
}

// The segment k with t_k <= t < t_k+1; requires t_0 <= t < t_n-1. From the cursor's
// segment, forward or backward, by galloping: steps of 1, 2, 4, ... until t is passed,
// then a binary search in the last step. A column of the curve editor a few keys on costs
// a comparison or two; a jump across n keys, 2 log2 n.
std::size_t PlaybackCurve::seek(double t, PlaybackCurveCursor& cursor) const
{
    const double* times = times_.data();
    const std::size_t last = times_.size() - 1;
    const std::size_t k = cursor.built == built_ && cursor.segment < last ? cursor.segment : 0;
    std::size_t lo = k, hi = k + 1;  // becomes t_lo <= t < t_hi
    if (t >= times[k]) {
        for (std::size_t step = 1; t >= times[hi]; step *= 2) {  // t < t_last ends it
            lo = hi;
            hi = last - lo > step ? lo + step : last;
        }
    } else {
        hi = k;
        for (std::size_t step = 1;; step *= 2) {  // t_0 <= t ends it
            lo = hi > step ? hi - step : 0;
            if (times[lo] <= t) break;
            hi = lo;
        }
    }
    const std::size_t found = static_cast<std::size_t>(std::upper_bound(times + lo + 1, times + hi, t) - times) - 1;
    cursor.built = built_;
    cursor.segment = found;
    return found;
}

double PlaybackCurve::sample(double t, PlaybackCurveCursor& cursor) const
{
    const std::size_t n = times_.size();
    if (n == 0) return fallback_;
    if (!(t >= times_[0])) return first_;  // before the first key, or NaN
    if (t >= times_[n - 1]) return last_;
    const std::size_t k = seek(t, cursor);
    switch (mode_) {
    case Mode::Scalar: {
        const double* r = records_.data() + kScalarRecord * k;
        const double u = (t - times_[k]) * r[0];
        return r[1] + u * (r[2] + u * (r[3] + u * r[4]));
    }
    case Mode::QuatSlerp: {
        const double* r = records_.data() + kSlerpRecord * k;
        const double u = (t - times_[k]) * r[0];
        const double* m = r + 1;
        const double* d = r + 5;
        if (r[10] == 0) {
            double s, c;
            sinCos((u - 0.5) * r[9], s, c);
            return m[component_] * c + d[component_] * s;
        }
        // slerpFlat's lerp branch: m holds a, d holds b - a; normalised as a whole.
        double q[4];
        for (int l = 0; l < 4; ++l) q[l] = m[l] + u * d[l];
        const double f = 1 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        return q[component_] * f;
    }
    case Mode::QuatCubic: {
        const double* r = records_.data() + kCubicRecord * k;
        const double u = (t - times_[k]) * r[0];
        const double* c = r + 1;
        double q[4];
        for (int l = 0; l < 4; ++l) q[l] = c[l] + u * (c[4 + l] + u * (c[8 + l] + u * c[12 + l]));
        // three.js Quaternion.normalize: a zero quaternion becomes the identity.
        const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        if (norm == 0) return component_ == 3 ? 1.0 : 0.0;
        return q[component_] * (1 / norm);
    }
    }
    return fallback_;
}

}  // namespace kinema
