#pragma once
// The scene a document animates: nodes with stable ids, names, parents and rest TRS.
// A node's index is its position in `nodes` (for an imported glTF, its glTF node index);
// tracks and parents refer to nodes by id, which survives reordering.
#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <unordered_map>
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

    // -1 when no node has this id. A linear search: for many look-ups use NodeLookup.
    int indexOf(NodeId id) const;
    NodeId nextFreeId() const;
};

// Id -> index for one scene, built once (binding a clip of 30,000 tracks to a scene of
// 10,000 nodes by linear search took 99 ms; with this, well under a millisecond).
class NodeLookup {
public:
    explicit NodeLookup(const Scene& scene);
    int indexOf(NodeId id) const;

private:
    std::unordered_map<NodeId, int> index_;
};

}  // namespace kinema
