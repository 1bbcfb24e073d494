#include "io/subdivision_mark.h"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace kinema {

using nlohmann::json;

namespace {

std::optional<SubdivisionMark> readMark(const json& mesh, std::size_t m, std::vector<std::string>& warnings)
{
    if (!mesh.is_object()) return std::nullopt;
    const auto extras = mesh.find("extras");
    if (extras == mesh.end() || !extras->is_object()) return std::nullopt;
    const auto kinema = extras->find("kinema");
    if (kinema == extras->end() || !kinema->is_object()) return std::nullopt;
    const auto sub = kinema->find("subdivision");
    if (sub == kinema->end()) return std::nullopt;
    const std::string who = "meshes[" + std::to_string(m) + "].extras.kinema.subdivision";
    if (!sub->is_object()) {
        warnings.push_back(who + " is not an object; the mesh is not a cage");
        return std::nullopt;
    }
    SubdivisionMark mark;
    const auto level = sub->find("level");
    if (level != sub->end()) {
        if (!level->is_number_integer() || level->get<long>() < 0 || level->get<long>() > kMaxSubdivLevel) {
            warnings.push_back(who + ".level must be an integer from 0 to " + std::to_string(kMaxSubdivLevel) + "; the mesh is not a cage");
            return std::nullopt;
        }
        mark.level = level->get<int>();
    }
    const auto scheme = sub->find("scheme");
    if (scheme != sub->end()) {
        if (*scheme == "catmark") mark.scheme = SubdivScheme::Catmark;
        else if (*scheme != "loop") {
            warnings.push_back(who + ".scheme must be \"loop\" or \"catmark\"; the mesh is not a cage");
            return std::nullopt;
        }
    }
    return mark;
}

}  // namespace

SubdivisionMarks subdivisionMarks(const SourceAsset& source)
{
    SubdivisionMarks out;
    if (source.empty()) return out;
    const json j = json::parse(source.gltfJson, nullptr, false);
    if (!j.is_object()) return out;
    const auto meshes = j.find("meshes");
    if (meshes == j.end() || !meshes->is_array()) return out;
    for (std::size_t m = 0; m < meshes->size(); ++m) out.meshes.push_back(readMark((*meshes)[m], m, out.warnings));
    return out;
}

std::vector<int> meshesOfNodes(const SourceAsset& source)
{
    std::vector<int> out;
    if (source.empty()) return out;
    const json j = json::parse(source.gltfJson, nullptr, false);
    if (!j.is_object() || !j.contains("nodes") || !j["nodes"].is_array()) return out;
    const std::size_t meshes = j.contains("meshes") && j["meshes"].is_array() ? j["meshes"].size() : 0;
    for (const json& n : j["nodes"]) {
        const long mesh = n.is_object() && n.contains("mesh") && n["mesh"].is_number_integer() ? n["mesh"].get<long>() : -1;
        out.push_back(mesh >= 0 && static_cast<std::size_t>(mesh) < meshes ? static_cast<int>(mesh) : -1);
    }
    return out;
}

SourceAsset withSubdivisionMark(const SourceAsset& source, int mesh, std::optional<SubdivisionMark> mark)
{
    json j = json::parse(source.gltfJson, nullptr, false);
    if (!j.is_object() || !j.contains("meshes") || !j["meshes"].is_array() || mesh < 0 || static_cast<std::size_t>(mesh) >= j["meshes"].size() ||
        !j["meshes"][static_cast<std::size_t>(mesh)].is_object())
        throw std::invalid_argument("the document has no mesh " + std::to_string(mesh));
    if (mark && (mark->level < 0 || mark->level > kMaxSubdivLevel))
        throw std::invalid_argument("subdivision level " + std::to_string(mark->level) + " is out of range (0 to " + std::to_string(kMaxSubdivLevel) + ")");
    json& m = j["meshes"][static_cast<std::size_t>(mesh)];
    if (mark) {
        if (!m.contains("extras") || !m["extras"].is_object()) m["extras"] = json::object();
        if (!m["extras"].contains("kinema") || !m["extras"]["kinema"].is_object()) m["extras"]["kinema"] = json::object();
        m["extras"]["kinema"]["subdivision"] = {{"level", mark->level}, {"scheme", toString(mark->scheme)}};
    } else if (m.contains("extras") && m["extras"].is_object() && m["extras"].contains("kinema") && m["extras"]["kinema"].is_object()) {
        m["extras"]["kinema"].erase("subdivision");
        if (m["extras"]["kinema"].empty()) m["extras"].erase("kinema");
        if (m["extras"].empty()) m.erase("extras");
    }
    SourceAsset out = source;
    out.gltfJson = j.dump();
    return out;
}

SubdivisionMark refinementOf(const SubdivisionMarks& marks, std::size_t mesh, SubdivisionChoice choice)
{
    const std::optional<SubdivisionMark> mark = mesh < marks.meshes.size() ? marks.meshes[mesh] : std::nullopt;
    SubdivisionMark out;
    if (mark) out.scheme = mark->scheme;
    if (choice.level < 0) out.level = mark ? mark->level : 0;
    else out.level = mark || choice.all ? choice.level : 0;
    return out;
}

RenderAsset subdivideAsset(RenderAsset asset, const SubdivisionMarks& marks, SubdivisionChoice choice, bool strict)
{
    asset.warnings.insert(asset.warnings.end(), marks.warnings.begin(), marks.warnings.end());
    for (std::size_t m = 0; m < asset.meshes.size(); ++m) {
        const SubdivisionMark how = refinementOf(marks, m, choice);
        if (how.level == 0) continue;
        for (RenderPrimitive& p : asset.meshes[m].primitives) {
            try {
                p = subdividePrimitive(p, how.level, how.scheme);
            } catch (const SubdivError& e) {
                const std::string who = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p.index) + "]: ";
                if (strict) throw SubdivError(who + e.what());
                asset.warnings.push_back(who + e.what() + "; shown unrefined");
            }
        }
    }
    return asset;
}

}  // namespace kinema
