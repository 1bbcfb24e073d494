#include "model/scene.h"

#include <algorithm>

namespace kinema {

int Scene::indexOf(NodeId id) const
{
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].id == id) return static_cast<int>(i);
    return -1;
}

NodeId Scene::nextFreeId() const
{
    NodeId maxId = kNoNode;
    for (const Node& node : nodes) maxId = std::max(maxId, node.id);
    return maxId + 1;
}

}  // namespace kinema
