#include "model/detail/reduce_fit.h"

#include <algorithm>
#include <cmath>

#include "model/curve.h"
#include "model/rotation.h"

namespace kinema::detail {

void fitValue(const FitInput& in, std::size_t a, std::size_t b, std::size_t m, double* out)
{
    const std::size_t d = in.dim;
    const double td = in.t[b] - in.t[a];
    const double s = (in.t[m] - in.t[a]) / td;
    const double* va = in.v.data() + a * d;
    const double* vb = in.v.data() + b * d;
    switch (in.model) {
    case FitModel::Hermite:
    case FitModel::NormalisedHermite: {
        const double* ma = in.slope.data() + a * d;
        const double* mb = in.slope.data() + b * d;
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

// Whether the model on samples a..b stays within the tolerance at every sample between.
// (The caller measures the result itself, on the track it builds: model/reduce.cpp.)
bool segmentFits(const FitInput& in, std::size_t a, std::size_t b)
{
    std::vector<double> value(in.dim);
    for (std::size_t m = a + 1; m < b; ++m) {
        fitValue(in, a, b, m, value.data());
        if (!(in.distance(value.data(), in.v.data() + m * in.dim) <= in.tolerance)) return false;
    }
    return true;
}

}  // namespace

FitResult fitGreedy(const FitInput& in)
{
    FitResult r;
    const auto& anchors = in.anchors;
    std::size_t i = 0;  // index into anchors
    r.keys.push_back(anchors[0]);
    while (i + 1 < anchors.size()) {
        auto fits = [&](std::size_t j) { return segmentFits(in, anchors[i], anchors[j]); };
        if (!fits(i + 1)) {
            r.kept.push_back(1);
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
        r.kept.push_back(0);
        i = good;
        r.keys.push_back(anchors[i]);
    }
    return r;
}

}  // namespace kinema::detail
