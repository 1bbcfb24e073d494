#pragma once
// three.js CubicInterpolant (InterpolateSmooth, r187) as Hermite slopes.
//
// On a segment [t0, t1] with values v0, v1, CubicInterpolant.interpolate_ evaluates
//   f(p) = sP(p) vP + s0(p) v0 + s1(p) v1 + sN(p) vN,   p = (t - t0) / (t1 - t0),
// with wP = (t1 - t0) / 2 / (t0 - tP) and wN = (t1 - t0) / 2 / (tN - t1) for a previous
// point (tP, vP) and a next one (tN, vN). Every s is a cubic in p; f(0) = v0, f(1) = v1,
// and differentiating (docs/IMPORT.md has the steps)
//   f'(t0) = (v1 - v0) / (2 (t1 - t0)) + (v0 - vP) / (2 (t0 - tP))
//   f'(t1) = (v1 - v0) / (2 (t1 - t0)) + (vN - v1) / (2 (tN - t1)),
// so f is exactly the cubic Hermite with those end slopes: Kinema's cubic key. Inside the
// track (tP, vP) and (tN, vN) are the neighbouring keys, so both slopes at a key are the
// mean of its two secants. At the ends the previous / next point comes from the ending
// (intervalChanged_):
//   ZeroSlope     start: (2 t0 - t1, v1)       -> slope 0
//                 end:   (2 t1 - t0, v1)       -> half the last secant (not 0)
//   ZeroCurvature start: (t1, v1)              -> the first secant
//                 end:   (t0, v0)              -> the last secant
//   WrapAround    start: (t0 - (t_n - t_n-1), v_n-1)
//                 end:   (t1 + (t_1 - t_0), v_1)
#include <cstddef>
#include <vector>

#include "model/curve.h"

namespace kinema::detail {

enum class CubicEnding : unsigned char { ZeroCurvature, ZeroSlope, WrapAround };  // 2400, 2401, 2402

struct CubicEndings {
    CubicEnding start = CubicEnding::ZeroSlope;  // what AnimationAction sets for LoopOnce
    CubicEnding end = CubicEnding::ZeroSlope;
};

// The keys of one component: `times` strictly increasing, values[k * stride + offset].
// Cubic keys (the last one's interpolation unused) whose slopes reproduce
// CubicInterpolant with these endings. Interior keys are TangentMode::Auto (Kinema's Auto
// slope is the same mean of secants, so editing keeps the three.js shape); end keys
// Flat, Auto or Free as their slope is 0, the secant or neither.
std::vector<Key> threeSmoothKeys(const std::vector<double>& times, const std::vector<double>& values, std::size_t stride,
                                 std::size_t offset, const CubicEndings& endings);

}  // namespace kinema::detail
