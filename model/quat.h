#pragma once
// Quaternions as three.js and glTF store them: (x, y, z, w). Plain struct so that the
// component order can never be confused with glm's (w, x, y, z) constructor.
#include <cmath>

namespace kinema {

struct Quat {
    double x = 0, y = 0, z = 0, w = 1;
    bool operator==(const Quat&) const = default;
};

inline double dot(const Quat& a, const Quat& b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
inline double norm(const Quat& q) { return std::sqrt(dot(q, q)); }
inline Quat operator-(const Quat& q) { return {-q.x, -q.y, -q.z, -q.w}; }
inline Quat operator+(const Quat& a, const Quat& b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
inline Quat operator*(const Quat& q, double s) { return {q.x * s, q.y * s, q.z * s, q.w * s}; }
inline Quat conjugate(const Quat& q) { return {-q.x, -q.y, -q.z, q.w}; }

// three.js Quaternion.normalize: a zero quaternion becomes the identity.
inline Quat normalize(const Quat& q)
{
    const double n = norm(q);
    if (n == 0) return {};
    return q * (1.0 / n);
}

// Hamilton product a * b (three.js Quaternion.multiplyQuaternions).
inline Quat multiply(const Quat& a, const Quat& b)
{
    return {a.x * b.w + a.w * b.x + a.y * b.z - a.z * b.y,
            a.y * b.w + a.w * b.y + a.z * b.x - a.x * b.z,
            a.z * b.w + a.w * b.z + a.x * b.y - a.y * b.x,
            a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

}  // namespace kinema
