#include "io/detail/three_clip.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "io/detail/three_track_name.h"
#include "io/gltf_import.h"
#include "model/tangents.h"

namespace kinema::detail {

namespace {

using nlohmann::json;

constexpr int kDiscrete = 2300, kLinear = 2301, kSmooth = 2302, kBezier = 2303;

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw ImportError(where + ": " + what); }

double f32(double v) { return static_cast<double>(static_cast<float>(v)); }

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }

// KeyframeTrack's value type, from getTrackTypeForValueTypeName.
enum class ValueType { Number, Vector, Color, Quaternion, Bool, String };

std::optional<ValueType> valueType(const std::string& t)
{
    if (t == "scalar" || t == "double" || t == "float" || t == "number" || t == "integer") return ValueType::Number;
    if (t == "vector" || t == "vector2" || t == "vector3" || t == "vector4") return ValueType::Vector;
    if (t == "color") return ValueType::Color;
    if (t == "quaternion") return ValueType::Quaternion;
    if (t == "bool" || t == "boolean") return ValueType::Bool;
    if (t == "string") return ValueType::String;
    return std::nullopt;
}

struct RawTrack {
    std::string where;  // "walk.json: animations[0].tracks[3]"
    std::string name;
    ValueType type = ValueType::Number;
    int interpolation = kLinear;
    std::vector<double> times;
    std::vector<double> values;
    std::size_t valueSize = 0;
    std::vector<bool> holds;  // per key after cleanTimes: its segment is constant (a step's flat side)
};

double number(const json& v, const std::string& where)
{
    if (!v.is_number()) fail(where, "is " + std::string(v.type_name()) + ", not a number");
    const double d = v.get<double>();
    if (!std::isfinite(d) || !std::isfinite(f32(d))) fail(where, "is not a finite float32");
    return d;
}

// AnimationClip.parse's parseKeyframeTrack, without building anything yet.
RawTrack readTrack(const json& j, const std::string& where, double frameTime)
{
    RawTrack t;
    t.where = where;
    if (!j.is_object()) fail(where, "is not a track object");
    if (!j.contains("name") || !j["name"].is_string()) fail(where, "has no \"name\" string");
    t.name = j["name"].get<std::string>();
    t.where = where + " (" + inQuotes(t.name) + ")";
    if (!j.contains("type") || !j["type"].is_string()) fail(t.where, "track type undefined (three.js cannot parse it)");
    const auto type = valueType(j["type"].get<std::string>());
    if (!type) fail(t.where + ".type", inQuotes(j["type"].get<std::string>()) + " is not a three.js track type");
    t.type = *type;
    const bool discreteOnly = t.type == ValueType::Bool || t.type == ValueType::String;
    t.interpolation = discreteOnly ? kDiscrete : kLinear;
    if (j.contains("interpolation") && !j["interpolation"].is_null()) {
        const double i = number(j["interpolation"], t.where + ".interpolation");
        if (i != kDiscrete && i != kLinear && i != kSmooth && i != kBezier)
            fail(t.where + ".interpolation", std::to_string(i) + " is not InterpolateDiscrete (2300), Linear (2301) or Smooth (2302)");
        if (!discreteOnly) t.interpolation = static_cast<int>(i);
    }
    if (t.interpolation == kBezier) fail(t.where + ".interpolation", "InterpolateBezier (2303) is not imported yet");
    if (t.type == ValueType::String) return t;  // reported as unsupported by the caller
    auto value = [&](const json& v, const std::string& at) {
        if (t.type == ValueType::Bool) {
            if (!v.is_boolean()) fail(at, "is not true or false");
            return v.get<bool>() ? 1.0 : 0.0;
        }
        return f32(number(v, at));
    };
    if (!j.contains("times")) {
        // AnimationUtils.flattenJSON(json.keys, times, values, 'value'): keys without a value are skipped.
        if (!j.contains("keys") || !j["keys"].is_array()) fail(t.where, "has neither \"times\" nor \"keys\"");
        const json& keys = j["keys"];
        for (std::size_t k = 0; k < keys.size(); ++k) {
            const std::string at = t.where + ".keys[" + std::to_string(k) + "]";
            if (!keys[k].is_object() || !keys[k].contains("value")) continue;
            if (!keys[k].contains("time")) fail(at, "has no \"time\"");
            t.times.push_back(f32(number(keys[k]["time"], at + ".time")));
            const json& v = keys[k]["value"];
            if (v.is_array())
                for (std::size_t c = 0; c < v.size(); ++c) t.values.push_back(value(v[c], at + ".value[" + std::to_string(c) + "]"));
            else
                t.values.push_back(value(v, at + ".value"));
        }
    } else {
        const json& times = j["times"];
        if (!times.is_array()) fail(t.where + ".times", "is not an array");
        if (!j.contains("values") || !j["values"].is_array()) fail(t.where + ".values", "is missing or not an array");
        const json& values = j["values"];
        t.times.reserve(times.size());
        for (std::size_t k = 0; k < times.size(); ++k) t.times.push_back(f32(number(times[k], t.where + ".times[" + std::to_string(k) + "]")));
        t.values.reserve(values.size());
        for (std::size_t k = 0; k < values.size(); ++k) t.values.push_back(value(values[k], t.where + ".values[" + std::to_string(k) + "]"));
    }
    if (t.times.empty()) fail(t.where + ".times", "no keyframes (three.js refuses the track)");
    if (t.values.size() % t.times.size() != 0 || t.values.empty())
        fail(t.where, std::to_string(t.values.size()) + " values for " + std::to_string(t.times.size()) +
                          " times: not a whole number of values per key");
    t.valueSize = t.values.size() / t.times.size();
    if (frameTime != 1.0)  // KeyframeTrack.scale(1 / fps) on the Float32Array
        for (double& time : t.times) time = f32(time * frameTime);
    return t;
}

// Repeated times: three.js takes the later key at that time (right-continuous) and,
// for Linear, interpolates towards the earlier one just before it. Kinema keys need
// increasing times. When the earlier key repeats the key before it (a flat run into a
// step, as Kinema's own export writes a step), the segment before becomes constant: exact.
// Otherwise the earlier key moves one float32 step back (Linear), or goes (Discrete: it is
// never shown). Decreasing times, and repeats in a Smooth track (whose weights three.js
// divides by the zero gap), are refused.
void cleanTimes(RawTrack& t, bool canHold, std::vector<std::string>& warnings)
{
    std::vector<double> times, values;
    std::vector<bool> holds;
    const std::size_t n = t.times.size(), w = t.valueSize;
    auto value = [&](std::size_t k) { return t.values.begin() + static_cast<std::ptrdiff_t>(k * w); };
    bool moved = false;
    for (std::size_t k = 0; k < n; ++k) {
        if (k > 0 && t.times[k] < t.times[k - 1])
            fail(t.where + ".times[" + std::to_string(k) + "]", "time " + std::to_string(t.times[k]) + " is before the previous key's " +
                                                                   std::to_string(t.times[k - 1]));
        const bool repeatsNext = k + 1 < n && t.times[k + 1] == t.times[k];
        const bool repeatsPrev = k > 0 && t.times[k - 1] == t.times[k];
        if (repeatsNext && t.interpolation == kSmooth)
            fail(t.where + ".times[" + std::to_string(k + 1) + "]", "repeats the time of the key before it, which three.js's smooth interpolation divides by");
        double time = t.times[k];
        if (repeatsNext) {
            if (t.interpolation == kDiscrete || repeatsPrev) continue;  // never played
            if (canHold && !times.empty() && std::equal(value(k), value(k) + static_cast<std::ptrdiff_t>(w), values.end() - static_cast<std::ptrdiff_t>(w))) {
                holds.back() = true;  // flat up to the step: a constant segment is exact
                continue;
            }
            time = static_cast<double>(std::nextafter(static_cast<float>(time), -std::numeric_limits<float>::infinity()));
            if (!times.empty() && time <= times.back()) continue;
            moved = true;
        }
        times.push_back(time);
        holds.push_back(false);
        values.insert(values.end(), value(k), value(k) + static_cast<std::ptrdiff_t>(w));
    }
    if (moved)
        warnings.push_back(t.where + ": repeated key times (a step after a ramp): the key before each step is kept one float32 step (~60 ns at 1 s) earlier");
    t.times = std::move(times);
    t.values = std::move(values);
    t.holds = std::move(holds);
}

Curve componentCurve(const RawTrack& t, std::size_t offset, const CubicEndings& endings)
{
    Curve c;
    if (t.interpolation == kSmooth) {
        c.keys = threeSmoothKeys(t.times, t.values, t.valueSize, offset, endings);
        return c;
    }
    for (std::size_t k = 0; k < t.times.size(); ++k) {
        Key key;
        key.time = t.times[k];
        key.value = t.values[k * t.valueSize + offset];
        const bool hold = t.interpolation == kDiscrete || (k < t.holds.size() && t.holds[k]);
        key.interpolation = hold ? Interpolation::Constant : Interpolation::Linear;
        key.tangentMode = hold ? TangentMode::Flat : TangentMode::Linear;
        c.keys.push_back(key);
    }
    updateTangents(c);
    return c;
}

struct Binder {
    BindScene& bind;
    const ThreeClipContext& ctx;
    ThreeClipRead out;
    std::vector<int> order;
    std::map<int, std::size_t> weightsTrack;  // node -> its weights track in out.clip
    std::map<std::pair<int, std::string>, std::string> taken;  // (node, target) -> first track's name

    int node(const std::string& name)
    {
        int n = findThreeNode(bind, ctx.root, order, name);
        if (n >= 0 || !bind.synthesise || name.empty() || name == ".") return n;
        Node added;
        added.id = bind.scene.nextFreeId();
        added.name = name;
        bind.scene.nodes.push_back(added);
        bind.names.push_back(name);
        bind.uuids.emplace_back();
        bind.morphNames.emplace_back();
        if (!bind.aliases.empty()) bind.aliases.emplace_back();
        order.push_back(static_cast<int>(bind.scene.nodes.size() - 1));
        return static_cast<int>(bind.scene.nodes.size() - 1);
    }

    void unbound(const RawTrack& t, const std::string& why)
    {
        out.unbound.push_back(t.name);
        out.warnings.push_back(t.where + ": not imported: " + why);
    }

    bool claim(const RawTrack& t, int n, const std::string& target)
    {
        auto [it, fresh] = taken.emplace(std::pair{n, target}, t.name);
        if (!fresh)
            out.warnings.push_back(t.where + ": animates what track " + inQuotes(it->second) +
                                   " animates; three.js blends the two, Kinema keeps the first");
        return fresh;
    }

    void add(Track track) { out.clip.tracks.emplace_back(std::move(track)); }

    void vectorTrack(const RawTrack& t, int n, TrackKind kind)
    {
        if (t.valueSize != 3) return unbound(t, std::to_string(t.valueSize) + " values per key; " + std::string(toString(kind)) + " takes 3");
        if (!claim(t, n, std::string(toString(kind)))) return;
        Track track = makeTrack(bind.scene.nodes[static_cast<std::size_t>(n)].id, kind);
        for (std::size_t c = 0; c < 3; ++c) track.curves[c] = componentCurve(t, c, ctx.endings);
        add(std::move(track));
    }

    void quaternionTrack(const RawTrack& t, int n)
    {
        if (t.valueSize != 4) return unbound(t, std::to_string(t.valueSize) + " values per key; a quaternion takes 4");
        if (!claim(t, n, "rotation")) return;
        Track track = makeTrack(bind.scene.nodes[static_cast<std::size_t>(n)].id, TrackKind::QuatRotation);
        QuatCurve q;
        q.interpolation = t.interpolation == kDiscrete ? Interpolation::Constant : Interpolation::Linear;
        if (t.interpolation == kSmooth)
            out.warnings.push_back(t.where + ": InterpolateSmooth on a quaternion track: three.js has no smooth quaternion interpolant and plays it Linear (slerp), and so does Kinema");
        for (std::size_t k = 0; k < t.times.size(); ++k) {
            const double* v = &t.values[k * 4];
            QuatKey key;
            key.time = t.times[k];
            key.value = {v[0], v[1], v[2], v[3]};
            if (v[0] == 0 && v[1] == 0 && v[2] == 0 && v[3] == 0) fail(t.where + ".values[" + std::to_string(k * 4) + "]", "a zero quaternion is no rotation");
            q.keys.push_back(key);
        }
        track.rotation = std::move(q);
        add(std::move(track));
    }

    std::size_t weightsFor(int n, std::size_t count)
    {
        auto it = weightsTrack.find(n);
        if (it == weightsTrack.end()) {
            Track track = makeTrack(bind.scene.nodes[static_cast<std::size_t>(n)].id, TrackKind::Weights, 1);
            track.curves.clear();
            it = weightsTrack.emplace(n, out.clip.tracks.size()).first;
            add(std::move(track));
        }
        Track& track = out.clip.tracks[it->second].edit();
        while (track.curves.size() < count) track.curves.emplace_back(Curve{});
        return it->second;
    }

    void morphTrack(const RawTrack& t, int n, const std::optional<std::string>& index)
    {
        Node& node = bind.scene.nodes[static_cast<std::size_t>(n)];
        const auto& dictionary = bind.morphNames[static_cast<std::size_t>(n)];
        if (!index) {  // the whole morphTargetInfluences array, one value per target per key
            if (!bind.synthesise && t.valueSize != node.weights.size())
                return unbound(t, std::to_string(t.valueSize) + " values per key for a node with " + std::to_string(node.weights.size()) + " morph targets");
            if (!claim(t, n, "weights")) return;
            const std::size_t w = weightsFor(n, t.valueSize);
            for (std::size_t c = 0; c < t.valueSize; ++c) out.clip.tracks[w].edit().curves[c] = componentCurve(t, c, ctx.endings);
            if (node.weights.size() < t.valueSize) node.weights.resize(t.valueSize, 0.0);
            return;
        }
        // PropertyBinding: the morphTargetDictionary first, then the index as a number.
        std::optional<std::size_t> target;
        if (auto it = dictionary.find(*index); it != dictionary.end()) target = static_cast<std::size_t>(it->second);
        else if (!index->empty() && index->find_first_not_of("0123456789") == std::string::npos && index->size() < 7)
            target = static_cast<std::size_t>(std::stoul(*index));
        if (!target) return unbound(t, "no morph target named " + inQuotes(*index));
        if (!bind.synthesise && *target >= node.weights.size())
            return unbound(t, "morph target " + std::to_string(*target) + " of a node with " + std::to_string(node.weights.size()));
        if (t.valueSize != 1) return unbound(t, std::to_string(t.valueSize) + " values per key for one morph target");
        if (!claim(t, n, "weights[" + std::to_string(*target) + "]") || taken.count({n, "weights"})) return;
        const std::size_t w = weightsFor(n, *target + 1);
        out.clip.tracks[w].edit().curves[*target] = componentCurve(t, 0, ctx.endings);
        if (node.weights.size() < *target + 1) node.weights.resize(*target + 1, 0.0);
    }

    void propertyTrack(const RawTrack& t, int n, const std::string& path)
    {
        if (t.type != ValueType::Number && t.type != ValueType::Bool)
            return unbound(t, "a " + std::string(t.type == ValueType::Color ? "color" : t.type == ValueType::String ? "string" : "vector") +
                                  " property track; Kinema keeps number and boolean properties");
        if (t.valueSize != 1) return unbound(t, std::to_string(t.valueSize) + " values per key; a property track takes 1");
        if (!claim(t, n, path)) return;
        Track track = makeTrack(bind.scene.nodes[static_cast<std::size_t>(n)].id, TrackKind::Property);
        track.property = path;
        track.curves[0] = componentCurve(t, 0, ctx.endings);
        add(std::move(track));
    }

    void track(RawTrack& t)
    {
        const auto parsed = parseThreeTrackName(t.name);
        if (!parsed) return unbound(t, "three.js cannot parse the track name");
        if (t.type == ValueType::String) return unbound(t, "a string track; Kinema animates numbers");
        // A quaternion curve has one interpolation for all its segments: no constant one.
        cleanTimes(t, t.type != ValueType::Quaternion, out.warnings);
        std::string nodeName = parsed->nodeName.value_or("");
        bool bone = false;
        if (parsed->objectName == "bones") {
            // .bones[name]: the skeleton's bone of that name. Kinema has no skeletons of
            // its own: the bone is the node of that name (docs/IMPORT.md).
            if (!parsed->objectIndex) return unbound(t, ".bones without a bone name");
            nodeName = *parsed->objectIndex;
            bone = true;
        }
        const int n = node(nodeName);
        if (n < 0)
            return unbound(t, nodeName.empty() || nodeName == "." ? "it animates the mixer's root, which is not a node here (pass --scene)"
                                                                  : "no node named " + inQuotes(nodeName));
        const std::string& p = parsed->propertyName;
        const bool plain = bone || !parsed->objectName;
        if (plain && p == "position" && !parsed->propertyIndex) return vectorTrack(t, n, TrackKind::Translation);
        if (plain && p == "scale" && !parsed->propertyIndex) return vectorTrack(t, n, TrackKind::Scale);
        if (plain && p == "quaternion" && !parsed->propertyIndex) return quaternionTrack(t, n);
        if (plain && p == "morphTargetInfluences") return morphTrack(t, n, parsed->propertyIndex);
        // three.js binds a .rotation vector track through Euler.fromArray, which takes no
        // offset: the mixer sets the Euler from the start of its buffer, not from the
        // track's value (r187 plays it as no rotation). Not imported; animate .quaternion.
        if (plain && p == "rotation")
            return unbound(t, ".rotation (an Euler) does not play in three.js's AnimationMixer (Euler.fromArray takes no buffer offset); animate .quaternion");
        std::string path;
        if (parsed->objectName && !bone) path += "." + *parsed->objectName + (parsed->objectIndex ? "[" + *parsed->objectIndex + "]" : "");
        path += "." + p + (parsed->propertyIndex ? "[" + *parsed->propertyIndex + "]" : "");
        propertyTrack(t, n, path);
    }
};

}  // namespace

ThreeClipRead readThreeClip(const json& j, BindScene& bind, const ThreeClipContext& ctx)
{
    if (!j.is_object()) fail(ctx.where, "is not an AnimationClip object");
    Binder b{bind, ctx, {}, preorder(bind.scene, ctx.root), {}, {}};
    Clip& clip = b.out.clip;
    if (j.contains("name") && !j["name"].is_null()) {
        if (!j["name"].is_string()) fail(ctx.where + ".name", "is not a string");
        clip.name = j["name"].get<std::string>();
    }
    double frameTime = 1.0;
    if (j.contains("fps") && !j["fps"].is_null()) {
        const double fps = number(j["fps"], ctx.where + ".fps");
        if (fps != 0) frameTime = 1.0 / fps;  // parse: 1 / (json.fps || 1)
        if (fps < 0) fail(ctx.where + ".fps", "is negative");
    }
    if (!j.contains("tracks") || !j["tracks"].is_array()) fail(ctx.where + ".tracks", "is missing or not an array");
    const json& tracks = j["tracks"];
    for (std::size_t i = 0; i < tracks.size(); ++i) {
        RawTrack t = readTrack(tracks[i], ctx.where + ".tracks[" + std::to_string(i) + "]", frameTime);
        b.track(t);
    }
    // Every weights track has a curve per morph target of its node (empty: the rest weight).
    for (const auto& [n, w] : b.weightsTrack) {
        const std::size_t count = bind.scene.nodes[static_cast<std::size_t>(n)].weights.size();
        Track& track = clip.tracks[w].edit();
        while (track.curves.size() < count) track.curves.emplace_back(Curve{});
    }
    double duration = -1;
    if (j.contains("duration") && !j["duration"].is_null()) duration = number(j["duration"], ctx.where + ".duration");
    clip.duration = duration < 0 ? lastKeyTime(clip) : duration;
    if (j.contains("blendMode") && j["blendMode"].is_number() && j["blendMode"].get<double>() == 2501)
        b.out.warnings.push_back(ctx.where + ": AdditiveAnimationBlendMode: Kinema's clips play as normal (non-additive) clips");
    for (std::size_t i = 0; i < clip.tracks.size(); ++i) clip.tracks[i].edit().id = static_cast<TrackId>(i + 1);
    return std::move(b.out);
}

}  // namespace kinema::detail
