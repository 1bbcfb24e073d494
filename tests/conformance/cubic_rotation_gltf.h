#pragma once
// What the conformance tests of rotation repair (repair_test) and exact cubic export
// (cubic_exact_test) share: a one-node CUBICSPLINE rotation glTF written from given keys,
// sample times, and the command runner that parses JSON output.
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "model/quat_curve.h"
#include "run_command.h"

namespace kinema::conformance {

// A file name of its own for each test (prefix, process, test name).
inline std::string testTemp(const std::string& prefix, const std::string& name)
{
    return ::testing::TempDir() + "/" + prefix + "-" + std::to_string(::getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "-" + name;
}

// Runs a command that prints JSON; a non-zero exit throws with its stderr.
inline nlohmann::json runJson(const std::string& command)
{
    const CommandResult r = runCommand(command);
    if (r.status != 0) throw std::runtime_error(command + "\nexit " + std::to_string(r.status) + ": " + r.err);
    return nlohmann::json::parse(r.out);
}

// n times from t0 to t1, comma-separated, exact to the double.
inline std::string timesList(double t0, double t1, int n)
{
    std::string s;
    for (int i = 0; i < n; ++i) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.17g", t0 + (t1 - t0) * i / (n - 1));
        s += (i ? "," : "") + std::string(buffer);
    }
    return s;
}

// RFC 4648 base64, written here so that test files do not depend on Kinema's own codec.
inline std::string base64(const std::string& bytes)
{
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) | static_cast<unsigned char>(bytes[i + 2]);
        out += {table[(v >> 18) & 63], table[(v >> 12) & 63], table[(v >> 6) & 63], table[v & 63]};
    }
    if (i + 1 == bytes.size()) {
        const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
        out += {table[(v >> 18) & 63], table[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == bytes.size()) {
        const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
        out += {table[(v >> 18) & 63], table[(v >> 12) & 63], table[(v >> 6) & 63], '='};
    }
    return out;
}

struct CubicRotationNames {
    std::string node, animation;
    std::string generator;  // empty: none
};

// One node, one CUBICSPLINE rotation sampler with the keys as given (float32, glTF's
// in-tangent, value, out-tangent per key), in a data: URI.
inline void writeCubicRotationGltf(const QuatCurve& curve, const std::string& path, const CubicRotationNames& names)
{
    using nlohmann::json;
    std::string bytes;
    auto put = [&](double v) {
        const float f = static_cast<float>(v);
        bytes.append(reinterpret_cast<const char*>(&f), sizeof f);
    };
    for (const QuatKey& k : curve.keys) put(k.time);
    const std::size_t timesBytes = bytes.size();
    for (const QuatKey& k : curve.keys)
        for (const Quat& q : {k.inTangent, k.value, k.outTangent}) {
            put(q.x);
            put(q.y);
            put(q.z);
            put(q.w);
        }
    const std::size_t n = curve.keys.size();
    json asset = {{"version", "2.0"}};
    if (!names.generator.empty()) asset["generator"] = names.generator;
    const json gltf = {
        {"asset", asset},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"name", names.node}}}},
        {"buffers", {{{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}}}},
        {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", timesBytes}},
                         {{"buffer", 0}, {"byteOffset", timesBytes}, {"byteLength", bytes.size() - timesBytes}}}},
        {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", n}, {"type", "SCALAR"},
                        {"min", {static_cast<float>(curve.keys.front().time)}}, {"max", {static_cast<float>(curve.keys.back().time)}}},
                       {{"bufferView", 1}, {"componentType", 5126}, {"count", 3 * n}, {"type", "VEC4"}}}},
        {"animations", {{{"name", names.animation},
                         {"samplers", {{{"input", 0}, {"output", 1}, {"interpolation", "CUBICSPLINE"}}}},
                         {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "rotation"}}}}}}}}}};
    std::ofstream(path) << gltf.dump();
}

}  // namespace kinema::conformance
