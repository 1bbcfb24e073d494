#pragma once
// The scene a document animates: nodes with stable ids, names, parents and rest TRS.
// A node's index is its position in `nodes` (for an imported glTF, its glTF node index);
// tracks and parents refer to nodes by id, which survives reordering.
#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "model/quat.h"

namespace kinema {

using NodeId = std::uint32_t;
inline constexpr NodeId kNoNode = 0;  // ids start at 1

struct Node {
    NodeId id = kNoNode;
    std::string name;
    NodeId parent = kNoNode;
    glm::dvec3 translation{0.0};
    Quat rotation;
    glm::dvec3 scale{1.0};
    std::vector<double> weights;  // rest morph target weights
    bool operator==(const Node&) const = default;
};

struct Scene {
    std::vector<Node> nodes;
    bool operator==(const Scene&) const = default;

    // -1 when no node has this id.
    int indexOf(NodeId id) const;
    NodeId nextFreeId() const;
};

}  // namespace kinema
