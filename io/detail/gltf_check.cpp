#include "io/detail/gltf_check.h"

#include <cmath>
#include <functional>
#include <map>
#include <regex>
#include <set>


namespace kinema::gltf {

using nlohmann::json;

namespace {

const char* kindOf(const json& j)
{
    switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "a number";
    }
}

class Structure {
public:
    Structure(const json& root, std::vector<std::string>& out) : root_(root), out_(out) {}

    void problem(const std::string& where, const std::string& what) { out_.push_back((where.empty() ? "the file" : where) + ": " + what); }

    static std::string at(const std::string& where, std::size_t i) { return where + "[" + std::to_string(i) + "]"; }
    static std::string dot(const std::string& where, const std::string& key) { return where.empty() ? key : where + "." + key; }

    // Top-level array `key`: an array, not empty, of objects. Returns nullptr if absent or bad.
    const json* collection(const std::string& key)
    {
        auto it = root_.find(key);
        if (it == root_.end()) return nullptr;
        if (!it->is_array()) {
            problem(key, std::string("is ") + kindOf(*it) + ", not an array");
            return nullptr;
        }
        if (it->empty()) problem(key, "is an empty array (leave it out instead)");
        for (std::size_t i = 0; i < it->size(); ++i)
            if (!(*it)[i].is_object()) problem(at(key, i), std::string("is ") + kindOf((*it)[i]) + ", not an object");
        return &*it;
    }

    std::size_t count(const std::string& key) const
    {
        auto it = root_.find(key);
        return it != root_.end() && it->is_array() ? it->size() : 0;
    }

    bool required(const json& obj, const char* key, const std::string& where)
    {
        if (!obj.is_object() || obj.contains(key)) return obj.is_object();
        problem(where, std::string("property '") + key + "' must be defined");
        return false;
    }

    // obj[key], if present, must index into the top-level `target` collection.
    void reference(const json& obj, const char* key, const std::string& where, const std::string& target)
    {
        if (!obj.is_object() || !obj.contains(key)) return;
        referenceValue(obj[key], dot(where, key), target, count(target));
    }

    void referenceValue(const json& v, const std::string& where, const std::string& target, std::size_t size)
    {
        if (!v.is_number_integer() || v.get<long long>() < 0)
            problem(where, std::string("is ") + kindOf(v) + (v.is_number() ? " that is not an index" : "") + ", not an index into " + target);
        else if (static_cast<std::size_t>(v.get<long long>()) >= size)
            problem(where, "refers to " + target + "[" + std::to_string(v.get<long long>()) + "], which does not exist");
    }

    // obj[key], if present, must be a non-empty array; returns it.
    const json* array(const json& obj, const char* key, const std::string& where, bool mayBeEmpty = false)
    {
        if (!obj.is_object() || !obj.contains(key)) return nullptr;
        const json& v = obj[key];
        if (!v.is_array()) {
            problem(dot(where, key), std::string("is ") + kindOf(v) + ", not an array");
            return nullptr;
        }
        if (v.empty() && !mayBeEmpty) problem(dot(where, key), "is an empty array");
        return &v;
    }

    const json* object(const json& obj, const char* key, const std::string& where)
    {
        if (!obj.is_object() || !obj.contains(key)) return nullptr;
        const json& v = obj[key];
        if (!v.is_object()) {
            problem(dot(where, key), std::string("is ") + kindOf(v) + ", not an object");
            return nullptr;
        }
        return &v;
    }

    void number(const json& obj, const char* key, const std::string& where, bool positive, bool nonZero = false)
    {
        if (!obj.is_object() || !obj.contains(key)) return;
        const json& v = obj[key];
        if (!v.is_number()) {
            problem(dot(where, key), std::string("is ") + kindOf(v) + ", not a number");
            return;
        }
        const double d = v.get<double>();
        if (!std::isfinite(d) || (positive && d <= 0) || (nonZero && d == 0)) problem(dot(where, key), "value " + v.dump() + " is out of range");
    }

    void run(bool glb, bool glbHasBin)
    {
        if (!root_.is_object()) {
            problem("", "the JSON is not an object");
            return;
        }
        asset();
        extensions();
        accessors();
        animations();
        buffers(glb, glbHasBin);
        bufferViews();
        cameras();
        images();
        materials();
        meshes();
        nodes();
        scenes();
        skins();
        if (const json* s = collection("samplers")) (void)s;
        if (const json* t = collection("textures"))
            for (std::size_t i = 0; i < t->size(); ++i) {
                reference((*t)[i], "sampler", at("textures", i), "samplers");
                reference((*t)[i], "source", at("textures", i), "images");
            }
    }

private:
    void asset()
    {
        if (!required(root_, "asset", "")) return;
        const json& a = root_["asset"];
        if (!a.is_object()) {
            problem("asset", std::string("is ") + kindOf(a) + ", not an object");
            return;
        }
        if (!required(a, "version", "asset")) return;
        static const std::regex pattern("^([0-9]+)\\.([0-9]+)$");
        std::smatch m;
        const std::string version = a["version"].is_string() ? a["version"].get<std::string>() : "";
        if (!std::regex_match(version, m, pattern)) {
            problem("asset.version", a["version"].dump() + " is not of the form \"2.0\"");
            return;
        }
        if (m[1] != "2") problem("asset.version", "major version " + m[1].str() + " is not glTF 2");
        if (a.contains("minVersion") && a["minVersion"].is_string()) {
            std::smatch mv;
            const std::string min = a["minVersion"].get<std::string>();
            if (!std::regex_match(min, mv, pattern) || std::stoi(mv[1]) > std::stoi(m[1]) ||
                (mv[1] == m[1] && std::stoi(mv[2]) > std::stoi(m[2])))
                problem("asset.minVersion", "\"" + min + "\" is greater than the version or malformed");
        }
    }

    void extensions()
    {
        std::set<std::string> used;
        for (const char* list : {"extensionsUsed", "extensionsRequired"})
            if (const json* l = array(root_, list, "", false)) {
                std::set<std::string> seen;
                for (const json& e : *l)
                    if (e.is_string() && !seen.insert(e.get<std::string>()).second)
                        problem(list, "names \"" + e.get<std::string>() + "\" twice");
            }
        if (const json* u = array(root_, "extensionsUsed", "", false))
            for (const json& e : *u)
                if (e.is_string()) used.insert(e.get<std::string>());
        if (const json* r = array(root_, "extensionsRequired", "", false)) {
            if (!root_.contains("extensionsUsed")) problem("extensionsRequired", "needs extensionsUsed");
            for (const json& e : *r)
                if (e.is_string() && !used.count(e.get<std::string>()))
                    problem("extensionsRequired", "\"" + e.get<std::string>() + "\" is not in extensionsUsed");
        }
        // Every "extensions" object anywhere: its values are objects, its names declared.
        std::function<void(const json&, const std::string&)> walk = [&](const json& j, const std::string& where) {
            if (j.is_object()) {
                for (auto it = j.begin(); it != j.end(); ++it) {
                    const std::string w = dot(where, it.key());
                    if (it.key() == "extensions" && it->is_object()) {
                        for (auto e = it->begin(); e != it->end(); ++e) {
                            if (!e->is_object()) problem(dot(w, e.key()), std::string("is ") + kindOf(*e) + ", not an object");
                            if (!used.count(e.key())) problem(dot(w, e.key()), "the extension is not declared in extensionsUsed");
                        }
                    } else if (it.key() != "extras") {
                        walk(*it, w);
                    }
                }
            } else if (j.is_array()) {
                for (std::size_t i = 0; i < j.size(); ++i) walk(j[i], at(where, i));
            }
        };
        walk(root_, "");
    }

    void accessors()
    {
        const json* list = collection("accessors");
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const json& a = (*list)[i];
            const std::string w = at("accessors", i);
            required(a, "componentType", w);
            required(a, "count", w);
            required(a, "type", w);
            reference(a, "bufferView", w, "bufferViews");
            if (a.is_object() && a.contains("byteOffset") && !a.contains("bufferView")) problem(dot(w, "byteOffset"), "needs a bufferView");
            if (a.is_object() && a.value("normalized", false) && a.contains("componentType") &&
                (a["componentType"] == 5126 || a["componentType"] == 5125))
                problem(dot(w, "normalized"), "only byte and short components may be normalized");
            if (const json* s = object(a, "sparse", w)) {
                const std::string sw = dot(w, "sparse");
                required(*s, "count", sw);
                if (required(*s, "indices", sw)) {
                    required((*s)["indices"], "bufferView", dot(sw, "indices"));
                    required((*s)["indices"], "componentType", dot(sw, "indices"));
                    reference((*s)["indices"], "bufferView", dot(sw, "indices"), "bufferViews");
                }
                if (required(*s, "values", sw)) {
                    required((*s)["values"], "bufferView", dot(sw, "values"));
                    reference((*s)["values"], "bufferView", dot(sw, "values"), "bufferViews");
                }
            }
        }
    }

    void animations()
    {
        const json* list = collection("animations");
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const json& a = (*list)[i];
            const std::string w = at("animations", i);
            required(a, "channels", w);
            required(a, "samplers", w);
            const json* samplers = array(a, "samplers", w);
            const std::size_t samplerCount = samplers ? samplers->size() : 0;
            if (const json* channels = array(a, "channels", w))
                for (std::size_t c = 0; c < channels->size(); ++c) {
                    const json& ch = (*channels)[c];
                    const std::string cw = at(dot(w, "channels"), c);
                    required(ch, "sampler", cw);
                    if (ch.is_object() && ch.contains("sampler"))
                        referenceValue(ch["sampler"], dot(cw, "sampler"), w + ".samplers", samplerCount);
                    if (required(ch, "target", cw)) {
                        required(ch["target"], "path", dot(cw, "target"));
                        reference(ch["target"], "node", dot(cw, "target"), "nodes");
                    }
                }
            if (samplers)
                for (std::size_t s = 0; s < samplers->size(); ++s) {
                    const std::string sw = at(dot(w, "samplers"), s);
                    required((*samplers)[s], "input", sw);
                    required((*samplers)[s], "output", sw);
                    reference((*samplers)[s], "input", sw, "accessors");
                    reference((*samplers)[s], "output", sw, "accessors");
                    for (const char* key : {"input", "output"}) stridedAnimationData((*samplers)[s], key, sw);
                }
        }
    }

    // The spec allows byteStride only for vertex attributes; the validator reports
    // ANIMATION_SAMPLER_ACCESSOR_WITH_BYTESTRIDE. Kinema, like three.js, still reads the
    // data with the stride.
    void stridedAnimationData(const json& sampler, const char* key, const std::string& where)
    {
        const json* accessors = indexed("accessors", sampler, key);
        if (!accessors) return;
        const json& accessor = *accessors;
        const json* view = indexed("bufferViews", accessor, "bufferView");
        if (!view || !view->contains("byteStride")) return;
        std::string what = "accessor " + sampler[key].dump() + " is in bufferViews[" + accessor["bufferView"].dump() +
                           "], which defines byteStride: glTF forbids byteStride for animation data";
        if ((*view)["byteStride"] != json(elementBytes(accessor)))
            what += "; Kinema reads it with the stride, but three.js r187 takes the whole interleaved array as the keys and "
                    "plays this sampler wrongly, or hangs (Kinema's export writes it packed)";
        problem(dot(where, key), what);
    }

    // Bytes per element of an accessor; 0 when its type or component type is unknown.
    static long elementBytes(const json& accessor)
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

    // root_[list][obj[key]] when obj[key] is a valid index and that element is an object.
    const json* indexed(const char* list, const json& obj, const char* key) const
    {
        if (!obj.is_object() || !obj.contains(key) || !obj[key].is_number_unsigned()) return nullptr;
        const auto it = root_.find(list);
        if (it == root_.end() || !it->is_array()) return nullptr;
        const std::size_t i = obj[key].get<std::size_t>();
        if (i >= it->size() || !(*it)[i].is_object()) return nullptr;
        return &(*it)[i];
    }

    void buffers(bool glb, bool glbHasBin)
    {
        const json* list = collection("buffers");
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const json& b = (*list)[i];
            const std::string w = at("buffers", i);
            required(b, "byteLength", w);
            number(b, "byteLength", w, true);
            if (b.is_object() && !b.contains("uri")) {
                if (!glb || i != 0)
                    problem(w, "has no uri, which only the first buffer of a .glb may lack");
                else if (!glbHasBin)
                    problem(w, "refers to the GLB's BIN chunk, which the file does not have");
            }
        }
    }

    void bufferViews()
    {
        const json* list = collection("bufferViews");
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const json& v = (*list)[i];
            const std::string w = at("bufferViews", i);
            required(v, "buffer", w);
            required(v, "byteLength", w);
            reference(v, "buffer", w, "buffers");
            number(v, "byteLength", w, true);
            if (v.is_object() && v.contains("byteStride")) {
                const json& s = v["byteStride"];
                if (!s.is_number_integer() || s.get<long long>() < 4 || s.get<long long>() > 252 || s.get<long long>() % 4)
                    problem(dot(w, "byteStride"), "must be a multiple of 4 from 4 to 252");
                else if (v.contains("byteLength") && v["byteLength"].is_number() && s.get<double>() > v["byteLength"].get<double>())
                    problem(dot(w, "byteStride"), "is greater than the view's byteLength");
                if (v.contains("target") && v["target"] == 34963) problem(dot(w, "byteStride"), "an index buffer view (target 34963) cannot have a stride");
            }
            // The view must fit in its buffer's declared length.
            if (v.is_object() && v.contains("buffer") && v["buffer"].is_number_unsigned() && v["buffer"].get<std::size_t>() < count("buffers")) {
                const json& b = root_["buffers"][v["buffer"].get<std::size_t>()];
                if (b.is_object() && b.contains("byteLength") && b["byteLength"].is_number() && v.contains("byteLength") && v["byteLength"].is_number()) {
                    const double end = v.value("byteOffset", 0.0) + v["byteLength"].get<double>();
                    if (end > b["byteLength"].get<double>()) problem(w, "runs past the end of its buffer");
                }
            }
        }
    }

    void cameras()
    {
        const json* list = collection("cameras");
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const json& c = (*list)[i];
            const std::string w = at("cameras", i);
            if (!required(c, "type", w)) continue;
            const std::string type = c["type"].is_string() ? c["type"].get<std::string>() : "";
            if (type != "perspective" && type != "orthographic") {
                problem(dot(w, "type"), "must be \"perspective\" or \"orthographic\"");
                continue;
            }
            if (c.contains(type == "perspective" ? "orthographic" : "perspective")) problem(w, "has both perspective and orthographic");
            if (!required(c, type.c_str(), w)) continue;
            const json& p = c[type];
            const std::string pw = dot(w, type);
            if (type == "perspective") {
                required(p, "yfov", pw);
                required(p, "znear", pw);
                number(p, "yfov", pw, true);
                number(p, "znear", pw, true);
                number(p, "aspectRatio", pw, true);
                number(p, "zfar", pw, true);
                if (p.is_object() && p.contains("zfar") && p.contains("znear") && p["zfar"].is_number() && p["znear"].is_number() &&
                    p["zfar"].get<double>() <= p["znear"].get<double>())
                    problem(pw, "zfar is not greater than znear");
            } else {
                for (const char* key : {"xmag", "ymag", "zfar", "znear"}) required(p, key, pw);
                number(p, "xmag", pw, false, true);
                number(p, "ymag", pw, false, true);
                if (p.is_object() && p.contains("zfar") && p.contains("znear") && p["zfar"].is_number() && p["znear"].is_number() &&
                    p["zfar"].get<double>() <= p["znear"].get<double>())
                    problem(pw, "zfar is not greater than znear");
            }
        }
    }

    void images()
    {
        const json* list = collection("images");
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const json& im = (*list)[i];
            const std::string w = at("images", i);
            if (!im.is_object()) continue;
            if (im.contains("uri") == im.contains("bufferView")) problem(w, "needs exactly one of uri and bufferView");
            if (im.contains("bufferView") && !im.contains("mimeType")) problem(dot(w, "bufferView"), "needs a mimeType");
            reference(im, "bufferView", w, "bufferViews");
            if (im.contains("mimeType") && im["mimeType"] != "image/png" && im["mimeType"] != "image/jpeg")
                problem(dot(w, "mimeType"), im["mimeType"].dump() + " is not image/png or image/jpeg");
            if (im.contains("uri") && im["uri"].is_string()) {
                const std::string uri = im["uri"].get<std::string>();
                const bool png = uri.rfind("data:image/png;base64,", 0) == 0, jpeg = uri.rfind("data:image/jpeg;base64,", 0) == 0;
                if (uri.rfind("data:", 0) == 0 && !png && !jpeg) {
                    problem(dot(w, "uri"), "a data: URI that is not base64 PNG or JPEG");
                } else if (png || jpeg) {
                    // The first bytes say what the image is: PNG starts 89 50 4E 47, JPEG FF D8 FF.
                    const std::string head = uri.substr(uri.find(',') + 1, 8);
                    const bool looksPng = head.rfind("iVBORw0K", 0) == 0, looksJpeg = head.rfind("/9j/", 0) == 0;
                    if ((png && !looksPng) || (jpeg && !looksJpeg))
                        problem(dot(w, "uri"), std::string("the data is not a ") + (png ? "PNG" : "JPEG") + " image as its media type says");
                    if (im.contains("mimeType") && im["mimeType"].is_string() && im["mimeType"].get<std::string>() != (png ? "image/png" : "image/jpeg"))
                        problem(dot(w, "mimeType"), im["mimeType"].dump() + " does not match the data URI's media type");
                }
            }
        }
    }

    void textureInfo(const json& holder, const char* key, const std::string& where)
    {
        if (const json* t = object(holder, key, where)) {
            required(*t, "index", dot(where, key));
            reference(*t, "index", dot(where, key), "textures");
        }
    }

    void materials()
    {
        const json* list = collection("materials");
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const json& m = (*list)[i];
            const std::string w = at("materials", i);
            for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"}) textureInfo(m, key, w);
            if (const json* p = object(m, "pbrMetallicRoughness", w)) {
                textureInfo(*p, "baseColorTexture", dot(w, "pbrMetallicRoughness"));
                textureInfo(*p, "metallicRoughnessTexture", dot(w, "pbrMetallicRoughness"));
            }
        }
    }

    static bool validAttribute(const std::string& name)
    {
        static const std::regex pattern("^(POSITION|NORMAL|TANGENT|(TEXCOORD|COLOR|JOINTS|WEIGHTS)_(0|[1-9][0-9]*)|_.*)$");
        return std::regex_match(name, pattern);
    }

    void meshes()
    {
        const json* list = collection("meshes");
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const json& m = (*list)[i];
            const std::string w = at("meshes", i);
            required(m, "primitives", w);
            const json* prims = array(m, "primitives", w);
            if (!prims) continue;
            long targets = -1;
            for (std::size_t p = 0; p < prims->size(); ++p) {
                const json& prim = (*prims)[p];
                const std::string pw = at(dot(w, "primitives"), p);
                if (!prim.is_object()) {
                    problem(pw, std::string("is ") + kindOf(prim) + ", not an object");
                    continue;
                }
                if (required(prim, "attributes", pw)) {
                    if (!prim["attributes"].is_object())
                        problem(dot(pw, "attributes"), std::string("is ") + kindOf(prim["attributes"]) + ", not an object");
                    else if (prim["attributes"].empty())
                        problem(dot(pw, "attributes"), "is empty");
                    else
                        for (auto a = prim["attributes"].begin(); a != prim["attributes"].end(); ++a) {
                            if (!validAttribute(a.key())) problem(dot(dot(pw, "attributes"), a.key()), "is not a glTF attribute name");
                            referenceValue(*a, dot(dot(pw, "attributes"), a.key()), "accessors", count("accessors"));
                        }
                }
                reference(prim, "indices", pw, "accessors");
                reference(prim, "material", pw, "materials");
                long here = 0;
                if (const json* t = array(prim, "targets", pw)) {
                    here = static_cast<long>(t->size());
                    for (std::size_t k = 0; k < t->size(); ++k) {
                        const std::string tw = at(dot(pw, "targets"), k);
                        if (!(*t)[k].is_object()) {
                            problem(tw, std::string("is ") + kindOf((*t)[k]) + ", not an object");
                            continue;
                        }
                        if ((*t)[k].empty()) problem(tw, "is empty");
                        for (auto a = (*t)[k].begin(); a != (*t)[k].end(); ++a) {
                            if (a.key() != "POSITION" && a.key() != "NORMAL" && a.key() != "TANGENT" && a.key().rfind("TEXCOORD_", 0) != 0 &&
                                a.key().rfind("COLOR_", 0) != 0 && a.key()[0] != '_')
                                problem(dot(tw, a.key()), "is not a morph target attribute");
                            if (!prim.contains("attributes") || !prim["attributes"].is_object() || !prim["attributes"].contains(a.key()))
                                problem(dot(tw, a.key()), "has no base attribute in the primitive");
                            referenceValue(*a, dot(tw, a.key()), "accessors", count("accessors"));
                        }
                    }
                }
                if (targets >= 0 && here != targets) problem(w, "its primitives have different numbers of morph targets");
                targets = here;
            }
            if (m.contains("weights") && m["weights"].is_array() && targets >= 0 && static_cast<long>(m["weights"].size()) != targets)
                problem(dot(w, "weights"), "has " + std::to_string(m["weights"].size()) + " weights for " + std::to_string(targets) + " morph targets");
        }
    }

    void nodes()
    {
        const json* list = collection("nodes");
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const json& n = (*list)[i];
            const std::string w = at("nodes", i);
            if (!n.is_object()) continue;
            reference(n, "camera", w, "cameras");
            reference(n, "mesh", w, "meshes");
            reference(n, "skin", w, "skins");
            if (const json* c = array(n, "children", w))
                for (std::size_t k = 0; k < c->size(); ++k) referenceValue((*c)[k], at(dot(w, "children"), k), "nodes", count("nodes"));
            if (n.contains("matrix") && (n.contains("translation") || n.contains("rotation") || n.contains("scale")))
                problem(w, "has both a matrix and translation/rotation/scale");
            if (n.contains("matrix") && n["matrix"].is_array() && n["matrix"].size() == 16 && !decomposable(n["matrix"]))
                problem(dot(w, "matrix"), "cannot be decomposed into translation, rotation and scale");
            if (n.contains("skin") && !n.contains("mesh")) problem(dot(w, "skin"), "needs a mesh");
            if (n.contains("weights") && !n.contains("mesh")) problem(dot(w, "weights"), "needs a mesh");
            for (const char* key : {"translation", "rotation", "scale", "matrix", "weights"})
                if (const json* v = array(n, key, w))
                    for (std::size_t k = 0; k < v->size(); ++k)
                        if (!(*v)[k].is_number() || !std::isfinite((*v)[k].get<double>())) problem(at(dot(w, key), k), "is not a finite number");
            if (n.contains("rotation") && n["rotation"].is_array() && n["rotation"].size() == 4) {
                double len = 0;
                for (const json& c : n["rotation"])
                    if (c.is_number()) len += c.get<double>() * c.get<double>();
                if (std::abs(std::sqrt(len) - 1) > 5e-4) problem(dot(w, "rotation"), "is not a unit quaternion");
            }
            if (n.contains("weights") && n["weights"].is_array() && n.contains("mesh") && n["mesh"].is_number_unsigned() &&
                n["mesh"].get<std::size_t>() < count("meshes")) {
                const json& mesh = root_["meshes"][n["mesh"].get<std::size_t>()];
                std::size_t targets = 0;
                if (mesh.contains("primitives") && mesh["primitives"].is_array() && !mesh["primitives"].empty() &&
                    mesh["primitives"][0].contains("targets") && mesh["primitives"][0]["targets"].is_array())
                    targets = mesh["primitives"][0]["targets"].size();
                if (n["weights"].size() != targets) problem(dot(w, "weights"), "has " + std::to_string(n["weights"].size()) + " weights for " + std::to_string(targets) + " morph targets");
            }
        }
    }

    // A TRS matrix: last row (0, 0, 0, 1), non-zero scale, orthogonal columns (no shear).
    static bool decomposable(const json& m)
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

    void scenes()
    {
        reference(root_, "scene", "", "scenes");
        const json* list = collection("scenes");
        if (!list) return;
        std::set<long long> children;
        if (root_.contains("nodes") && root_["nodes"].is_array())
            for (const json& n : root_["nodes"])
                if (n.is_object() && n.contains("children") && n["children"].is_array())
                    for (const json& c : n["children"])
                        if (c.is_number_integer()) children.insert(c.get<long long>());
        for (std::size_t i = 0; i < list->size(); ++i) {
            const std::string w = at("scenes", i);
            if (const json* nodes = array((*list)[i], "nodes", w))
                for (std::size_t k = 0; k < nodes->size(); ++k) {
                    referenceValue((*nodes)[k], at(dot(w, "nodes"), k), "nodes", count("nodes"));
                    if ((*nodes)[k].is_number_integer() && children.count((*nodes)[k].get<long long>()))
                        problem(at(dot(w, "nodes"), k), "is a child of another node, not a root");
                }
        }
    }

    void skins()
    {
        const json* list = collection("skins");
        if (!list) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const json& s = (*list)[i];
            const std::string w = at("skins", i);
            required(s, "joints", w);
            if (const json* j = array(s, "joints", w))
                for (std::size_t k = 0; k < j->size(); ++k) referenceValue((*j)[k], at(dot(w, "joints"), k), "nodes", count("nodes"));
            reference(s, "skeleton", w, "nodes");
            reference(s, "inverseBindMatrices", w, "accessors");
        }
    }

    const json& root_;
    std::vector<std::string>& out_;
};

}  // namespace

std::vector<std::string> checkStructure(const json& gltf, bool glb, bool glbHasBin)
{
    std::vector<std::string> out;
    Structure(gltf, out).run(glb, glbHasBin);
    return out;
}

}  // namespace kinema::gltf
