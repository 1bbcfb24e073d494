#pragma once
// Fitting rotation curves, shared by glTF export (io/detail/sampler_build) and the
// rotation repairs (model/repair.h): probing a track's curves at a time, the steps a
// cubic or linear curve must ramp over, quaternion keys on one hemisphere, slerp-safe
// densifying, and the Euler -> quaternion CUBICSPLINE fit with exact derivatives and
// refinement to a tolerance.
#include <glm/vec3.hpp>

#include <functional>
#include <string>
#include <vector>

#include "model/quat.h"
#include "model/rotation.h"
#include "model/track.h"

namespace kinema {

// One curve around time t: the value (right-continuous), the left limit, and the one-sided
// slopes d/dt. Only a constant segment can make value != leftValue (a step at its end key).
struct Probe {
    double value = 0, leftValue = 0, left = 0, right = 0;
};
Probe probe(const Curve& curve, double t, double rest);

// Every key time of the track's curves (and quaternion keys), ascending, once each.
std::vector<double> mergedKeyTimes(const Track& track);
// Every segment of every curve has this interpolation (true for a track without segments).
bool allSegments(const Track& track, Interpolation interpolation);

// Where a curve steps (its left limit differs from its value), a key just before the step
// lets CUBICSPLINE/LINEAR ramp over a millisecond instead of the whole segment.
struct Timeline {
    std::vector<double> times;
    std::vector<char> rampEnd;  // times[i] ends a ramp that starts at times[i - 1]
};
Timeline withRamps(const Track& track, const std::vector<double>& rest, std::vector<double> times, std::vector<std::string>& notes);

// A quaternion key with tangents per second (glTF CUBICSPLINE's, divided by nothing).
struct RotKey {
    double t = 0;
    Quat q, in{0, 0, 0, 0}, out{0, 0, 0, 0};
};

// d/dt of quatFromEuler(e(t)) where de = d/dt e: q = qA * qB * qC for order "ABC".
Quat eulerQuatDerivative(const glm::dvec3& e, const glm::dvec3& de, EulerOrder order);
// glTF CUBICSPLINE rotation between two keys (tangents per second), then normalised.
Quat hermiteQuat(const Quat& a, const Quat& outA, const Quat& b, const Quat& inB, double td, double s);

// Keys on one hemisphere: each key's dot with the previous one is >= 0; a negated key
// has its tangents negated with it, which is the same rotation curve. Returns how many.
int hemisphere(std::vector<RotKey>& keys);

// Slerp plays the short way: where consecutive keys are more than `maxStep` radians apart,
// samples of `exact` are added (by halving) so that the path played is `exact`'s. A key i
// with breakBefore[i] set (the rotation jumps there) is not split from its predecessor.
// `added` counts the keys added.
std::vector<RotKey> densify(std::vector<RotKey> keys, const std::function<Quat(double)>& exact, double maxStep,
                            const std::vector<char>& breakBefore, int& added);

// Splits segments (halving, at most 24 deep) until the CUBICSPLINE quaternion curve is
// within tolerance / 2 radians of `exact` (checked at 31 points a segment) and no two keys
// are more than `maxStep` apart. `key(t)` gives a new key with exact value and derivative.
std::vector<RotKey> refineCubic(const std::vector<RotKey>& keys, const std::function<RotKey(double)>& key,
                                const std::function<Quat(double)>& exact, double tolerance, double maxStep,
                                const std::vector<char>& breakBefore, int& added);

// An Euler track as CUBICSPLINE quaternion keys: exact values and derivatives at every
// key time (a step ramps over the millisecond before it, a straight chord), keys added
// until within `toleranceDegrees` of the Euler motion and no two keys more than `maxStep`
// apart, all on one hemisphere. `rest` holds the angles empty curves show. The ramps'
// end keys are flagged in `rampEnd` (one per returned key); notes say what was done.
struct EulerFit {
    std::vector<RotKey> keys;
    std::vector<char> rampEnd;
    std::vector<std::string> notes;
};
EulerFit fitEulerCubic(const Track& track, const std::vector<double>& rest, double toleranceDegrees, double maxStep);

// The angle between two rotations from the chord |a - b| (q and -q agree): acos near 1
// cannot resolve angles below ~1e-7 rad, the chord can.
double preciseAngle(const Quat& a, const Quat& b);

}  // namespace kinema
