#include "io/detail/sampler_build.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>

#include "model/evaluate.h"
#include "model/playback.h"
#include "model/rotation.h"
#include "model/rotation_fit.h"

namespace kinema::gltf {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRampSeconds = 1e-3;  // how long a step among cubic segments ramps
// Keys 90 degrees or more apart get a key between: the shared code splits above its
// bound, and the largest double below pi/2 makes that ">= pi/2".
const double kMaxQuatStep = std::nextafter(kPi / 2, 0.0);

// Key times are doubles in the document and float32 in the file. A key where the value
// steps (STEP keys, the end of a ramp) is rounded down, so that at the document's key time
// the file has stepped too; other keys round to nearest. Times stay strictly increasing.
std::vector<float> fileTimes(const std::vector<double>& times, const std::vector<char>& roundDown)
{
    std::vector<float> out;
    out.reserve(times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
        float f = static_cast<float>(times[i]);
        if (i < roundDown.size() && roundDown[i] && static_cast<double>(f) > times[i]) f = std::nextafter(f, -INFINITY);
        if (!out.empty() && f <= out.back()) f = std::nextafter(out.back(), INFINITY);
        out.push_back(f);
    }
    return out;
}

std::vector<double> restComponents(const Track& track, const Node& node)
{
    switch (track.kind) {
    case TrackKind::Translation: return {node.translation.x, node.translation.y, node.translation.z};
    case TrackKind::Scale: return {node.scale.x, node.scale.y, node.scale.z};
    case TrackKind::EulerRotation: {
        const glm::dvec3 e = eulerFromQuat(node.rotation, track.order);
        return {e.x, e.y, e.z};
    }
    case TrackKind::Weights: {
        std::vector<double> w(track.curves.size(), 0.0);
        for (std::size_t i = 0; i < w.size() && i < node.weights.size(); ++i) w[i] = node.weights[i];
        return w;
    }
    default: return std::vector<double>(track.curves.size(), 0.0);
    }
}

// Which of `keys` (a superset of the timeline's times) end a ramp.
template <class K>
std::vector<char> rampEnds(const std::vector<K>& keys, const Timeline& tl)
{
    std::vector<char> out(keys.size(), 0);
    std::size_t j = 0;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        while (j < tl.times.size() && tl.times[j] < keys[i].t) ++j;
        if (j < tl.times.size() && tl.times[j] == keys[i].t) out[i] = tl.rampEnd[j];
    }
    return out;
}

std::vector<double> fpsGrid(double t0, double t1, double fps, const std::vector<double>& keep)
{
    // Huge key times (1e30 s) would ask for more keys than any player wants, and for a
    // loop counter beyond `long`: refused, with the numbers.
    if (!((t1 - t0) * fps <= kMaxSampledKeys))
        throw SamplerError("sampling " + std::to_string(t1 - t0) + " s (keys from " + std::to_string(t0) + " to " + std::to_string(t1) +
                           " s) at " + std::to_string(fps) + " fps would write more than " + std::to_string(static_cast<long>(kMaxSampledKeys)) +
                           " keys; export it with --mode cubic or step, or fix the key times");
    std::vector<double> times(keep.begin(), keep.end());
    const long first = static_cast<long>(std::ceil(t0 * fps)), last = static_cast<long>(std::floor(t1 * fps));
    for (long i = first; i <= last; ++i) times.push_back(static_cast<double>(i) / fps);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
}

void push(std::vector<float>& out, const Quat& q)
{
    out.push_back(static_cast<float>(q.x));
    out.push_back(static_cast<float>(q.y));
    out.push_back(static_cast<float>(q.z));
    out.push_back(static_cast<float>(q.w));
}

// --- vectors: translation, scale, weights ---
SamplerData buildVector(const Track& track, const Node& node, const SamplerOptions& options)
{
    SamplerData out;
    out.components = static_cast<int>(track.curves.size());
    const std::vector<double> rest = restComponents(track, node);
    std::vector<double> times = mergedKeyTimes(track);
    if (times.empty()) return out;
    const std::size_t n = track.curves.size();
    auto valuesAt = [&](double t) {
        for (std::size_t c = 0; c < n; ++c) out.values.push_back(static_cast<float>(probe(*track.curves[c], t, rest[c]).value));
    };
    if (options.mode == ExportMode::Step || times.size() == 1 || (options.mode == ExportMode::Cubic && allSegments(track, Interpolation::Constant))) {
        out.interpolation = Interpolation::Constant;
        for (double t : times) valuesAt(t);
        out.times = fileTimes(times, std::vector<char>(times.size(), 1));
        return out;
    }
    if (options.mode == ExportMode::Linear || allSegments(track, Interpolation::Linear)) {
        out.interpolation = Interpolation::Linear;
        if (options.mode == ExportMode::Linear) times = fpsGrid(times.front(), times.back(), options.fps, times);
        const Timeline tl = withRamps(track, rest, times, out.notes);
        for (double t : tl.times) valuesAt(t);
        out.times = fileTimes(tl.times, tl.rampEnd);
        return out;
    }
    // CUBICSPLINE: between consecutive merged times every curve is one polynomial piece,
    // so its end values and one-sided slopes give it back exactly.
    out.interpolation = Interpolation::Cubic;
    const Timeline tl = withRamps(track, rest, times, out.notes);
    const std::size_t keys = tl.times.size();
    out.times = fileTimes(tl.times, tl.rampEnd);
    for (std::size_t i = 0; i < keys; ++i) {
        const double t = tl.times[i];
        std::vector<float> in(n), value(n), outT(n);
        for (std::size_t c = 0; c < n; ++c) {
            const Probe p = probe(*track.curves[c], t, rest[c]);
            double left = p.left, right = p.right;
            if (tl.rampEnd[i] && p.leftValue != p.value) left = (p.value - p.leftValue) / (t - tl.times[i - 1]);
            if (i + 1 < keys && tl.rampEnd[i + 1]) {
                const Probe next = probe(*track.curves[c], tl.times[i + 1], rest[c]);
                if (next.leftValue != next.value) right = (next.value - next.leftValue) / (tl.times[i + 1] - t);
            }
            in[c] = static_cast<float>(i == 0 ? 0.0 : left);
            value[c] = static_cast<float>(p.value);
            outT[c] = static_cast<float>(i + 1 == keys ? 0.0 : right);
        }
        out.values.insert(out.values.end(), in.begin(), in.end());
        out.values.insert(out.values.end(), value.begin(), value.end());
        out.values.insert(out.values.end(), outT.begin(), outT.end());
    }
    return out;
}

// --- rotations ---
SamplerData writeRotation(const std::vector<RotKey>& keys, Interpolation interpolation, const std::vector<char>& roundDown = {})
{
    SamplerData out;
    out.components = 4;
    out.interpolation = interpolation;
    std::vector<double> times;
    for (const RotKey& k : keys) times.push_back(k.t);
    out.times = fileTimes(times, interpolation == Interpolation::Constant ? std::vector<char>(times.size(), 1) : roundDown);
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (interpolation == Interpolation::Cubic) push(out.values, i == 0 ? Quat{0, 0, 0, 0} : keys[i].in);
        push(out.values, keys[i].q);
        if (interpolation == Interpolation::Cubic) push(out.values, i + 1 == keys.size() ? Quat{0, 0, 0, 0} : keys[i].out);
    }
    return out;
}

// Slerp plays the short way: where samples are 90 degrees or more apart, add samples so
// that the authored path is the one played. A segment that ends in a step (rampEnd[i]:
// the rotation jumps at keys[i]) is left alone: the motion has no path there to follow,
// and samples between would only crowd towards the step time.
std::vector<RotKey> densify(std::vector<RotKey> keys, const std::function<Quat(double)>& exact, std::vector<std::string>& notes,
                            const std::vector<char>& rampEnd)
{
    int added = 0;
    keys = kinema::densify(std::move(keys), exact, kMaxQuatStep, rampEnd, added);
    if (added) notes.push_back(std::to_string(added) + " keys added where rotations were 90 degrees or more apart, so slerp follows the authored path");
    return keys;
}

SamplerData buildEuler(const Track& track, const Node& node, const SamplerOptions& options)
{
    const std::vector<double> rest = restComponents(track, node);
    std::vector<double> times = mergedKeyTimes(track);
    SamplerData empty;
    empty.components = 4;
    if (times.empty()) return empty;
    auto angles = [&](double t) {
        return glm::dvec3(probe(*track.curves[0], t, rest[0]).value, probe(*track.curves[1], t, rest[1]).value,
                          probe(*track.curves[2], t, rest[2]).value);
    };
    auto exact = [&](double t) { return quatFromEuler(angles(t), track.order); };
    std::vector<std::string> notes;

    if (options.mode == ExportMode::Step || times.size() == 1 || (options.mode == ExportMode::Cubic && allSegments(track, Interpolation::Constant))) {
        std::vector<RotKey> keys;
        for (double t : times) keys.push_back({t, exact(t), {}, {}});
        hemisphere(keys);
        SamplerData out = writeRotation(keys, Interpolation::Constant);
        return out;
    }
    if (options.mode == ExportMode::Linear) {
        times = fpsGrid(times.front(), times.back(), options.fps, times);
        const Timeline tl = withRamps(track, rest, times, notes);
        std::vector<RotKey> keys;
        for (double t : tl.times) {
            keys.push_back({t, exact(t), {}, {}});
            if (keys.size() > 1 && dot(keys[keys.size() - 2].q, keys.back().q) < 0) keys.back().q = -keys.back().q;
        }
        keys = densify(std::move(keys), exact, notes, tl.rampEnd);
        SamplerData out = writeRotation(keys, Interpolation::Linear, rampEnds(keys, tl));
        out.notes = std::move(notes);
        return out;
    }

    // CUBICSPLINE from the Euler motion: exact values and derivatives at every key, and
    // keys added until Hermite-then-normalise follows the Euler motion within tolerance.
    EulerFit fit = fitEulerCubic(track, rest, options.toleranceDegrees, kMaxQuatStep);
    SamplerData out = writeRotation(fit.keys, Interpolation::Cubic, fit.rampEnd);
    out.notes = std::move(fit.notes);
    return out;
}

SamplerData buildQuat(const Track& track, const SamplerOptions& options)
{
    const QuatCurve& curve = *track.rotation;
    SamplerData empty;
    empty.components = 4;
    if (curve.keys.empty()) return empty;
    std::vector<std::string> notes;
    if (options.mode == ExportMode::Linear && curve.keys.size() > 1) {
        std::vector<double> times;
        for (const QuatKey& k : curve.keys) times.push_back(k.time);
        times = fpsGrid(times.front(), times.back(), options.fps, times);
        std::vector<RotKey> keys;
        for (double tt : times) {
            keys.push_back({tt, evaluate(curve, tt), {}, {}});
            if (keys.size() > 1 && dot(keys[keys.size() - 2].q, keys.back().q) < 0) keys.back().q = -keys.back().q;
        }
        // A STEP curve jumps at its keys: ramp from just before each key.
        if (curve.interpolation == Interpolation::Constant) {
            std::vector<RotKey> ramped;
            for (std::size_t i = 0; i < keys.size(); ++i) {
                if (i > 0) {
                    const double start = keys[i].t - std::min(kRampSeconds, (keys[i].t - keys[i - 1].t) / 4);
                    if (start > ramped.back().t && start < keys[i].t && !(evaluate(curve, start) == keys[i].q))
                        ramped.push_back({start, evaluate(curve, start), {}, {}});
                }
                ramped.push_back(keys[i]);
            }
            keys = std::move(ramped);
            hemisphere(keys);
            notes.push_back("STEP keys written as LINEAR ramps over the millisecond before each key");
        }
        // STEP keys (after the first) are where the rotation jumps.
        auto stepKeys = [&] {
            std::vector<char> down(keys.size(), 0);
            if (curve.interpolation == Interpolation::Constant)
                for (std::size_t i = 1; i < keys.size(); ++i)
                    down[i] = std::any_of(curve.keys.begin(), curve.keys.end(), [&](const QuatKey& k) { return k.time == keys[i].t; });
            return down;
        };
        keys = densify(std::move(keys), [&](double t) { return evaluate(curve, t); }, notes, stepKeys());
        const std::vector<char> down = stepKeys();
        SamplerData out = writeRotation(keys, Interpolation::Linear, down);
        out.notes = std::move(notes);
        return out;
    }
    std::vector<RotKey> keys;
    for (const QuatKey& k : curve.keys) keys.push_back({k.time, k.value, k.inTangent, k.outTangent});
    const Interpolation interpolation = options.mode == ExportMode::Step ? Interpolation::Constant : curve.interpolation;
    // One hemisphere only where three.js plays it the same: slerpFlat (LINEAR) takes the
    // short way whatever the signs, and STEP holds q, which is -q. CUBICSPLINE is
    // componentwise Hermite, so a negated key changes the path (up to 166 degrees for a
    // sign-canonicalised Blender file): its keys are written as the document has them, and
    // a swing across a sign flip is a warning with its repair (docs/EXPORT.md).
    if (interpolation != Interpolation::Cubic) hemisphere(keys);
    SamplerData out = writeRotation(keys, interpolation);
    out.notes = std::move(notes);
    return out;
}

// One track played by the runtime (model/playback.h) at ascending times: the values
// applyTrack and rotationAt give (tests/model/playback_test.cpp holds them equal within
// 1e-9), without a search per sample or a pose copied per sample.
class TrackPlayer {
public:
    TrackPlayer(const Track& track, const Node& node)
    {
        Node n = node;
        n.id = track.node;
        scene_.nodes.push_back(std::move(n));
        Clip clip;
        clip.tracks.emplace_back(track);
        playback_ = PlaybackClip(scene_, clip);
        pose_ = restPose(scene_);
    }

    const NodePose& at(double t)
    {
        samplePlayback(playback_, t, context_);
        applyPlayback(playback_, context_, pose_);
        return pose_.nodes[0];
    }

private:
    Scene scene_;
    PlaybackClip playback_;
    PlaybackContext context_;
    Pose pose_;
};

}  // namespace

SamplerData buildSampler(const Track& track, const Node& node, const SamplerOptions& options)
{
    switch (track.kind) {
    case TrackKind::Translation:
    case TrackKind::Scale:
    case TrackKind::Weights: return buildVector(track, node, options);
    case TrackKind::EulerRotation: return buildEuler(track, node, options);
    case TrackKind::QuatRotation: return buildQuat(track, options);
    case TrackKind::Property: break;
    }
    return {};
}

Track trackFromSampler(const SamplerData& data, NodeId node, TrackKind kind)
{
    const std::size_t comps = static_cast<std::size_t>(data.components);
    Track track = makeTrack(node, kind == TrackKind::EulerRotation ? TrackKind::QuatRotation : kind, comps);
    const std::size_t parts = data.interpolation == Interpolation::Cubic ? 3 : 1;
    auto at = [&](std::size_t k, std::size_t part, std::size_t c) { return static_cast<double>(data.values[(k * parts + part) * comps + c]); };
    const std::size_t valuePart = parts == 3 ? 1 : 0;
    if (track.kind == TrackKind::QuatRotation) {
        QuatCurve curve;
        curve.interpolation = data.interpolation;
        for (std::size_t k = 0; k < data.times.size(); ++k) {
            auto q = [&](std::size_t part) { return Quat{at(k, part, 0), at(k, part, 1), at(k, part, 2), at(k, part, 3)}; };
            QuatKey key{static_cast<double>(data.times[k]), q(valuePart), {0, 0, 0, 0}, {0, 0, 0, 0}};
            if (parts == 3) {
                key.inTangent = q(0);
                key.outTangent = q(2);
            }
            curve.keys.push_back(key);
        }
        track.rotation = std::move(curve);
        return track;
    }
    for (std::size_t c = 0; c < comps; ++c) {
        Curve curve;
        for (std::size_t k = 0; k < data.times.size(); ++k) {
            Key key;
            key.time = static_cast<double>(data.times[k]);
            key.value = at(k, valuePart, c);
            key.interpolation = data.interpolation;
            key.tangentMode = TangentMode::Broken;
            if (parts == 3) {
                key.inSlope = at(k, 0, c);
                key.outSlope = at(k, 2, c);
            }
            curve.keys.push_back(key);
        }
        track.curves[c] = std::move(curve);
    }
    return track;
}

double deviation(const Track& original, const Track& written, const Node& node, double t0, double t1)
{
    const std::vector<double> originalTimes = mergedKeyTimes(original), writtenTimes = mergedKeyTimes(written);
    // Dense enough to find the peak of a cubic between keys, within a fixed budget.
    const std::size_t segments = originalTimes.size() + writtenTimes.size() + 1;
    const int perSegment = static_cast<int>(std::clamp<std::size_t>(200000 / segments, 4, 64));
    // Sample times in order, each once, within [t0, t1]: each track's times come out
    // sorted (but for segments shorter than the step back from a key), so they are
    // merged, not sorted. (Building a std::set of them took 40% of a whole export;
    // sorting the vector, 35%.)
    auto samplesOf = [&](const std::vector<double>& keyTimes) {
        std::vector<double> out;
        out.reserve(keyTimes.size() * static_cast<std::size_t>(perSegment + 1));
        for (std::size_t i = 0; i < keyTimes.size(); ++i) {
            // Just before a key is where a step (or a STEP export of a slope) differs most.
            out.push_back(keyTimes[i] - std::max(1e-9, 1e-7 * std::abs(keyTimes[i])));
            out.push_back(keyTimes[i]);
            if (i + 1 < keyTimes.size())
                for (int s = 1; s < perSegment; ++s) out.push_back(keyTimes[i] + (keyTimes[i + 1] - keyTimes[i]) * s / perSegment);
        }
        if (!std::is_sorted(out.begin(), out.end())) std::sort(out.begin(), out.end());
        return out;
    };
    const std::vector<double> fromOriginal = samplesOf(originalTimes), fromWritten = samplesOf(writtenTimes);
    std::vector<double> times;
    times.reserve(fromOriginal.size() + fromWritten.size() + 2);
    times.push_back(t0);
    std::merge(fromOriginal.begin(), fromOriginal.end(), fromWritten.begin(), fromWritten.end(), std::back_inserter(times));
    times.push_back(t1);
    times.erase(std::remove_if(times.begin(), times.end(), [&](double t) { return t < t0 || t > t1; }), times.end());
    if (!std::is_sorted(times.begin(), times.end())) std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    TrackPlayer playOriginal(original, node), playWritten(written, node);
    double worst = 0;
    if (original.kind == TrackKind::EulerRotation || original.kind == TrackKind::QuatRotation) {
        // The angle between two rotations can peak sharply (it folds at 180 degrees) between
        // samples: where either rotation turns more than half a degree from one sample to
        // the next, sample in between as well.
        constexpr double kStep = 0.5 * kPi / 180;
        // Times ascend (each piece lies between the samples around it): forward playback.
        auto at = [&](TrackPlayer& track, double t) { return track.at(t).rotation; };
        bool first = true;
        double previous = t0;
        Quat previousA, previousB;
        for (double t : times) {
            const Quat a = at(playOriginal, t), b = at(playWritten, t);
            const double turn = first ? 0.0 : std::max(preciseAngle(previousA, a), preciseAngle(previousB, b));
            const int pieces = static_cast<int>(std::min(1e4, std::ceil(turn / kStep)));
            for (int p = 1; p < pieces; ++p) {
                const double tp = previous + (t - previous) * p / pieces;
                worst = std::max(worst, preciseAngle(at(playOriginal, tp), at(playWritten, tp)) * 180 / kPi);
            }
            worst = std::max(worst, preciseAngle(a, b) * 180 / kPi);
            first = false;
            previous = t;
            previousA = a;
            previousB = b;
        }
        return worst;
    }
    for (double t : times) {
        const NodePose& a = playOriginal.at(t);
        const NodePose& b = playWritten.at(t);
        switch (original.kind) {
        case TrackKind::Translation:
        case TrackKind::Scale: {
            const glm::dvec3 d = original.kind == TrackKind::Translation ? a.translation - b.translation : a.scale - b.scale;
            worst = std::max({worst, std::abs(d.x), std::abs(d.y), std::abs(d.z)});
            break;
        }
        case TrackKind::Weights:
            for (std::size_t i = 0; i < a.weights.size() && i < b.weights.size(); ++i) worst = std::max(worst, std::abs(a.weights[i] - b.weights[i]));
            break;
        case TrackKind::EulerRotation:
        case TrackKind::QuatRotation:
        case TrackKind::Property: break;
        }
    }
    return worst;
}

}  // namespace kinema::gltf
