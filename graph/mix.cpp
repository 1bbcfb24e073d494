#include "graph/mix.h"

#include "model/rotation.h"

namespace kinema {

namespace {
glm::dvec3 lerp(const glm::dvec3& a, const glm::dvec3& b, double t)
{
    const double s = 1 - t;
    return a * s + b * t;  // PropertyMixer._lerp's operation order
}
double lerp(double a, double b, double t)
{
    const double s = 1 - t;
    return a * s + b * t;
}
}  // namespace

void accumulate(MixedScalar& m, double v, double w)
{
    if (w == 0) return;
    if (m.weight == 0) {
        m.accu = v;
        m.weight = w;
        return;
    }
    m.weight += w;
    m.accu = lerp(m.accu, v, w / m.weight);
}

void accumulateAdditive(MixedScalar& m, double v, double w)
{
    if (w == 0) return;
    if (m.additiveWeight == 0) m.add = 0;
    m.add = m.add + v * w;
    m.additiveWeight += w;
}

double result(const MixedScalar& m, double rest)
{
    double r = m.weight == 0 ? rest : m.accu;
    if (m.weight > 0 && m.weight < 1) r = lerp(r, rest, 1 - m.weight);
    if (m.additiveWeight > 0) r = r + m.add;
    return r;
}

void accumulate(MixedVec3& m, const glm::dvec3& v, double w)
{
    if (w == 0) return;
    if (m.weight == 0) {
        m.accu = v;
        m.weight = w;
        return;
    }
    m.weight += w;
    m.accu = lerp(m.accu, v, w / m.weight);
}

void accumulate(MixedQuat& m, const Quat& q, double w)
{
    if (w == 0) return;
    if (m.weight == 0) {
        m.accu = q;
        m.weight = w;
        return;
    }
    m.weight += w;
    m.accu = slerpFlat(m.accu, q, w / m.weight);
}

void accumulateAdditive(MixedVec3& m, const glm::dvec3& v, double w)
{
    if (w == 0) return;
    if (m.additiveWeight == 0) m.add = glm::dvec3(0.0);
    m.add = m.add + v * w;
    m.additiveWeight += w;
}

void accumulateAdditive(MixedQuat& m, const Quat& q, double w)
{
    if (w == 0) return;
    if (m.additiveWeight == 0) m.add = Quat{};
    m.add = slerpFlat(m.add, multiply(m.add, q), w);
    m.additiveWeight += w;
}

glm::dvec3 result(const MixedVec3& m, const glm::dvec3& rest)
{
    glm::dvec3 r = m.weight == 0 ? rest : m.accu;
    if (m.weight > 0 && m.weight < 1) r = lerp(r, rest, 1 - m.weight);
    if (m.additiveWeight > 0) r = r + m.add;
    return r;
}

Quat result(const MixedQuat& m, const Quat& rest)
{
    Quat r = m.weight == 0 ? rest : m.accu;
    if (m.weight > 0 && m.weight < 1) r = slerpFlat(r, rest, 1 - m.weight);
    if (m.additiveWeight > 0) r = slerpFlat(r, multiply(r, m.add), 1);
    return r;
}

}  // namespace kinema
