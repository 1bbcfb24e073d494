#include "io/gltf_import.h"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sys/stat.h>
#include <thread>

#include "io/atomic_file.h"
#include "io/detail/glb.h"
#include "io/detail/gltf_accessor.h"
#include "io/detail/gltf_bin_aside.h"
#include "io/detail/gltf_check.h"
#include "io/detail/gltf_keys.h"
#include "io/detail/gltf_uri.h"
#include "io/detail/json_limits.h"
#include "io/detail/matrix_decompose.h"
#include "model/rotation.h"
#include "model/worker_pool.h"

namespace kinema {

namespace {

using gltf::AccessorView;

std::string lower(std::string s)
{
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string folderOf(const std::string& path)
{
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

// One spelling per file for the allowed set: "/a//b/./c.bin" and "/a/b/c.bin" are the same
// file, and tinygltf joins folder and URI its own way.
std::string samePath(const std::string& path) { return std::filesystem::path(path).lexically_normal().string(); }

// tinygltf's file access: no shell expansion (its default ExpandFilePath uses wordexp),
// and only the files our URI check allowed.
struct FileAccess {
    std::set<std::string> allowed;
    std::size_t maxBytes = 0;
};

bool fileExists(const std::string& path, void*)
{
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// tinygltf joins the file's folder and the URI even when the URI is an absolute path the
// user allowed: give such a path back as it is.
std::string expandPath(const std::string& path, void* user)
{
    const auto* access = static_cast<const FileAccess*>(user);
    const std::string normal = samePath(path);
    for (const std::string& allowed : access->allowed)
        if (!allowed.empty() && allowed[0] == '/' && normal.size() > allowed.size() &&
            normal.compare(normal.size() - allowed.size(), allowed.size(), allowed) == 0)
            return allowed;
    return normal;
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user)
{
    const auto* access = static_cast<const FileAccess*>(user);
    if (!access->allowed.count(samePath(path))) {
        if (err) *err += "not loaded: " + path + "\n";
        return false;
    }
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) {
        if (err) *err += "cannot open " + path + "\n";
        return false;
    }
    // One read of the whole file (istreambuf_iterator went byte by byte).
    const std::streamoff size = in.tellg();
    if (size > 0 && static_cast<std::uint64_t>(size) > access->maxBytes) {
        if (err) *err += fileTooLargeMessage(path, static_cast<std::size_t>(size), access->maxBytes) + "\n";
        return false;
    }
    in.seekg(0);
    out->resize(size > 0 ? static_cast<std::size_t>(size) : 0);
    if (size > 0 && !in.read(reinterpret_cast<char*>(out->data()), size)) {
        if (err) *err += "cannot read " + path + "\n";
        return false;
    }
    return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*)
{
    if (err) *err += "import never writes files\n";
    return false;
}

// Kinema never needs pixels; images are kept as the file has them.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*)
{
    return true;
}

std::string oneLine(std::string s)
{
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    std::replace(s.begin(), s.end(), '\n', ';');
    return s;
}

// A channel that passed every check: its track, still without keys, and where the keys
// come from (gltf_keys.h).
struct PlannedTrack {
    Track track;
    std::shared_ptr<const AccessorView> input, output;  // shared by the channels that share an accessor
    Interpolation interpolation = Interpolation::Linear;
    std::size_t perKey = 1;

    gltf::SamplerData sampler() const { return {input.get(), output.get(), interpolation, perKey}; }
};

class Importer {
public:
    Importer(std::string path, const GltfImportOptions& options) : path_(std::move(path)), options_(options) {}

    GltfImport run()
    {
        std::string bytes;
        try {
            bytes = readInputFile(path_, options_.limits.maxFileBytes);
        } catch (const IoError& e) {
            throw ImportError(e.what());
        }
        const bool glb = gltf::looksLikeGlb(bytes);
        std::string_view jsonText = bytes;
        std::string_view bin;  // the GLB's BIN chunk, inside `bytes`
        bool hasBin = false;
        if (glb) {
            try {
                const gltf::GlbChunks chunks = gltf::parseGlb(bytes);
                jsonText = chunks.json;
                bin = chunks.bin;
                hasBin = !chunks.bin.empty();
            } catch (const gltf::GlbError& e) {
                fail(e.what());
            }
        }
        // JSON forbids a byte order mark; three.js's JSON.parse would reject the file.
        if (jsonText.size() >= 3 && jsonText.substr(0, 3) == "\xEF\xBB\xBF") fail("the JSON starts with a byte order mark, which glTF forbids");
        // Before any parser: nlohmann and tinygltf recurse on nesting (20,000 levels of
        // `extras` overflowed the stack) and allocate per value.
        JsonLimits jsonLimits = options_.limits.json;
        jsonLimits.maxBytes = std::min(jsonLimits.maxBytes, options_.limits.maxFileBytes);
        if (const auto problem = scanJsonLimits(jsonText, jsonLimits)) fail(problem->message());
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(jsonText);
        } catch (const nlohmann::json::exception& e) {
            fail(std::string("not valid JSON: ") + e.what());
        }
        if (!j.is_object()) fail("the JSON is not an object");
        for (const std::string& p : gltf::checkStructure(j, glb, hasBin)) warn(p);
        checkUris(j);
        if (glb) checkEmbeddedBuffers(j);
        std::optional<gltf::BinAside> aside;
        if (glb && bin.size() >= options_.binInPlaceBytes) aside = gltf::glbWithBinAside(j, bin);
        loadWithTinygltf(aside ? aside->glb : bytes, glb);
        // Where each buffer's bytes are: tinygltf's copy, or the BIN chunk in `bytes`.
        buffers_ = gltf::bufferBytes(model_);
        std::vector<bool> binPrefix(buffers_.size(), false);  // holds the BIN chunk's first bytes
        for (std::size_t i = 0; i < buffers_.size(); ++i) {
            if (aside && i < aside->lengths.size() && aside->lengths[i] > 0) {
                buffers_[i] = {reinterpret_cast<const unsigned char*>(bin.data()), aside->lengths[i]};
                binPrefix[i] = true;
            } else if (!aside && glb && model_.buffers[i].uri.empty() && buffers_[i].size <= bin.size()) {
                binPrefix[i] = true;  // tinygltf's ParseBuffer copied the chunk's first byteLength bytes
            }
        }
        for (const std::string& p : gltf::checkData(j, model_, buffers_, options_.limits.maxUnbackedElements)) warn(p);
        buildScene();
        buildClips();
        SourceAsset source;
        source.gltfJson = j.dump();  // canonical, so a .kinema round trip compares equal
        source.folder = folderOf(path_);
        source.buffers = gltf::sourceBuffers(bytes, bin, buffers_, binPrefix);
        views_.clear();
        buffers_.clear();
        for (auto& buffer : model_.buffers) std::vector<unsigned char>().swap(buffer.data);  // the document has what it needs
        doc_.source = std::move(source);
        GltfImport result;
        result.doc = std::move(doc_);
        result.warnings = std::move(warnings_);
        return result;
    }

private:
    [[noreturn]] void fail(const std::string& why) const { throw ImportError(path_ + ": " + why); }
    void warn(const std::string& what) { warnings_.push_back(path_ + ": " + what); }

    void checkUris(const nlohmann::json& j)
    {
        const std::string base = folderOf(path_);
        access_.maxBytes = options_.limits.maxFileBytes;
        for (const char* kind : {"buffers", "images"}) {
            auto it = j.find(kind);
            if (it == j.end() || !it->is_array()) continue;
            for (std::size_t i = 0; i < it->size(); ++i) {
                const auto& item = (*it)[i];
                if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
                const std::string& full = item["uri"].get_ref<const std::string&>();
                // A data: URI can be megabytes long: name it by its beginning.
                const std::string uri = full.size() > 80 ? full.substr(0, 60) + "..." : full;
                const std::string who = std::string(kind) + "[" + std::to_string(i) + "].uri";
                const gltf::UriCheck check = gltf::checkUri(full);
                switch (check.kind) {
                case gltf::UriKind::Data: continue;
                case gltf::UriKind::Remote: fail(who + ": \"" + uri + "\" is not a local file; Kinema reads no network addresses");
                case gltf::UriKind::Invalid: fail(who + ": \"" + uri + "\" is not a valid URI (" + check.why + ")");
                case gltf::UriKind::Outside:
                    if (!options_.allowOutsideUris)
                        fail(who + ": \"" + uri + "\" leaves the file's folder; pass --allow-outside-uris to read it anyway");
                    break;
                case gltf::UriKind::Inside: break;
                }
                access_.allowed.insert(samePath(check.absolute ? check.path : base + "/" + check.path));
            }
        }
    }

    // A GLB's buffer without a uri is the BIN chunk. With a byteLength of 0, tinygltf copies
    // its zero bytes through data.at(0), which throws out of its loader (fuzz_glb found it:
    // fuzz/regressions/glb/empty-embedded-buffer.glb). glTF asks byteLength >= 1.
    void checkEmbeddedBuffers(const nlohmann::json& j)
    {
        auto it = j.find("buffers");
        if (it == j.end() || !it->is_array()) return;
        for (std::size_t i = 0; i < it->size(); ++i) {
            const auto& b = (*it)[i];
            if (!b.is_object() || b.contains("uri") || !b.contains("byteLength") || !b["byteLength"].is_number()) continue;
            if (b["byteLength"].get<double>() < 1)
                fail("buffers[" + std::to_string(i) + "]: byteLength " + b["byteLength"].dump() +
                     ": a buffer holds at least 1 byte (glTF 2.0: byteLength >= 1)");
        }
    }

    void loadWithTinygltf(const std::string& bytes, bool glb)
    {
        tinygltf::TinyGLTF loader;
        loader.SetImageLoader(skipImage, nullptr);
        tinygltf::FsCallbacks fs{fileExists, expandPath, readWholeFile, writeWholeFile, &access_};
        loader.SetFsCallbacks(fs);
        std::string err, twarn;
        const std::string base = folderOf(path_);
        bool ok = false;
        try {
            ok = glb ? loader.LoadBinaryFromMemory(&model_, &err, &twarn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                   static_cast<unsigned int>(bytes.size()), base)
                     : loader.LoadASCIIFromString(&model_, &err, &twarn, bytes.data(), static_cast<unsigned int>(bytes.size()), base);
        } catch (const std::exception& e) {
            // Whatever else tinygltf throws on a file it did not expect is a refusal, not a crash.
            fail(std::string("tinygltf could not read the file (") + e.what() + ")");
        }
        if (!ok) fail(oneLine(err.empty() ? "tinygltf could not read the file" : err));
        if (!twarn.empty()) {
            // tinygltf says "image[0]"; Kinema names objects as the JSON does, "images[0]".
            std::string text = oneLine(twarn);
            for (std::size_t at = text.find("image["); at != std::string::npos; at = text.find("image[", at + 7)) text.insert(at + 5, "s");
            warn(text);
        }
    }

    // --- scene ---
    void buildScene()
    {
        Scene scene;
        const std::size_t n = model_.nodes.size();
        std::vector<int> parent(n, -1);
        for (std::size_t i = 0; i < n; ++i) {
            const auto& children = model_.nodes[i].children;
            for (std::size_t c = 0; c < children.size(); ++c) {
                const int child = children[c];
                const std::string who = "nodes[" + std::to_string(i) + "].children[" + std::to_string(c) + "]";
                if (child < 0 || static_cast<std::size_t>(child) >= n) fail(who + ": node " + std::to_string(child) + " does not exist");
                if (static_cast<std::size_t>(child) == i) fail(who + ": a node cannot be its own child");
                if (parent[static_cast<std::size_t>(child)] >= 0)
                    fail(who + ": node " + std::to_string(child) + " is already a child of node " +
                         std::to_string(parent[static_cast<std::size_t>(child)]));
                parent[static_cast<std::size_t>(child)] = static_cast<int>(i);
            }
        }
        for (std::size_t i = 0; i < n; ++i) {  // a cycle would hang three.js's traversal
            std::size_t steps = 0;
            for (int p = parent[i]; p >= 0 && steps <= n; p = parent[static_cast<std::size_t>(p)]) ++steps;
            if (steps > n) fail("nodes[" + std::to_string(i) + "]: is its own ancestor");
        }
        for (std::size_t i = 0; i < n; ++i) {
            const tinygltf::Node& g = model_.nodes[i];
            Node node;
            node.id = static_cast<NodeId>(i + 1);
            node.name = g.name;
            node.parent = parent[i] < 0 ? kNoNode : static_cast<NodeId>(parent[i] + 1);
            restTransform(g, node, "nodes[" + std::to_string(i) + "]");
            node.weights = restWeights(g);
            scene.nodes.push_back(std::move(node));
        }
        doc_.scene = std::move(scene);
    }

    void restTransform(const tinygltf::Node& g, Node& node, const std::string& who)
    {
        auto finite = [&](const std::vector<double>& v, const char* what) {
            for (double x : v)
                if (!std::isfinite(x)) fail(who + "." + what + ": not a finite number");
        };
        finite(g.matrix, "matrix");
        finite(g.translation, "translation");
        finite(g.rotation, "rotation");
        finite(g.scale, "scale");
        if (g.matrix.size() == 16) {
            if (!detail::decomposeMatrix(g.matrix, node))
                warn(who + ".matrix: a column of zero length (scale 0) has no rotation to decompose; the rotation is taken as the identity");
            return;
        }
        if (g.translation.size() == 3) node.translation = {g.translation[0], g.translation[1], g.translation[2]};
        if (g.rotation.size() == 4) node.rotation = {g.rotation[0], g.rotation[1], g.rotation[2], g.rotation[3]};
        if (g.scale.size() == 3) node.scale = {g.scale[0], g.scale[1], g.scale[2]};
    }

    std::size_t morphTargetCount(const tinygltf::Node& g) const
    {
        if (g.mesh < 0 || static_cast<std::size_t>(g.mesh) >= model_.meshes.size()) return 0;
        const auto& mesh = model_.meshes[static_cast<std::size_t>(g.mesh)];
        return mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
    }

    // three.js: morphTargetInfluences start at 0, mesh.weights apply, node.weights override.
    std::vector<double> restWeights(const tinygltf::Node& g) const
    {
        const std::size_t n = morphTargetCount(g);
        std::vector<double> w(n, 0.0);
        if (n == 0) return w;
        const auto& mesh = model_.meshes[static_cast<std::size_t>(g.mesh)];
        const std::vector<double>& given = !g.weights.empty() ? g.weights : mesh.weights;
        for (std::size_t i = 0; i < n && i < given.size(); ++i) w[i] = std::isfinite(given[i]) ? given[i] : 0.0;
        return w;
    }

    // --- animations ---
    // Each accessor is read once, however many samplers use it: a sparse one is decoded
    // into a list, which all the planned tracks hold until their keys are built.
    std::shared_ptr<const AccessorView> accessor(int index, const std::string& who, const char* role)
    {
        if (auto known = views_.find(index); known != views_.end()) return known->second;
        try {
            auto view = std::make_shared<const AccessorView>(gltf::viewAccessor(model_, buffers_, index, options_.limits.maxUnbackedElements));
            views_.emplace(index, view);
            return view;
        } catch (const gltf::AccessorError& e) {
            fail(who + ": " + role + " " + e.what());
        }
    }

    void buildClips()
    {
        std::set<std::string> names;
        std::vector<Clip> clips;
        std::vector<PlannedTrack> planned;  // every clip's tracks, clip after clip
        std::vector<std::size_t> trackCounts;
        for (std::size_t a = 0; a < model_.animations.size(); ++a) {
            const tinygltf::Animation& anim = model_.animations[a];
            Clip clip;
            clip.name = anim.name.empty() ? "animation_" + std::to_string(a) : anim.name;
            if (names.count(clip.name)) {
                std::string unique;
                for (int k = 1; names.count(unique = clip.name + "_" + std::to_string(k)); ++k) {
                }
                warn("animations[" + std::to_string(a) + "]: the name \"" + clip.name + "\" is used by an earlier animation; the clip is called \"" + unique + "\"");
                clip.name = unique;
            }
            names.insert(clip.name);
            std::set<std::pair<int, std::string>> targets;
            const std::size_t before = planned.size();
            for (std::size_t c = 0; c < anim.channels.size(); ++c) {
                auto track = planTrack(a, c, targets);
                if (track) planned.push_back(std::move(*track));
            }
            trackCounts.push_back(planned.size() - before);
            clips.push_back(std::move(clip));
        }
        buildKeys(planned);
        std::size_t next = 0;
        for (std::size_t a = 0; a < clips.size(); ++a) {
            Clip& clip = clips[a];
            for (std::size_t t = 0; t < trackCounts[a]; ++t) clip.tracks.emplace_back(std::move(planned[next++].track));
            clip.duration = lastKeyTime(clip);
            doc_.clips.emplace_back(std::move(clip));
        }
    }

    // Every check of channel c of animation a, in the file's order, and its track without
    // keys; nullopt when the channel is skipped (with a warning).
    std::optional<PlannedTrack> planTrack(std::size_t a, std::size_t c, std::set<std::pair<int, std::string>>& targets)
    {
        const tinygltf::Animation& anim = model_.animations[a];
        const tinygltf::AnimationChannel& ch = anim.channels[c];
        const std::string cw = "animations[" + std::to_string(a) + "].channels[" + std::to_string(c) + "]";
        if (ch.target_node < 0) {
            warn(cw + ": has no target node (an extension such as KHR_animation_pointer?); skipped, as three.js's GLTFLoader skips it");
            return std::nullopt;
        }
        if (static_cast<std::size_t>(ch.target_node) >= model_.nodes.size())
            fail(cw + ".target.node: node " + std::to_string(ch.target_node) + " does not exist");
        const std::string& path = ch.target_path;
        TrackKind kind;
        if (path == "translation")
            kind = TrackKind::Translation;
        else if (path == "rotation")
            kind = TrackKind::QuatRotation;
        else if (path == "scale")
            kind = TrackKind::Scale;
        else if (path == "weights")
            kind = TrackKind::Weights;
        else {
            warn(cw + ".target.path: \"" + path + "\" is not translation, rotation, scale or weights; skipped");
            return std::nullopt;
        }
        if (!targets.insert({ch.target_node, path}).second) {
            warn(cw + ": animates the " + path + " of node " + std::to_string(ch.target_node) +
                 " a second time (glTF forbids it; three.js would average the two); only the first channel is kept");
            return std::nullopt;
        }
        const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(ch.target_node)];
        if (node.matrix.size() == 16 && kind != TrackKind::Weights)
            warn(cw + ": targets node " + std::to_string(ch.target_node) + ", which has a matrix (glTF forbids animating it); three.js decomposes the matrix and plays the channel, and so does Kinema");
        if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= anim.samplers.size())
            fail(cw + ".sampler: sampler " + std::to_string(ch.sampler) + " does not exist");
        const tinygltf::AnimationSampler& s = anim.samplers[static_cast<std::size_t>(ch.sampler)];
        const std::string sw = "animations[" + std::to_string(a) + "].samplers[" + std::to_string(ch.sampler) + "]";

        Interpolation interpolation;
        if (s.interpolation.empty() || s.interpolation == "LINEAR")
            interpolation = Interpolation::Linear;
        else if (s.interpolation == "STEP")
            interpolation = Interpolation::Constant;
        else if (s.interpolation == "CUBICSPLINE")
            interpolation = Interpolation::Cubic;
        else
            fail(sw + ".interpolation: \"" + s.interpolation + "\" is not LINEAR, STEP or CUBICSPLINE");

        const std::shared_ptr<const AccessorView> inputView = accessor(s.input, sw, "input");
        const AccessorView& input = *inputView;
        const std::string iw = sw + ": input accessor " + std::to_string(s.input);
        if (input.components != 1 || input.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || input.normalized)
            fail(iw + ": key times must be FLOAT SCALAR, not " + std::string(gltf::componentTypeName(input.componentType)) + " " +
                 gltf::typeName(model_.accessors[static_cast<std::size_t>(s.input)].type));
        const std::size_t keyCount = input.count;
        auto time = [&input](std::size_t k) { return input.at(k, 0); };
        for (std::size_t k = 1; k < keyCount; ++k)
            if (!(time(k) > time(k - 1))) fail(iw + ": times not increasing at index " + std::to_string(k));
        if (time(0) < 0)
            warn(iw + ": times start before 0 (" + std::to_string(time(0)) + " s; glTF forbids it); kept, as three.js plays them");
        const auto& inAcc = model_.accessors[static_cast<std::size_t>(s.input)];
        if (inAcc.minValues.empty() || inAcc.maxValues.empty()) warn(iw + ": has no min/max (glTF requires them)");
        if (interpolation == Interpolation::Cubic && keyCount < 2)
            warn(sw + ": CUBICSPLINE with one key (glTF needs at least 2); it plays as a constant");

        const std::shared_ptr<const AccessorView> outputView = accessor(s.output, sw, "output");
        const AccessorView& output = *outputView;
        const std::string ow = sw + ": output accessor " + std::to_string(s.output);
        const int wantComponents = kind == TrackKind::QuatRotation ? 4 : kind == TrackKind::Weights ? 1 : 3;
        const bool floatOrNormalized = output.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                                       (output.normalized && output.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
        const bool typeOk = output.components == wantComponents &&
                            (kind == TrackKind::Translation || kind == TrackKind::Scale ? output.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT
                                                                                        : floatOrNormalized);
        if (!typeOk)
            fail(ow + ": " + path + " values must be " +
                 (kind == TrackKind::QuatRotation ? "VEC4 FLOAT or normalized BYTE/SHORT"
                  : kind == TrackKind::Weights    ? "SCALAR FLOAT or normalized BYTE/SHORT"
                                                  : "VEC3 FLOAT") +
                 ", not " + (output.normalized ? "normalized " : "") + gltf::componentTypeName(output.componentType) + " " +
                 gltf::typeName(model_.accessors[static_cast<std::size_t>(s.output)].type));
        if (output.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || output.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
            if (kind == TrackKind::QuatRotation) fail(ow + ": rotation values must be signed (BYTE or SHORT) when normalized");

        std::size_t perKey = 1;
        if (kind == TrackKind::Weights) {
            perKey = morphTargetCount(node);
            if (perKey == 0) {
                warn(cw + ": animates weights of node " + std::to_string(ch.target_node) + ", which has no morph targets; skipped");
                return std::nullopt;
            }
        }
        const std::size_t parts = interpolation == Interpolation::Cubic ? 3 : 1;
        const std::size_t expected = keyCount * parts * perKey;
        if (output.count != expected)
            fail(ow + ": has " + std::to_string(output.count) + " elements; " + std::to_string(keyCount) + " keys" +
                 (parts == 3 ? " of CUBICSPLINE (in-tangent, value, out-tangent)" : "") +
                 (perKey > 1 ? " of " + std::to_string(perKey) + " morph targets" : "") + " need " + std::to_string(expected));

        PlannedTrack planned{makeTrack(static_cast<NodeId>(ch.target_node + 1), kind, perKey), inputView, outputView, interpolation, perKey};
        if (kind == TrackKind::QuatRotation) {
            const gltf::SamplerData sampler = planned.sampler();
            for (std::size_t k = 0; k < keyCount; ++k) {
                const std::size_t part = sampler.valuePart();
                const Quat value{sampler.at(k, part, 0, 0), sampler.at(k, part, 0, 1), sampler.at(k, part, 0, 2), sampler.at(k, part, 0, 3)};
                if (norm(value) == 0) fail(ow + ": key " + std::to_string(k) + " is a zero quaternion, which is no rotation");
                if (std::abs(norm(value) - 1) > 5e-3 && !nonUnitWarned_.count(s.output)) {
                    nonUnitWarned_.insert(s.output);
                    warn(ow + ": key " + std::to_string(k) + " is not a unit quaternion (length " + std::to_string(norm(value)) +
                         "); kept as it is, as three.js plays it");
                }
            }
        }
        return planned;
    }

    // Builds the keys of every planned track; on several threads when there are many
    // (options.parallelKeys): nothing here can fail but an allocation, and each track is
    // its own. For the 10.8 M keys of the bench fixture most of the time is the first
    // write of 1.2 GB of keys, which two cores share.
    void buildKeys(std::vector<PlannedTrack>& planned) const
    {
        auto build = [&planned](std::size_t i) {
            PlannedTrack& p = planned[i];
            const gltf::SamplerData sampler = p.sampler();
            if (p.track.kind == TrackKind::QuatRotation) {
                p.track.rotation = gltf::quatCurve(sampler);
                return;
            }
            const bool weights = p.track.kind == TrackKind::Weights;
            for (std::size_t ci = 0; ci < p.track.curves.size(); ++ci)
                p.track.curves[ci] = gltf::scalarCurve(sampler, weights ? ci : 0, weights ? 0 : ci);
        };
        std::size_t keys = 0;
        for (const PlannedTrack& p : planned) keys += p.input->count;
        const unsigned threads = keys <= options_.parallelKeys ? 1 : std::clamp(std::thread::hardware_concurrency(), 2u, 4u);
        if (threads == 1 || planned.size() < 2) {
            for (std::size_t i = 0; i < planned.size(); ++i) build(i);
            return;
        }
        std::vector<std::exception_ptr> errors(planned.size());
        WorkerPool pool(threads);
        pool.run(planned.size(), [&](std::size_t i) {
            try {
                build(i);
            } catch (...) {
                errors[i] = std::current_exception();
            }
        });
        for (const std::exception_ptr& e : errors)
            if (e) std::rethrow_exception(e);
    }

    std::string path_;
    GltfImportOptions options_;
    FileAccess access_;
    tinygltf::Model model_;
    std::vector<gltf::BufferBytes> buffers_;  // each buffer's bytes, while the clips are built
    std::map<int, std::shared_ptr<const AccessorView>> views_;  // the accessors read so far
    Document doc_;
    std::vector<std::string> warnings_;
    std::set<int> nonUnitWarned_;
};

}  // namespace

bool isGltfPath(const std::string& path)
{
    const std::string p = lower(path);
    auto ends = [&](const char* ext) {
        const std::size_t n = std::char_traits<char>::length(ext);
        return p.size() >= n && p.compare(p.size() - n, n, ext) == 0;
    };
    return ends(".gltf") || ends(".glb");
}

GltfImport importGltf(const std::string& path, const GltfImportOptions& options) { return Importer(path, options).run(); }

}  // namespace kinema
