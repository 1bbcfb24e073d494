#include "io/detail/node_names.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "model/document.h"

namespace kinema::gltf {

std::string sanitizeNodeName(const std::string& name)
{
    std::string out;
    for (char c : name) {
        if (c == '[' || c == ']' || c == '.' || c == ':' || c == '/') continue;
        out += std::isspace(static_cast<unsigned char>(c)) ? '_' : c;
    }
    return out;
}

namespace {

std::string nameOf(const nlohmann::json& o)
{
    return o.is_object() && o.contains("name") && o["name"].is_string() ? o["name"].get<std::string>() : std::string();
}

const nlohmann::json* listOf(const nlohmann::json& j, const char* key)
{
    return j.is_object() && j.contains(key) && j[key].is_array() ? &j[key] : nullptr;
}

// "base_12" -> {"base", 12}; {"", 0} when the name has no _<digits> suffix.
std::pair<std::string, long> splitSuffix(const std::string& name)
{
    const auto underscore = name.find_last_of('_');
    if (underscore == std::string::npos || underscore == 0 || underscore + 1 == name.size() || name.size() - underscore > 10)
        return {};
    for (std::size_t i = underscore + 1; i < name.size(); ++i)
        if (!std::isdigit(static_cast<unsigned char>(name[i]))) return {};
    return {name.substr(0, underscore), std::stol(name.substr(underscore + 1))};
}

}  // namespace

LoaderNames loaderNames(const nlohmann::json& j)
{
    LoaderNames out;
    if (const auto* scenes = listOf(j, "scenes"))
        for (const auto& s : *scenes)
            if (!nameOf(s).empty()) out.first.push_back(nameOf(s));

    // A camera or light is named right after the node it is attached to; one whose name
    // is its node's takes a suffix then and cannot take the node's name. Any other may
    // be named before a node of its name is.
    const nlohmann::json* nodes = listOf(j, "nodes");
    auto attachedOnlyToItsNamesake = [&](const std::string& name, auto&& refersToIt) {
        bool any = false;
        if (nodes)
            for (const auto& n : *nodes)
                if (refersToIt(n)) {
                    if (sanitizeNodeName(nameOf(n)) != sanitizeNodeName(name)) return false;
                    any = true;
                }
        return any;
    };
    auto add = [&](const std::string& name, auto&& refersToIt) {
        (attachedOnlyToItsNamesake(name, refersToIt) ? out.later : out.first).push_back(name);
    };
    if (const auto* cameras = listOf(j, "cameras"))
        for (std::size_t i = 0; i < cameras->size(); ++i) {
            const std::string n = nameOf((*cameras)[i]);
            if (n.empty()) continue;
            add(n, [i](const nlohmann::json& node) {
                return node.is_object() && node.contains("camera") && node["camera"].is_number_unsigned() && node["camera"].get<std::size_t>() == i;
            });
        }
    if (j.is_object() && j.contains("extensions") && j["extensions"].is_object() && j["extensions"].contains("KHR_lights_punctual"))
        if (const auto* lights = listOf(j["extensions"]["KHR_lights_punctual"], "lights"))
            for (std::size_t i = 0; i < lights->size(); ++i) {
                const std::string n = nameOf((*lights)[i]);
                add(n.empty() ? "light_" + std::to_string(i) : n, [i](const nlohmann::json& node) {
                    if (!node.is_object() || !node.contains("extensions") || !node["extensions"].is_object()) return false;
                    const nlohmann::json& e = node["extensions"];
                    return e.contains("KHR_lights_punctual") && e["KHR_lights_punctual"].is_object() &&
                           e["KHR_lights_punctual"].contains("light") && e["KHR_lights_punctual"]["light"].is_number_unsigned() &&
                           e["KHR_lights_punctual"]["light"].get<std::size_t>() == i;
                });
            }
    if (const auto* meshes = listOf(j, "meshes"))
        for (std::size_t i = 0; i < meshes->size(); ++i) {
            const nlohmann::json& m = (*meshes)[i];
            const std::string n = nameOf(m).empty() ? "mesh_" + std::to_string(i) : nameOf(m);
            std::size_t primitives = 1;
            if (const auto* p = listOf(m, "primitives")) primitives = std::max<std::size_t>(1, p->size());
            out.later.insert(out.later.end(), primitives, n);
        }
    return out;
}

UniqueNames uniqueNodeNames(const std::vector<std::string>& names, const std::vector<bool>& needsName, const LoaderNames& others)
{
    // How many times the loader will be asked for each sanitised name: the k-th request
    // after the first gets "<name>_k", so "<name>_1" .. "<name>_<count-1>" are generated.
    // Of nodes sharing a name only the first keeps it, so nodes count once per name.
    std::map<std::string, long> requests;
    for (const auto& n : names)
        if (!n.empty()) requests[sanitizeNodeName(n)] = 1;
    for (const auto& n : others.first) ++requests[sanitizeNodeName(n)];
    for (const auto& n : others.later) ++requests[sanitizeNodeName(n)];
    std::set<std::string> taken;
    for (const auto& n : others.first) taken.insert(sanitizeNodeName(n));
    // Sanitised names later nodes keep as they are, so a rename never takes one.
    std::multiset<std::string> ahead;
    for (const auto& n : names)
        if (!n.empty()) ahead.insert(sanitizeNodeName(n));

    auto generated = [&](const std::string& n) {
        const auto [base, k] = splitSuffix(n);
        if (base.empty()) return false;
        const auto it = requests.find(base);
        return it != requests.end() && k < it->second;
    };
    auto acceptable = [&](const std::string& n) { return !n.empty() && !taken.count(n) && !generated(n); };

    UniqueNames out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::string& original = names[i];
        const std::string sanitized = sanitizeNodeName(original);
        if (!original.empty()) ahead.erase(ahead.find(sanitized));
        const bool wanted = !original.empty() || (i < needsName.size() && needsName[i]);
        std::string written = original;
        if (wanted && !acceptable(sanitized)) {
            const std::string stem = sanitized.empty() ? "node" : sanitized;
            for (long k = std::max<long>(1, requests.count(stem) ? requests[stem] : 0);; ++k) {
                written = stem + "_" + std::to_string(k);
                if (acceptable(written) && !ahead.count(written)) break;
            }
            out.changes.push_back(original.empty()
                                      ? "node " + std::to_string(i) + ": unnamed and animated, written as \"" + written +
                                            "\" so that three.js JSON clips can name it"
                                      : "node " + std::to_string(i) + ": \"" + original + "\" written as \"" + written +
                                            "\" so that three.js's GLTFLoader binds every track to its own node");
        }
        const std::string loaded = sanitizeNodeName(written);
        if (!loaded.empty()) taken.insert(loaded);
        out.names.push_back(written);
        out.loaded.push_back(loaded);
    }
    return out;
}

UniqueNames exportNodeNames(const Document& doc, const nlohmann::json& gltf)
{
    const Scene& scene = *doc.scene;
    std::vector<std::string> names;
    for (const Node& n : scene.nodes) names.push_back(n.name);
    std::vector<bool> animated(names.size(), false);
    const NodeLookup lookup(scene);
    for (const auto& clip : doc.clips)
        for (const auto& track : clip->tracks) {
            const int index = lookup.indexOf(track->node);
            if (index >= 0) animated[static_cast<std::size_t>(index)] = true;
        }
    return uniqueNodeNames(names, animated, loaderNames(gltf));
}

}  // namespace kinema::gltf
