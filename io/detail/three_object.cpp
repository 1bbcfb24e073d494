#include "io/detail/three_object.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>

#include "io/detail/matrix_decompose.h"
#include "io/gltf_import.h"
#include "model/rotation.h"

namespace kinema::detail {

namespace {
using nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw ImportError(where + ": " + what); }

std::vector<double> numbers(const json& j, std::size_t count, const std::string& where)
{
    if (!j.is_array() || j.size() < count) fail(where, "is not an array of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) {
        if (!j[i].is_number() || !std::isfinite(j[i].get<double>())) fail(where + "[" + std::to_string(i) + "]", "is not a finite number");
        out.push_back(j[i].get<double>());
    }
    return out;
}

// Mesh.updateMorphTargets: the first morph attribute's entries, named by their `name`
// or their index.
std::map<std::string, int> geometryMorphNames(const json& geometry)
{
    std::map<std::string, int> out;
    if (!geometry.is_object() || !geometry.contains("data") || !geometry["data"].is_object()) return out;
    const json& data = geometry["data"];
    if (!data.contains("morphAttributes") || !data["morphAttributes"].is_object() || data["morphAttributes"].empty()) return out;
    const json& first = data["morphAttributes"].begin().value();
    if (!first.is_array()) return out;
    for (std::size_t m = 0; m < first.size(); ++m) {
        std::string name = std::to_string(m);
        if (first[m].is_object() && first[m].contains("name") && first[m]["name"].is_string() && !first[m]["name"].get<std::string>().empty())
            name = first[m]["name"].get<std::string>();
        out.emplace(name, static_cast<int>(m));
    }
    return out;
}
}  // namespace

bool isObjectLoaderJson(const json& file)
{
    return file.is_object() && file.contains("object") && file["object"].is_object() && file.contains("metadata") &&
           file["metadata"].is_object() && file["metadata"].contains("type") && file["metadata"]["type"] == "Object";
}

ThreeObjectScene readThreeObjects(const json& file, const std::string& where)
{
    ThreeObjectScene out;
    std::map<std::string, const json*> geometries;
    if (file.contains("geometries") && file["geometries"].is_array())
        for (const json& g : file["geometries"])
            if (g.is_object() && g.contains("uuid") && g["uuid"].is_string()) geometries.emplace(g["uuid"].get<std::string>(), &g);
    std::map<std::string, std::size_t> clipIndex;
    if (file.contains("animations") && file["animations"].is_array())
        for (std::size_t i = 0; i < file["animations"].size(); ++i) {
            const json& c = file["animations"][i];
            if (c.is_object() && c.contains("uuid") && c["uuid"].is_string()) clipIndex.emplace(c["uuid"].get<std::string>(), i);
        }
    out.clipRoots.assign(file.contains("animations") && file["animations"].is_array() ? file["animations"].size() : 0, 0);
    std::vector<bool> rootSet(out.clipRoots.size(), false);

    struct Pending {
        const json* object;
        NodeId parent;
        std::string path;
    };
    std::vector<Pending> stack{{&file["object"], kNoNode, "object"}};
    BindScene& bind = out.bind;
    while (!stack.empty()) {
        const Pending p = stack.back();
        stack.pop_back();
        const json& o = *p.object;
        if (!o.is_object()) fail(where + ": " + p.path, "is not an object");
        const int index = static_cast<int>(bind.scene.nodes.size());
        Node node;
        node.id = static_cast<NodeId>(index + 1);
        node.parent = p.parent;
        if (o.contains("name") && o["name"].is_string()) node.name = o["name"].get<std::string>();
        if (o.contains("matrix")) {
            if (!decomposeMatrix(numbers(o["matrix"], 16, where + ": " + p.path + ".matrix"), node))
                out.warnings.push_back(where + ": " + p.path + ".matrix: a column of zero length (scale 0) has no rotation to decompose; the rotation is taken as the identity");
            if (o.contains("matrixAutoUpdate") && o["matrixAutoUpdate"].is_boolean() && !o["matrixAutoUpdate"].get<bool>())
                out.warnings.push_back(where + ": " + p.path + ": matrixAutoUpdate is false: three.js keeps the matrix and ignores animated position, rotation and scale; Kinema plays them");
        } else {
            if (o.contains("position")) {
                const auto v = numbers(o["position"], 3, where + ": " + p.path + ".position");
                node.translation = {v[0], v[1], v[2]};
            }
            if (o.contains("rotation")) {  // Euler [x, y, z, order]
                const auto v = numbers(o["rotation"], 3, where + ": " + p.path + ".rotation");
                EulerOrder order = EulerOrder::XYZ;
                if (o["rotation"].size() > 3 && o["rotation"][3].is_string())
                    if (auto e = eulerOrderFromString(o["rotation"][3].get<std::string>())) order = *e;
                node.rotation = quatFromEuler({v[0], v[1], v[2]}, order);
            }
            if (o.contains("quaternion")) {
                const auto v = numbers(o["quaternion"], 4, where + ": " + p.path + ".quaternion");
                node.rotation = {v[0], v[1], v[2], v[3]};
            }
            if (o.contains("scale")) {
                const auto v = numbers(o["scale"], 3, where + ": " + p.path + ".scale");
                node.scale = {v[0], v[1], v[2]};
            }
        }
        if (o.contains("pivot"))
            out.warnings.push_back(where + ": " + p.path + ": a pivot: Kinema has none; the node rotates about its origin");
        std::map<std::string, int> morphs;
        if (o.contains("geometry") && o["geometry"].is_string())
            if (auto g = geometries.find(o["geometry"].get<std::string>()); g != geometries.end()) morphs = geometryMorphNames(*g->second);
        if (o.contains("morphTargetDictionary") && o["morphTargetDictionary"].is_object()) {
            morphs.clear();
            for (auto it = o["morphTargetDictionary"].begin(); it != o["morphTargetDictionary"].end(); ++it)
                if (it.value().is_number_integer() && it.value().get<long>() >= 0 && it.value().get<long>() < 100000)
                    morphs[it.key()] = it.value().get<int>();
        }
        std::size_t targets = 0;
        for (const auto& [name, i] : morphs) targets = std::max(targets, static_cast<std::size_t>(i) + 1);
        node.weights.assign(targets, 0.0);
        if (o.contains("morphTargetInfluences") && o["morphTargetInfluences"].is_array()) {
            const json& w = o["morphTargetInfluences"];
            if (w.size() > 100000) fail(where + ": " + p.path + ".morphTargetInfluences", "has more than 100000 entries");
            node.weights.resize(std::max(targets, w.size()), 0.0);
            for (std::size_t i = 0; i < w.size(); ++i) node.weights[i] = w[i].is_number() ? w[i].get<double>() : 0.0;
        }
        std::string uuid = o.contains("uuid") && o["uuid"].is_string() ? o["uuid"].get<std::string>() : "";
        bind.scene.nodes.push_back(node);
        bind.names.push_back(node.name);
        bind.uuids.push_back(uuid);
        bind.morphNames.push_back(morphs);
        bind.aliases.emplace_back();
        if (o.contains("animations") && o["animations"].is_array())
            for (const json& a : o["animations"])
                if (a.is_string())
                    if (auto c = clipIndex.find(a.get<std::string>()); c != clipIndex.end() && !rootSet[c->second]) {
                        out.clipRoots[c->second] = index;
                        rootSet[c->second] = true;
                    }
        if (o.contains("children")) {
            const json& children = o["children"];
            if (!children.is_array()) fail(where + ": " + p.path + ".children", "is not an array");
            for (std::size_t i = children.size(); i-- > 0;)
                stack.push_back({&children[i], node.id, p.path + ".children[" + std::to_string(i) + "]"});
        }
    }
    return out;
}

}  // namespace kinema::detail
