#include "io/detail/three_bind.h"

#include <unordered_map>

#include "io/detail/node_names.h"

namespace kinema::detail {

BindScene bindSceneOf(const Scene& scene, bool sanitise)
{
    BindScene out;
    out.scene = scene;
    for (const Node& n : scene.nodes) out.names.push_back(sanitise ? gltf::sanitizeNodeName(n.name) : n.name);
    out.uuids.assign(scene.nodes.size(), "");
    out.morphNames.assign(scene.nodes.size(), {});
    out.aliases.assign(scene.nodes.size(), "");
    return out;
}

std::vector<int> preorder(const Scene& scene, int root)
{
    std::unordered_map<NodeId, int> index;
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) index[scene.nodes[i].id] = static_cast<int>(i);
    std::vector<std::vector<int>> children(scene.nodes.size());
    std::vector<int> roots;
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        auto parent = index.find(scene.nodes[i].parent);
        if (scene.nodes[i].parent == kNoNode || parent == index.end())
            roots.push_back(static_cast<int>(i));
        else
            children[static_cast<std::size_t>(parent->second)].push_back(static_cast<int>(i));
    }
    std::vector<int> order, stack;
    const std::vector<int>& top = root < 0 ? roots : children[static_cast<std::size_t>(root)];
    for (auto it = top.rbegin(); it != top.rend(); ++it) stack.push_back(*it);
    std::vector<bool> seen(scene.nodes.size(), false);  // a parent cycle must not loop forever
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        if (seen[static_cast<std::size_t>(n)]) continue;
        seen[static_cast<std::size_t>(n)] = true;
        order.push_back(n);
        const auto& c = children[static_cast<std::size_t>(n)];
        for (auto it = c.rbegin(); it != c.rend(); ++it) stack.push_back(*it);
    }
    return order;
}

int findThreeNode(const BindScene& bind, int root, const std::vector<int>& order, const std::string& name)
{
    auto matches = [&](int n) {
        const auto i = static_cast<std::size_t>(n);
        return bind.names[i] == name || (!bind.uuids[i].empty() && bind.uuids[i] == name);
    };
    if (root >= 0 && (name.empty() || name == "." || matches(root))) return root;
    if (root < 0 && (name.empty() || name == ".")) return -1;
    for (int n : order)
        if (matches(n)) return n;
    if (!bind.aliases.empty())
        for (int n : order)
            if (!bind.aliases[static_cast<std::size_t>(n)].empty() && bind.aliases[static_cast<std::size_t>(n)] == name) return n;
    return -1;
}

}  // namespace kinema::detail
