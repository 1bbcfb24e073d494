#include "io/detail/three_cubic.h"

namespace kinema::detail {

namespace {
// f'(t0) and f'(t1) of CubicInterpolant's segment, as derived in the header.
double startSlope(double t0, double v0, double t1, double v1, double tP, double vP)
{
    return (v1 - v0) / (2 * (t1 - t0)) + (v0 - vP) / (2 * (t0 - tP));
}
double endSlope(double t0, double v0, double t1, double v1, double tN, double vN)
{
    return (v1 - v0) / (2 * (t1 - t0)) + (vN - v1) / (2 * (tN - t1));
}
}  // namespace

std::vector<Key> threeSmoothKeys(const std::vector<double>& times, const std::vector<double>& values, std::size_t stride,
                                 std::size_t offset, const CubicEndings& endings)
{
    const std::size_t n = times.size();
    auto v = [&](std::size_t k) { return values[k * stride + offset]; };
    std::vector<Key> keys(n);
    for (std::size_t k = 0; k < n; ++k) {
        keys[k].time = times[k];
        keys[k].value = v(k);
        keys[k].interpolation = Interpolation::Cubic;
        keys[k].tangentMode = TangentMode::Auto;
    }
    if (n < 2) {
        if (n == 1) keys[0].tangentMode = TangentMode::Flat;
        return keys;
    }
    const std::size_t last = n - 1;
    // Interior keys: the previous and next keys are the neighbours.
    for (std::size_t k = 1; k < last; ++k) {
        const double m = startSlope(times[k], v(k), times[k + 1], v(k + 1), times[k - 1], v(k - 1));
        keys[k].inSlope = keys[k].outSlope = m;
    }
    const double t0 = times[0], t1 = times[1];
    double first = 0;
    TangentMode firstMode = TangentMode::Free;
    switch (endings.start) {
    case CubicEnding::ZeroSlope:
        first = startSlope(t0, v(0), t1, v(1), 2 * t0 - t1, v(1));
        firstMode = TangentMode::Flat;
        break;
    case CubicEnding::ZeroCurvature:
        first = startSlope(t0, v(0), t1, v(1), t1, v(1));
        firstMode = TangentMode::Auto;
        break;
    case CubicEnding::WrapAround:
        first = startSlope(t0, v(0), t1, v(1), t0 + times[last - 1] - times[last], v(last - 1));
        break;
    }
    const double a = times[last - 1], b = times[last];
    double lastSlope = 0;
    TangentMode lastMode = TangentMode::Free;
    switch (endings.end) {
    case CubicEnding::ZeroSlope:
        lastSlope = endSlope(a, v(last - 1), b, v(last), 2 * b - a, v(last));
        break;
    case CubicEnding::ZeroCurvature:
        lastSlope = endSlope(a, v(last - 1), b, v(last), a, v(last - 1));
        lastMode = TangentMode::Auto;
        break;
    case CubicEnding::WrapAround:
        lastSlope = endSlope(a, v(last - 1), b, v(last), b + times[1] - times[0], v(1));
        break;
    }
    keys[0].inSlope = keys[0].outSlope = first;
    keys[0].tangentMode = firstMode;
    keys[last].inSlope = keys[last].outSlope = lastSlope;
    keys[last].tangentMode = lastMode;
    // ZeroSlope's start slope is exactly 0 only up to rounding of (v1 - v0) terms.
    if (endings.start == CubicEnding::ZeroSlope) keys[0].inSlope = keys[0].outSlope = 0;
    return keys;
}

}  // namespace kinema::detail
