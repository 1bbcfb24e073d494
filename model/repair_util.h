#pragma once
// Helpers shared by model/diagnose.cpp and model/repair*.cpp (not a public API).
#include <glm/vec3.hpp>

#include <array>
#include <functional>
#include <vector>

#include "model/document.h"
#include "model/edits.h"
#include "model/quat.h"
#include "model/rotation.h"
#include "model/track.h"

namespace kinema::repair_detail {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegree = kPi / 180;

// The axes (0 = X, 1 = Y, 2 = Z) of an order, first to last: "ZXY" gives {2, 0, 1}.
std::array<int, 3> axesOf(EulerOrder order);

// Among the triples that give e's rotation (2 pi unwraps of each angle, and the
// (a + pi, pi - b, c + pi) family in the order's own first/middle/last axes), the one
// closest to `previous` (least sum of squared differences).
glm::dvec3 closestEuler(const glm::dvec3& e, const glm::dvec3& previous, EulerOrder order);

// The node's rest rotation, and its angles in the track's order for empty Euler curves.
Quat restRotation(const Document& doc, const Track& track);
std::vector<double> restAngles(const Document& doc, const Track& track);

// The Euler angles the track shows at t (empty curves show the rest angle).
glm::dvec3 eulerAt(const Track& track, const std::vector<double>& rest, double t);

// Largest angle in degrees between the rotations two tracks give, sampled at their key
// times and 64 points between each (and finer where either turns fast).
double rotationDeviationDegrees(const Track& a, const Track& b, const Quat& rest);
// Largest |difference| of the values two tracks' curves give (same curve count).
double curveDeviation(const Track& a, const Track& b);

// The degrees-as-radians heuristic (docs/ROTATION-REPAIR.md).
bool looksLikeDegrees(const Track& track);

// A curve whose keys (at least two) all hold one value.
bool constantValues(const Curve& curve);
bool constantValues(const QuatCurve& curve);
// ... whose played slopes (out of every key but the last, in of every key but the first,
// on cubic segments) are not all zero.
bool hasPlayedSlopes(const Curve& curve);
bool hasPlayedTangents(const QuatCurve& curve);

bool isZero(const Quat& q);

}  // namespace kinema::repair_detail
