#include "io/gltf_export.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <set>

#include "io/atomic_file.h"
#include "io/detail/gltf_rewrite.h"
#include "io/detail/gltf_subdivide.h"
#include "io/detail/node_names.h"
#include "io/export_findings.h"
#include "model/clip.h"

namespace kinema {

using nlohmann::json;

namespace {

constexpr int kFloat = 5126;

const char* samplerName(Interpolation i)
{
    switch (i) {
    case Interpolation::Constant: return "STEP";
    case Interpolation::Linear: return "LINEAR";
    case Interpolation::Cubic: return "CUBICSPLINE";
    }
    return "LINEAR";
}

const char* pathOf(TrackKind kind)
{
    switch (kind) {
    case TrackKind::Translation: return "translation";
    case TrackKind::EulerRotation:
    case TrackKind::QuatRotation: return "rotation";
    case TrackKind::Scale: return "scale";
    case TrackKind::Weights: return "weights";
    case TrackKind::Property: return nullptr;
    }
    return nullptr;
}

std::string lowerExtension(const std::string& path)
{
    const auto dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

// Accessors and buffer views for new data, appended after what the file already holds.
class BufferWriter {
public:
    BufferWriter(json& doc, std::string& bin) : doc_(doc), bin_(bin) {}

    int addFloats(const std::vector<float>& data, const char* type, std::size_t count, bool bounds)
    {
        while (bin_.size() % 4) bin_.push_back('\0');
        json& views = array("bufferViews");
        views.push_back({{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", data.size() * sizeof(float)}});
        // -0 written as +0: the same number in every formula three.js applies, but a
        // different bit pattern would make a re-export of the file differ from the file
        // (a -0 key value read back evaluates to +0), and import, export, import would not be
        // a fixed point (tests/conformance/fixed_point_test.cpp).
        for (float v : data) {
            const float canonical = v + 0.0f;
            bin_.append(reinterpret_cast<const char*>(&canonical), sizeof canonical);
        }
        json accessor = {{"bufferView", views.size() - 1}, {"componentType", kFloat}, {"count", count}, {"type", type}};
        if (bounds && !data.empty()) {
            const auto [lo, hi] = std::minmax_element(data.begin(), data.end());
            accessor["min"] = json::array({*lo});
            accessor["max"] = json::array({*hi});
        }
        json& accessors = array("accessors");
        accessors.push_back(std::move(accessor));
        return static_cast<int>(accessors.size() - 1);
    }

private:
    json& array(const char* key)
    {
        if (!doc_.contains(key) || !doc_[key].is_array()) doc_[key] = json::array();
        return doc_[key];
    }
    json& doc_;
    std::string& bin_;
};


json vec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

// A document authored in Kinema: nodes with their rest TRS and hierarchy, one scene.
json freshScene(const Scene& scene)
{
    json nodes = json::array(), roots = json::array();
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        const Node& n = scene.nodes[i];
        json jn = json::object();
        if (n.translation != glm::dvec3(0.0)) jn["translation"] = vec(n.translation);
        if (!(n.rotation == Quat{})) jn["rotation"] = json::array({n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w});
        if (n.scale != glm::dvec3(1.0)) jn["scale"] = vec(n.scale);
        json children = json::array();
        for (std::size_t c = 0; c < scene.nodes.size(); ++c)
            if (scene.nodes[c].parent == n.id) children.push_back(c);
        if (!children.empty()) jn["children"] = std::move(children);
        if (n.parent == kNoNode || scene.indexOf(n.parent) < 0) roots.push_back(i);
        nodes.push_back(std::move(jn));
    }
    json j = {{"asset", {{"version", "2.0"}, {"generator", "Kinema"}}}, {"scene", 0}, {"scenes", json::array({{{"nodes", roots}}})}};
    if (!nodes.empty()) j["nodes"] = std::move(nodes);
    return j;
}

std::size_t morphTargets(const json& j, std::size_t node)
{
    if (!j.contains("nodes") || node >= j["nodes"].size()) return 0;
    const json& n = j["nodes"][node];
    if (!n.contains("mesh") || !n["mesh"].is_number_integer() || !j.contains("meshes")) return 0;
    const auto mesh = n["mesh"].get<std::size_t>();
    if (mesh >= j["meshes"].size()) return 0;
    const json& m = j["meshes"][mesh];
    if (!m.contains("primitives") || m["primitives"].empty()) return 0;
    const json& p = m["primitives"][0];
    return p.contains("targets") && p["targets"].is_array() ? p["targets"].size() : 0;
}

std::string glbBytes(const std::string& jsonText, const std::string& bin)
{
    auto padded = [](std::string s, char pad) {
        while (s.size() % 4) s.push_back(pad);
        return s;
    };
    const std::string j = padded(jsonText, ' '), b = padded(bin, '\0');
    auto u32 = [](std::string& out, std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    std::string out;
    const std::size_t total = 12 + 8 + j.size() + (b.empty() ? 0 : 8 + b.size());
    u32(out, 0x46546C67);
    u32(out, 2);
    u32(out, static_cast<std::uint32_t>(total));
    u32(out, static_cast<std::uint32_t>(j.size()));
    u32(out, 0x4E4F534A);
    out += j;
    if (!b.empty()) {
        u32(out, static_cast<std::uint32_t>(b.size()));
        u32(out, 0x004E4942);
        out += b;
    }
    return out;
}

std::string fileName(const std::string& path)
{
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

double GltfExportReport::maxDeviation(bool rotations) const
{
    double worst = 0;
    for (const auto& t : tracks)
        if (!t.skipped && (t.unit == "deg") == rotations) worst = std::max(worst, t.deviation);
    return worst;
}

TrackExport trackReport(const Clip& clip, const Track& track, const Scene& scene, int node)
{
    TrackExport te;
    te.clip = clip.name;
    te.node = node;
    te.nodeName = node >= 0 ? scene.nodes[static_cast<std::size_t>(node)].name : "";
    te.property = track.kind == TrackKind::Property ? track.property : pathOf(track.kind);
    te.unit = track.kind == TrackKind::EulerRotation || track.kind == TrackKind::QuatRotation ? "deg" : "";
    if (track.kind == TrackKind::EulerRotation) te.notes.push_back("Euler " + std::string(toString(track.order)) + " written as quaternions");
    return te;
}

GltfExportReport exportGltf(const Document& doc, const std::string& path, const GltfExportOptions& options)
{
    const std::string ext = lowerExtension(path);
    if (ext != "glb" && ext != "gltf") throw GltfExportError(path + ": the file name must end in .glb or .gltf");
    if (options.mode == gltf::ExportMode::Linear && !(options.fps > 0 && options.fps <= 1000))
        throw GltfExportError("--fps must be between 0 and 1000");
    if (!(options.toleranceDegrees > 0)) throw GltfExportError("--tolerance must be greater than 0");
    if (options.subdivideLevel < 0 || options.subdivideLevel > kMaxSubdivLevel)
        throw GltfExportError("the subdivision level must be from 0 to " + std::to_string(kMaxSubdivLevel) + ", not " + std::to_string(options.subdivideLevel));
    GltfExportReport report;
    const Scene& scene = *doc.scene;

    json j;
    std::string bin;
    if (!doc.source->empty()) {
        gltf::Rewritten base;
        try {
            base = gltf::withoutAnimations(*doc.source);
        } catch (const std::exception& e) {
            throw GltfExportError(path + ": cannot keep the imported file's content: " + std::string(e.what()));
        }
        j = std::move(base.json);
        bin = std::move(base.bin);
        report.warnings = std::move(base.warnings);
        // A file without nodes (a mesh library, the validator's asset tests) is fine with a
        // scene of none.
        const std::size_t fileNodes = j.contains("nodes") && j["nodes"].is_array() ? j["nodes"].size() : 0;
        if (fileNodes != scene.nodes.size())
            throw GltfExportError(path + ": the document's nodes no longer match the imported file's");
    } else {
        j = freshScene(scene);
    }

    const gltf::UniqueNames unique = gltf::exportNodeNames(doc, j);
    for (const auto& change : unique.changes)
        report.warnings.push_back(change);
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        if (unique.names[i].empty())
            j["nodes"][i].erase("name");
        else
            j["nodes"][i]["name"] = unique.names[i];
    }

    if (options.subdivideLevel > 0) {
        if (doc.source->empty()) {
            report.warnings.push_back("no mesh to subdivide: the document has no imported meshes");
        } else {
            try {
                gltf::subdivideMeshes(j, bin, doc, {options.subdivideLevel, options.subdivideAll}, report.warnings);
            } catch (const SubdivError& e) {
                throw GltfExportError(path + ": " + e.what());
            }
        }
    }

    // diagnose's errors in what is written: warnings naming the fix (io/export_findings.h).
    // Tracks whose numbers are not finite or whose times do not increase cannot be
    // written as glTF at all (the validator refuses both; three.js plays NaN): skipped.
    const std::vector<Finding> findings = exportFindings(doc, options.clip);
    std::set<std::pair<std::size_t, std::size_t>> unwritable;
    for (const Finding& f : findings)
        if (f.kind == "non-finite" || f.kind == "non-increasing-times") unwritable.insert({f.track.clip, f.track.track});

    BufferWriter writer(j, bin);
    json animations = json::array();
    gltf::SamplerOptions sopt{options.mode, options.fps, options.toleranceDegrees};
    bool anyClip = false;
    const NodeLookup nodes(scene);
    for (std::size_t clipIndex = 0; clipIndex < doc.clips.size(); ++clipIndex) {
        const Clip& clip = *doc.clips[clipIndex];
        if (!options.clip.empty() && clip.name != options.clip) continue;
        anyClip = true;
        json samplers = json::array(), channels = json::array();
        std::vector<gltf::SamplerData> datas;
        datas.reserve(clip.tracks.size());
        std::vector<std::size_t> reportIndex;
        for (std::size_t trackIndex = 0; trackIndex < clip.tracks.size(); ++trackIndex) {
            const Track& track = *clip.tracks[trackIndex];
            const int index = nodes.indexOf(track.node);
            TrackExport te = trackReport(clip, track, scene, index);
            auto skip = [&](const std::string& why) {
                te.skipped = true;
                te.notes.push_back(why);
                report.tracks.push_back(te);
            };
            if (index < 0) {
                skip("its node is not in the scene");
                continue;
            }
            if (unwritable.count({clipIndex, trackIndex})) {
                skip("holds NaN or infinite numbers, or key times that do not increase: not written (glTF cannot carry them; see the warning)");
                continue;
            }
            if (track.kind == TrackKind::Property) {
                skip("glTF cannot carry a " + track.property + " track for three.js (three.js's GLTFLoader reads no KHR_animation_pointer); export it with --format three-json");
                continue;
            }
            if (track.kind == TrackKind::Weights && morphTargets(j, static_cast<std::size_t>(index)) != track.curves.size()) {
                skip("node " + std::to_string(index) + " has no mesh with " + std::to_string(track.curves.size()) + " morph targets to carry the weights");
                continue;
            }
            const std::string who = "clip \"" + clip.name + "\", node " + std::to_string(index) + " \"" + te.nodeName + "\", " + te.property;
            gltf::SamplerData data;
            try {
                data = gltf::buildSampler(track, scene.nodes[static_cast<std::size_t>(index)], sopt);
            } catch (const gltf::SamplerError& e) {
                throw GltfExportError(path + ": " + who + ": " + e.what());
            }
            if (data.times.empty()) {
                skip("no keys");
                continue;
            }
            // glTF holds float32: a value or time beyond 3.4e38 would be written as infinity.
            auto finite = [](const std::vector<float>& v) { return std::all_of(v.begin(), v.end(), [](float f) { return std::isfinite(f); }); };
            if (!finite(data.times) || !finite(data.values))
                throw GltfExportError(path + ": " + who + ": a key time or value is too large for float32 (beyond 3.4e38)");
            te.notes.insert(te.notes.end(), data.notes.begin(), data.notes.end());
            datas.push_back(std::move(data));
            reportIndex.push_back(report.tracks.size());
            report.tracks.push_back(te);
        }
        if (datas.empty()) {
            report.warnings.push_back("clip \"" + clip.name + "\": nothing glTF can carry; no animation written");
            continue;
        }
        // three.js takes a clip's duration from its last key: make the last key the clip's end.
        float last = 0;
        for (const auto& d : datas) last = std::max(last, d.times.back());
        if (static_cast<float>(clip.duration) > last) {
            gltf::SamplerData& d = datas.front();
            const std::size_t parts = d.interpolation == Interpolation::Cubic ? 3 : 1, comps = static_cast<std::size_t>(d.components);
            std::vector<float> lastKey(d.values.end() - static_cast<long>(parts * comps), d.values.end());
            if (parts == 3) std::fill(lastKey.begin(), lastKey.begin() + static_cast<long>(comps), 0.0f);
            d.times.push_back(static_cast<float>(clip.duration));
            d.values.insert(d.values.end(), lastKey.begin(), lastKey.end());
            report.tracks[reportIndex.front()].notes.push_back("a held key at the clip's end (" + std::to_string(clip.duration) +
                                                                " s) so three.js's clip lasts as long");
        } else if (last > static_cast<float>(clip.duration)) {
            report.warnings.push_back("clip \"" + clip.name + "\": keys reach " + std::to_string(last) + " s, past its duration of " +
                                      std::to_string(clip.duration) + " s; three.js's clip lasts until the last key");
        }
        for (std::size_t i = 0; i < datas.size(); ++i) {
            gltf::SamplerData& d = datas[i];
            TrackExport& te = report.tracks[reportIndex[i]];
            const Track* source = nullptr;
            for (const auto& t : clip.tracks)
                if (scene.indexOf(t->node) == te.node && (te.property == (pathOf(t->kind) ? pathOf(t->kind) : ""))) source = &*t;
            const char* type = d.components == 4 ? "VEC4" : d.components == 3 && source->kind != TrackKind::Weights ? "VEC3" : "SCALAR";
            const std::size_t elements = d.values.size() / (type[0] == 'S' ? 1 : static_cast<std::size_t>(d.components));
            const int input = writer.addFloats(d.times, "SCALAR", d.times.size(), true);
            const int output = writer.addFloats(d.values, type, elements, false);
            samplers.push_back({{"input", input}, {"output", output}, {"interpolation", samplerName(d.interpolation)}});
            channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", te.node}, {"path", te.property}}}});
            te.interpolation = samplerName(d.interpolation);
            te.keys = d.times.size();
            const Track back = gltf::trackFromSampler(d, source->node, source->kind);
            te.deviation = gltf::deviation(*source, back, scene.nodes[static_cast<std::size_t>(te.node)], 0.0, std::max(clip.duration, static_cast<double>(last)));
        }
        animations.push_back({{"name", clip.name}, {"samplers", samplers}, {"channels", channels}});
    }
    if (!options.clip.empty() && !anyClip) throw GltfExportError("no clip named \"" + options.clip + "\"");
    for (const Finding& f : findings) report.warnings.push_back(exportFindingWarning(doc, f));
    if (!animations.empty()) j["animations"] = std::move(animations);

    while (bin.size() % 4) bin.push_back('\0');
    if (!bin.empty()) {
        json buffer = {{"byteLength", bin.size()}};
        if (ext == "gltf") {
            const std::string binName = fileName(path.substr(0, path.size() - 5)) + ".bin";
            buffer["uri"] = binName;
            writeFileAtomically(path.substr(0, path.size() - 5) + ".bin", bin);
        }
        j["buffers"] = json::array({buffer});
    }
    if (ext == "glb")
        writeFileAtomically(path, glbBytes(j.dump(), bin));
    else
        writeFileAtomically(path, j.dump(1) + "\n");
    return report;
}

}  // namespace kinema
