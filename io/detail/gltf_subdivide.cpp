#include "io/detail/gltf_subdivide.h"

#include <algorithm>
#include <cstring>

namespace kinema::gltf {

using nlohmann::json;

namespace {

constexpr int kUnsignedShort = 5123, kUnsignedInt = 5125, kFloat = 5126;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

class Writer {
public:
    Writer(json& j, std::string& bin) : j_(j), bin_(bin) {}

    // glTF 2.0 section 3.6.2.4: accessor offsets aligned to the component size; 4 covers all.
    int add(const void* data, std::size_t bytes, int componentType, const char* type, std::size_t count, int target)
    {
        while (bin_.size() % 4) bin_.push_back('\0');
        if (!j_.contains("bufferViews") || !j_["bufferViews"].is_array()) j_["bufferViews"] = json::array();
        if (!j_.contains("accessors") || !j_["accessors"].is_array()) j_["accessors"] = json::array();
        json& views = j_["bufferViews"];
        views.push_back({{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}, {"target", target}});
        bin_.append(static_cast<const char*>(data), bytes);
        j_["accessors"].push_back({{"bufferView", views.size() - 1}, {"componentType", componentType}, {"count", count}, {"type", type}});
        return static_cast<int>(j_["accessors"].size() - 1);
    }

    int floats(const std::vector<float>& v, const char* type, int comps, bool bounds)
    {
        const int a = add(v.data(), v.size() * sizeof(float), kFloat, type, v.size() / static_cast<std::size_t>(comps), kArrayBuffer);
        if (bounds) {  // POSITION accessors must have min and max (glTF 2.0 section 3.7.2.1)
            json lo = json::array(), hi = json::array();
            for (int c = 0; c < comps; ++c) {
                float mn = v.empty() ? 0 : v[static_cast<std::size_t>(c)], mx = mn;
                for (std::size_t i = static_cast<std::size_t>(c); i < v.size(); i += static_cast<std::size_t>(comps)) {
                    mn = std::min(mn, v[i]);
                    mx = std::max(mx, v[i]);
                }
                lo.push_back(mn);
                hi.push_back(mx);
            }
            j_["accessors"][static_cast<std::size_t>(a)]["min"] = lo;
            j_["accessors"][static_cast<std::size_t>(a)]["max"] = hi;
        }
        return a;
    }

    int joints(const std::vector<float>& v)
    {
        std::vector<std::uint16_t> u(v.size());
        for (std::size_t i = 0; i < v.size(); ++i) u[i] = static_cast<std::uint16_t>(v[i]);
        return add(u.data(), u.size() * 2, kUnsignedShort, "VEC4", u.size() / 4, kArrayBuffer);
    }

    int indices(const std::vector<std::uint32_t>& v) { return add(v.data(), v.size() * 4, kUnsignedInt, "SCALAR", v.size(), kElementArrayBuffer); }

private:
    json& j_;
    std::string& bin_;
};

void replacePrimitive(json& p, const RenderPrimitive& r, Writer& w, const std::string& who, std::vector<std::string>& warnings)
{
    json& at = p["attributes"];
    std::vector<std::string> dropped;
    for (auto it = at.begin(); it != at.end(); ++it)
        if (it.key() != "POSITION" && it.key() != "NORMAL" && it.key() != "TEXCOORD_0" && it.key() != "JOINTS_0" && it.key() != "WEIGHTS_0")
            dropped.push_back(it.key());
    json fresh = json::object();
    fresh["POSITION"] = w.floats(r.positions, "VEC3", 3, true);
    fresh["NORMAL"] = w.floats(r.normals, "VEC3", 3, false);
    if (!r.uvs.empty()) fresh["TEXCOORD_0"] = w.floats(r.uvs, "VEC2", 2, false);
    if (!r.weights.empty()) {
        fresh["JOINTS_0"] = w.joints(r.joints);
        fresh["WEIGHTS_0"] = w.floats(r.weights, "VEC4", 4, false);
    }
    at = std::move(fresh);
    p["indices"] = w.indices(r.indices);
    p.erase("mode");  // triangles
    if (p.contains("targets") && p["targets"].is_array()) {
        for (std::size_t t = 0; t < p["targets"].size(); ++t) {
            json target = json::object();
            if (t < r.morphPositions.size()) target["POSITION"] = w.floats(r.morphPositions[t], "VEC3", 3, true);
            if (t < r.morphNormals.size() && !r.morphNormals[t].empty()) target["NORMAL"] = w.floats(r.morphNormals[t], "VEC3", 3, false);
            if (p["targets"][t].is_object() && p["targets"][t].contains("TANGENT")) dropped.push_back("targets[" + std::to_string(t) + "].TANGENT");
            p["targets"][t] = std::move(target);
        }
    }
    if (!dropped.empty()) {
        std::string list;
        for (const auto& d : dropped) list += (list.empty() ? "" : ", ") + d;
        warnings.push_back(who + ": refined without " + list + " (subdivision carries POSITION, NORMAL, TEXCOORD_0, JOINTS_0, WEIGHTS_0 and morph targets)");
    }
}

}  // namespace

void subdivideMeshes(json& j, std::string& bin, const Document& doc, SubdivisionChoice choice, std::vector<std::string>& warnings)
{
    const SubdivisionMarks marks = subdivisionMarks(*doc.source);
    bool any = false;
    for (std::size_t m = 0; m < marks.meshes.size(); ++m) any = any || refinementOf(marks, m, choice).level > 0;
    warnings.insert(warnings.end(), marks.warnings.begin(), marks.warnings.end());
    if (!any) {
        warnings.push_back(choice.all || marks.meshes.empty() ? "no mesh to subdivide"
                                                              : "no mesh is marked as a subdivision cage (extras.kinema.subdivision); --subdivide-all refines every mesh");
        return;
    }
    RenderAsset cage = renderAsset(*doc.source, *doc.scene);
    for (const std::string& warning : cage.warnings) warnings.push_back(warning + " (kept unrefined)");
    cage.warnings.clear();
    const RenderAsset refined = subdivideAsset(std::move(cage), marks, choice, true);
    Writer w(j, bin);
    for (std::size_t m = 0; m < refined.meshes.size() && m < j["meshes"].size(); ++m) {
        const SubdivisionMark how = refinementOf(marks, m, choice);
        if (how.level == 0) continue;
        json& mesh = j["meshes"][m];
        for (const RenderPrimitive& r : refined.meshes[m].primitives) {
            if (r.indices.empty()) {
                warnings.push_back("meshes[" + std::to_string(m) + "].primitives[" + std::to_string(r.index) + "]: no triangle with area; kept unrefined");
                continue;
            }
            replacePrimitive(mesh["primitives"][r.index], r, w, "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(r.index) + "]", warnings);
        }
        if (mesh.contains("extras") && mesh["extras"].is_object() && mesh["extras"].contains("kinema") && mesh["extras"]["kinema"].is_object()) {
            mesh["extras"]["kinema"].erase("subdivision");
            if (mesh["extras"]["kinema"].empty()) mesh["extras"].erase("kinema");
            if (mesh["extras"].empty()) mesh.erase("extras");
        }
    }
}

}  // namespace kinema::gltf
