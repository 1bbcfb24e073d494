// The value rules of gltf_check.cpp's table, one function per kind of object. Each is given
// a JSON object; its required properties and references are the table's and not repeated.
#include "io/detail/gltf_check_rules.h"

#include <cmath>
#include <functional>
#include <map>
#include <regex>
#include <set>

namespace kinema::gltf::detail {

namespace {

// Bytes per element of an accessor; 0 when its type or component type is unknown.
long elementBytes(const json& accessor)
{
    static const std::map<std::string, long> components = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4},
                                                           {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
    static const std::map<long, long> sizes = {{5120, 1}, {5121, 1}, {5122, 2}, {5123, 2}, {5125, 4}, {5126, 4}};
    if (!accessor.contains("type") || !accessor["type"].is_string() || !accessor.contains("componentType") ||
        !accessor["componentType"].is_number_integer())
        return 0;
    const auto c = components.find(accessor["type"].get<std::string>());
    const auto z = sizes.find(accessor["componentType"].get<long>());
    return c == components.end() || z == sizes.end() ? 0 : c->second * z->second;
}

// A TRS matrix: last row (0, 0, 0, 1), non-zero scale, orthogonal columns (no shear).
bool decomposable(const json& m)
{
    double te[16];
    for (int i = 0; i < 16; ++i) {
        if (!m[static_cast<std::size_t>(i)].is_number()) return false;
        te[i] = m[static_cast<std::size_t>(i)].get<double>();
    }
    if (te[3] != 0 || te[7] != 0 || te[11] != 0 || te[15] != 1) return false;
    double len[3];
    for (int c = 0; c < 3; ++c) len[c] = std::sqrt(te[c * 4] * te[c * 4] + te[c * 4 + 1] * te[c * 4 + 1] + te[c * 4 + 2] * te[c * 4 + 2]);
    if (len[0] == 0 || len[1] == 0 || len[2] == 0) return false;
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b) {
            const double d = te[a * 4] * te[b * 4] + te[a * 4 + 1] * te[b * 4 + 1] + te[a * 4 + 2] * te[b * 4 + 2];
            if (std::abs(d) > 1e-4 * len[a] * len[b]) return false;
        }
    return true;
}

bool validAttribute(const std::string& name)
{
    static const std::regex pattern("^(POSITION|NORMAL|TANGENT|(TEXCOORD|COLOR|JOINTS|WEIGHTS)_(0|[1-9][0-9]*)|_.*)$");
    return std::regex_match(name, pattern);
}

// Two runs of decimal digits compared as numbers, however long (std::stoi would throw).
bool greater(const std::string& a, const std::string& b)
{
    const auto digits = [](const std::string& s) { return s.substr(std::min(s.find_first_not_of('0'), s.size())); };
    const std::string x = digits(a), y = digits(b);
    return x.size() != y.size() ? x.size() > y.size() : x > y;
}

bool zfarNotAboveZnear(const json& p)
{
    return p.contains("zfar") && p.contains("znear") && p["zfar"].is_number() && p["znear"].is_number() &&
           p["zfar"].get<double>() <= p["znear"].get<double>();
}

}  // namespace

void rootRules(Checker& c, const json& root, const std::string&)
{
    std::set<std::string> used;
    for (const char* list : {"extensionsUsed", "extensionsRequired"})
        if (const json* l = c.array(root, list, "", false)) {
            std::set<std::string> seen;
            for (const json& e : *l)
                if (e.is_string() && !seen.insert(e.get<std::string>()).second) c.problem(list, "names \"" + e.get<std::string>() + "\" twice");
        }
    if (root.contains("extensionsUsed") && root["extensionsUsed"].is_array())
        for (const json& e : root["extensionsUsed"])
            if (e.is_string()) used.insert(e.get<std::string>());
    if (root.contains("extensionsRequired") && root["extensionsRequired"].is_array()) {
        if (!root.contains("extensionsUsed")) c.problem("extensionsRequired", "needs extensionsUsed");
        for (const json& e : root["extensionsRequired"])
            if (e.is_string() && !used.count(e.get<std::string>())) c.problem("extensionsRequired", "\"" + e.get<std::string>() + "\" is not in extensionsUsed");
    }
    // Every "extensions" object anywhere: its values are objects, its names declared.
    std::function<void(const json&, const std::string&)> walk = [&](const json& j, const std::string& where) {
        if (j.is_object()) {
            for (auto it = j.begin(); it != j.end(); ++it) {
                const std::string w = Checker::dot(where, it.key());
                if (it.key() == "extensions" && it->is_object()) {
                    for (auto e = it->begin(); e != it->end(); ++e) {
                        if (!e->is_object()) c.problem(Checker::dot(w, e.key()), std::string("is ") + Checker::kindOf(*e) + ", not an object");
                        if (!used.count(e.key())) c.problem(Checker::dot(w, e.key()), "the extension is not declared in extensionsUsed");
                    }
                } else if (it.key() != "extras") {
                    walk(*it, w);
                }
            }
        } else if (j.is_array()) {
            for (std::size_t i = 0; i < j.size(); ++i) walk(j[i], Checker::at(where, i));
        }
    };
    walk(root, "");
}

void assetRules(Checker& c, const json& a, const std::string&)
{
    if (!a.contains("version")) return;
    static const std::regex pattern("^([0-9]+)\\.([0-9]+)$");
    std::smatch m;
    const std::string version = a["version"].is_string() ? a["version"].get<std::string>() : "";
    if (!std::regex_match(version, m, pattern)) {
        c.problem("asset.version", a["version"].dump() + " is not of the form \"2.0\"");
        return;
    }
    if (m[1] != "2") c.problem("asset.version", "major version " + m[1].str() + " is not glTF 2");
    if (a.contains("minVersion") && a["minVersion"].is_string()) {
        std::smatch mv;
        const std::string min = a["minVersion"].get<std::string>();
        if (!std::regex_match(min, mv, pattern) || greater(mv[1], m[1]) || (mv[1] == m[1] && greater(mv[2], m[2])))
            c.problem("asset.minVersion", "\"" + min + "\" is greater than the version or malformed");
    }
}

void accessorRules(Checker& c, const json& a, const std::string& w)
{
    if (a.contains("byteOffset") && !a.contains("bufferView")) c.problem(Checker::dot(w, "byteOffset"), "needs a bufferView");
    if (a.contains("normalized") && !a["normalized"].is_boolean())
        c.problem(Checker::dot(w, "normalized"), std::string("is ") + Checker::kindOf(a["normalized"]) + ", not a boolean");
    else if (a.value("normalized", false) && a.contains("componentType") && (a["componentType"] == 5126 || a["componentType"] == 5125))
        c.problem(Checker::dot(w, "normalized"), "only byte and short components may be normalized");
}

void animationSamplerRules(Checker& c, const json& sampler, const std::string& where)
{
    // The spec allows byteStride only for vertex attributes; the validator reports
    // ANIMATION_SAMPLER_ACCESSOR_WITH_BYTESTRIDE. Kinema, like three.js, still reads the
    // data with the stride.
    for (const char* key : {"input", "output"}) {
        const json* accessor = c.indexed("accessors", sampler, key);
        if (!accessor) continue;
        const json* view = c.indexed("bufferViews", *accessor, "bufferView");
        if (!view || !view->contains("byteStride")) continue;
        std::string what = "accessor " + sampler[key].dump() + " is in bufferViews[" + (*accessor)["bufferView"].dump() +
                           "], which defines byteStride: glTF forbids byteStride for animation data";
        if ((*view)["byteStride"] != json(elementBytes(*accessor)))
            what += "; Kinema reads it with the stride, but three.js r187 takes the whole interleaved array as the keys and "
                    "plays this sampler wrongly, or hangs (Kinema's export writes it packed)";
        c.problem(Checker::dot(where, key), what);
    }
}

void bufferRules(Checker& c, const json& b, const std::string& w)
{
    c.number(b, "byteLength", w, true);
    if (b.contains("uri")) return;
    if (!c.glb() || w != "buffers[0]")
        c.problem(w, "has no uri, which only the first buffer of a .glb may lack");
    else if (!c.glbHasBin())
        c.problem(w, "refers to the GLB's BIN chunk, which the file does not have");
}

void bufferViewRules(Checker& c, const json& v, const std::string& w)
{
    c.number(v, "byteLength", w, true);
    c.number(v, "byteOffset", w, false);
    if (v.contains("byteStride")) {
        const json& s = v["byteStride"];
        if (!s.is_number_integer() || s.get<long long>() < 4 || s.get<long long>() > 252 || s.get<long long>() % 4)
            c.problem(Checker::dot(w, "byteStride"), "must be a multiple of 4 from 4 to 252");
        else if (v.contains("byteLength") && v["byteLength"].is_number() && s.get<double>() > v["byteLength"].get<double>())
            c.problem(Checker::dot(w, "byteStride"), "is greater than the view's byteLength");
        if (v.contains("target") && v["target"] == 34963) c.problem(Checker::dot(w, "byteStride"), "an index buffer view (target 34963) cannot have a stride");
    }
    // The view must fit in its buffer's declared length.
    if (const json* b = c.indexed("buffers", v, "buffer"))
        if (b->contains("byteLength") && (*b)["byteLength"].is_number() && v.contains("byteLength") && v["byteLength"].is_number()) {
            const double offset = v.contains("byteOffset") && v["byteOffset"].is_number() ? v["byteOffset"].get<double>() : 0.0;
            const double end = offset + v["byteLength"].get<double>();
            if (end > (*b)["byteLength"].get<double>()) c.problem(w, "runs past the end of its buffer");
        }
}

void cameraRules(Checker& c, const json& camera, const std::string& w)
{
    if (!camera.contains("type")) return;
    const std::string type = camera["type"].is_string() ? camera["type"].get<std::string>() : "";
    if (type != "perspective" && type != "orthographic") {
        c.problem(Checker::dot(w, "type"), "must be \"perspective\" or \"orthographic\"");
        return;
    }
    if (camera.contains(type == "perspective" ? "orthographic" : "perspective")) c.problem(w, "has both perspective and orthographic");
    c.required(camera, type.c_str(), w);
}

void perspectiveRules(Checker& c, const json& p, const std::string& pw)
{
    for (const char* key : {"yfov", "znear", "aspectRatio", "zfar"}) c.number(p, key, pw, true);
    if (zfarNotAboveZnear(p)) c.problem(pw, "zfar is not greater than znear");
}

void orthographicRules(Checker& c, const json& p, const std::string& pw)
{
    c.number(p, "xmag", pw, false, true);
    c.number(p, "ymag", pw, false, true);
    if (zfarNotAboveZnear(p)) c.problem(pw, "zfar is not greater than znear");
}

void imageRules(Checker& c, const json& im, const std::string& w)
{
    if (im.contains("uri") == im.contains("bufferView")) c.problem(w, "needs exactly one of uri and bufferView");
    if (im.contains("bufferView") && !im.contains("mimeType")) c.problem(Checker::dot(w, "bufferView"), "needs a mimeType");
    if (im.contains("mimeType") && im["mimeType"] != "image/png" && im["mimeType"] != "image/jpeg")
        c.problem(Checker::dot(w, "mimeType"), im["mimeType"].dump() + " is not image/png or image/jpeg");
    if (!im.contains("uri") || !im["uri"].is_string()) return;
    const std::string uri = im["uri"].get<std::string>();
    const bool png = uri.rfind("data:image/png;base64,", 0) == 0, jpeg = uri.rfind("data:image/jpeg;base64,", 0) == 0;
    if (uri.rfind("data:", 0) == 0 && !png && !jpeg) {
        c.problem(Checker::dot(w, "uri"), "a data: URI that is not base64 PNG or JPEG");
    } else if (png || jpeg) {
        // The first bytes say what the image is: PNG starts 89 50 4E 47, JPEG FF D8 FF.
        const std::string head = uri.substr(uri.find(',') + 1, 8);
        const bool looksPng = head.rfind("iVBORw0K", 0) == 0, looksJpeg = head.rfind("/9j/", 0) == 0;
        if ((png && !looksPng) || (jpeg && !looksJpeg))
            c.problem(Checker::dot(w, "uri"), std::string("the data is not a ") + (png ? "PNG" : "JPEG") + " image as its media type says");
        if (im.contains("mimeType") && im["mimeType"].is_string() && im["mimeType"].get<std::string>() != (png ? "image/png" : "image/jpeg"))
            c.problem(Checker::dot(w, "mimeType"), im["mimeType"].dump() + " does not match the data URI's media type");
    }
}

void meshRules(Checker& c, const json& m, const std::string& w)
{
    if (!m.contains("primitives") || !m["primitives"].is_array()) return;
    long targets = -1;
    for (const json& prim : m["primitives"]) {
        if (!prim.is_object()) continue;
        const long here = prim.contains("targets") && prim["targets"].is_array() ? static_cast<long>(prim["targets"].size()) : 0;
        if (targets >= 0 && here != targets) c.problem(w, "its primitives have different numbers of morph targets");
        targets = here;
    }
    if (m.contains("weights") && m["weights"].is_array() && targets >= 0 && static_cast<long>(m["weights"].size()) != targets)
        c.problem(Checker::dot(w, "weights"), "has " + std::to_string(m["weights"].size()) + " weights for " + std::to_string(targets) + " morph targets");
}

void primitiveRules(Checker& c, const json& prim, const std::string& pw)
{
    const std::string aw = Checker::dot(pw, "attributes");
    const bool attributes = prim.contains("attributes") && prim["attributes"].is_object();
    if (attributes && prim["attributes"].empty()) c.problem(aw, "is empty");
    if (attributes)
        for (auto a = prim["attributes"].begin(); a != prim["attributes"].end(); ++a)
            if (!validAttribute(a.key())) c.problem(Checker::dot(aw, a.key()), "is not a glTF attribute name");
    if (!prim.contains("targets") || !prim["targets"].is_array()) return;
    const json& list = prim["targets"];
    for (std::size_t k = 0; k < list.size(); ++k) {
        const json& target = list[k];
        const std::string tw = Checker::at(Checker::dot(pw, "targets"), k);
        if (!target.is_object()) continue;
        if (target.empty()) c.problem(tw, "is empty");
        for (auto a = target.begin(); a != target.end(); ++a) {
            const std::string& name = a.key();
            if (name != "POSITION" && name != "NORMAL" && name != "TANGENT" && name.rfind("TEXCOORD_", 0) != 0 && name.rfind("COLOR_", 0) != 0 &&
                name[0] != '_')
                c.problem(Checker::dot(tw, name), "is not a morph target attribute");
            if (!attributes || !prim["attributes"].contains(name)) c.problem(Checker::dot(tw, name), "has no base attribute in the primitive");
        }
    }
}

void nodeRules(Checker& c, const json& n, const std::string& w)
{
    if (n.contains("matrix") && (n.contains("translation") || n.contains("rotation") || n.contains("scale")))
        c.problem(w, "has both a matrix and translation/rotation/scale");
    if (n.contains("matrix") && n["matrix"].is_array() && n["matrix"].size() == 16 && !decomposable(n["matrix"]))
        c.problem(Checker::dot(w, "matrix"), "cannot be decomposed into translation, rotation and scale");
    if (n.contains("skin") && !n.contains("mesh")) c.problem(Checker::dot(w, "skin"), "needs a mesh");
    if (n.contains("weights") && !n.contains("mesh")) c.problem(Checker::dot(w, "weights"), "needs a mesh");
    for (const char* key : {"translation", "rotation", "scale", "matrix", "weights"})
        if (const json* v = c.array(n, key, w))
            for (std::size_t k = 0; k < v->size(); ++k)
                if (!(*v)[k].is_number() || !std::isfinite((*v)[k].get<double>())) c.problem(Checker::at(Checker::dot(w, key), k), "is not a finite number");
    if (n.contains("rotation") && n["rotation"].is_array() && n["rotation"].size() == 4) {
        double len = 0;
        for (const json& q : n["rotation"])
            if (q.is_number()) len += q.get<double>() * q.get<double>();
        if (std::abs(std::sqrt(len) - 1) > 5e-4) c.problem(Checker::dot(w, "rotation"), "is not a unit quaternion");
    }
    if (!n.contains("weights") || !n["weights"].is_array()) return;
    if (!n.contains("mesh") || !n["mesh"].is_number_unsigned() || n["mesh"].get<std::size_t>() >= c.count("meshes")) return;
    const json& mesh = c.root()["meshes"][n["mesh"].get<std::size_t>()];
    std::size_t targets = 0;
    if (mesh.contains("primitives") && mesh["primitives"].is_array() && !mesh["primitives"].empty() && mesh["primitives"][0].contains("targets") &&
        mesh["primitives"][0]["targets"].is_array())
        targets = mesh["primitives"][0]["targets"].size();
    if (n["weights"].size() != targets)
        c.problem(Checker::dot(w, "weights"), "has " + std::to_string(n["weights"].size()) + " weights for " + std::to_string(targets) + " morph targets");
}

void sceneRules(Checker& c, const json& scene, const std::string& w)
{
    if (!scene.contains("nodes") || !scene["nodes"].is_array()) return;
    std::set<long long> children;
    if (c.root().contains("nodes") && c.root()["nodes"].is_array())
        for (const json& n : c.root()["nodes"])
            if (n.is_object() && n.contains("children") && n["children"].is_array())
                for (const json& child : n["children"])
                    if (child.is_number_integer()) children.insert(child.get<long long>());
    const json& nodes = scene["nodes"];
    for (std::size_t k = 0; k < nodes.size(); ++k)
        if (nodes[k].is_number_integer() && children.count(nodes[k].get<long long>()))
            c.problem(Checker::at(Checker::dot(w, "nodes"), k), "is a child of another node, not a root");
}

}  // namespace kinema::gltf::detail
