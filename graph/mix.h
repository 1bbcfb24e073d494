#pragma once
// Weighted accumulation of one animated value, as three.js r187's PropertyMixer does it
// (the blend graph builds on this so that a graph three.js can express plays the same):
// - normal blend: the first contribution sets accu = v and W = w; each next one does
//   W += w, accu = mix(accu, v, w / W), with mix = lerp for numbers and slerpFlat for
//   quaternions;
// - result: if W < 1, accu = mix(accu, rest, 1 - W); then additive contributions, which
//   start from identity and gather add = add + w * v (numbers) or
//   add = slerpFlat(add, add * v, w) (quaternions), are applied as accu + add or accu * add.
// slerpFlat here is mixSlerp (graph/mix_slerp.h): three.js's formula and branches with
// its own acos and sines, within 1e-15 of libm's.
#include <glm/vec3.hpp>

#include "graph/mix_slerp.h"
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

// Contributions with weight 0 are skipped, as the mixer skips actions of weight 0. Inline:
// the blend graph calls these for every value of every node of every frame.
namespace detail {
inline glm::dvec3 lerp(const glm::dvec3& a, const glm::dvec3& b, double t)
{
    const double s = 1 - t;
    return a * s + b * t;  // PropertyMixer._lerp's operation order
}
inline double lerp(double a, double b, double t)
{
    const double s = 1 - t;
    return a * s + b * t;
}
}  // namespace detail

inline void accumulate(MixedScalar& m, double v, double w)
{
    if (w == 0) return;
    if (m.weight == 0) {
        m.accu = v;
        m.weight = w;
        return;
    }
    m.weight += w;
    m.accu = detail::lerp(m.accu, v, w / m.weight);
}

inline void accumulateAdditive(MixedScalar& m, double v, double w)
{
    if (w == 0) return;
    if (m.additiveWeight == 0) m.add = 0;
    m.add = m.add + v * w;
    m.additiveWeight += w;
}

inline double result(const MixedScalar& m, double rest)
{
    double r = m.weight == 0 ? rest : m.accu;
    if (m.weight > 0 && m.weight < 1) r = detail::lerp(r, rest, 1 - m.weight);
    if (m.additiveWeight > 0) r = r + m.add;
    return r;
}

inline void accumulate(MixedVec3& m, const glm::dvec3& v, double w)
{
    if (w == 0) return;
    if (m.weight == 0) {
        m.accu = v;
        m.weight = w;
        return;
    }
    m.weight += w;
    m.accu = detail::lerp(m.accu, v, w / m.weight);
}

inline void accumulate(MixedQuat& m, const Quat& q, double w)
{
    if (w == 0) return;
    if (m.weight == 0) {
        m.accu = q;
        m.weight = w;
        return;
    }
    m.weight += w;
    m.accu = mixSlerp(m.accu, q, w / m.weight);
}

inline void accumulateAdditive(MixedVec3& m, const glm::dvec3& v, double w)
{
    if (w == 0) return;
    if (m.additiveWeight == 0) m.add = glm::dvec3(0.0);
    m.add = m.add + v * w;
    m.additiveWeight += w;
}

inline void accumulateAdditive(MixedQuat& m, const Quat& q, double w)
{
    if (w == 0) return;
    if (m.additiveWeight == 0)
        m.add = mixSlerpFromIdentity(q, w);  // slerp(I, I * q, w)
    else
        m.add = mixSlerp(m.add, multiply(m.add, q), w);
    m.additiveWeight += w;
}

inline glm::dvec3 result(const MixedVec3& m, const glm::dvec3& rest)
{
    glm::dvec3 r = m.weight == 0 ? rest : m.accu;
    if (m.weight > 0 && m.weight < 1) r = detail::lerp(r, rest, 1 - m.weight);
    if (m.additiveWeight > 0) r = r + m.add;
    return r;
}

inline Quat result(const MixedQuat& m, const Quat& rest)
{
    Quat r = m.weight == 0 ? rest : m.accu;
    if (m.weight > 0 && m.weight < 1) r = mixSlerp(r, rest, 1 - m.weight);
    if (m.additiveWeight > 0) r = mixSlerpToEnd(r, multiply(r, m.add));
    return r;
}

// Two properties at once (mix_slerp.h's pairs, one SlerpWeights2 for both slerps): the
// same as accumulate, accumulateAdditive and result on each. m0 and m1 are different
// properties.
inline void accumulate2(MixedQuat& m0, const Quat& q0, MixedQuat& m1, const Quat& q1, double w)
{
    if (w == 0) return;
    if (m0.weight == 0 || m1.weight == 0) {
        accumulate(m0, q0, w);
        accumulate(m1, q1, w);
        return;
    }
    m0.weight += w;
    m1.weight += w;
    mixSlerp2(m0.accu, q0, w / m0.weight, m1.accu, q1, w / m1.weight, m0.accu, m1.accu);
}

inline void accumulateAdditive2(MixedQuat& m0, const Quat& q0, MixedQuat& m1, const Quat& q1, double w)
{
    if (w == 0) return;
    if (m0.additiveWeight != 0 || m1.additiveWeight != 0) {
        accumulateAdditive(m0, q0, w);
        accumulateAdditive(m1, q1, w);
        return;
    }
    mixSlerpFromIdentity2(q0, q1, w, m0.add, m1.add);
    m0.additiveWeight += w;
    m1.additiveWeight += w;
}

inline void result2(const MixedQuat& m0, const Quat& rest0, const MixedQuat& m1, const Quat& rest1, Quat& r0, Quat& r1)
{
    if (!(m0.weight > 0 && m0.weight < 1 && m1.weight > 0 && m1.weight < 1)) {
        r0 = result(m0, rest0);
        r1 = result(m1, rest1);
        return;
    }
    Quat a, b;
    mixSlerp2(m0.accu, rest0, 1 - m0.weight, m1.accu, rest1, 1 - m1.weight, a, b);
    r0 = m0.additiveWeight > 0 ? mixSlerpToEnd(a, multiply(a, m0.add)) : a;
    r1 = m1.additiveWeight > 0 ? mixSlerpToEnd(b, multiply(b, m1.add)) : b;
}

}  // namespace kinema
