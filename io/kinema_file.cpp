#include "io/kinema_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <optional>
#include <string_view>
#include <set>

#include "io/atomic_file.h"
#include "io/detail/base64.h"
#include "io/detail/kinema_sax.h"
#include "model/tangents.h"
#include "model/validate.h"

namespace kinema {

using nlohmann::json;

namespace {

// --- names used in the file ---
const char* name(Interpolation i)
{
    switch (i) {
    case Interpolation::Constant: return "constant";
    case Interpolation::Linear: return "linear";
    case Interpolation::Cubic: return "cubic";
    }
    return "cubic";
}

const char* name(TangentMode m)
{
    switch (m) {
    case TangentMode::Auto: return "auto";
    case TangentMode::AutoClamped: return "auto-clamped";
    case TangentMode::Flat: return "flat";
    case TangentMode::Linear: return "linear";
    case TangentMode::Free: return "free";
    case TangentMode::Broken: return "broken";
    }
    return "auto-clamped";
}

// --- reading, with the JSON path of every value in its error ---
class Reader {
public:
    explicit Reader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& why) const
    {
        throw LoadError(source_ + ": " + (path.empty() ? std::string() : path + ": ") + why);
    }

    static const char* typeName(const json& j)
    {
        switch (j.type()) {
        case json::value_t::null: return "null";
        case json::value_t::boolean: return "a boolean";
        case json::value_t::string: return "a string";
        case json::value_t::array: return "an array";
        case json::value_t::object: return "an object";
        case json::value_t::discarded: return "nothing";
        case json::value_t::binary: return "an array";  // a packed number column (io/detail/kinema_sax.h)
        default: return "a number";
        }
    }

    const json& field(const json& obj, const char* key, const std::string& path) const
    {
        auto it = obj.find(key);
        if (it == obj.end()) fail(join(path, key), "missing");
        return *it;
    }

    const json* optional(const json& obj, const char* key) const
    {
        auto it = obj.find(key);
        return it == obj.end() ? nullptr : &*it;
    }

    const json& object(const json& j, const std::string& path) const
    {
        if (!j.is_object()) fail(path, std::string("expected an object, got ") + typeName(j));
        return j;
    }

    const json& array(const json& j, const std::string& path) const
    {
        if (!j.is_array()) fail(path, std::string("expected an array, got ") + typeName(j));
        return j;
    }

    double number(const json& j, const std::string& path) const
    {
        if (!j.is_number()) fail(path, std::string("expected a number, got ") + typeName(j));
        const double v = j.get<double>();
        if (!std::isfinite(v)) fail(path, "not a finite number");
        return v;
    }

    bool boolean(const json& j, const std::string& path) const
    {
        if (!j.is_boolean()) fail(path, std::string("expected a boolean, got ") + typeName(j));
        return j.get<bool>();
    }

    std::string string(const json& j, const std::string& path) const
    {
        if (!j.is_string()) fail(path, std::string("expected a string, got ") + typeName(j));
        return j.get<std::string>();
    }

    NodeId id(const json& j, const std::string& path) const
    {
        if (!j.is_number_unsigned() || j.get<std::uint64_t>() > 0xffffffffu)
            fail(path, std::string("expected a node id (a whole number >= 1), got ") + typeName(j));
        return static_cast<NodeId>(j.get<std::uint64_t>());
    }

    glm::dvec3 vec3(const json& j, const std::string& path) const
    {
        if (!j.is_array() || j.size() != 3) fail(path, "expected an array of 3 numbers");
        return {number(j[0], path + "[0]"), number(j[1], path + "[1]"), number(j[2], path + "[2]")};
    }

    Quat quat(const json& j, const std::string& path) const
    {
        if (j.is_binary()) {  // format 3's quaternions under "clips" come packed
            if (detail::packedCount(j) != 4) fail(path, "expected an array of 4 numbers (x, y, z, w)");
            return {detail::packedAt(j, 0), detail::packedAt(j, 1), detail::packedAt(j, 2), detail::packedAt(j, 3)};
        }
        if (!j.is_array() || j.size() != 4) fail(path, "expected an array of 4 numbers (x, y, z, w)");
        return {number(j[0], path + "[0]"), number(j[1], path + "[1]"), number(j[2], path + "[2]"),
                number(j[3], path + "[3]")};
    }

    template <class E, std::size_t N>
    E choice(const json& j, const std::string& path, const std::pair<E, const char*> (&options)[N]) const
    {
        const std::string text = string(j, path);
        std::string known;
        for (const auto& [value, label] : options) {
            if (text == label) return value;
            known += (known.empty() ? "" : ", ") + std::string(label);
        }
        fail(path, "\"" + text + "\" is not one of " + known);
    }

    static std::string join(const std::string& path, const char* key) { return path.empty() ? key : path + "." + key; }
    static std::string at(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

private:
    std::string source_;
};

constexpr std::pair<Interpolation, const char*> kInterpolations[] = {
    {Interpolation::Constant, "constant"}, {Interpolation::Linear, "linear"}, {Interpolation::Cubic, "cubic"}};
constexpr std::pair<TangentMode, const char*> kTangentModes[] = {
    {TangentMode::Auto, "auto"}, {TangentMode::AutoClamped, "auto-clamped"}, {TangentMode::Flat, "flat"},
    {TangentMode::Linear, "linear"}, {TangentMode::Free, "free"}, {TangentMode::Broken, "broken"}};
constexpr std::pair<EulerOrder, const char*> kOrders[] = {
    {EulerOrder::XYZ, "XYZ"}, {EulerOrder::YZX, "YZX"}, {EulerOrder::ZXY, "ZXY"},
    {EulerOrder::XZY, "XZY"}, {EulerOrder::YXZ, "YXZ"}, {EulerOrder::ZYX, "ZYX"}};
constexpr std::pair<TrackKind, const char*> kKinds[] = {
    {TrackKind::Translation, "translation"}, {TrackKind::Scale, "scale"},
    {TrackKind::EulerRotation, "euler"},     {TrackKind::QuatRotation, "rotation"},
    {TrackKind::Weights, "weights"},         {TrackKind::Property, "property"}};

constexpr std::pair<LoopMode, const char*> kLoops[] = {
    {LoopMode::Once, "once"}, {LoopMode::Repeat, "repeat"}, {LoopMode::PingPong, "ping-pong"}};
constexpr std::pair<CrossfadeMode, const char*> kFadeModes[] = {
    {CrossfadeMode::Constant, "constant"}, {CrossfadeMode::Curve, "curve"}, {CrossfadeMode::Timed, "timed"}};
constexpr const char* kNodeKinds[] = {"clip", "crossfade", "additive", "mask", "time-scale", "output"};

void checkTime(const Reader& r, double time, const double* previous, const std::string& path)
{
    if (previous && !(time > *previous)) r.fail(path, "not greater than the previous key");
}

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
    // memory first, a tenth of loading a large document).
    curve.keys.reserve(n);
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

Curve readCurve(const Reader& r, const json& j, const std::string& path, const json* sharedTime = nullptr,
                const std::string& sharedPath = {}, bool float32 = false)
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

json writeCurve(const Curve& curve);

const char* name(LoopMode m)
{
    for (const auto& [value, label] : kLoops)
        if (value == m) return label;
    return "repeat";
}

const char* name(CrossfadeMode m)
{
    for (const auto& [value, label] : kFadeModes)
        if (value == m) return label;
    return "constant";
}

// Graphs (version 3). The reader checks types, parameter ranges, unique ids and that
// edges join existing ports; whether a graph is complete (an output, every input
// connected, clips that exist) is validateGraph's, so a graph being built can be saved.
GraphNodeParams readGraphParams(const Reader& r, const json& j, const std::string& path, const std::string& kind)
{
    const auto num = [&](const char* key, double fallback) {
        const json* v = r.optional(j, key);
        return v ? r.number(*v, Reader::join(path, key)) : fallback;
    };
    if (kind == "clip") {
        ClipNode n;
        n.clip = r.string(r.field(j, "clip", path), Reader::join(path, "clip"));
        n.start = num("start", 0);
        n.speed = num("speed", 1);
        if (auto* v = r.optional(j, "loop")) n.loop = r.choice(*v, Reader::join(path, "loop"), kLoops);
        if (auto* v = r.optional(j, "trim"); v && !v->is_null()) {
            const std::string tp = Reader::join(path, "trim");
            if (!v->is_array() || v->size() != 2) r.fail(tp, "expected [start, end]");
            n.trim = TrimRange{r.number((*v)[0], tp + "[0]"), r.number((*v)[1], tp + "[1]")};
        }
        return n;
    }
    if (kind == "crossfade") {
        CrossfadeNode n;
        if (auto* v = r.optional(j, "mode")) n.mode = r.choice(*v, Reader::join(path, "mode"), kFadeModes);
        n.weight = num("weight", 0.5);
        if (auto* v = r.optional(j, "curve")) n.curve = readCurve(r, *v, Reader::join(path, "curve"));
        n.start = num("start", 0);
        n.duration = num("duration", 1);
        if (auto* v = r.optional(j, "warp")) n.warp = r.boolean(*v, Reader::join(path, "warp"));
        return n;
    }
    if (kind == "additive") return AdditiveNode{num("weight", 1), num("referenceTime", 0)};
    if (kind == "mask") {
        MaskNode n;
        const std::string ep = Reader::join(path, "entries");
        const json& entries = r.array(r.field(j, "entries", path), ep);
        for (std::size_t i = 0; i < entries.size(); ++i) {
            const std::string p = Reader::at(ep, i);
            const json& je = r.object(entries[i], p);
            MaskEntry e;
            e.node = r.id(r.field(je, "node", p), Reader::join(p, "node"));
            if (auto* v = r.optional(je, "subtree")) e.subtree = r.boolean(*v, Reader::join(p, "subtree"));
            n.entries.push_back(e);
        }
        return n;
    }
    if (kind == "time-scale") return TimeScaleNode{num("scale", 1)};
    return OutputNode{};
}

// Comment frames (optional; files before them have none): {"id", "title", "rect": [x, y,
// width, height], "colour": "#rrggbb"}.
void readFrames(const Reader& r, const json& j, const std::string& path, const std::string& label, BlendGraph& g)
{
    const json* frames = r.optional(j, "frames");
    if (!frames) return;
    const std::string fp = Reader::join(path, "frames");
    r.array(*frames, fp);
    for (std::size_t i = 0; i < frames->size(); ++i) {
        const std::string p = Reader::at(fp, i);
        const json& jf = r.object((*frames)[i], p);
        CommentFrame f;
        f.id = r.id(r.field(jf, "id", p), Reader::join(p, "id"));
        if (f.id == 0) r.fail(Reader::join(p, "id"), label + ": frame ids start at 1");
        if (g.findFrame(f.id)) r.fail(Reader::join(p, "id"), label + ": frame id " + std::to_string(f.id) + " is used twice");
        if (auto* v = r.optional(jf, "title")) f.title = r.string(*v, Reader::join(p, "title"));
        const std::string rp = Reader::join(p, "rect");
        const json& rect = r.field(jf, "rect", p);
        if (!rect.is_array() || rect.size() != 4) r.fail(rp, "expected an array of 4 numbers (x, y, width, height)");
        f.x = r.number(rect[0], rp + "[0]");
        f.y = r.number(rect[1], rp + "[1]");
        f.width = r.number(rect[2], rp + "[2]");
        f.height = r.number(rect[3], rp + "[3]");
        if (auto* v = r.optional(jf, "colour")) {
            const std::string cp = Reader::join(p, "colour");
            const std::string c = r.string(*v, cp);
            const bool hex = c.size() == 7 && c[0] == '#' &&
                             std::all_of(c.begin() + 1, c.end(), [](char ch) { return std::isxdigit(static_cast<unsigned char>(ch)) != 0; });
            if (!hex) r.fail(cp, "expected a colour \"#rrggbb\", got \"" + c + "\"");
            f.colour = static_cast<std::uint32_t>(std::stoul(c.substr(1), nullptr, 16));
        }
        if (const auto problems = frameProblems(f); !problems.empty()) r.fail(p, label + ", frame " + std::to_string(f.id) + ": " + problems.front());
        g.frames.push_back(std::move(f));
    }
}

BlendGraph readGraph(const Reader& r, const json& j, const std::string& path, const Document& doc)
{
    r.object(j, path);
    BlendGraph g;
    if (auto* v = r.optional(j, "id")) g.id = r.id(*v, Reader::join(path, "id"));
    if (g.id != 0 && doc.graphIndexOf(g.id) >= 0) r.fail(Reader::join(path, "id"), "graph id " + std::to_string(g.id) + " is used by an earlier graph");
    g.name = r.string(r.field(j, "name", path), Reader::join(path, "name"));
    if (g.name.empty()) r.fail(Reader::join(path, "name"), "a graph needs a name");
    if (doc.graphIndex(g.name) >= 0) r.fail(Reader::join(path, "name"), "\"" + g.name + "\" is used by an earlier graph");
    const std::string label = "graph \"" + g.name + "\"";
    const std::string np = Reader::join(path, "nodes");
    const json& nodes = r.array(r.field(j, "nodes", path), np);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const std::string p = Reader::at(np, i);
        const json& jn = r.object(nodes[i], p);
        GraphNode n;
        n.id = r.id(r.field(jn, "id", p), Reader::join(p, "id"));
        if (n.id == 0) r.fail(Reader::join(p, "id"), label + ": node ids start at 1");
        if (g.find(n.id)) r.fail(Reader::join(p, "id"), label + ": node id " + std::to_string(n.id) + " is used twice");
        if (auto* v = r.optional(jn, "name")) n.name = r.string(*v, Reader::join(p, "name"));
        const std::string kind = r.string(r.field(jn, "kind", p), Reader::join(p, "kind"));
        if (std::find(std::begin(kNodeKinds), std::end(kNodeKinds), kind) == std::end(kNodeKinds))
            r.fail(Reader::join(p, "kind"), label + ": \"" + kind + "\" is not one of clip, crossfade, additive, mask, time-scale, output");
        n.params = readGraphParams(r, jn, p, kind);
        if (const auto problems = parameterProblems(n.params); !problems.empty())
            r.fail(p, label + ", " + describe(n) + ": " + problems.front());
        if (auto* v = r.optional(jn, "position")) {
            const std::string pp = Reader::join(p, "position");
            if (!v->is_array() || v->size() != 2) r.fail(pp, "expected an array of 2 numbers (x, y)");
            n.x = r.number((*v)[0], pp + "[0]");
            n.y = r.number((*v)[1], pp + "[1]");
        }
        g.nodes.push_back(std::move(n));
    }
    const std::string ep = Reader::join(path, "edges");
    const json& edges = r.array(r.field(j, "edges", path), ep);
    for (std::size_t i = 0; i < edges.size(); ++i) {
        const std::string p = Reader::at(ep, i);
        const json& je = r.object(edges[i], p);
        Edge e;
        e.fromNode = r.id(r.field(je, "from", p), Reader::join(p, "from"));
        e.toNode = r.id(r.field(je, "to", p), Reader::join(p, "to"));
        const auto port = [&](const char* key) {
            const json* v = r.optional(je, key);
            if (!v) return 0;
            if (!v->is_number_unsigned() || v->get<std::uint64_t>() > 16) r.fail(Reader::join(p, key), "expected a port number");
            return static_cast<int>(v->get<std::uint64_t>());
        };
        e.fromPort = port("fromPort");
        e.toPort = port("toPort");
        const GraphNode* from = g.find(e.fromNode);
        const GraphNode* to = g.find(e.toNode);
        if (!from) r.fail(Reader::join(p, "from"), label + ": no node " + std::to_string(e.fromNode));
        if (!to) r.fail(Reader::join(p, "to"), label + ": no node " + std::to_string(e.toNode));
        if (!hasOutput(from->params) || e.fromPort != 0)
            r.fail(Reader::join(p, "fromPort"), label + ", " + describe(*from) + ": no output port " + std::to_string(e.fromPort));
        if (static_cast<std::size_t>(e.toPort) >= inputPorts(to->params).size())
            r.fail(Reader::join(p, "toPort"), label + ", " + describe(*to) + ": no input port " + std::to_string(e.toPort));
        if (g.inputEdge(e.toNode, e.toPort))
            r.fail(p, label + ", " + describe(*to) + ": input " + std::to_string(e.toPort) + " is connected twice");
        g.edges.push_back(e);
    }
    readFrames(r, j, path, label, g);
    return g;
}

json writeGraph(const BlendGraph& g)
{
    json nodes = json::array();
    for (const GraphNode& n : g.nodes) {
        json jn = {{"id", n.id}, {"kind", std::string(kindName(n.params))}};
        if (!n.name.empty()) jn["name"] = n.name;
        if (n.x != 0 || n.y != 0) jn["position"] = json::array({n.x, n.y});
        if (const auto* c = std::get_if<ClipNode>(&n.params)) {
            jn["clip"] = c->clip;
            jn["start"] = c->start;
            jn["speed"] = c->speed;
            jn["loop"] = name(c->loop);
            if (c->trim) jn["trim"] = json::array({c->trim->start, c->trim->end});
        } else if (const auto* f = std::get_if<CrossfadeNode>(&n.params)) {
            jn["mode"] = name(f->mode);
            jn["weight"] = f->weight;
            if (f->mode == CrossfadeMode::Curve) jn["curve"] = writeCurve(f->curve);
            jn["start"] = f->start;
            jn["duration"] = f->duration;
            jn["warp"] = f->warp;
        } else if (const auto* a = std::get_if<AdditiveNode>(&n.params)) {
            jn["weight"] = a->weight;
            jn["referenceTime"] = a->referenceTime;
        } else if (const auto* m = std::get_if<MaskNode>(&n.params)) {
            json entries = json::array();
            for (const MaskEntry& e : m->entries) entries.push_back({{"node", e.node}, {"subtree", e.subtree}});
            jn["entries"] = entries;
        } else if (const auto* t = std::get_if<TimeScaleNode>(&n.params)) {
            jn["scale"] = t->scale;
        }
        nodes.push_back(std::move(jn));
    }
    json edges = json::array();
    for (const Edge& e : g.edges)
        edges.push_back({{"from", e.fromNode}, {"fromPort", e.fromPort}, {"to", e.toNode}, {"toPort", e.toPort}});
    json out = {{"name", g.name}, {"nodes", nodes}, {"edges", edges}};
    if (!g.frames.empty()) {
        json frames = json::array();
        for (const CommentFrame& f : g.frames) {
            char colour[8];
            std::snprintf(colour, sizeof colour, "#%06x", static_cast<unsigned>(f.colour));
            frames.push_back({{"id", f.id}, {"title", f.title}, {"rect", json::array({f.x, f.y, f.width, f.height})}, {"colour", colour}});
        }
        out["frames"] = frames;
    }
    if (g.id != 0) out["id"] = g.id;
    return out;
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

json writeCurve(const Curve& curve)
{
    json keys = json::array();
    for (const Key& k : curve.keys)
        keys.push_back({{"time", k.time}, {"value", k.value}, {"in", k.inSlope}, {"out", k.outSlope},
                        {"interpolation", name(k.interpolation)}, {"tangent", name(k.tangentMode)}});
    return {{"keys", keys}};
}

json writeQuat(const Quat& q) { return json::array({q.x, q.y, q.z, q.w}); }
json writeVec3(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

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

namespace {

// The .kinema text is written directly, key by key: building the whole document as an
// nlohmann::json tree first (one std::map per key) took 6.9 GB for an imported 21 MB
// glTF of 1.6 M keys. Small parts (nodes, graphs) still go through nlohmann.
class TextWriter {
public:
    std::string text;

    TextWriter& raw(std::string_view s)
    {
        text += s;
        return *this;
    }
    // A double as nlohmann writes it: shortest round trip, ".0" on integral values, null
    // for what JSON cannot hold.
    // Set while a track whose every number is a float32 value is written ("float32": true):
    // numbers then take float's shortest form, about half as many digits.
    bool float32 = false;

    TextWriter& number(double v)
    {
        if (float32) return number32(v);
        if (!std::isfinite(v)) return raw("null");
        char buffer[32];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
        const std::string_view digits(buffer, static_cast<std::size_t>(result.ptr - buffer));
        text += digits;
        if (digits.find_first_of(".e") == std::string_view::npos) text += ".0";
        return *this;
    }
    // The reader parses a double and rounds it to float; where that could miss (a double
    // rounding), the double's own form is written, which rounds back exactly.
    TextWriter& number32(double v)
    {
        const auto f = static_cast<float>(v);
        char buffer[32];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, f);
        double parsed = 0;
        std::from_chars(buffer, result.ptr, parsed);
        if (static_cast<float>(parsed) != f) {
            float32 = false;
            number(v);
            float32 = true;
            return *this;
        }
        const std::string_view digits(buffer, static_cast<std::size_t>(result.ptr - buffer));
        text += digits;
        if (digits.find_first_of(".e") == std::string_view::npos) text += ".0";
        return *this;
    }
    TextWriter& integer(std::uint64_t v)
    {
        text += std::to_string(v);
        return *this;
    }
    TextWriter& string(const std::string& s)
    {
        text += json(s).dump();
        return *this;
    }
    TextWriter& quat(const Quat& q)
    {
        raw("[").number(q.x).raw(", ").number(q.y).raw(", ").number(q.z).raw(", ").number(q.w).raw("]");
        return *this;
    }
};

// Format 4 writes keys as columns: one array per field instead of an object per key
// (docs/FILE_FORMAT.md). Names are written once when every key has the same; slopes only
// when a key's tangent is free or broken (the others are recomputed on load, as before).
template <class Get>
void column(TextWriter& w, const char* field, std::size_t n, Get get)
{
    w.raw(", \"").raw(field).raw("\": [");
    for (std::size_t i = 0; i < n; ++i) {
        if (i) w.raw(i % 16 ? ", " : ",\n      ");
        w.number(get(i));
    }
    w.raw("]");
}

template <class Get>
void nameColumn(TextWriter& w, const char* field, std::size_t n, Get get)
{
    bool same = true;
    for (std::size_t i = 1; i < n && same; ++i) same = std::string_view(get(i)) == get(0);
    w.raw(", \"").raw(field).raw("\": ");
    if (same) {
        w.raw("\"").raw(n ? get(0) : "cubic").raw("\"");
        return;
    }
    w.raw("[");
    for (std::size_t i = 0; i < n; ++i) w.raw(i ? ", \"" : "\"").raw(get(i)).raw("\"");
    w.raw("]");
}

bool sameTimes(const Curve& a, const Curve& b)
{
    return a.keys.size() == b.keys.size() &&
           std::equal(a.keys.begin(), a.keys.end(), b.keys.begin(), [](const Key& x, const Key& y) { return x.time == y.time; });
}

bool writesSlopes(const Curve& curve);

void writeCurveColumns(TextWriter& w, const Curve& curve, bool sharedTime)
{
    const auto& keys = curve.keys;
    const std::size_t n = keys.size();
    w.raw("{\"value\": [");
    for (std::size_t i = 0; i < n; ++i) {
        if (i) w.raw(i % 16 ? ", " : ",\n      ");
        w.number(keys[i].value);
    }
    w.raw("]");
    if (!sharedTime) column(w, "time", n, [&](std::size_t i) { return keys[i].time; });
    if (writesSlopes(curve)) {
        column(w, "in", n, [&](std::size_t i) { return keys[i].inSlope; });
        column(w, "out", n, [&](std::size_t i) { return keys[i].outSlope; });
    }
    nameColumn(w, "interpolation", n, [&](std::size_t i) { return name(keys[i].interpolation); });
    if (n) nameColumn(w, "tangent", n, [&](std::size_t i) { return name(keys[i].tangentMode); });
    w.raw("}");
}

bool fitsFloat(double v) { return std::isfinite(v) && static_cast<double>(static_cast<float>(v)) == v; }

bool fitsFloat(const Quat& q) { return fitsFloat(q.x) && fitsFloat(q.y) && fitsFloat(q.z) && fitsFloat(q.w); }

bool writesSlopes(const Curve& curve)
{
    return std::any_of(curve.keys.begin(), curve.keys.end(), [](const Key& k) {
        return k.tangentMode == TangentMode::Free || k.tangentMode == TangentMode::Broken;
    });
}

// Whether every number the track's columns hold is a float32 value, as imported glTF's are.
// Slopes that are not written (derived modes, recomputed on load) do not count.
bool fitsFloat(const Track& t)
{
    for (const QuatKey& k : t.rotation->keys)
        if (!fitsFloat(k.time) || !fitsFloat(k.value) || !fitsFloat(k.inTangent) || !fitsFloat(k.outTangent)) return false;
    for (const auto& curve : t.curves) {
        const bool slopes = writesSlopes(*curve);
        for (const Key& k : curve->keys)
            if (!fitsFloat(k.time) || !fitsFloat(k.value) || (slopes && (!fitsFloat(k.inSlope) || !fitsFloat(k.outSlope))))
                return false;
    }
    return t.keyCount() > 0;
}

void writeTrackColumns(TextWriter& w, const Track& t);

void writeTrack(TextWriter& w, const Track& t)
{
    w.raw("    {");
    if (t.id != 0) w.raw("\"id\": ").integer(t.id).raw(", ");
    w.raw("\"node\": ").integer(t.node).raw(", \"kind\": ").string(std::string(toString(t.kind)));
    if (!t.name.empty()) w.raw(", \"name\": ").string(t.name);
    w.float32 = fitsFloat(t);
    if (w.float32) w.raw(", \"float32\": true");
    writeTrackColumns(w, t);
    w.float32 = false;
}

void writeTrackColumns(TextWriter& w, const Track& t)
{
    if (t.kind == TrackKind::QuatRotation) {
        const auto& keys = t.rotation->keys;
        const std::size_t n = keys.size();
        w.raw(", \"interpolation\": \"").raw(name(t.rotation->interpolation)).raw("\"");
        const auto part = [](const Quat& q, std::size_t c) { return c == 0 ? q.x : c == 1 ? q.y : c == 2 ? q.z : q.w; };
        column(w, "time", n, [&](std::size_t i) { return keys[i].time; });
        column(w, "value", 4 * n, [&](std::size_t i) { return part(keys[i / 4].value, i % 4); });
        const Quat zero{0, 0, 0, 0};
        const bool tangents = std::any_of(keys.begin(), keys.end(), [&](const QuatKey& k) {
            return !(k.inTangent == zero) || !(k.outTangent == zero);
        });
        if (tangents) {
            column(w, "in", 4 * n, [&](std::size_t i) { return part(keys[i / 4].inTangent, i % 4); });
            column(w, "out", 4 * n, [&](std::size_t i) { return part(keys[i / 4].outTangent, i % 4); });
        }
        w.raw("}");
        return;
    }
    if (t.kind == TrackKind::EulerRotation) w.raw(", \"order\": ").string(std::string(toString(t.order)));
    if (t.kind == TrackKind::Property) w.raw(", \"property\": ").string(t.property);
    // Curves of one track usually share their key times (every import does): written once.
    bool shared = t.curves.size() > 1 && !t.curves[0]->keys.empty();
    for (std::size_t c = 1; c < t.curves.size() && shared; ++c) shared = sameTimes(*t.curves[0], *t.curves[c]);
    if (shared) {
        const auto& keys = t.curves[0]->keys;
        column(w, "time", keys.size(), [&](std::size_t i) { return keys[i].time; });
    }
    w.raw(", \"curves\": [");
    for (std::size_t c = 0; c < t.curves.size(); ++c) {
        w.raw(c ? ",\n     " : "\n     ");
        writeCurveColumns(w, *t.curves[c], shared);
    }
    w.raw("]}");
}

}  // namespace

std::string toKinemaJson(const Document& doc)
{
    TextWriter w;
    w.raw("{\"format\": \"kinema\", \"version\": ").integer(static_cast<std::uint64_t>(kKinemaFormatVersion));
    w.raw(",\n \"scene\": {\"nodes\": [");
    for (std::size_t i = 0; i < doc.scene->nodes.size(); ++i) {
        const Node& n = doc.scene->nodes[i];
        json jn = {{"id", n.id}, {"name", n.name}, {"translation", writeVec3(n.translation)},
                   {"rotation", writeQuat(n.rotation)}, {"scale", writeVec3(n.scale)}};
        jn["parent"] = n.parent == kNoNode ? json(nullptr) : json(n.parent);
        if (!n.weights.empty()) jn["weights"] = n.weights;
        w.raw(i ? ",\n  " : "\n  ").raw(jn.dump());
    }
    w.raw("]},\n \"clips\": [");
    for (std::size_t c = 0; c < doc.clips.size(); ++c) {
        const Clip& clip = *doc.clips[c];
        w.raw(c ? ",\n  " : "\n  ").raw("{");
        if (clip.id != 0) w.raw("\"id\": ").integer(clip.id).raw(", ");
        w.raw("\"name\": ").string(clip.name).raw(", \"duration\": ").number(clip.duration);
        w.raw(", \"fps\": ").number(clip.fps).raw(", \"tracks\": [");
        for (std::size_t t = 0; t < clip.tracks.size(); ++t) {
            w.raw(t ? ",\n" : "\n");
            writeTrack(w, *clip.tracks[t]);
        }
        w.raw("]}");
    }
    w.raw("],\n \"graphs\": [");
    for (std::size_t g = 0; g < doc.graphs.size(); ++g) w.raw(g ? ",\n  " : "\n  ").raw(writeGraph(*doc.graphs[g]).dump(1));
    w.raw("]");
    if (!doc.source->empty()) {
        if (!json::accept(doc.source->gltfJson)) throw std::invalid_argument("the document's imported glTF JSON is not valid JSON");
        // gltfJson is the canonical dump of the imported file's JSON, so it goes in as is;
        // base64 needs no escaping.
        w.raw(",\n \"source\": {\"folder\": ").string(doc.source->folder).raw(",\n  \"buffers\": [");
        for (std::size_t b = 0; b < doc.source->buffers.size(); ++b)
            w.raw(b ? ",\n   \"" : "\n   \"").raw(base64Encode(doc.source->buffers[b])).raw("\"");
        w.raw("],\n  \"gltf\": ").raw(doc.source->gltfJson).raw("}");
    }
    w.raw("}\n");
    return std::move(w.text);
}

Document loadKinema(const std::string& path, const InputLimits& limits)
{
    std::string text;
    try {
        text = readInputFile(path, limits.maxFileBytes);
    } catch (const IoError& e) {
        throw LoadError(e.what());
    }
    JsonLimits jsonLimits = limits.json;
    jsonLimits.maxBytes = std::min(jsonLimits.maxBytes, limits.maxFileBytes);
    return parseKinema(text, path, jsonLimits);
}

void saveKinema(const Document& doc, const std::string& path) { writeFileAtomically(path, toKinemaJson(doc)); }

}  // namespace kinema
