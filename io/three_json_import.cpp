#include "io/three_json_import.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "io/detail/json_limits.h"
#include "io/input_limits.h"
#include "io/detail/node_names.h"
#include "io/detail/three_clip.h"
#include "io/detail/three_object.h"
#include "io/document_file.h"
#include "io/gltf_import.h"
#include "model/ids.h"

namespace kinema {

namespace {
using nlohmann::json;

detail::CubicEnding ending(SmoothEnding e)
{
    switch (e) {
    case SmoothEnding::ZeroCurvature: return detail::CubicEnding::ZeroCurvature;
    case SmoothEnding::WrapAround: return detail::CubicEnding::WrapAround;
    case SmoothEnding::ZeroSlope: break;
    }
    return detail::CubicEnding::ZeroSlope;
}

// Clip names are unique in a document: a taken name gets _1, _2, ...
std::string uniqueName(const Document& doc, std::string name, std::size_t index, const std::string& where, std::vector<std::string>& warnings)
{
    if (name.empty()) {
        name = "animation_" + std::to_string(index);
        warnings.push_back(where + ": the clip has no name; it is called \"" + name + "\"");
    }
    if (doc.clipIndex(name) < 0) return name;
    for (int k = 1;; ++k) {
        const std::string candidate = name + "_" + std::to_string(k);
        if (doc.clipIndex(candidate) < 0) {
            warnings.push_back(where + ": a clip named \"" + name + "\" exists; this one is called \"" + candidate + "\"");
            return candidate;
        }
    }
}
}  // namespace

bool isThreeJsonPath(const std::string& path)
{
    return path.size() > 5 && std::equal(path.end() - 5, path.end(), ".json", [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

std::optional<SmoothEnding> smoothEndingFromString(const std::string& text)
{
    if (text == "zero-slope") return SmoothEnding::ZeroSlope;
    if (text == "zero-curvature") return SmoothEnding::ZeroCurvature;
    if (text == "wrap-around") return SmoothEnding::WrapAround;
    return std::nullopt;
}

ThreeJsonImport importThreeJson(const std::string& path, const ThreeJsonImportOptions& options)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ImportError(path + ": cannot be read");
    std::stringstream text;
    text << in.rdbuf();
    return importThreeJsonText(text.str(), path, options);
}

namespace {
ThreeJsonImport importParsed(const json& file, const std::string& name, const ThreeJsonImportOptions& options);
}

ThreeJsonImport importThreeJsonText(const std::string& text, const std::string& name, const ThreeJsonImportOptions& options)
{
    // The limits every JSON reader checks first (io/detail/json_limits.h): depth, values, size.
    if (auto problem = scanJsonLimits(text, defaultInputLimits().json)) throw ImportError(name + ": " + problem->message());
    json file;
    try {
        file = json::parse(text);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers past double
        throw ImportError(name + ": not JSON: " + e.what());
    }
    try {
        return importParsed(file, name, options);
    } catch (const json::exception& e) {  // a type the readers did not expect: still the file's fault
        throw ImportError(name + ": unexpected JSON: " + e.what());
    }
}

namespace {
ThreeJsonImport importParsed(const json& file, const std::string& name, const ThreeJsonImportOptions& options)
{
    ThreeJsonImport out;
    detail::BindScene bind;
    std::vector<std::pair<const json*, std::string>> clips;  // clip object, its JSON path
    std::vector<int> roots;
    if (detail::isObjectLoaderJson(file)) {
        if (options.scene) throw ImportError(name + ": an ObjectLoader file has its own scene; --scene is for clip files");
        detail::ThreeObjectScene objects = detail::readThreeObjects(file, name);
        bind = std::move(objects.bind);
        out.warnings = std::move(objects.warnings);
        if (file.contains("animations")) {
            if (!file["animations"].is_array()) throw ImportError(name + ": animations: is not an array");
            for (std::size_t i = 0; i < file["animations"].size(); ++i) {
                clips.emplace_back(&file["animations"][i], "$.animations[" + std::to_string(i) + "]");
                roots.push_back(objects.clipRoots[i]);
            }
        }
    } else {
        if (file.is_array()) {
            for (std::size_t i = 0; i < file.size(); ++i) clips.emplace_back(&file[i], "$[" + std::to_string(i) + "]");
        } else if (file.is_object() && file.contains("tracks")) {
            clips.emplace_back(&file, "$");
        } else {
            throw ImportError(name + ": neither an AnimationClip JSON object (with \"tracks\"), an array of them, nor an ObjectLoader file (metadata.type \"Object\")");
        }
        roots.assign(clips.size(), -1);
        if (options.scene) {
            OpenedDocument scene = openDocumentFile(*options.scene, options.allowOutsideUris);
            out.doc = std::move(scene.doc);
            for (std::string& w : scene.warnings) out.warnings.push_back(std::move(w));
            bind = detail::bindSceneOf(*out.doc.scene, true);
            // Kinema's exports may name nodes the model leaves unnamed (or renames
            // repeated names): those names bind too, after the model's own.
            json source = json::object();
            if (!out.doc.source->empty()) source = json::parse(out.doc.source->gltfJson, nullptr, false);
            if (!source.is_discarded()) {
                const gltf::UniqueNames names = gltf::exportNodeNames(out.doc, source);
                for (std::size_t i = 0; i < names.loaded.size() && i < bind.aliases.size(); ++i)
                    if (names.loaded[i] != bind.names[i]) bind.aliases[i] = names.loaded[i];
            }
        } else {
            bind.synthesise = true;
        }
    }
    std::vector<Clip> read;
    for (std::size_t i = 0; i < clips.size(); ++i) {
        detail::ThreeClipContext ctx{name + ": " + clips[i].second, {ending(options.smoothStart), ending(options.smoothEnd)}, roots[i]};
        detail::ThreeClipRead r = detail::readThreeClip(*clips[i].first, bind, ctx);
        for (std::string& w : r.warnings) out.warnings.push_back(std::move(w));
        for (std::string& u : r.unbound) out.unbound.push_back(std::move(u));
        read.push_back(std::move(r.clip));
    }
    out.doc.scene = bind.scene;
    for (std::size_t i = 0; i < read.size(); ++i) {
        Clip& clip = read[i];
        clip.id = 0;
        clip.name = uniqueName(out.doc, clip.name, i, name + ": " + clips[i].second, out.warnings);
        out.doc.clips.emplace_back(std::move(clip));
    }
    assignMissingIds(out.doc);
    return out;
}
}  // namespace

}  // namespace kinema
