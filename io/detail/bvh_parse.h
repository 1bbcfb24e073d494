#pragma once
// BVH (Biovision hierarchy) text as it is written: HIERARCHY (ROOT / JOINT / End Site
// blocks with OFFSET and CHANNELS) and MOTION (Frames:, Frame Time:, one line of numbers
// per frame). The hierarchy is read with an explicit stack, so nesting depth costs no
// call stack; frames are read line by line and only as many are kept as the file has,
// whatever "Frames:" claims.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace kinema::detail {

// Axis 0, 1, 2 = X, Y, Z.
struct BvhChannel {
    bool rotation = false;
    int axis = 0;
};

struct BvhJoint {
    std::string name;            // "" for an End Site
    int parent = -1;             // index in BvhFile::joints
    glm::dvec3 offset{0.0};
    std::vector<BvhChannel> channels;
    std::size_t firstChannel = 0;  // its first value's column in a frame
    bool endSite = false;
    std::size_t line = 0;
};

struct BvhFile {
    std::vector<BvhJoint> joints;  // depth-first pre-order, as written
    std::size_t channelCount = 0;
    double frameTime = 0;
    std::vector<double> frames;  // frame f, column c at frames[f * channelCount + c]
    std::size_t frameCount = 0;
    std::vector<std::string> warnings;
};

// Throws ImportError (io/gltf_import.h): "take.bvh: line 57: frame 3 has 68 numbers; the
// hierarchy has 69 channels".
BvhFile parseBvh(std::string_view text, const std::string& name);

}  // namespace kinema::detail
