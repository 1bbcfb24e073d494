#include "model/detail/reduce_fit.h"

#include <algorithm>
#include <cmath>

#include "model/curve.h"
#include "model/rotation.h"

namespace kinema::detail {

void fitValue(const FitInput& in, std::size_t a, std::size_t b, const double* ma, const double* mb, std::size_t m, double* out)
{
    const std::size_t d = in.dim;
    const double td = in.t[b] - in.t[a];
    const double s = (in.t[m] - in.t[a]) / td;
    const double* va = in.v.data() + a * d;
    const double* vb = in.v.data() + b * d;
    switch (in.model) {
    case FitModel::Hermite:
    case FitModel::NormalisedHermite: {
        for (std::size_t c = 0; c < d; ++c) out[c] = hermite(va[c], ma[c], vb[c], mb[c], td, s);
        if (in.model == FitModel::NormalisedHermite) {
            const Quat q = normalize(Quat{out[0], out[1], out[2], out[3]});
            out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
        }
        return;
    }
    case FitModel::Lerp:
        for (std::size_t c = 0; c < d; ++c) out[c] = va[c] * (1 - s) + vb[c] * s;
        return;
    case FitModel::Slerp: {
        const Quat q = slerpFlat({va[0], va[1], va[2], va[3]}, {vb[0], vb[1], vb[2], vb[3]}, s);
        out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
        return;
    }
    }
}

namespace {

// The slopes at a and b (dim each) that fit the samples strictly between them best in the
// weighted least-squares sense (weight w[m - a - 1] for sample m, all 1 without w), the
// end values fixed: the Hermite value is linear in the two slopes (h10 td ma + h11 td mb
// plus the ends' part), so each component is a 2 x 2 normal system. A dense bake of a
// cubic (Blender's Bezier keys with flat or clamped handles) is fitted exactly, where
// central differences of the samples miss its end slopes.
bool leastSquaresSlopes(const FitInput& in, std::size_t a, std::size_t b, const double* w, double* ma, double* mb)
{
    const std::size_t d = in.dim;
    const double td = in.t[b] - in.t[a];
    if (b < a + 3 || !(td > 0)) return false;
    for (std::size_t c = 0; c < d; ++c) {
        double saa = 0, sab = 0, sbb = 0, sar = 0, sbr = 0;
        const double va = in.v[a * d + c], vb = in.v[b * d + c];
        for (std::size_t m = a + 1; m < b; ++m) {
            const double s = (in.t[m] - in.t[a]) / td, s2 = s * s, s3 = s2 * s;
            const double h00 = 2 * s3 - 3 * s2 + 1, h01 = 3 * s2 - 2 * s3;
            const double fa = (s3 - 2 * s2 + s) * td, fb = (s3 - s2) * td;
            const double r = in.v[m * d + c] - h00 * va - h01 * vb;
            const double k = w ? w[m - a - 1] : 1.0;
            saa += k * fa * fa, sab += k * fa * fb, sbb += k * fb * fb, sar += k * fa * r, sbr += k * fb * r;
        }
        const double det = saa * sbb - sab * sab;
        if (!(det > 1e-12 * saa * sbb)) return false;
        ma[c] = (sar * sbb - sbr * sab) / det;
        mb[c] = (sbr * saa - sar * sab) / det;
        if (!std::isfinite(ma[c]) || !std::isfinite(mb[c])) return false;
    }
    return true;
}

// The largest deviation of the model on samples a..b with these slopes from the samples
// between, and each one's deviation into e (when given).
double deviation(const FitInput& in, std::size_t a, std::size_t b, const double* ma, const double* mb, std::vector<double>* e)
{
    std::vector<double> value(in.dim);
    double worst = 0;
    for (std::size_t m = a + 1; m < b; ++m) {
        fitValue(in, a, b, ma, mb, m, value.data());
        const double x = in.distance(value.data(), in.v.data() + m * in.dim);
        if (!(x <= worst)) worst = x;  // NaN sticks
        if (e) (*e)[m - a - 1] = x;
    }
    return worst;
}

// Whether a segment a..b holds, and with which slopes (Hermite models). The least-squares
// slopes first; where they miss, Lawson's iteration towards the minimax slopes (each
// sample's weight times its deviation, a few rounds), which spreads the deviation evenly
// instead of averaging it; then the central differences of the samples at the ends.
bool segmentFits(const FitInput& in, std::size_t a, std::size_t b, double* ma, double* mb)
{
    const std::size_t d = in.dim;
    if (in.model == FitModel::Lerp || in.model == FitModel::Slerp) {
        std::fill(ma, ma + d, 0.0);
        std::fill(mb, mb + d, 0.0);
        return deviation(in, a, b, ma, mb, nullptr) <= in.tolerance;
    }
    constexpr int kLawsonRounds = 6;
    if (b >= a + 3) {
        std::vector<double> w(b - a - 1, 1.0), e(b - a - 1);
        for (int round = 0; round <= kLawsonRounds; ++round) {
            if (!leastSquaresSlopes(in, a, b, w.data(), ma, mb)) break;
            const double worst = deviation(in, a, b, ma, mb, &e);
            if (worst <= in.tolerance) return true;
            if (!(worst < 4 * in.tolerance)) break;  // far off: no rounds will bring it in
            double sum = 0;
            for (std::size_t k = 0; k < w.size(); ++k) sum += w[k] *= e[k];
            if (!(sum > 0)) break;
            for (double& x : w) x /= sum;
        }
    }
    std::copy(in.slope.begin() + static_cast<std::ptrdiff_t>(a * d), in.slope.begin() + static_cast<std::ptrdiff_t>((a + 1) * d), ma);
    std::copy(in.slope.begin() + static_cast<std::ptrdiff_t>(b * d), in.slope.begin() + static_cast<std::ptrdiff_t>((b + 1) * d), mb);
    return deviation(in, a, b, ma, mb, nullptr) <= in.tolerance;
}

}  // namespace

FitResult fitGreedy(const FitInput& in)
{
    FitResult r;
    const auto& anchors = in.anchors;
    const std::size_t d = in.dim;
    std::vector<double> ma(d), mb(d);
    std::size_t i = 0;  // index into anchors
    r.keys.push_back(anchors[0]);
    while (i + 1 < anchors.size()) {
        auto fits = [&](std::size_t j) { return segmentFits(in, anchors[i], anchors[j], ma.data(), mb.data()); };
        if (!fits(i + 1)) {
            r.kept.push_back(1);
            r.startSlope.insert(r.startSlope.end(), d, 0.0);
            r.endSlope.insert(r.endSlope.end(), d, 0.0);
            ++i;
            r.keys.push_back(anchors[i]);
            continue;
        }
        // Probe 2, 4, 8 ... anchors ahead, then bisect between the last fit and the first miss.
        std::size_t good = i + 1, step = 2;
        std::size_t bad = anchors.size();
        while (true) {
            const std::size_t j = std::min(i + step, anchors.size() - 1);
            if (j == good) break;
            if (!fits(j)) {
                bad = j;
                break;
            }
            good = j;
            if (j == anchors.size() - 1) break;
            step *= 2;
        }
        while (bad - good > 1 && bad != anchors.size()) {
            const std::size_t mid = good + (bad - good) / 2;
            (fits(mid) ? good : bad) = mid;
        }
        fits(good);  // its slopes (it held before, with the same data)
        r.kept.push_back(0);
        r.startSlope.insert(r.startSlope.end(), ma.begin(), ma.end());
        r.endSlope.insert(r.endSlope.end(), mb.begin(), mb.end());
        i = good;
        r.keys.push_back(anchors[i]);
    }
    return r;
}

}  // namespace kinema::detail
