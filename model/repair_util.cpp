#include "model/repair_util.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string_view>

#include "model/evaluate.h"
#include "model/rotation_fit.h"

namespace kinema::repair_detail {

std::array<int, 3> axesOf(EulerOrder order)
{
    const std::string_view s = toString(order);
    return {s[0] - 'X', s[1] - 'X', s[2] - 'X'};
}

namespace {
double unwrapNear(double v, double target) { return v + 2 * kPi * std::round((target - v) / (2 * kPi)); }

double distance2(const glm::dvec3& a, const glm::dvec3& b)
{
    const glm::dvec3 d = a - b;
    return d.x * d.x + d.y * d.y + d.z * d.z;
}
}  // namespace

glm::dvec3 closestEuler(const glm::dvec3& e, const glm::dvec3& previous, EulerOrder order)
{
    const auto ax = axesOf(order);
    glm::dvec3 flipped = e;
    flipped[ax[0]] += kPi;
    flipped[ax[1]] = kPi - e[ax[1]];
    flipped[ax[2]] += kPi;
    glm::dvec3 best = e;
    double bestDistance = INFINITY;
    for (const glm::dvec3& candidate : {e, flipped}) {
        glm::dvec3 c;
        for (int i = 0; i < 3; ++i) c[i] = unwrapNear(candidate[i], previous[i]);
        const double d = distance2(c, previous);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

Quat restRotation(const Document& doc, const Track& track)
{
    const int index = doc.scene->indexOf(track.node);
    return index < 0 ? Quat{} : doc.scene->nodes[static_cast<std::size_t>(index)].rotation;
}

std::vector<double> restAngles(const Document& doc, const Track& track)
{
    const glm::dvec3 e = eulerFromQuat(restRotation(doc, track), track.order);
    return {e.x, e.y, e.z};
}

glm::dvec3 eulerAt(const Track& track, const std::vector<double>& rest, double t)
{
    glm::dvec3 e;
    for (int c = 0; c < 3; ++c) {
        const auto i = static_cast<std::size_t>(c);
        e[c] = i < track.curves.size() ? evaluate(*track.curves[i], t, rest[i]) : rest[i];
    }
    return e;
}

namespace {
std::vector<double> sampleTimes(const Track& a, const Track& b)
{
    std::set<double> keys;
    for (double t : mergedKeyTimes(a)) keys.insert(t);
    for (double t : mergedKeyTimes(b)) keys.insert(t);
    std::vector<double> k(keys.begin(), keys.end()), out;
    for (std::size_t i = 0; i < k.size(); ++i) {
        out.push_back(k[i]);
        if (i + 1 < k.size())
            for (int s = 1; s < 64; ++s) out.push_back(k[i] + (k[i + 1] - k[i]) * s / 64);
    }
    return out;
}
}  // namespace

double rotationDeviationDegrees(const Track& a, const Track& b, const Quat& rest)
{
    const std::vector<double> times = sampleTimes(a, b);
    double worst = 0;
    constexpr double kStep = 0.5 * kPi / 180;
    Quat previousA, previousB;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const Quat qa = rotationAt(a, times[i], rest), qb = rotationAt(b, times[i], rest);
        if (i > 0) {
            // The angle between two rotations can peak sharply between samples: where either
            // turns more than half a degree from one sample to the next, look in between.
            const double turn = std::max(preciseAngle(previousA, qa), preciseAngle(previousB, qb));
            const int pieces = static_cast<int>(std::min(1e3, std::ceil(turn / kStep)));
            for (int p = 1; p < pieces; ++p) {
                const double t = times[i - 1] + (times[i] - times[i - 1]) * p / pieces;
                worst = std::max(worst, preciseAngle(rotationAt(a, t, rest), rotationAt(b, t, rest)));
            }
        }
        worst = std::max(worst, preciseAngle(qa, qb));
        previousA = qa;
        previousB = qb;
    }
    return worst * 180 / kPi;
}

double curveDeviation(const Track& a, const Track& b)
{
    const std::vector<double> times = sampleTimes(a, b);
    double worst = 0;
    for (std::size_t c = 0; c < a.curves.size() && c < b.curves.size(); ++c)
        for (double t : times) worst = std::max(worst, std::abs(evaluate(*a.curves[c], t) - evaluate(*b.curves[c], t)));
    return worst;
}

bool looksLikeDegrees(const Track& track)
{
    if (track.kind != TrackKind::EulerRotation) return false;
    double largest = 0;
    int bigComponents = 0;
    bool reverses = false, fast = false;
    for (const auto& curve : track.curves) {
        const auto& keys = curve->keys;
        double curveLargest = 0;
        int direction = 0;
        for (std::size_t k = 0; k < keys.size(); ++k) {
            if (!std::isfinite(keys[k].value)) return false;
            curveLargest = std::max(curveLargest, std::abs(keys[k].value));
            if (k == 0) continue;
            const double step = keys[k].value - keys[k - 1].value;
            const double dt = keys[k].time - keys[k - 1].time;
            if (dt > 0 && std::abs(step) / dt > 20 * kPi) fast = true;  // 10 turns a second
            const int d = step > 0 ? 1 : step < 0 ? -1 : 0;
            if (d != 0 && direction != 0 && d != direction && curveLargest > 2 * kPi) reverses = true;
            if (d != 0) direction = d;
        }
        if (curveLargest > 2 * kPi) ++bigComponents;
        largest = std::max(largest, curveLargest);
    }
    // Two turns or more as radians, but within one turn as degrees; and not a plain spin.
    return largest > 4 * kPi && largest <= 360 + 1e-9 && (reverses || bigComponents > 1 || fast);
}

namespace {
bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }
}  // namespace

bool constantValues(const Curve& curve)
{
    const auto& keys = curve.keys;
    if (keys.size() < 2) return false;
    return std::all_of(keys.begin(), keys.end(), [&](const Key& k) { return near(k.value, keys[0].value); });
}

bool constantValues(const QuatCurve& curve)
{
    const auto& keys = curve.keys;
    if (keys.size() < 2) return false;
    const Quat& q0 = keys[0].value;
    return std::all_of(keys.begin(), keys.end(), [&](const QuatKey& k) {
        return near(k.value.x, q0.x) && near(k.value.y, q0.y) && near(k.value.z, q0.z) && near(k.value.w, q0.w);
    });
}

bool hasPlayedSlopes(const Curve& curve)
{
    const auto& keys = curve.keys;
    for (std::size_t k = 0; k + 1 < keys.size(); ++k)
        if (keys[k].interpolation == Interpolation::Cubic && (keys[k].outSlope != 0 || keys[k + 1].inSlope != 0)) return true;
    return false;
}

bool isZero(const Quat& q) { return q.x == 0 && q.y == 0 && q.z == 0 && q.w == 0; }

bool hasPlayedTangents(const QuatCurve& curve)
{
    if (curve.interpolation != Interpolation::Cubic) return false;
    const auto& keys = curve.keys;
    for (std::size_t k = 0; k + 1 < keys.size(); ++k)
        if (!isZero(keys[k].outTangent) || !isZero(keys[k + 1].inTangent)) return true;
    return false;
}

}  // namespace kinema::repair_detail
