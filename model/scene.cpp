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

NodeLookup::NodeLookup(const Scene& scene)
{
    index_.reserve(scene.nodes.size());
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) index_.emplace(scene.nodes[i].id, static_cast<int>(i));
}

int NodeLookup::indexOf(NodeId id) const
{
    auto it = index_.find(id);
    return it == index_.end() ? -1 : it->second;
}

}  // namespace kinema
