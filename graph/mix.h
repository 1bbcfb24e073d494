#pragma once
// Weighted accumulation of one animated value, as three.js r187's PropertyMixer does it
// (the blend graph builds on this so that a graph three.js can express plays the same):
// - normal blend: the first contribution sets accu = v and W = w; each next one does
//   W += w, accu = mix(accu, v, w / W), with mix = lerp for numbers and slerpFlat for
//   quaternions;
// - result: if W < 1, accu = mix(accu, rest, 1 - W); then additive contributions, which
//   start from identity and gather add = add + w * v (numbers) or
//   add = slerpFlat(add, add * v, w) (quaternions), are applied as accu + add or accu * add.
#include <glm/vec3.hpp>

#include "model/quat.h"

namespace kinema {

template <class T>
struct Mixed {
    T accu{};
    double weight = 0;
    T add{};
    double additiveWeight = 0;
};

using MixedScalar = Mixed<double>;  // morph weights and scalar properties
using MixedVec3 = Mixed<glm::dvec3>;
using MixedQuat = Mixed<Quat>;

// Contributions with weight 0 are skipped, as the mixer skips actions of weight 0.
void accumulate(MixedScalar& m, double v, double w);
void accumulateAdditive(MixedScalar& m, double v, double w);
double result(const MixedScalar& m, double rest);
void accumulate(MixedVec3& m, const glm::dvec3& v, double w);
void accumulate(MixedQuat& m, const Quat& q, double w);
void accumulateAdditive(MixedVec3& m, const glm::dvec3& v, double w);
void accumulateAdditive(MixedQuat& m, const Quat& q, double w);

glm::dvec3 result(const MixedVec3& m, const glm::dvec3& rest);
Quat result(const MixedQuat& m, const Quat& rest);

}  // namespace kinema
