// The .kinema reader: a SAX parse (io/detail/kinema_sax.h), then model values with the
// JSON path of every bad one in its error. Graphs are read in io/kinema_graph_file.cpp.
#include "io/kinema_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <set>

#include "io/detail/base64.h"
#include "io/detail/kinema_names.h"
#include "io/detail/kinema_reader.h"
#include "io/detail/kinema_sax.h"
#include "io/detail/prefault.h"
#include "model/tangents.h"
#include "model/validate.h"

namespace kinema {

using detail::Reader;
using nlohmann::json;

namespace detail {

namespace {

// A column of numbers (format 4): a JSON array, or the packed form the parse keeps them in.
class Column {
public:
    // float32: the track's numbers are float32 values written in float's shortest form
    // (the writer's "float32": true), so each is rounded to float to get the value back.
    Column(const Reader& r, const json& j, std::string path, bool float32 = false)
        : r_(r), j_(j), path_(std::move(path)), float32_(float32)
    {
        if (!j.is_binary() && !j.is_array()) r.fail(path_, std::string("expected an array of numbers, got ") + Reader::typeName(j));
    }
    std::size_t size() const { return j_.is_binary() ? detail::packedCount(j_) : j_.size(); }
    double operator[](std::size_t i) const
    {
        const double v = j_.is_binary() ? detail::packedAt(j_, i) : r_.number(j_[i], Reader::at(path_, i));
        if (!std::isfinite(v)) r_.fail(Reader::at(path_, i), "not a finite number");
        if (!float32_) return v;
        const auto f = static_cast<float>(v);
        if (!std::isfinite(f)) r_.fail(Reader::at(path_, i), "beyond float32's range in a float32 track");
        return static_cast<double>(f);
    }
    const std::string& path() const { return path_; }
    // Fails unless the column has `n` numbers per key of `keys`.
    void expect(std::size_t keys, std::size_t n, const Column& times) const
    {
        if (size() != keys * n)
            r_.fail(path_, "has " + std::to_string(size()) + " numbers; " + times.path() + " has " + std::to_string(keys) +
                               " keys" + (n > 1 ? ", so " + std::to_string(keys * n) + " are needed" : std::string()));
    }

private:
    const Reader& r_;
    const json& j_;
    std::string path_;
    bool float32_;
};

// A key's enum in format 4: one name for every key, or an array of a name per key.
template <class E, std::size_t N>
class NameColumn {
public:
    NameColumn(const Reader& r, const json* j, std::string path, std::size_t keys, E fallback,
               const std::pair<E, const char*> (&options)[N])
        : r_(r), j_(j), path_(std::move(path)), options_(options), all_(fallback)
    {
        if (!j) return;
        if (j->is_string()) {
            all_ = r.choice(*j, path_, options);
            j_ = nullptr;
        } else if (!j->is_array() || j->size() != keys) {
            r.fail(path_, "expected a name or an array of " + std::to_string(keys) + " names");
        }
    }
    E operator[](std::size_t i) const { return j_ ? r_.choice((*j_)[i], Reader::at(path_, i), options_) : all_; }

private:
    const Reader& r_;
    const json* j_;
    std::string path_;
    const std::pair<E, const char*> (&options_)[N];
    E all_;
};

// Format 4: "float32": true on a track says its columns hold float32 values (imports).
bool float32Track(const Reader& r, const json& track, const std::string& path)
{
    const json* v = r.optional(track, "float32");
    return v && r.boolean(*v, Reader::join(path, "float32"));
}

// Format 4: a curve is columns, "time", "value" and, when a key has a free or broken
// tangent, "in" and "out". A track whose curves share their times writes "time" once, on
// the track (`shared`).
Curve readCurveColumns(const Reader& r, const json& j, const std::string& path, const json* shared,
                       const std::string& sharedPath, bool f32)
{
    const json* jt = r.optional(j, "time");
    if (!jt && !shared) r.fail(Reader::join(path, "time"), "missing");
    const Column time(r, jt ? *jt : *shared, jt ? Reader::join(path, "time") : sharedPath, f32);
    const std::size_t n = time.size();
    const Column value(r, r.field(j, "value", path), Reader::join(path, "value"), f32);
    value.expect(n, 1, time);
    const json* jin = r.optional(j, "in");
    const json* jout = r.optional(j, "out");
    std::optional<Column> in, out;
    if (jin) in.emplace(r, *jin, Reader::join(path, "in"), f32).expect(n, 1, time);
    if (jout) out.emplace(r, *jout, Reader::join(path, "out"), f32).expect(n, 1, time);
    const NameColumn interpolation(r, r.optional(j, "interpolation"), Reader::join(path, "interpolation"), n,
                                   Interpolation::Cubic, kInterpolations);
    const NameColumn tangent(r, r.optional(j, "tangent"), Reader::join(path, "tangent"), n, TangentMode::AutoClamped,
                             kTangentModes);
    Curve curve;
    // reserve and push_back, not resize: each key is written once (a resize zeroes the
    // memory first, a tenth of loading a large document). n is the columns' real length.
    curve.keys.reserve(n);
    detail::prefaultForWriting(curve.keys.data(), n * sizeof(Key));
    for (std::size_t k = 0; k < n; ++k) {
        Key key;
        key.time = time[k];
        if (k > 0 && !(key.time > curve.keys[k - 1].time)) r.fail(Reader::at(time.path(), k), "not greater than the previous key");
        key.value = value[k];
        key.interpolation = interpolation[k];
        key.tangentMode = tangent[k];
        if (in) key.inSlope = (*in)[k];
        if (out) key.outSlope = (*out)[k];
        if (key.tangentMode == TangentMode::Free && !in) key.inSlope = key.outSlope;
        if (key.tangentMode == TangentMode::Free && !out) key.outSlope = key.inSlope;
        curve.keys.push_back(key);
    }
    updateTangents(curve);
    return curve;
}

// Format 4 quaternion track: "time", "value" (x, y, z, w per key) and, unless all zero,
// "in" and "out" (4 per key).
QuatCurve readQuatColumns(const Reader& r, const json& j, const std::string& path, QuatCurve curve)
{
    const bool f32 = float32Track(r, j, path);
    const Column time(r, r.field(j, "time", path), Reader::join(path, "time"), f32);
    const std::size_t n = time.size();
    const Column value(r, r.field(j, "value", path), Reader::join(path, "value"), f32);
    value.expect(n, 4, time);
    const json* jin = r.optional(j, "in");
    const json* jout = r.optional(j, "out");
    std::optional<Column> in, out;
    if (jin) in.emplace(r, *jin, Reader::join(path, "in"), f32).expect(n, 4, time);
    if (jout) out.emplace(r, *jout, Reader::join(path, "out"), f32).expect(n, 4, time);
    const auto quatAt = [](const Column& c, std::size_t k) { return Quat{c[4 * k], c[4 * k + 1], c[4 * k + 2], c[4 * k + 3]}; };
    curve.keys.clear();
    curve.keys.reserve(n);
    detail::prefaultForWriting(curve.keys.data(), n * sizeof(QuatKey));
    for (std::size_t k = 0; k < n; ++k) {
        QuatKey key;
        key.time = time[k];
        if (k > 0 && !(key.time > curve.keys[k - 1].time)) r.fail(Reader::at(time.path(), k), "not greater than the previous key");
        key.value = quatAt(value, k);
        if (norm(key.value) == 0)
            r.fail(value.path(), "key " + std::to_string(k) + ": a zero quaternion is not a rotation");
        if (in) key.inTangent = quatAt(*in, k);
        if (out) key.outTangent = quatAt(*out, k);
        curve.keys.push_back(key);
    }
    return curve;
}

}  // namespace

Curve readCurve(const Reader& r, const json& j, const std::string& path, const json* sharedTime,
                const std::string& sharedPath, bool float32)
{
    r.object(j, path);
    if (!r.optional(j, "keys")) return readCurveColumns(r, j, path, sharedTime, sharedPath, float32);
    const std::string keysPath = Reader::join(path, "keys");
    const json& keys = r.array(r.field(j, "keys", path), keysPath);
    Curve curve;
    curve.keys.reserve(keys.size());
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const std::string kp = Reader::at(keysPath, k);
        const json& jk = r.object(keys[k], kp);
        Key key;
        key.time = r.number(r.field(jk, "time", kp), Reader::join(kp, "time"));
        checkTime(r, key.time, curve.keys.empty() ? nullptr : &curve.keys.back().time, Reader::join(kp, "time"));
        key.value = r.number(r.field(jk, "value", kp), Reader::join(kp, "value"));
        if (auto* v = r.optional(jk, "interpolation")) key.interpolation = r.choice(*v, Reader::join(kp, "interpolation"), kInterpolations);
        if (auto* v = r.optional(jk, "tangent")) key.tangentMode = r.choice(*v, Reader::join(kp, "tangent"), kTangentModes);
        if (auto* v = r.optional(jk, "in")) key.inSlope = r.number(*v, Reader::join(kp, "in"));
        if (auto* v = r.optional(jk, "out")) key.outSlope = r.number(*v, Reader::join(kp, "out"));
        // A free key written with one slope has in == out.
        if (key.tangentMode == TangentMode::Free && !r.optional(jk, "in")) key.inSlope = key.outSlope;
        if (key.tangentMode == TangentMode::Free && !r.optional(jk, "out")) key.outSlope = key.inSlope;
        curve.keys.push_back(key);
    }
    // Slopes of Auto, AutoClamped, Flat and Linear keys are derived state: recompute them
    // so that a hand-written or older file cannot disagree with its own modes.
    updateTangents(curve);
    return curve;
}

}  // namespace detail

namespace {

using namespace detail;

QuatCurve readQuatCurve(const Reader& r, const json& j, const std::string& path)
{
    QuatCurve curve;
    if (auto* v = r.optional(j, "interpolation")) curve.interpolation = r.choice(*v, Reader::join(path, "interpolation"), kInterpolations);
    if (!r.optional(j, "keys")) return readQuatColumns(r, j, path, std::move(curve));
    const std::string keysPath = Reader::join(path, "keys");
    const json& keys = r.array(r.field(j, "keys", path), keysPath);
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const std::string kp = Reader::at(keysPath, k);
        const json& jk = r.object(keys[k], kp);
        QuatKey key;
        key.time = r.number(r.field(jk, "time", kp), Reader::join(kp, "time"));
        checkTime(r, key.time, curve.keys.empty() ? nullptr : &curve.keys.back().time, Reader::join(kp, "time"));
        key.value = r.quat(r.field(jk, "value", kp), Reader::join(kp, "value"));
        if (norm(key.value) == 0) r.fail(Reader::join(kp, "value"), "a zero quaternion is not a rotation");
        if (auto* v = r.optional(jk, "in")) key.inTangent = r.quat(*v, Reader::join(kp, "in"));
        if (auto* v = r.optional(jk, "out")) key.outTangent = r.quat(*v, Reader::join(kp, "out"));
        curve.keys.push_back(key);
    }
    return curve;
}

Track readTrack(const Reader& r, const json& j, const std::string& path, const NodeLookup& nodes)
{
    r.object(j, path);
    Track track;
    if (auto* v = r.optional(j, "id")) track.id = r.id(*v, Reader::join(path, "id"));
    track.node = r.id(r.field(j, "node", path), Reader::join(path, "node"));
    if (nodes.indexOf(track.node) < 0) r.fail(Reader::join(path, "node"), "no node with id " + std::to_string(track.node));
    track.kind = r.choice(r.field(j, "kind", path), Reader::join(path, "kind"), kKinds);
    if (auto* v = r.optional(j, "name")) track.name = r.string(*v, Reader::join(path, "name"));
    if (track.kind == TrackKind::QuatRotation) {
        track.rotation = readQuatCurve(r, j, path);
        return track;
    }
    if (track.kind == TrackKind::EulerRotation)
        if (auto* v = r.optional(j, "order")) track.order = r.choice(*v, Reader::join(path, "order"), kOrders);
    if (track.kind == TrackKind::Property) {
        track.property = r.string(r.field(j, "property", path), Reader::join(path, "property"));
        if (track.property.size() < 2 || track.property[0] != '.')
            r.fail(Reader::join(path, "property"), "\"" + track.property + "\" is not a three.js property path like \".material.opacity\"");
    }
    const std::string cp = Reader::join(path, "curves");
    const json& curves = r.array(r.field(j, "curves", path), cp);
    const auto required = requiredCurveCount(track.kind);
    if (required && curves.size() != *required)
        r.fail(cp, "a " + std::string(toString(track.kind)) + " track needs " + std::to_string(*required) +
                       " curves, not " + std::to_string(curves.size()));
    if (curves.empty()) r.fail(cp, "a weights track needs a curve per morph target");
    const json* sharedTime = r.optional(j, "time");  // format 4: the times of all its curves
    const bool f32 = float32Track(r, j, path);
    for (std::size_t c = 0; c < curves.size(); ++c)
        track.curves.emplace_back(readCurve(r, curves[c], Reader::at(cp, c), sharedTime, Reader::join(path, "time"), f32));
    return track;
}

Scene readScene(const Reader& r, const json& j)
{
    r.object(j, "scene");
    const json& nodes = r.array(r.field(j, "nodes", "scene"), "scene.nodes");
    Scene scene;
    std::set<NodeId> ids;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const std::string np = Reader::at("scene.nodes", i);
        const json& jn = r.object(nodes[i], np);
        Node node;
        node.id = r.id(r.field(jn, "id", np), Reader::join(np, "id"));
        if (node.id == kNoNode) r.fail(Reader::join(np, "id"), "node ids start at 1");
        if (!ids.insert(node.id).second) r.fail(Reader::join(np, "id"), "id " + std::to_string(node.id) + " is used twice");
        if (auto* v = r.optional(jn, "name")) node.name = r.string(*v, Reader::join(np, "name"));
        if (auto* v = r.optional(jn, "parent"); v && !v->is_null()) node.parent = r.id(*v, Reader::join(np, "parent"));
        if (auto* v = r.optional(jn, "translation")) node.translation = r.vec3(*v, Reader::join(np, "translation"));
        if (auto* v = r.optional(jn, "rotation")) node.rotation = r.quat(*v, Reader::join(np, "rotation"));
        if (auto* v = r.optional(jn, "scale")) node.scale = r.vec3(*v, Reader::join(np, "scale"));
        if (auto* v = r.optional(jn, "weights")) {
            const std::string wp = Reader::join(np, "weights");
            r.array(*v, wp);
            for (std::size_t w = 0; w < v->size(); ++w) node.weights.push_back(r.number((*v)[w], Reader::at(wp, w)));
        }
        scene.nodes.push_back(std::move(node));
    }
    const NodeLookup lookup(scene);  // linear look-ups made big scenes quadratic to load
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        const NodeId parent = scene.nodes[i].parent;
        if (parent != kNoNode && lookup.indexOf(parent) < 0)
            r.fail(Reader::join(Reader::at("scene.nodes", i), "parent"), "no node with id " + std::to_string(parent));
    }
    return scene;
}

// Version 1 (the pre-release layout) referred to nodes by their index: nodes had no
// "id", parents were indices, and tracks had "nodeIndex". Version 2 gives every node a
// stable id (index + 1 for migrated files) so that tracks survive reordering.
void migrateV1(const Reader& r, json& doc)
{
    if (!doc.contains("scene") || !doc["scene"].is_object() || !doc["scene"].contains("nodes") ||
        !doc["scene"]["nodes"].is_array())
        return;  // the v2 reader reports what is missing
    json& nodes = doc["scene"]["nodes"];
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        json& node = nodes[i];
        if (!node.is_object()) continue;
        node["id"] = i + 1;
        if (auto it = node.find("parent"); it != node.end() && it->is_number_integer()) {
            const auto p = it->get<long long>();
            const std::string path = Reader::join(Reader::at("scene.nodes", i), "parent");
            if (p < -1 || p >= static_cast<long long>(nodes.size())) r.fail(path, "no node with index " + std::to_string(p));
            *it = p < 0 ? json(nullptr) : json(static_cast<std::uint64_t>(p + 1));
        }
    }
    if (!doc.contains("clips") || !doc["clips"].is_array()) return;
    for (std::size_t c = 0; c < doc["clips"].size(); ++c) {
        json& clip = doc["clips"][c];
        if (!clip.is_object() || !clip.contains("tracks") || !clip["tracks"].is_array()) continue;
        for (std::size_t t = 0; t < clip["tracks"].size(); ++t) {
            json& track = clip["tracks"][t];
            if (!track.is_object() || !track.contains("nodeIndex")) continue;
            const std::string path = "clips[" + std::to_string(c) + "].tracks[" + std::to_string(t) + "].nodeIndex";
            const json& index = track["nodeIndex"];
            if (!index.is_number_unsigned() || index.get<std::uint64_t>() >= nodes.size())
                r.fail(path, "not the index of a node");
            track["node"] = index.get<std::uint64_t>() + 1;
            track.erase("nodeIndex");
        }
    }
}

}  // namespace

Document parseKinema(const std::string& text, const std::string& source, const JsonLimits& limits)
{
    const Reader r(source);
    if (text.size() > limits.maxBytes) r.fail("", scanJsonLimits(text, limits)->what);

    // The parse is SAX (io/detail/kinema_sax.h): key columns stay packed doubles, and once
    // "format", "version" and "scene" have been read (the writer puts them first), each track
    // is read as soon as its JSON ends and its JSON is dropped. Anything else (an older
    // version 1 that needs migrating, a hand-written file in another order) is read from the
    // tree at the end, as before.
    std::optional<Scene> earlyScene;
    std::optional<NodeLookup> earlyLookup;
    std::vector<std::vector<std::optional<Track>>> earlyTracks;  // [clip][track]
    const auto streamable = [](const json& root) {
        const auto format = root.find("format");
        const auto version = root.find("version");
        return format != root.end() && format->is_string() && format->get_ref<const std::string&>() == "kinema" &&
               version != root.end() && version->is_number_integer() && version->get<long long>() >= 2 &&
               version->get<long long>() <= kKinemaFormatVersion;
    };
    detail::KinemaSaxHooks hooks;
    hooks.scene = [&](const json& root, json& scene) {
        if (!streamable(root)) return false;
        earlyScene = readScene(r, scene);
        earlyLookup.emplace(*earlyScene);
        return true;
    };
    hooks.track = [&](const json& root, std::size_t c, std::size_t t, json& value) {
        if (!earlyScene || !streamable(root)) return false;
        if (earlyTracks.size() <= c) earlyTracks.resize(c + 1);
        if (earlyTracks[c].size() <= t) earlyTracks[c].resize(t + 1);
        earlyTracks[c][t] = readTrack(r, value, Reader::at(Reader::join(Reader::at("clips", c), "tracks"), t), *earlyLookup);
        return true;
    };
    json doc;
    // The parse counts depth and values itself (one pass over the text, not two); the path
    // of a limit it meets comes from scanJsonLimits, run on the refused text only.
    if (const auto error = detail::parseKinemaTree(text, hooks, doc, limits.maxDepth, limits.maxValues)) {
        if (error->limit) {
            if (const auto problem = scanJsonLimits(text, limits)) r.fail(problem->where, problem->what);
            r.fail("", "JSON " + error->what);
        }
        if (error->overflow) {
            // nlohmann reports numbers beyond double's range (1e999) this way.
            const auto bracket = error->what.find("] ");
            r.fail("", "not valid JSON: " + (bracket == std::string::npos ? error->what : error->what.substr(bracket + 2)));
        }
        // Report a line and column, not just a byte offset.
        std::size_t line = 1, column = 1;
        for (std::size_t i = 0; i + 1 < error->byte && i < text.size(); ++i) {
            if (text[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        r.fail("", "not valid JSON at line " + std::to_string(line) + ", column " + std::to_string(column));
    }
    r.object(doc, "(top level)");
    const json* format = r.optional(doc, "format");
    if (!format || !format->is_string() || format->get<std::string>() != "kinema")
        r.fail("format", "missing or not \"kinema\": this is not a Kinema document");
    const json& version = r.field(doc, "version", "");
    if (!version.is_number_integer()) r.fail("version", std::string("expected a whole number, got ") + Reader::typeName(version));
    const long long v = version.get<long long>();
    if (v > kKinemaFormatVersion)
        r.fail("version", "format version " + std::to_string(v) + " is newer than this Kinema reads (" +
                              std::to_string(kKinemaFormatVersion) + "): open it with a newer Kinema");
    if (v < 1) r.fail("version", "format version " + std::to_string(v) + " does not exist");
    if (v == 1) migrateV1(r, doc);

    Document result;
    result.scene = earlyScene ? std::move(*earlyScene) : readScene(r, r.field(doc, "scene", ""));
    const Scene& scene = *result.scene;
    const NodeLookup nodeLookup(scene);
    const json& clips = r.array(r.field(doc, "clips", ""), "clips");
    for (std::size_t c = 0; c < clips.size(); ++c) {
        const std::string cp = Reader::at("clips", c);
        const json& jc = r.object(clips[c], cp);
        Clip clip;
        // Ids are optional (files before them, and files written by hand); 0 means none.
        if (auto* jid = r.optional(jc, "id")) clip.id = r.id(*jid, Reader::join(cp, "id"));
        if (clip.id != 0 && result.clipIndexOf(clip.id) >= 0)
            r.fail(Reader::join(cp, "id"), "clip id " + std::to_string(clip.id) + " is used by an earlier clip");
        clip.name = r.string(r.field(jc, "name", cp), Reader::join(cp, "name"));
        if (clip.name.empty()) r.fail(Reader::join(cp, "name"), "a clip needs a name");
        if (result.clipIndex(clip.name) >= 0) r.fail(Reader::join(cp, "name"), "\"" + clip.name + "\" is used by an earlier clip");
        clip.duration = r.number(r.field(jc, "duration", cp), Reader::join(cp, "duration"));
        if (clip.duration < 0) r.fail(Reader::join(cp, "duration"), "negative");
        if (auto* f = r.optional(jc, "fps")) {
            clip.fps = r.number(*f, Reader::join(cp, "fps"));
            if (clip.fps <= 0) r.fail(Reader::join(cp, "fps"), "not a positive number");
        }
        const std::string tp = Reader::join(cp, "tracks");
        const json& tracks = r.array(r.field(jc, "tracks", cp), tp);
        for (std::size_t t = 0; t < tracks.size(); ++t) {
            std::optional<Track>* early = c < earlyTracks.size() && t < earlyTracks[c].size() ? &earlyTracks[c][t] : nullptr;
            Track track = early && *early ? std::move(**early) : readTrack(r, tracks[t], Reader::at(tp, t), nodeLookup);
            if (track.id != 0 && clip.trackIndex(track.id) >= 0)
                r.fail(Reader::join(Reader::at(tp, t), "id"), "track id " + std::to_string(track.id) + " is used by an earlier track of this clip");
            clip.tracks.emplace_back(std::move(track));
        }
        result.clips.emplace_back(std::move(clip));
    }
    // Version 3 added graphs; older files have none.
    if (auto* graphs = r.optional(doc, "graphs")) {
        r.array(*graphs, "graphs");
        for (std::size_t g = 0; g < graphs->size(); ++g)
            result.graphs.emplace_back(readGraph(r, (*graphs)[g], Reader::at("graphs", g), result));
    }
    if (auto* src = r.optional(doc, "source")) {
        r.object(*src, "source");
        SourceAsset asset;
        const json& g = r.object(r.field(*src, "gltf", "source"), "source.gltf");
        asset.gltfJson = g.dump();
        if (auto* f = r.optional(*src, "folder")) asset.folder = r.string(*f, "source.folder");
        const json& buffers = r.array(r.field(*src, "buffers", "source"), "source.buffers");
        for (std::size_t i = 0; i < buffers.size(); ++i) {
            auto bytes = base64Decode(r.string(buffers[i], Reader::at("source.buffers", i)));
            if (!bytes) r.fail(Reader::at("source.buffers", i), "not base64");
            asset.buffers.push_back(std::move(*bytes));
        }
        const std::size_t nodes = g.contains("nodes") && g["nodes"].is_array() ? g["nodes"].size() : 0;
        if (nodes != result.scene->nodes.size())
            r.fail("source.gltf.nodes", "has " + std::to_string(nodes) + " nodes; the scene has " + std::to_string(result.scene->nodes.size()));
        result.source = std::move(asset);
    }
    // Whatever the reader did not check field by field (a parent cycle, say).
    for (const Problem& p : validate(result)) {
        if (p.what.find("unit quaternion") != std::string::npos) continue;  // accepted; diagnose reports it
        r.fail(p.where, p.what);
    }
    return result;
}

}  // namespace kinema
