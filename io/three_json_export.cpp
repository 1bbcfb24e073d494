#include "io/three_json_export.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <set>

#include "io/atomic_file.h"
#include "io/detail/node_names.h"
#include "io/detail/sampler_build.h"
#include "model/clip.h"
#include "model/evaluate.h"
#include "model/rotation.h"

namespace kinema {

namespace {

// three.js constants (src/constants.js, r187).
constexpr int kInterpolateDiscrete = 2300;
constexpr int kNormalAnimationBlendMode = 2500;

const char* const kNoCubic =
    "three.js JSON has no interpolation that plays Kinema's cubic curves: InterpolateSmooth is a different spline, "
    "glTF's CUBICSPLINE interpolants exist only inside GLTFLoader, and quaternion tracks cannot be cubic at all; "
    "use --mode linear (the default for three-json, sampled at --fps) or --mode step, or export glTF for exact cubic curves";

std::string lowerExtension(const std::string& path)
{
    const auto dot = path.find_last_of('.');
    const auto slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot + 1);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}


// The shortest text that gives back f through JavaScript's double parse and the
// Float32Array conversion of KeyframeTrack (a double rounding: checked, with the exact
// double of f as the fallback).
void appendFloat(std::string& out, float f)
{
    char buffer[64];
    auto result = std::to_chars(buffer, buffer + sizeof buffer - 1, f);
    *result.ptr = '\0';
    if (static_cast<float>(std::strtod(buffer, nullptr)) != f) result = std::to_chars(buffer, buffer + sizeof buffer - 1, static_cast<double>(f));
    out.append(buffer, result.ptr);
}

void appendFloats(std::string& out, const std::vector<float>& values)
{
    out += '[';
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) out += ',';
        appendFloat(out, values[i]);
    }
    out += ']';
}

// A UUID shaped like three.js's MathUtils.generateUUID, derived from the clip's content:
// the same clip exports to the same file, and clips that differ get different UUIDs
// (AnimationMixer.clipAction caches actions by clip UUID).
std::string contentUuid(const std::string& text)
{
    auto fnv1a = [&](std::uint64_t h, std::uint64_t salt) {
        h ^= salt;
        for (unsigned char c : text) {
            h ^= c;
            h *= 0x100000001b3ULL;
        }
        return h;
    };
    const std::uint64_t a = fnv1a(0xcbf29ce484222325ULL, 0), b = fnv1a(0xcbf29ce484222325ULL, 0x9e3779b97f4a7c15ULL);
    unsigned char bytes[16];
    for (int i = 0; i < 8; ++i) {
        bytes[i] = static_cast<unsigned char>(a >> (8 * i));
        bytes[8 + i] = static_cast<unsigned char>(b >> (8 * i));
    }
    bytes[6] = static_cast<unsigned char>((bytes[6] & 0x0f) | 0x40);
    bytes[8] = static_cast<unsigned char>((bytes[8] & 0x3f) | 0x80);
    static const char* hex = "0123456789abcdef";
    std::string uuid;
    for (int i = 0; i < 16; ++i) {
        if (i == 4 || i == 6 || i == 8 || i == 10) uuid += '-';
        uuid += hex[bytes[i] >> 4];
        uuid += hex[bytes[i] & 0x0f];
    }
    return uuid;
}

// The Object3D property a track animates (GLTFLoader's names) and its ValueTypeName.
std::pair<std::string, const char*> threeTarget(const Track& track)
{
    switch (track.kind) {
    case TrackKind::Translation: return {".position", "vector"};
    case TrackKind::Scale: return {".scale", "vector"};
    case TrackKind::EulerRotation:
    case TrackKind::QuatRotation: return {".quaternion", "quaternion"};
    case TrackKind::Weights: return {".morphTargetInfluences", "number"};
    case TrackKind::Property: return {track.property, "number"};
    }
    return {"", "number"};
}

// A property track is one scalar curve: as a one-target weights track, buildSampler,
// trackFromSampler and deviation treat it exactly as it evaluates.
Track samplerView(const Track& track)
{
    if (track.kind != TrackKind::Property) return track;
    Track view = makeTrack(track.node, TrackKind::Weights, track.curves.size());
    view.curves = track.curves;
    return view;
}

bool allConstant(const Track& track)
{
    if (track.kind == TrackKind::QuatRotation) return track.rotation->interpolation == Interpolation::Constant;
    for (const auto& c : track.curves)
        for (std::size_t k = 0; k + 1 < c->keys.size(); ++k)
            if (c->keys[k].interpolation != Interpolation::Constant) return false;
    return true;
}

// The value each curve falls back to without keys, as model/evaluate.cpp has it.
std::vector<double> fallbacks(const Track& track, const Node& node)
{
    const std::size_t n = track.curves.size();
    switch (track.kind) {
    case TrackKind::Translation: return {node.translation.x, node.translation.y, node.translation.z};
    case TrackKind::Scale: return {node.scale.x, node.scale.y, node.scale.z};
    case TrackKind::EulerRotation: {
        const bool complete = std::none_of(track.curves.begin(), track.curves.end(), [](const Cow<Curve>& c) { return c->keys.empty(); });
        const glm::dvec3 e = complete ? glm::dvec3(0.0) : eulerFromQuat(node.rotation, track.order);
        return {e.x, e.y, e.z};
    }
    case TrackKind::Weights: {
        std::vector<double> w(n, 0.0);
        for (std::size_t i = 0; i < n && i < node.weights.size(); ++i) w[i] = node.weights[i];
        return w;
    }
    default: return std::vector<double>(n, 0.0);
    }
}

// The value just before t: a constant segment that ends at t holds its own value there.
double leftLimit(const Curve& curve, double t, double fallback)
{
    const auto& keys = curve.keys;
    auto it = std::lower_bound(keys.begin(), keys.end(), t, [](const Key& k, double time) { return k.time < time; });
    if (it != keys.end() && it != keys.begin() && it->time == t && std::prev(it)->interpolation == Interpolation::Constant)
        return std::prev(it)->value;
    return evaluate(curve, t, fallback);
}

// Key times at which the track's value jumps: where a constant segment ends in another value.
std::vector<double> stepTimes(const Track& track)
{
    std::set<double> times;
    if (track.kind == TrackKind::QuatRotation) {
        const QuatCurve& q = *track.rotation;
        if (q.interpolation == Interpolation::Constant)
            for (std::size_t k = 1; k < q.keys.size(); ++k)
                if (!(q.keys[k - 1].value == q.keys[k].value)) times.insert(q.keys[k].time);
    }
    for (const auto& c : track.curves)
        for (std::size_t k = 1; k < c->keys.size(); ++k)
            if (c->keys[k - 1].interpolation == Interpolation::Constant && c->keys[k - 1].value != c->keys[k].value)
                times.insert(c->keys[k].time);
    return {times.begin(), times.end()};
}

// The track's value just before a step at t, laid out as the sampler's values.
std::vector<double> leftValue(const Track& track, const Node& node, double t)
{
    if (track.kind == TrackKind::QuatRotation) {
        const auto& keys = track.rotation->keys;
        auto it = std::lower_bound(keys.begin(), keys.end(), t, [](const QuatKey& k, double time) { return k.time < time; });
        const Quat q = it == keys.begin() ? keys.front().value : std::prev(it)->value;
        return {q.x, q.y, q.z, q.w};
    }
    const std::vector<double> rest = fallbacks(track, node);
    std::vector<double> v;
    for (std::size_t c = 0; c < track.curves.size(); ++c) v.push_back(leftLimit(*track.curves[c], t, rest[c]));
    if (track.kind != TrackKind::EulerRotation) return v;
    const Quat q = quatFromEuler({v[0], v[1], v[2]}, track.order);
    return {q.x, q.y, q.z, q.w};
}

bool near(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b)); }

std::set<double> keyTimesOf(const Track& track)
{
    std::set<double> times;
    for (const auto& c : track.curves)
        for (const Key& k : c->keys) times.insert(k.time);
    for (const QuatKey& k : track.rotation->keys) times.insert(k.time);
    return times;
}

// three.js keeps times in a Float32Array, which moves a key by up to a float32 step (60 ns
// at 1 s; a step key is rounded down, so that the file has stepped at the document's
// time). Measured with the document's key times, the deviation shows what was sampled and
// rounded in values, not a step's full height over those nanoseconds.
void snapToKeyTimes(Track& written, const std::set<double>& keyTimes)
{
    auto snap = [&](double& t) {
        auto it = keyTimes.lower_bound(t);
        for (auto c : {it, it == keyTimes.begin() ? it : std::prev(it)})
            if (c != keyTimes.end() && std::abs(t - *c) <= 2.5e-7 * std::abs(*c)) t = *c;
    };
    for (auto& c : written.curves) {
        Curve& curve = c.edit();
        for (Key& k : curve.keys) snap(k.time);
    }
    if (!written.rotation->keys.empty()) {
        QuatCurve& q = written.rotation.edit();
        for (QuatKey& k : q.keys) snap(k.time);
    }
}

// LINEAR data from buildSampler ramps every step over the millisecond before it, because
// glTF times must increase. three.js times need not: at two keys with one time its
// Interpolant takes the later one (right-continuous, as Kinema evaluates), and nothing is
// interpolated between them. So each ramp becomes the left value and the right value at
// the step's time. Ramp keys are the keys in the millisecond before a step that are
// neither a document key time nor on the fps grid. Returns the number of steps made exact.
std::size_t exactSteps(gltf::SamplerData& d, const Track& track, const Node& node, double fps)
{
    const std::vector<double> steps = stepTimes(track);
    if (steps.empty()) return 0;
    const std::set<double> keyTimes = keyTimesOf(track);
    auto isBase = [&](double t) {
        auto it = keyTimes.lower_bound(t - 1e-6 * std::max(1.0, std::abs(t)));
        if (it != keyTimes.end() && near(t, *it)) return true;
        return near(t, std::round(t * fps) / fps);
    };
    const std::size_t n = static_cast<std::size_t>(d.components);
    std::size_t made = 0;
    for (auto s = steps.rbegin(); s != steps.rend(); ++s) {  // from the end: earlier indices stay valid
        const double ts = *s;
        float down = static_cast<float>(ts);
        if (static_cast<double>(down) > ts) down = std::nextafter(down, -INFINITY);
        const std::size_t j = static_cast<std::size_t>(std::lower_bound(d.times.begin(), d.times.end(), down) - d.times.begin());
        if (j == 0 || j >= d.times.size() || !near(d.times[j], ts)) continue;
        std::size_t first = j;
        while (first > 0 && static_cast<double>(d.times[first - 1]) >= ts - 1e-3 - 1e-6 * std::max(1.0, std::abs(ts)) &&
               !isBase(d.times[first - 1]))
            --first;
        std::vector<double> left = leftValue(track, node, ts);
        if (n == 4 && first > 0) {
            const std::size_t p = (first - 1) * 4;
            const double dp = left[0] * d.values[p] + left[1] * d.values[p + 1] + left[2] * d.values[p + 2] + left[3] * d.values[p + 3];
            if (dp < 0)
                for (double& x : left) x = -x;
        }
        // Both keys at the step's time rounded down, so that three.js has stepped at the
        // document's time (whichever way the sampler rounded it).
        const float at = first > 0 && d.times[first - 1] >= down ? d.times[j] : down;
        d.times.erase(d.times.begin() + static_cast<long>(first), d.times.begin() + static_cast<long>(j));
        d.values.erase(d.values.begin() + static_cast<long>(first * n), d.values.begin() + static_cast<long>(j * n));
        d.times.insert(d.times.begin() + static_cast<long>(first), at);
        d.times[first + 1] = at;
        std::vector<float> lf;
        for (double x : left) lf.push_back(static_cast<float>(x));
        d.values.insert(d.values.begin() + static_cast<long>(first * n), lf.begin(), lf.end());
        ++made;
    }
    if (made == steps.size())
        // The sampler's notes about ramps no longer hold.
        d.notes.erase(std::remove_if(d.notes.begin(), d.notes.end(), [](const std::string& note) { return note.find("ramp") != std::string::npos; }),
                      d.notes.end());
    if (made)
        d.notes.push_back(std::to_string(made) + (made == 1 ? " step" : " steps") + " written as two keys at one time, which three.js plays exactly");
    return made;
}

// CUBICSPLINE data (a single-key quaternion track keeps its interpolation in buildSampler)
// without its tangents.
void dropTangents(gltf::SamplerData& d)
{
    if (d.interpolation != Interpolation::Cubic) return;
    const std::size_t n = static_cast<std::size_t>(d.components);
    std::vector<float> values;
    for (std::size_t k = 0; k < d.times.size(); ++k)
        values.insert(values.end(), d.values.begin() + static_cast<long>((3 * k + 1) * n), d.values.begin() + static_cast<long>((3 * k + 2) * n));
    d.values = std::move(values);
    d.interpolation = d.times.size() > 1 ? Interpolation::Linear : Interpolation::Constant;
    if (d.times.size() > 1) d.notes.push_back("cubic keys written as linear");
}

// One KeyframeTrack as KeyframeTrack.toJSON writes it: name, times, values, interpolation
// only when it is not the default InterpolateLinear, type.
std::string trackJson(const std::string& name, const char* type, const gltf::SamplerData& d)
{
    std::string s = "{\"name\":" + nlohmann::json(name).dump() + ",\"times\":";
    appendFloats(s, d.times);
    s += ",\"values\":";
    appendFloats(s, d.values);
    if (d.interpolation == Interpolation::Constant) s += ",\"interpolation\":" + std::to_string(kInterpolateDiscrete);
    s += ",\"type\":\"" + std::string(type) + "\"}";
    return s;
}

bool finite(const std::vector<float>& v)
{
    return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

}  // namespace

void checkOptions(const ThreeJsonExportOptions& options)
{
    if (options.mode == gltf::ExportMode::Cubic) throw ThreeJsonExportError(std::string("--mode cubic: ") + kNoCubic);
    if (options.mode == gltf::ExportMode::Linear && !(options.fps > 0 && options.fps <= 1000))
        throw ThreeJsonExportError("--fps must be between 0 and 1000");
}

ThreeJsonClips toThreeJson(const Document& doc, const ThreeJsonExportOptions& options)
{
    checkOptions(options);
    const Scene& scene = *doc.scene;
    ThreeJsonClips out;
    ThreeJsonExportReport& report = out.report;

    nlohmann::json source = nlohmann::json::object();
    if (!doc.source->empty()) {
        source = nlohmann::json::parse(doc.source->gltfJson, nullptr, false);
        if (source.is_discarded())
            report.warnings.push_back("the imported file's JSON could not be read again; node names may differ from the glTF export's");
    }
    const gltf::UniqueNames unique = gltf::exportNodeNames(doc, source);
    for (const auto& change : unique.changes)
        report.warnings.push_back(change);

    std::vector<std::string> clipTexts;
    bool anyClip = false;
    const NodeLookup nodes(scene);
    for (const auto& clipPtr : doc.clips) {
        const Clip& clip = *clipPtr;
        if (!options.clip.empty() && clip.name != options.clip) continue;
        anyClip = true;
        const double end = std::max(clip.duration, lastKeyTime(clip));
        std::string tracks;
        std::map<std::string, std::size_t> writtenAt;  // track name -> report index
        for (const auto& trackPtr : clip.tracks) {
            const Track& track = *trackPtr;
            const int index = nodes.indexOf(track.node);
            TrackExport te = trackReport(clip, track, scene, index);
            auto skip = [&](const std::string& why) {
                te.skipped = true;
                te.notes.push_back(why);
                report.tracks.push_back(te);
                report.trackNames.emplace_back();
            };
            if (index < 0) {
                skip("its node is not in the scene");
                continue;
            }
            const Node& node = scene.nodes[static_cast<std::size_t>(index)];
            const Track view = samplerView(track);
            // A track of steps only is exact as InterpolateDiscrete, with far fewer keys.
            const bool discrete = options.mode == gltf::ExportMode::Step || allConstant(view);
            const gltf::SamplerOptions sopt{discrete ? gltf::ExportMode::Step : gltf::ExportMode::Linear, options.fps, 0.01};
            gltf::SamplerData d;
            try {
                d = gltf::buildSampler(view, node, sopt);
            } catch (const gltf::SamplerError& e) {
                throw ThreeJsonExportError("clip \"" + clip.name + "\", node " + std::to_string(index) + ": " + e.what());
            }
            if (d.times.empty()) {
                skip("no keys");
                continue;
            }
            dropTangents(d);
            if (d.interpolation == Interpolation::Linear) exactSteps(d, view, node, options.fps);
            const auto [suffix, type] = threeTarget(track);
            const std::string name = unique.loaded[static_cast<std::size_t>(index)] + suffix;
            if (!finite(d.times) || !finite(d.values))
                throw ThreeJsonExportError("clip \"" + clip.name + "\", track " + name + ": a value is too large for float32");
            te.notes.insert(te.notes.end(), d.notes.begin(), d.notes.end());
            te.interpolation = d.interpolation == Interpolation::Constant ? "InterpolateDiscrete" : "InterpolateLinear";
            te.keys = d.times.size();
            Track written = gltf::trackFromSampler(d, track.node, view.kind);
            snapToKeyTimes(written, keyTimesOf(view));
            te.deviation = gltf::deviation(view, written, node, 0.0, end);
            if (auto it = writtenAt.find(name); it != writtenAt.end())
                report.warnings.push_back("clip \"" + clip.name + "\": two tracks write " + name +
                                          "; three.js blends them half and half where Kinema shows the later one");
            writtenAt[name] = report.tracks.size();
            if (!tracks.empty()) tracks += ',';
            tracks += trackJson(name, type, d);
            report.tracks.push_back(te);
            report.trackNames.push_back(name);
        }
        if (lastKeyTime(clip) > clip.duration)
            report.warnings.push_back("clip \"" + clip.name + "\": keys reach " + std::to_string(lastKeyTime(clip)) + " s, past its duration of " +
                                      std::to_string(clip.duration) + " s, which three.js keeps: it never plays them");
        // AnimationClip.toJSON's fields, in its order.
        const std::string body = "{\"name\":" + nlohmann::json(clip.name).dump() + ",\"duration\":" + nlohmann::json(clip.duration).dump() +
                                 ",\"tracks\":[" + tracks + "]";
        clipTexts.push_back(body + ",\"uuid\":\"" + contentUuid(body) + "\",\"blendMode\":" + std::to_string(kNormalAnimationBlendMode) +
                            ",\"userData\":\"{}\"}");
    }
    if (!options.clip.empty() && !anyClip) throw ThreeJsonExportError("no clip named \"" + options.clip + "\"");
    out.json = "[";
    for (std::size_t i = 0; i < clipTexts.size(); ++i) out.json += (i ? ",\n" : "\n") + clipTexts[i];
    out.json += clipTexts.empty() ? "]\n" : "\n]\n";
    return out;
}

ThreeJsonExportReport exportThreeJson(const Document& doc, const std::string& path, const ThreeJsonExportOptions& options)
{
    if (lowerExtension(path) != "json") throw ThreeJsonExportError(path + ": three.js clip JSON is written to a .json file");
    ThreeJsonClips clips = toThreeJson(doc, options);
    writeFileAtomically(path, clips.json);
    return std::move(clips.report);
}

}  // namespace kinema
