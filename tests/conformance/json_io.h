#pragma once
// Conversions between Kinema values and the JSON the Node scripts exchange, and short
// text forms of inputs for failure messages (17 digits: enough to reproduce a case).
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

#include "model/quat.h"

namespace kinema::conformance {

inline nlohmann::json toJson(const Quat& q)
{
    return nlohmann::json::array({q.x, q.y, q.z, q.w});
}
inline nlohmann::json toJson(const glm::dvec3& v)
{
    return nlohmann::json::array({v.x, v.y, v.z});
}

inline std::string text(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}
inline std::string text(const Quat& q)
{
    return "(" + text(q.x) + ", " + text(q.y) + ", " + text(q.z) + ", " + text(q.w) + ")";
}
inline std::string text(const glm::dvec3& v)
{
    return "(" + text(v.x) + ", " + text(v.y) + ", " + text(v.z) + ")";
}

}  // namespace kinema::conformance
