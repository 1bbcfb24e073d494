#include "io/render_asset.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/detail/base64.h"
#include "io/detail/gltf_uri.h"

namespace kinema {

namespace {

using nlohmann::json;

struct Bad : std::runtime_error {
    using std::runtime_error::runtime_error;
};

int components(const std::string& type)
{
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4" || type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}

int componentSize(int componentType)
{
    switch (componentType) {
    case 5120: case 5121: return 1;
    case 5122: case 5123: return 2;
    case 5125: case 5126: return 4;
    default: return 0;
    }
}

// One component, normalised as glTF 2.0 section 3.11 says when `normalized`.
double component(const unsigned char* p, int componentType, bool normalized)
{
    switch (componentType) {
    case 5120: { std::int8_t v; std::memcpy(&v, p, 1); return normalized ? std::max(v / 127.0, -1.0) : v; }
    case 5121: { std::uint8_t v; std::memcpy(&v, p, 1); return normalized ? v / 255.0 : v; }
    case 5122: { std::int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(v / 32767.0, -1.0) : v; }
    case 5123: { std::uint16_t v; std::memcpy(&v, p, 2); return normalized ? v / 65535.0 : v; }
    case 5125: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    default: { float v; std::memcpy(&v, p, 4); return v; }
    }
}

class Reader {
public:
    Reader(const json& j, const SourceAsset& source) : j_(j), source_(source) {}

    // Accessor `index` as count * components doubles; `comps` is what the caller needs.
    std::vector<double> accessor(const json& indexValue, int comps) const
    {
        if (!indexValue.is_number_integer()) throw Bad("accessor index is not an integer");
        const long index = indexValue.get<long>();
        const json& all = j_.value("accessors", json::array());
        if (index < 0 || static_cast<std::size_t>(index) >= all.size()) throw Bad("accessor " + std::to_string(index) + " does not exist");
        const json& a = all[static_cast<std::size_t>(index)];
        const std::string who = "accessor " + std::to_string(index) + ": ";
        const int n = components(a.value("type", std::string()));
        const int type = a.value("componentType", 0);
        const int size = componentSize(type);
        const long count = a.value("count", -1L);
        if (n != comps) throw Bad(who + "has " + std::to_string(n) + " components, " + std::to_string(comps) + " expected");
        if (size == 0) throw Bad(who + "unknown componentType " + std::to_string(type));
        if (count < 0 || count > (1L << 28)) throw Bad(who + "bad count");
        const bool normalized = a.value("normalized", false);
        std::vector<double> out(static_cast<std::size_t>(count) * static_cast<std::size_t>(n), 0.0);
        if (a.contains("bufferView"))
            readView(a["bufferView"], a.value("byteOffset", 0L), static_cast<std::size_t>(count), n, type, normalized, 0, out, who);
        if (a.contains("sparse")) {
            const json& s = a["sparse"];
            const long sc = s.value("count", 0L);
            if (sc < 0 || sc > count) throw Bad(who + "bad sparse count");
            const json& si = s.value("indices", json::object());
            const json& sv = s.value("values", json::object());
            std::vector<double> idx(static_cast<std::size_t>(sc));
            readView(si.value("bufferView", json()), si.value("byteOffset", 0L), static_cast<std::size_t>(sc), 1,
                     si.value("componentType", 5125), false, 0, idx, who + "sparse indices: ");
            std::vector<double> vals(static_cast<std::size_t>(sc) * static_cast<std::size_t>(n));
            readView(sv.value("bufferView", json()), sv.value("byteOffset", 0L), static_cast<std::size_t>(sc), n, type, normalized, 0,
                     vals, who + "sparse values: ");
            for (std::size_t k = 0; k < idx.size(); ++k) {
                const double e = idx[k];
                if (e < 0 || e >= static_cast<double>(count)) throw Bad(who + "sparse index out of range");
                for (int c = 0; c < n; ++c)
                    out[static_cast<std::size_t>(e) * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] =
                        vals[k * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)];
            }
        }
        for (double v : out)
            if (!std::isfinite(v)) throw Bad(who + "holds a value that is not finite");
        return out;
    }

    // The bytes of buffer view `v` (for images).
    std::string viewBytes(const json& v) const
    {
        const View view = bufferView(v, "image: ");
        return std::string(reinterpret_cast<const char*>(view.data), view.length);
    }

private:
    struct View {
        const unsigned char* data = nullptr;
        std::size_t length = 0;
        std::size_t stride = 0;
    };

    View bufferView(const json& v, const std::string& who) const
    {
        if (!v.is_number_integer()) throw Bad(who + "no bufferView");
        const json& views = j_.value("bufferViews", json::array());
        const long vi = v.get<long>();
        if (vi < 0 || static_cast<std::size_t>(vi) >= views.size()) throw Bad(who + "bufferView " + std::to_string(vi) + " does not exist");
        const json& bv = views[static_cast<std::size_t>(vi)];
        const long b = bv.value("buffer", -1L);
        if (b < 0 || static_cast<std::size_t>(b) >= source_.buffers.size()) throw Bad(who + "buffer " + std::to_string(b) + " is not loaded");
        const std::string& bytes = source_.buffers[static_cast<std::size_t>(b)];
        const long offset = bv.value("byteOffset", 0L);
        const long length = bv.value("byteLength", -1L);
        if (offset < 0 || length < 0 || static_cast<std::size_t>(offset + length) > bytes.size())
            throw Bad(who + "bufferView " + std::to_string(vi) + " lies outside its buffer");
        View view;
        view.data = reinterpret_cast<const unsigned char*>(bytes.data()) + offset;
        view.length = static_cast<std::size_t>(length);
        view.stride = static_cast<std::size_t>(std::max(0L, bv.value("byteStride", 0L)));
        return view;
    }

    void readView(const json& v, long byteOffset, std::size_t count, int n, int type, bool normalized, std::size_t, std::vector<double>& out,
                  const std::string& who) const
    {
        const View view = bufferView(v, who);
        const int size = componentSize(type);
        if (size == 0) throw Bad(who + "unknown componentType");
        const std::size_t element = static_cast<std::size_t>(size) * static_cast<std::size_t>(n);
        const std::size_t stride = view.stride ? view.stride : element;
        if (byteOffset < 0) throw Bad(who + "negative byteOffset");
        if (count > 0 && static_cast<std::size_t>(byteOffset) + (count - 1) * stride + element > view.length)
            throw Bad(who + "reads past the end of its bufferView");
        for (std::size_t e = 0; e < count; ++e) {
            const unsigned char* p = view.data + static_cast<std::size_t>(byteOffset) + e * stride;
            for (int c = 0; c < n; ++c)
                out[e * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] = component(p + c * size, type, normalized);
        }
    }

    const json& j_;
    const SourceAsset& source_;
};

std::vector<float> floats(const std::vector<double>& v)
{
    std::vector<float> f(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) f[i] = static_cast<float>(v[i]);
    return f;
}

// Area-weighted vertex normals, for a primitive the file gives none (glTF 2.0 section
// 3.7.2.1 asks for flat normals; smooth ones read better in a preview and need no split).
std::vector<float> smoothNormals(const std::vector<float>& p, const std::vector<std::uint32_t>& idx)
{
    std::vector<float> n(p.size(), 0.0f);
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
        const std::size_t a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
        const float ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
        const float vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
        const float nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        for (std::size_t k : {a, b, c}) {
            n[k] += nx;
            n[k + 1] += ny;
            n[k + 2] += nz;
        }
    }
    for (std::size_t k = 0; k + 2 < n.size(); k += 3) {
        const float len = std::sqrt(n[k] * n[k] + n[k + 1] * n[k + 1] + n[k + 2] * n[k + 2]);
        if (len > 0) {
            n[k] /= len;
            n[k + 1] /= len;
            n[k + 2] /= len;
        } else {
            n[k + 1] = 1.0f;
        }
    }
    return n;
}

std::vector<std::uint32_t> triangles(int mode, std::size_t vertices, std::vector<std::uint32_t> idx, bool indexed)
{
    if (!indexed) {
        idx.resize(vertices);
        for (std::size_t i = 0; i < vertices; ++i) idx[i] = static_cast<std::uint32_t>(i);
    }
    if (mode == 4) return idx;
    std::vector<std::uint32_t> out;
    for (std::size_t i = 2; i < idx.size(); ++i) {
        if (mode == 5) {  // strip: every other triangle flips to keep the winding
            if (i % 2 == 0) out.insert(out.end(), {idx[i - 2], idx[i - 1], idx[i]});
            else out.insert(out.end(), {idx[i - 1], idx[i - 2], idx[i]});
        } else {  // fan
            out.insert(out.end(), {idx[0], idx[i - 1], idx[i]});
        }
    }
    return out;
}

RenderPrimitive primitive(const Reader& r, const json& p, const json& j, std::size_t targetCount)
{
    RenderPrimitive out;
    const json& at = p.value("attributes", json::object());
    if (!at.contains("POSITION")) throw Bad("has no POSITION");
    out.positions = floats(r.accessor(at["POSITION"], 3));
    const std::size_t n = out.vertexCount();
    auto sized = [n](std::vector<float> v, std::size_t per, const char* what) {
        if (v.size() != n * per) throw Bad(std::string(what) + " has a different count from POSITION");
        return v;
    };
    std::vector<std::uint32_t> idx;
    const bool indexed = p.contains("indices");
    if (indexed) {
        for (double v : r.accessor(p["indices"], 1)) {
            if (v < 0 || v >= static_cast<double>(n)) throw Bad("an index points past the vertices");
            idx.push_back(static_cast<std::uint32_t>(v));
        }
    }
    out.indices = triangles(p.value("mode", 4), n, std::move(idx), indexed);
    if (at.contains("NORMAL")) out.normals = sized(floats(r.accessor(at["NORMAL"], 3)), 3, "NORMAL");
    else out.normals = smoothNormals(out.positions, out.indices);
    if (at.contains("TEXCOORD_0")) out.uvs = sized(floats(r.accessor(at["TEXCOORD_0"], 2)), 2, "TEXCOORD_0");
    if (at.contains("JOINTS_0") && at.contains("WEIGHTS_0")) {
        out.joints = sized(floats(r.accessor(at["JOINTS_0"], 4)), 4, "JOINTS_0");
        out.weights = sized(floats(r.accessor(at["WEIGHTS_0"], 4)), 4, "WEIGHTS_0");
    }
    const json& targets = p.value("targets", json::array());
    for (std::size_t t = 0; t < targetCount; ++t) {
        const json& tg = t < targets.size() ? targets[t] : json::object();
        out.morphPositions.push_back(tg.contains("POSITION") ? sized(floats(r.accessor(tg["POSITION"], 3)), 3, "a target's POSITION")
                                                             : std::vector<float>(n * 3, 0.0f));
        out.morphNormals.push_back(tg.contains("NORMAL") ? sized(floats(r.accessor(tg["NORMAL"], 3)), 3, "a target's NORMAL")
                                                         : std::vector<float>());
    }
    if (p.contains("material") && p["material"].is_number_integer()) {
        const json& mats = j.value("materials", json::array());
        const long m = p["material"].get<long>();
        if (m >= 0 && static_cast<std::size_t>(m) < mats.size()) {
            const json& pbr = mats[static_cast<std::size_t>(m)].value("pbrMetallicRoughness", json::object());
            const json& f = pbr.value("baseColorFactor", json::array());
            if (f.is_array() && f.size() == 4)
                for (int c = 0; c < 4; ++c)
                    if (f[static_cast<std::size_t>(c)].is_number()) out.baseColor[c] = f[static_cast<std::size_t>(c)].get<float>();
            const json& tex = pbr.value("baseColorTexture", json::object());
            const json& textures = j.value("textures", json::array());
            const long ti = tex.value("index", -1L);
            if (ti >= 0 && static_cast<std::size_t>(ti) < textures.size() && !out.uvs.empty())
                out.image = static_cast<int>(textures[static_cast<std::size_t>(ti)].value("source", -1L));
        }
    }
    return out;
}

RenderImage image(const Reader& r, const json& im, const SourceAsset& source)
{
    RenderImage out;
    out.mimeType = im.value("mimeType", std::string());
    if (im.contains("bufferView")) {
        out.bytes = r.viewBytes(im["bufferView"]);
        return out;
    }
    const std::string uri = im.value("uri", std::string());
    const gltf::UriCheck check = gltf::checkUri(uri);
    if (check.kind == gltf::UriKind::Data) {
        const auto comma = uri.find(',');
        if (comma == std::string::npos) throw Bad("a data: URI without data");
        if (auto bytes = base64Decode(std::string_view(uri).substr(comma + 1))) out.bytes = std::move(*bytes);
        else throw Bad("a data: URI that is not base64");
    } else if (check.kind == gltf::UriKind::Inside || check.kind == gltf::UriKind::Outside) {
        try {
            out.bytes = readFile(check.absolute ? check.path : source.folder + "/" + check.path);
        } catch (const std::exception& e) {
            throw Bad(e.what());
        }
    } else {
        throw Bad("\"" + uri + "\" is not a local file");
    }
    return out;
}

}  // namespace

RenderAsset renderAsset(const SourceAsset& source, const Scene& scene)
{
    RenderAsset out;
    out.nodeMesh.assign(scene.nodes.size(), -1);
    out.nodeSkin.assign(scene.nodes.size(), -1);
    if (source.empty()) return out;
    json j;
    try {
        j = json::parse(source.gltfJson);
    } catch (const json::exception& e) {
        out.warnings.push_back(std::string("the kept glTF is not valid JSON: ") + e.what());
        return out;
    }
    if (!j.is_object()) return out;
    const Reader r(j, source);
    const NodeLookup lookup(scene);
    const auto sceneIndex = [&](long gltfNode) { return gltfNode < 0 ? -1 : lookup.indexOf(static_cast<NodeId>(gltfNode + 1)); };

    // Each part on its own: a JSON value of the wrong type (json::value on an array
    // throws) costs that part only, with a warning, never the rest.
    const auto guarded = [&out](const std::string& who, const auto& work) {
        try {
            work();
        } catch (const std::exception& e) {
            out.warnings.push_back(who + ": " + e.what() + "; not drawn");
        }
    };
    const json none = json::array();
    const auto array = [&j, &none](const char* key) -> const json& {
        auto it = j.find(key);
        return it != j.end() && it->is_array() ? *it : none;
    };
    const json& meshes = array("meshes");
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        RenderMesh mesh;
        guarded("meshes[" + std::to_string(m) + "]", [&] {
            mesh.name = meshes[m].value("name", std::string());
            const json& prims = meshes[m].value("primitives", json::array());
            std::size_t targets = 0;
            for (const json& p : prims) targets = std::max(targets, p.value("targets", json::array()).size());
            for (const json& w : meshes[m].value("weights", json::array())) mesh.weights.push_back(w.is_number() ? w.get<double>() : 0.0);
            mesh.weights.resize(targets, 0.0);
            for (std::size_t k = 0; k < prims.size(); ++k) {
                const std::string who = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(k) + "]: ";
                try {
                    const int mode = prims[k].value("mode", 4);
                    if (mode < 4 || mode > 6) {
                        out.warnings.push_back(who + "points and lines are not drawn");
                        continue;
                    }
                    mesh.primitives.push_back(primitive(r, prims[k], j, targets));
                    mesh.primitives.back().index = k;
                } catch (const std::exception& e) {
                    out.warnings.push_back(who + e.what() + "; not drawn");
                }
            }
        });
        out.meshes.push_back(std::move(mesh));
    }
    const json& skins = array("skins");
    for (std::size_t s = 0; s < skins.size(); ++s) {
        RenderSkin skin;
        guarded("skins[" + std::to_string(s) + "]", [&] {
            for (const json& jn : skins[s].value("joints", json::array())) skin.joints.push_back(jn.is_number_integer() ? sceneIndex(jn.get<long>()) : -1);
            skin.inverseBind.assign(skin.joints.size(), glm::dmat4(1.0));
            if (skins[s].contains("inverseBindMatrices")) {
                const std::vector<double> mats = r.accessor(skins[s]["inverseBindMatrices"], 16);
                for (std::size_t k = 0; k < skin.joints.size() && (k + 1) * 16 <= mats.size(); ++k)
                    for (int c = 0; c < 16; ++c) skin.inverseBind[k][c / 4][c % 4] = mats[k * 16 + static_cast<std::size_t>(c)];
            }
        });
        skin.inverseBind.resize(skin.joints.size(), glm::dmat4(1.0));
        out.skins.push_back(std::move(skin));
    }
    const json& images = array("images");
    for (std::size_t i = 0; i < images.size(); ++i) {
        out.images.emplace_back();
        guarded("images[" + std::to_string(i) + "]", [&] { out.images.back() = image(r, images[i], source); });
    }
    const json& nodes = array("nodes");
    for (std::size_t g = 0; g < nodes.size(); ++g) {
        const int i = sceneIndex(static_cast<long>(g));
        if (i < 0 || !nodes[g].is_object()) continue;
        guarded("nodes[" + std::to_string(g) + "]", [&] {
            const long mesh = nodes[g].value("mesh", -1L);
            const long skin = nodes[g].value("skin", -1L);
            if (mesh >= 0 && static_cast<std::size_t>(mesh) < out.meshes.size()) out.nodeMesh[static_cast<std::size_t>(i)] = static_cast<int>(mesh);
            if (skin >= 0 && static_cast<std::size_t>(skin) < out.skins.size()) out.nodeSkin[static_cast<std::size_t>(i)] = static_cast<int>(skin);
        });
    }
    return out;
}

}  // namespace kinema
