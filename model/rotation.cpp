#include "model/rotation.h"

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {
// three.js Euler.setFromRotationMatrix: beyond this |middle element| the middle angle is
// treated as +-90 degrees and one of the outer angles is set to zero.
constexpr double kGimbalThreshold = 0.9999999;

double clampUnit(double v) { return std::clamp(v, -1.0, 1.0); }
}  // namespace

std::string_view toString(EulerOrder order)
{
    switch (order) {
    case EulerOrder::XYZ: return "XYZ";
    case EulerOrder::YZX: return "YZX";
    case EulerOrder::ZXY: return "ZXY";
    case EulerOrder::XZY: return "XZY";
    case EulerOrder::YXZ: return "YXZ";
    case EulerOrder::ZYX: return "ZYX";
    }
    return "XYZ";
}

std::optional<EulerOrder> eulerOrderFromString(std::string_view text)
{
    for (EulerOrder order : kAllEulerOrders)
        if (toString(order) == text) return order;
    return std::nullopt;
}

Quat quatFromEuler(const glm::dvec3& angles, EulerOrder order)
{
    const double c1 = std::cos(angles.x / 2), c2 = std::cos(angles.y / 2), c3 = std::cos(angles.z / 2);
    const double s1 = std::sin(angles.x / 2), s2 = std::sin(angles.y / 2), s3 = std::sin(angles.z / 2);
    switch (order) {
    case EulerOrder::XYZ:
        return {s1 * c2 * c3 + c1 * s2 * s3, c1 * s2 * c3 - s1 * c2 * s3, c1 * c2 * s3 + s1 * s2 * c3,
                c1 * c2 * c3 - s1 * s2 * s3};
    case EulerOrder::YXZ:
        return {s1 * c2 * c3 + c1 * s2 * s3, c1 * s2 * c3 - s1 * c2 * s3, c1 * c2 * s3 - s1 * s2 * c3,
                c1 * c2 * c3 + s1 * s2 * s3};
    case EulerOrder::ZXY:
        return {s1 * c2 * c3 - c1 * s2 * s3, c1 * s2 * c3 + s1 * c2 * s3, c1 * c2 * s3 + s1 * s2 * c3,
                c1 * c2 * c3 - s1 * s2 * s3};
    case EulerOrder::ZYX:
        return {s1 * c2 * c3 - c1 * s2 * s3, c1 * s2 * c3 + s1 * c2 * s3, c1 * c2 * s3 - s1 * s2 * c3,
                c1 * c2 * c3 + s1 * s2 * s3};
    case EulerOrder::YZX:
        return {s1 * c2 * c3 + c1 * s2 * s3, c1 * s2 * c3 + s1 * c2 * s3, c1 * c2 * s3 - s1 * s2 * c3,
                c1 * c2 * c3 - s1 * s2 * s3};
    case EulerOrder::XZY:
        return {s1 * c2 * c3 - c1 * s2 * s3, c1 * s2 * c3 - s1 * c2 * s3, c1 * c2 * s3 + s1 * s2 * c3,
                c1 * c2 * c3 + s1 * s2 * s3};
    }
    return {};
}

Mat3 matrixFromQuat(const Quat& q)
{
    // Matrix4.compose with unit scale, in the same operation order.
    const double x2 = q.x + q.x, y2 = q.y + q.y, z2 = q.z + q.z;
    const double xx = q.x * x2, xy = q.x * y2, xz = q.x * z2;
    const double yy = q.y * y2, yz = q.y * z2, zz = q.z * z2;
    const double wx = q.w * x2, wy = q.w * y2, wz = q.w * z2;
    Mat3 r;
    r.m[0][0] = 1 - (yy + zz);
    r.m[1][0] = xy + wz;
    r.m[2][0] = xz - wy;
    r.m[0][1] = xy - wz;
    r.m[1][1] = 1 - (xx + zz);
    r.m[2][1] = yz + wx;
    r.m[0][2] = xz + wy;
    r.m[1][2] = yz - wx;
    r.m[2][2] = 1 - (xx + yy);
    return r;
}

Quat quatFromMatrix(const Mat3& mat)
{
    const auto& m = mat.m;
    const double m11 = m[0][0], m12 = m[0][1], m13 = m[0][2];
    const double m21 = m[1][0], m22 = m[1][1], m23 = m[1][2];
    const double m31 = m[2][0], m32 = m[2][1], m33 = m[2][2];
    const double trace = m11 + m22 + m33;
    Quat q;
    if (trace > 0) {
        const double s = 0.5 / std::sqrt(trace + 1.0);
        q = {(m32 - m23) * s, (m13 - m31) * s, (m21 - m12) * s, 0.25 / s};
    } else if (m11 > m22 && m11 > m33) {
        const double s = 2.0 * std::sqrt(1.0 + m11 - m22 - m33);
        q = {0.25 * s, (m12 + m21) / s, (m13 + m31) / s, (m32 - m23) / s};
    } else if (m22 > m33) {
        const double s = 2.0 * std::sqrt(1.0 + m22 - m11 - m33);
        q = {(m12 + m21) / s, 0.25 * s, (m23 + m32) / s, (m13 - m31) / s};
    } else {
        const double s = 2.0 * std::sqrt(1.0 + m33 - m11 - m22);
        q = {(m13 + m31) / s, (m23 + m32) / s, 0.25 * s, (m21 - m12) / s};
    }
    return q;
}

glm::dvec3 eulerFromMatrix(const Mat3& mat, EulerOrder order)
{
    const auto& m = mat.m;
    const double m11 = m[0][0], m12 = m[0][1], m13 = m[0][2];
    const double m21 = m[1][0], m22 = m[1][1], m23 = m[1][2];
    const double m31 = m[2][0], m32 = m[2][1], m33 = m[2][2];
    glm::dvec3 e(0.0);
    switch (order) {
    case EulerOrder::XYZ:
        e.y = std::asin(clampUnit(m13));
        if (std::abs(m13) < kGimbalThreshold) {
            e.x = std::atan2(-m23, m33);
            e.z = std::atan2(-m12, m11);
        } else {
            e.x = std::atan2(m32, m22);
            e.z = 0;
        }
        break;
    case EulerOrder::YXZ:
        e.x = std::asin(-clampUnit(m23));
        if (std::abs(m23) < kGimbalThreshold) {
            e.y = std::atan2(m13, m33);
            e.z = std::atan2(m21, m22);
        } else {
            e.y = std::atan2(-m31, m11);
            e.z = 0;
        }
        break;
    case EulerOrder::ZXY:
        e.x = std::asin(clampUnit(m32));
        if (std::abs(m32) < kGimbalThreshold) {
            e.y = std::atan2(-m31, m33);
            e.z = std::atan2(-m12, m22);
        } else {
            e.y = 0;
            e.z = std::atan2(m21, m11);
        }
        break;
    case EulerOrder::ZYX:
        e.y = std::asin(-clampUnit(m31));
        if (std::abs(m31) < kGimbalThreshold) {
            e.x = std::atan2(m32, m33);
            e.z = std::atan2(m21, m11);
        } else {
            e.x = 0;
            e.z = std::atan2(-m12, m22);
        }
        break;
    case EulerOrder::YZX:
        e.z = std::asin(clampUnit(m21));
        if (std::abs(m21) < kGimbalThreshold) {
            e.x = std::atan2(-m23, m22);
            e.y = std::atan2(-m31, m11);
        } else {
            e.x = 0;
            e.y = std::atan2(m13, m33);
        }
        break;
    case EulerOrder::XZY:
        e.z = std::asin(-clampUnit(m12));
        if (std::abs(m12) < kGimbalThreshold) {
            e.x = std::atan2(m32, m22);
            e.y = std::atan2(m13, m11);
        } else {
            e.x = std::atan2(-m23, m33);
            e.y = 0;
        }
        break;
    }
    return e;
}

glm::dvec3 eulerFromQuat(const Quat& q, EulerOrder order) { return eulerFromMatrix(matrixFromQuat(q), order); }

double angleBetween(const Quat& a, const Quat& b)
{
    return 2 * std::acos(std::abs(std::clamp(dot(a, b), -1.0, 1.0)));
}

Quat slerpFlat(const Quat& a, const Quat& b, double t)
{
    if (a == b) return a;
    Quat q1 = b;
    double cosine = dot(a, q1);
    if (cosine < 0) {
        q1 = -q1;
        cosine = -cosine;
    }
    double s = 1 - t;
    if (t == 1 || t == 0) {
        // The same result as the general branches below, without their acos and sines:
        // sin(0) is 0 and sin(theta) / sin(theta) is 1, so the slerp branch returns the end
        // quaternion exactly and the lerp branch returns it normalised. An additive layer's
        // final step, base * add, is a slerpFlat at 1 on every node of every frame.
        const Quat& end = t == 1 ? q1 : a;
        if (cosine < 0.9995) return end;
        const double f = 1 / std::sqrt(end.x * end.x + end.y * end.y + end.z * end.z + end.w * end.w);
        return {end.x * f, end.y * f, end.z * f, end.w * f};
    }
    if (cosine < 0.9995) {
        const double theta = std::acos(cosine);
        const double sine = std::sin(theta);
        s = std::sin(s * theta) / sine;
        t = std::sin(t * theta) / sine;
        return {a.x * s + q1.x * t, a.y * s + q1.y * t, a.z * s + q1.z * t, a.w * s + q1.w * t};
    }
    Quat r{a.x * s + q1.x * t, a.y * s + q1.y * t, a.z * s + q1.z * t, a.w * s + q1.w * t};
    const double f = 1 / std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w);
    return {r.x * f, r.y * f, r.z * f, r.w * f};
}

}  // namespace kinema
