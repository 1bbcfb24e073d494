#include "graph/bake.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <numbers>

#include "graph/validate_graph.h"
#include "model/evaluate.h"
#include "model/playback.h"
#include "model/rotation_fit.h"

namespace kinema {

namespace {

std::string number(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// "3,600,000,001" for a message; beyond what a double holds exactly, "3.6e+15".
std::string keyCount(double n)
{
    if (!(n < 1e15)) return number(n);
    const std::string digits = std::to_string(static_cast<long long>(n));
    std::string grouped;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) grouped += ',';
        grouped += digits[i];
    }
    return grouped;
}

enum class Kind : unsigned char { Translation, Rotation, Scale, Weights };

struct Channel {
    int node = 0;
    Kind kind = Kind::Translation;
    std::size_t size = 0;
};

// The channels the graph animates, in node order.
std::vector<Channel> channelsOf(const GraphEvaluator& g)
{
    const Document& doc = g.document();
    const std::size_t n = doc.scene->nodes.size();
    std::vector<char> t(n, 0), r(n, 0), s(n, 0);
    std::vector<std::size_t> w(n, 0);
    for (const GraphPath& p : g.paths()) {
        const Clip& clip = *doc.clips[p.clip];
        for (std::size_t k = 0; k < clip.tracks.size(); ++k) {
            const int ni = p.binding.nodeIndex[k];
            if (ni < 0 || (!p.mask.empty() && !p.mask[static_cast<std::size_t>(ni)])) continue;
            const auto i = static_cast<std::size_t>(ni);
            switch (clip.tracks[k]->kind) {
            case TrackKind::Translation: t[i] = 1; break;
            case TrackKind::Scale: s[i] = 1; break;
            case TrackKind::EulerRotation:
            case TrackKind::QuatRotation: r[i] = 1; break;
            case TrackKind::Weights: w[i] = std::max(w[i], clip.tracks[k]->curves.size()); break;
            case TrackKind::Property: break;  // glTF carries no property tracks
            }
        }
    }
    std::vector<Channel> out;
    for (std::size_t i = 0; i < n; ++i) {
        const int node = static_cast<int>(i);
        if (t[i]) out.push_back({node, Kind::Translation, 3});
        if (r[i]) out.push_back({node, Kind::Rotation, 4});
        if (s[i]) out.push_back({node, Kind::Scale, 3});
        if (w[i]) out.push_back({node, Kind::Weights, std::max(w[i], doc.scene->nodes[i].weights.size())});
    }
    return out;
}

std::vector<double> values(const Channel& c, const NodePose& p)
{
    switch (c.kind) {
    case Kind::Translation: return {p.translation.x, p.translation.y, p.translation.z};
    case Kind::Scale: return {p.scale.x, p.scale.y, p.scale.z};
    case Kind::Rotation: return {p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w};
    case Kind::Weights: {
        std::vector<double> w = p.weights;
        w.resize(c.size, 0.0);
        return w;
    }
    }
    return {};
}

using Sample = std::vector<std::vector<double>>;  // per channel

class Sampler {
public:
    Sampler(const GraphEvaluator& g, const std::vector<Channel>& channels) : g_(g), channels_(channels) {}
    Sample at(double t)
    {
        g_.evaluate(t, scratch_, pose_);
        Sample s;
        for (const Channel& c : channels_) s.push_back(values(c, pose_.nodes[static_cast<std::size_t>(c.node)]));
        return s;
    }

private:
    const GraphEvaluator& g_;
    const std::vector<Channel>& channels_;
    GraphScratch scratch_;
    Pose pose_;
};

double dot4(const std::vector<double>& a, const std::vector<double>& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

void alignTo(std::vector<double>& q, const std::vector<double>& reference)
{
    if (dot4(q, reference) < 0)
        for (double& v : q) v = -v;
}

struct BakedKey {
    double time = 0;
    Sample value, in, out;  // slopes per second (cubic only)
};

// One-sided slopes from the graph, second-order differences with a 0.1 ms step.
void slopes(Sampler& sampler, BakedKey& key, double start, double end)
{
    const double h = 1e-4;
    const auto diff = [&](double dir, Sample& into) {
        const Sample a = sampler.at(key.time + dir * h), b = sampler.at(key.time + 2 * dir * h);
        into = key.value;
        for (std::size_t c = 0; c < into.size(); ++c) {
            std::vector<double> va = a[c], vb = b[c];
            if (into[c].size() == 4 && va.size() == 4) {  // rotation: on the key's hemisphere
                alignTo(va, key.value[c]);
                alignTo(vb, key.value[c]);
            }
            for (std::size_t k = 0; k < into[c].size(); ++k)
                into[c][k] = dir * (-3 * key.value[c][k] + 4 * va[k] - vb[k]) / (2 * h);
        }
    };
    if (key.time - 2 * h >= start) diff(-1, key.in);
    if (key.time + 2 * h <= end) diff(1, key.out);
    if (key.in.empty()) key.in = key.out;
    if (key.out.empty()) key.out = key.in;
}

double hermite1(double v0, double m0, double v1, double m1, double td, double s) { return hermite(v0, m0, v1, m1, td, s); }

// The cubic between two keys at fraction s, per channel (rotations normalised).
Sample between(const BakedKey& a, const BakedKey& b, double s, const std::vector<Channel>& channels)
{
    const double td = b.time - a.time;
    Sample out(channels.size());
    for (std::size_t c = 0; c < channels.size(); ++c) {
        for (std::size_t k = 0; k < a.value[c].size(); ++k)
            out[c].push_back(hermite1(a.value[c][k], a.out[c][k], b.value[c][k], b.in[c][k], td, s));
        if (channels[c].kind == Kind::Rotation) {
            const double n = std::sqrt(dot4(out[c], out[c]));
            if (n > 0)
                for (double& v : out[c]) v /= n;
        }
    }
    return out;
}

double worst(const Sample& mine, const Sample& truth)
{
    double d = 0;
    for (std::size_t c = 0; c < mine.size(); ++c) {
        std::vector<double> t = truth[c];
        if (t.size() == 4 && mine[c].size() == 4) alignTo(t, mine[c]);
        for (std::size_t k = 0; k < t.size(); ++k) d = std::max(d, std::abs(mine[c][k] - t[k]));
    }
    return d;
}

Clip toClip(const std::vector<BakedKey>& keys, const std::vector<Channel>& channels, const Scene& scene, bool cubic,
            const BakeOptions& options, double duration)
{
    Clip clip;
    clip.name = options.clipName;
    clip.duration = duration;
    clip.fps = options.fps;
    for (std::size_t c = 0; c < channels.size(); ++c) {
        const Channel& ch = channels[c];
        const NodeId id = scene.nodes[static_cast<std::size_t>(ch.node)].id;
        if (ch.kind == Kind::Rotation) {
            Track track = makeTrack(id, TrackKind::QuatRotation);
            QuatCurve curve;
            curve.interpolation = cubic ? Interpolation::Cubic : Interpolation::Linear;
            std::vector<double> previous;
            for (const BakedKey& k : keys) {
                std::vector<double> v = k.value[c], in = cubic ? k.in[c] : std::vector<double>(4, 0.0),
                                    out = cubic ? k.out[c] : std::vector<double>(4, 0.0);
                if (!previous.empty() && dot4(v, previous) < 0)
                    for (auto* q : {&v, &in, &out})
                        for (double& x : *q) x = -x;
                previous = v;
                curve.keys.push_back({k.time, {v[0], v[1], v[2], v[3]}, {in[0], in[1], in[2], in[3]}, {out[0], out[1], out[2], out[3]}});
            }
            track.rotation = curve;
            clip.tracks.emplace_back(std::move(track));
            continue;
        }
        const TrackKind kind = ch.kind == Kind::Translation ? TrackKind::Translation
                               : ch.kind == Kind::Scale     ? TrackKind::Scale
                                                            : TrackKind::Weights;
        Track track = makeTrack(id, kind, ch.size);
        for (std::size_t k = 0; k < ch.size; ++k) {
            Curve curve;
            for (const BakedKey& key : keys) {
                Key out;
                out.time = key.time;
                out.value = key.value[c][k];
                out.interpolation = cubic ? Interpolation::Cubic : Interpolation::Linear;
                out.tangentMode = cubic ? TangentMode::Broken : TangentMode::Linear;
                if (cubic) {
                    out.inSlope = key.in[c][k];
                    out.outSlope = key.out[c][k];
                }
                curve.keys.push_back(out);
            }
            track.curves[k] = curve;
        }
        clip.tracks.emplace_back(std::move(track));
    }
    return clip;
}

}  // namespace

BakeResult bakeGraph(const GraphEvaluator& g, const BakeOptions& given)
{
    BakeOptions options = given;
    if (!(options.fps > 0) || !std::isfinite(options.fps)) throw GraphError("bake: fps must be a positive number");
    if (options.mode == BakeOptions::Mode::Cubic && !(options.tolerance > 0)) throw GraphError("bake: tolerance must be positive");
    if (options.clipName.empty()) options.clipName = g.graph().name;
    const double duration = options.duration.value_or(g.naturalDuration());
    if (!(duration >= 0) || !std::isfinite(duration)) throw GraphError("bake: duration must be a number >= 0");

    const std::vector<Channel> channels = channelsOf(g);
    Sampler sampler(g, channels);
    const bool cubic = options.mode == BakeOptions::Mode::Cubic;
    std::vector<BakedKey> keys;
    const auto key = [&](double t) {
        BakedKey k{t, sampler.at(t), {}, {}};
        if (cubic) slopes(sampler, k, 0, duration);
        return k;
    };
    // Linear: the frame grid. Cubic: a 10 fps grid refined where it misses the tolerance.
    const double rate = cubic ? 10.0 : options.fps;
    // Checked as a double first: a duration of 1e300 s has no size_t frame count.
    const double frameCount = std::ceil(duration * rate - 1e-9) + 1;  // and the end key
    if (!(frameCount <= static_cast<double>(options.maxKeys)))
        throw GraphError("bake: " + keyCount(frameCount) + " keys (" + number(duration) + " s at " + number(rate) +
                         " fps) are more than the " + keyCount(static_cast<double>(options.maxKeys)) +
                         " a bake makes; shorten the duration" + (cubic ? std::string() : " or lower the fps"));
    const auto frames = static_cast<std::size_t>(frameCount) - 1;
    for (std::size_t i = 0; i < frames; ++i) keys.push_back(key(static_cast<double>(i) / rate));
    keys.push_back(key(duration));
    if (cubic) {
        std::vector<BakedKey> refined{keys.front()};
        std::vector<BakedKey> pending(keys.rbegin(), keys.rend() - 1);  // a stack, next key last
        while (!pending.empty()) {
            const BakedKey& a = refined.back();
            const BakedKey& b = pending.back();
            bool fits = b.time - a.time <= 1e-3;
            if (!fits) {
                fits = true;
                for (double s : {0.25, 0.5, 0.75})
                    if (worst(between(a, b, s, channels), sampler.at(a.time + s * (b.time - a.time))) > options.tolerance) {
                        fits = false;
                        break;
                    }
            }
            if (refined.size() + pending.size() > options.maxKeys)
                throw GraphError("bake: the tolerance " + number(options.tolerance) + " needs more than " +
                                 keyCount(static_cast<double>(options.maxKeys)) + " keys over " + number(duration) +
                                 " s; raise the tolerance or shorten the duration");
            if (fits) {
                refined.push_back(b);
                pending.pop_back();
            } else {
                pending.push_back(key(0.5 * (a.time + b.time)));
            }
        }
        keys = std::move(refined);
    }

    BakeResult result;
    result.clip = toClip(keys, channels, *g.document().scene, cubic, options, duration);
    result.keys = keys.size();
    // Measure the clip against the graph as the playback runtime plays it (model/playback.h,
    // model/evaluate's values within 1e-9), at ascending times: forward playback.
    const Scene& scene = *g.document().scene;
    const PlaybackClip playback(scene, result.clip);
    PlaybackContext context;
    const Pose rest = restPose(scene);
    Pose baked = rest;
    const auto measure = [&](double t) {
        samplePlayback(playback, t, context);
        applyPlayback(playback, context, baked);
        const Sample truth = sampler.at(t);
        for (std::size_t c = 0; c < channels.size(); ++c) {
            const std::vector<double> mine = values(channels[c], baked.nodes[static_cast<std::size_t>(channels[c].node)]);
            if (channels[c].kind == Kind::Rotation) {
                // From the chord, as export measures (model/rotation_fit.h): 2 acos(|dot|) cannot
                // resolve angles below ~1e-7 rad, so a last-bit difference read as 1.7e-6 deg.
                const Quat a{mine[0], mine[1], mine[2], mine[3]}, b{truth[c][0], truth[c][1], truth[c][2], truth[c][3]};
                result.maxDeviationDegrees = std::max(result.maxDeviationDegrees, preciseAngle(a, b) * 180 / std::numbers::pi);
            } else {
                for (std::size_t k = 0; k < mine.size(); ++k)
                    result.maxDeviation = std::max(result.maxDeviation, std::abs(mine[k] - truth[c][k]));
            }
        }
    };
    for (std::size_t i = 0; i < keys.size(); ++i) {
        measure(keys[i].time);
        if (i + 1 < keys.size())
            for (int k = 1; k < 8; ++k) measure(keys[i].time + k / 8.0 * (keys[i + 1].time - keys[i].time));
    }
    return result;
}

}  // namespace kinema
