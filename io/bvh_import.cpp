#include "io/bvh_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "io/detail/bvh_parse.h"
#include "io/detail/utf8.h"
#include "io/gltf_import.h"
#include "model/ids.h"
#include "model/tangents.h"

namespace kinema {

namespace {

Curve linearCurve(const std::vector<double>& times, const std::vector<double>& values)
{
    Curve c;
    c.keys.resize(times.size());
    for (std::size_t k = 0; k < times.size(); ++k) {
        Key& key = c.keys[k];
        key.time = times[k];
        key.value = values[k];
        key.interpolation = Interpolation::Linear;
        key.tangentMode = TangentMode::Linear;
    }
    updateTangents(c);
    return c;
}

// The axis rotations of a CHANNELS line as one Euler order, when they are three distinct
// axes or fewer (missing axes go last, in X, Y, Z order, and stay 0); empty for a line
// that repeats an axis (Z X Z), which no Tait-Bryan order can hold.
std::optional<EulerOrder> orderOf(const std::vector<int>& axes)
{
    std::string order;
    for (int a : axes) {
        const char c = static_cast<char>('X' + a);
        if (order.find(c) != std::string::npos) return std::nullopt;
        order += c;
    }
    for (char c : std::string("XYZ"))
        if (order.find(c) == std::string::npos) order += c;
    return eulerOrderFromString(order);
}

std::string stem(const std::string& path)
{
    std::string s = path.substr(path.find_last_of("/\\") + 1);
    const std::size_t dot = s.rfind('.');
    return dot == std::string::npos || dot == 0 ? s : s.substr(0, dot);
}

}  // namespace

bool isBvhPath(const std::string& path)
{
    return path.size() > 4 && std::equal(path.end() - 4, path.end(), ".bvh", [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

BvhImport importBvh(const std::string& path, const BvhImportOptions& options)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ImportError(path + ": cannot be read");
    std::stringstream text;
    text << in.rdbuf();
    return importBvhText(text.str(), path, options);
}

BvhImport importBvhText(const std::string& text, const std::string& name, const BvhImportOptions& options)
{
    if (!(options.scale > 0) || !std::isfinite(options.scale)) throw ImportError(name + ": --scale must be a positive number");
    if (options.fps && (!(*options.fps > 0) || !std::isfinite(*options.fps) || *options.fps > 10000))
        throw ImportError(name + ": --fps must be a number from 0 to 10000");
    detail::BvhFile file = detail::parseBvh(text, name);
    BvhImport out;
    out.warnings = std::move(file.warnings);
    const double s = options.scale;
    const std::size_t frames = file.frameCount, cols = file.channelCount;
    Scene scene;
    for (std::size_t i = 0; i < file.joints.size(); ++i) {
        const detail::BvhJoint& j = file.joints[i];
        Node n;
        n.id = static_cast<NodeId>(i + 1);
        n.parent = j.parent < 0 ? kNoNode : static_cast<NodeId>(j.parent + 1);
        n.name = j.endSite ? file.joints[static_cast<std::size_t>(j.parent)].name + "_end" : j.name;
        n.translation = j.offset * s;
        scene.nodes.push_back(n);
    }
    // The times keys are read at: every frame, or the resampled grid (sampling the
    // per-frame tracks, which is what a player of the file shows at those times).
    std::vector<double> frameTimes(frames);
    // Key times rounded to float32, as BVHLoader's Float32Array (and every file format Kinema
    // writes) hold them, so that Kinema and three.js put the keys at the same instants.
    for (std::size_t f = 0; f < frames; ++f) frameTimes[f] = static_cast<double>(static_cast<float>(static_cast<double>(f) * file.frameTime));
    // A Frame Time those float32 times cannot hold is refused, not played wrongly (fuzz_bvh
    // found "Frame Time: 1e130": frame 1 at an infinite time, which no file can store).
    for (std::size_t f = 1; f < frames; ++f) {
        char message[200];
        if (!std::isfinite(frameTimes[f])) {
            std::snprintf(message, sizeof message, ": Frame Time %g puts frame %zu at %g s, past the longest key time (float32, %g s)",
                          file.frameTime, f, static_cast<double>(f) * file.frameTime, static_cast<double>(std::numeric_limits<float>::max()));
            throw ImportError(name + message);
        }
        if (!(frameTimes[f] > frameTimes[f - 1])) {
            std::snprintf(message, sizeof message, ": Frame Time %g is too small: frames %zu and %zu fall on the same key time (float32)",
                          file.frameTime, f - 1, f);
            throw ImportError(name + message);
        }
    }
    const double duration = frameTimes.empty() ? 0 : frameTimes.back();
    std::vector<double> times = frameTimes;
    if (options.fps) {
        times.clear();
        const double step = 1.0 / *options.fps;
        // Checked as a double before it becomes a count: "Frame Time: 1e30" resampled at 24
        // fps asks for 2.4e31 keys (a size_t cannot hold it, and no memory could). The
        // file's own frames cost what it holds; resampling makes at most a million keys a
        // channel, or as many as the file has frames.
        const double wanted = std::floor(duration / step + 1e-9);
        const double most = std::max(1e6, static_cast<double>(frames));
        if (!(wanted <= most)) {
            char message[160];
            std::snprintf(message, sizeof message, ": --fps %g over the file's %g s would make %.3g keys a channel, more than the %.0f Kinema makes; lower --fps or check the Frame Time",
                          *options.fps, duration, wanted + 1, most);
            throw ImportError(name + message);
        }
        const auto count = static_cast<std::size_t>(wanted);
        for (std::size_t k = 0; k <= count; ++k) times.push_back(static_cast<double>(k) * step);
        if (duration - times.back() > 1e-9) times.push_back(duration);
    }
    auto resample = [&](Curve c) {
        if (!options.fps) return c;
        std::vector<double> v;
        for (double t : times) v.push_back(evaluate(c, t));
        return linearCurve(times, v);
    };
    Clip clip;
    clip.name = detail::validUtf8(stem(name));  // a file name need not be UTF-8
    clip.duration = duration;
    clip.fps = options.fps ? *options.fps : 1.0 / file.frameTime;
    constexpr double kDeg = std::numbers::pi / 180.0;
    auto column = [&](std::size_t c) {
        std::vector<double> v(frames);
        for (std::size_t f = 0; f < frames; ++f) v[f] = file.frames[f * cols + c];
        return v;
    };
    for (std::size_t i = 0; i < file.joints.size(); ++i) {
        const detail::BvhJoint& j = file.joints[i];
        if (j.endSite || j.channels.empty()) continue;
        const NodeId node = static_cast<NodeId>(i + 1);
        std::vector<int> rotationAxes;
        std::vector<std::size_t> rotationColumns;
        std::optional<std::size_t> positionColumn[3];
        for (std::size_t c = 0; c < j.channels.size(); ++c) {
            const detail::BvhChannel& ch = j.channels[c];
            if (ch.rotation) {
                rotationAxes.push_back(ch.axis);
                rotationColumns.push_back(j.firstChannel + c);
            } else {
                positionColumn[ch.axis] = j.firstChannel + c;
            }
        }
        if (positionColumn[0] || positionColumn[1] || positionColumn[2]) {
            Track t = makeTrack(node, TrackKind::Translation);
            for (int a = 0; a < 3; ++a) {
                if (!positionColumn[a]) continue;  // empty curve: the rest translation, OFFSET
                std::vector<double> v = column(*positionColumn[a]);
                for (double& x : v) x = (j.offset[a] + x) * s;
                t.curves[static_cast<std::size_t>(a)] = resample(linearCurve(frameTimes, v));
            }
            clip.tracks.emplace_back(std::move(t));
        }
        if (rotationAxes.empty()) continue;
        const auto order = orderOf(rotationAxes);
        if (options.rotations == BvhRotations::Quaternion || !order) {
            if (!order)
                out.warnings.push_back(name + ": line " + std::to_string(j.line) + ": joint \"" + j.name +
                                       "\" repeats a rotation axis, which no Euler order holds: imported as a quaternion track");
            Track t = makeTrack(node, TrackKind::QuatRotation);
            QuatCurve q;
            q.interpolation = Interpolation::Linear;
            std::vector<Quat> perFrame(frames);
            for (std::size_t f = 0; f < frames; ++f) {
                Quat r;  // BVHLoader: rotation.multiply(axis rotation) in CHANNELS order
                for (std::size_t k = 0; k < rotationAxes.size(); ++k) {
                    glm::dvec3 angles(0.0);
                    angles[rotationAxes[k]] = file.frames[f * cols + rotationColumns[k]] * kDeg;
                    r = multiply(r, quatFromEuler(angles, EulerOrder::XYZ));
                }
                perFrame[f] = r;
            }
            QuatCurve framesCurve;
            framesCurve.interpolation = Interpolation::Linear;
            for (std::size_t f = 0; f < frames; ++f) framesCurve.keys.push_back({frameTimes[f], perFrame[f], {0, 0, 0, 0}, {0, 0, 0, 0}});
            if (options.fps)
                for (double time : times) q.keys.push_back({time, evaluate(framesCurve, time), {0, 0, 0, 0}, {0, 0, 0, 0}});
            else
                q = std::move(framesCurve);
            t.rotation = std::move(q);
            clip.tracks.emplace_back(std::move(t));
            continue;
        }
        Track t = makeTrack(node, TrackKind::EulerRotation);
        t.order = *order;
        for (int a = 0; a < 3; ++a) {
            auto at = std::find(rotationAxes.begin(), rotationAxes.end(), a);
            Curve c;
            if (at == rotationAxes.end()) {
                c.keys.push_back(Key{0, 0, 0, 0, Interpolation::Linear, TangentMode::Linear});
            } else {
                std::vector<double> v = column(rotationColumns[static_cast<std::size_t>(at - rotationAxes.begin())]);
                for (double& x : v) x *= kDeg;
                c = resample(linearCurve(frameTimes, v));
            }
            t.curves[static_cast<std::size_t>(a)] = std::move(c);
        }
        clip.tracks.emplace_back(std::move(t));
    }
    out.doc.scene = std::move(scene);
    out.doc.clips.emplace_back(std::move(clip));
    assignMissingIds(out.doc);
    return out;
}

}  // namespace kinema
