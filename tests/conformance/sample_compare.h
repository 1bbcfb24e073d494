#pragma once
// Compares two sample documents of the `kinema-cli sample --json` shape (one from Kinema,
// one from three.js's sample_gltf.mjs) clip by clip and node by node.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace kinema::conformance {

struct SampleTolerance {
    double units = 1e-5;    // translation, scale, weights: per component
    double degrees = 1e-3;  // rotations: the angle between the two (q and -q agree)
};

struct SampleDiff {
    double units = 0, degrees = 0;
    std::size_t compared = 0;
    std::vector<std::string> failures;  // the first few, each naming clip, node, time
};

SampleDiff compareSamples(const nlohmann::json& kinema, const nlohmann::json& three, const SampleTolerance& tolerance);

}  // namespace kinema::conformance
