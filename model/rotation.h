#pragma once
// Rotation math with three.js's exact formulas (r187): Quaternion.setFromEuler,
// Matrix4.compose, Euler.setFromRotationMatrix (with its 0.9999999 gimbal threshold),
// Quaternion.setFromRotationMatrix and Quaternion.slerpFlat. Angles are radians.
// Euler angles are intrinsic Tait-Bryan: order "ABC" means q = qA * qB * qC.
#include <glm/vec3.hpp>

#include <array>
#include <optional>
#include <string_view>

#include "model/quat.h"

namespace kinema {

enum class EulerOrder : unsigned char { XYZ, YZX, ZXY, XZY, YXZ, ZYX };
inline constexpr std::array<EulerOrder, 6> kAllEulerOrders = {EulerOrder::XYZ, EulerOrder::YZX, EulerOrder::ZXY,
                                                                EulerOrder::XZY, EulerOrder::YXZ, EulerOrder::ZYX};

std::string_view toString(EulerOrder order);
std::optional<EulerOrder> eulerOrderFromString(std::string_view text);

// Row-major 3x3 rotation matrix: m[row][col], so m[0][2] is three.js's m13.
struct Mat3 {
    double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};

// angles.x/.y/.z are always the angles about the X/Y/Z axes, whatever the order.
Quat quatFromEuler(const glm::dvec3& angles, EulerOrder order);
Mat3 matrixFromQuat(const Quat& q);
Quat quatFromMatrix(const Mat3& m);
glm::dvec3 eulerFromMatrix(const Mat3& m, EulerOrder order);
glm::dvec3 eulerFromQuat(const Quat& q, EulerOrder order);

// Angle in radians of the rotation that takes a to b (three.js Quaternion.angleTo),
// in [0, pi]; q and -q are the same rotation.
double angleBetween(const Quat& a, const Quat& b);

// three.js Quaternion.slerpFlat, bit for bit: shortest path via the dot sign, and lerp
// plus normalise when dot >= 0.9995. Not renormalised on the slerp branch.
Quat slerpFlat(const Quat& a, const Quat& b, double t);

}  // namespace kinema
