#include "io/preview_site.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "graph/evaluate_graph.h"
#include "graph/recipe.h"
#include "graph/validate_graph.h"
#include "io/gltf_export.h"
#include "io/three_recipe.h"

namespace kinema {

namespace fs = std::filesystem;

namespace {

std::string readWhole(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

std::string contentType(const std::string& path)
{
    const std::string ext = fs::path(path).extension().string();
    if (ext == ".html") return "text/html; charset=utf-8";
    if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
    if (ext == ".json") return "application/json";
    if (ext == ".glb") return "model/gltf-binary";
    if (ext == ".css") return "text/css";
    if (ext == ".png") return "image/png";
    if (ext == ".wasm") return "application/wasm";
    return "application/octet-stream";
}

// The export, through a private temporary folder (exportGltf writes files).
std::string exportGlb(const Document& doc, double toleranceDegrees, std::vector<std::string>& warnings)
{
    std::string pattern = (fs::temp_directory_path() / "kinema-preview-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw PreviewError("cannot make a temporary folder in " + fs::temp_directory_path().string());
    const fs::path dir = pattern;
    const fs::path file = dir / "scene.glb";
    std::string bytes;
    try {
        GltfExportOptions options;
        options.toleranceDegrees = toleranceDegrees;
        warnings = exportGltf(doc, file.string(), options).warnings;
        bytes = readWhole(file);
    } catch (...) {
        std::error_code ignored;
        fs::remove_all(dir, ignored);
        throw;
    }
    std::error_code ignored;
    fs::remove_all(dir, ignored);
    return bytes;
}

std::string checkedThreeDir(const std::string& given)
{
    const std::string dir = given.empty() ? defaultThreeDir() : given;
    const char* hint = " (pass --three-dir DIR or set KINEMA_THREE_DIR to the npm package three's folder; "
                       "`cd tests/conformance && npm ci` installs the pinned one)";
    for (const char* file : {"package.json", "build/three.module.js", "examples/jsm/loaders/GLTFLoader.js"})
        if (!fs::is_regular_file(fs::path(dir) / file)) throw PreviewError("three.js not found: " + dir + "/" + file + " is missing" + hint);
    return fs::canonical(dir).string();
}

nlohmann::json graphEntry(const Document& doc, const std::string& name)
{
    const int index = doc.graphIndex(name);
    if (index < 0) throw PreviewError("no graph named \"" + name + "\"");
    try {
        const GraphEvaluator evaluator(doc, *doc.graphs[static_cast<std::size_t>(index)]);
        const ThreeRecipe recipe = threeRecipe(evaluator);
        if (!recipe.expressible()) {
            std::string reasons;
            for (const std::string& r : recipe.bakeReasons) reasons += "\n  " + r;
            throw PreviewError("graph \"" + name + "\" needs baking (kinema-cli bake, then preview the baked file): three.js's mixer cannot play it as it is:" + reasons);
        }
        return {{"name", name}, {"duration", evaluator.naturalDuration()}, {"recipe", nlohmann::json::parse(threeRecipeJson(recipe))}};
    } catch (const GraphError& e) {
        throw PreviewError("graph \"" + name + "\": " + e.what());
    }
}
}  // namespace

std::string defaultThreeDir()
{
    if (const char* env = std::getenv("KINEMA_THREE_DIR"); env && *env) return env;
    return KINEMA_DEFAULT_THREE_DIR;
}

PreviewSite::PreviewSite(const Document& doc, const PreviewOptions& options)
{
    if (!options.clip.empty() && !options.graph.empty()) throw PreviewError("preview takes a clip or a graph, not both");
    if (!options.clip.empty() && doc.clipIndex(options.clip) < 0) throw PreviewError("no clip named \"" + options.clip + "\"");
    threeDir_ = checkedThreeDir(options.threeDir);
    nlohmann::json manifest = {{"title", options.title}, {"clips", nlohmann::json::array()}, {"graph", nullptr}};
    for (const auto& clip : doc.clips) manifest["clips"].push_back({{"name", clip->name}, {"duration", clip->duration}});
    if (!options.graph.empty()) manifest["graph"] = graphEntry(doc, options.graph);
    manifest["start"] = !options.graph.empty() ? options.graph : !options.clip.empty() ? options.clip : doc.clips.empty() ? "" : doc.clips[0]->name;
    try {
        manifest["three"] = nlohmann::json::parse(readWhole(fs::path(threeDir_) / "package.json")).value("version", "");
    } catch (const nlohmann::json::exception&) {
        manifest["three"] = "";
    }
    manifest_ = manifest.dump();
    glb_ = exportGlb(doc, options.eulerToleranceDegrees, warnings_);
}

HttpResponse PreviewSite::respond(const std::string& path) const
{
    if (path == "/" || path == "/index.html") return {200, "text/html; charset=utf-8", previewIndexHtml()};
    if (path == "/preview.js") return {200, "text/javascript; charset=utf-8", previewModuleJs()};
    if (path == "/preview.json") return {200, "application/json", manifest_};
    if (path == "/scene.glb") return {200, "model/gltf-binary", glb_};
    const std::string prefix = "/three/";
    if (path.rfind(prefix, 0) == 0 && path.size() > prefix.size()) {
        // The server already refused "." and ".." segments; a symbolic link inside the
        // package must not lead out of it either.
        std::error_code error;
        const fs::path file = fs::weakly_canonical(fs::path(threeDir_) / path.substr(prefix.size()), error);
        if (error || file.string().rfind(threeDir_ + "/", 0) != 0) return {403, "text/plain; charset=utf-8", "outside three.js: " + path + "\n"};
        if (fs::is_regular_file(file, error)) return {200, contentType(file.string()), readWhole(file)};
    }
    return {404, "text/plain; charset=utf-8", "not found: " + path + "\n"};
}

}  // namespace kinema
