// Sampling of model/playback.h: start the stream's records up to t (or reseek), then
// evaluate every lane and every slerp from the context's flat arrays.
#include <algorithm>
#include <cmath>
#include <limits>

#include "model/detail/playback_data.h"
#include "model/playback.h"

namespace kinema {

using detail::PlaybackChannel;
using detail::PlaybackData;
using detail::PlaybackMode;
using detail::PlaybackState;

PlaybackContext::PlaybackContext() : state_(std::make_unique<PlaybackState>()) {}
PlaybackContext::~PlaybackContext() = default;
PlaybackContext::PlaybackContext(PlaybackContext&&) noexcept = default;
PlaybackContext& PlaybackContext::operator=(PlaybackContext&&) noexcept = default;

namespace {

void resize(const PlaybackData& d, PlaybackState& s, std::vector<double>& values)
{
    s.current.assign(d.channels.size(), 0);
    values.assign(d.valueCount, 0.0);
    s.seeked = false;
    s.built = d.built;
}

// The record of channel ch in effect at t (model/detail/playback_data.h numbers them).
std::size_t recordAt(const PlaybackData& d, const PlaybackChannel& ch, double t)
{
    const std::size_t n = ch.keyCount;
    if (n == 0) return 0;
    const double* times = d.times.data() + ch.firstKey;
    if (!(t >= times[0])) return 0;  // before the first key, or NaN
    if (t >= times[n - 1]) return n;
    const std::size_t entries = n - 1;
    const double f = (t - times[0]) * ch.lookupScale;
    std::size_t k = d.lookup[ch.firstKey + (f < static_cast<double>(entries) ? static_cast<std::size_t>(f) : entries - 1)];
    while (t >= times[k + 1]) ++k;
    while (t < times[k]) --k;
    return k + 1;
}

void reseek(const PlaybackData& d, double t, PlaybackState& s)
{
    for (std::size_t c = 0; c < d.channels.size(); ++c) {
        const PlaybackChannel& ch = d.channels[c];
        s.current[c] = d.recordData[ch.firstRecord + recordAt(d, ch, t)];
    }
    const double at = t >= -std::numeric_limits<double>::infinity() ? t : -std::numeric_limits<double>::infinity();
    s.next = static_cast<std::size_t>(std::upper_bound(d.streamStart.begin(), d.streamStart.end(), at) - d.streamStart.begin());
    s.time = at;
    s.seeked = true;
}

// Playing forward: starts the records that start by t, in stream order; a jump that
// would start more records than there are channels reseeks instead.
void advance(const PlaybackData& d, double t, PlaybackState& s)
{
    if (!s.seeked || !(t >= s.time)) return reseek(d, t, s);
    const std::size_t budget = s.next + d.channels.size();
    std::size_t r = s.next;
    for (; r < d.streamStart.size() && d.streamStart[r] <= t; ++r) {
        if (r == budget) return reseek(d, t, s);
        s.current[d.stream[r].channel] = d.stream[r].data;
    }
    s.next = r;
    s.time = t;
}

// sin and cos on [0, pi/2] (slerp angles: theta is at most pi/2 on the shortest way) by
// their Taylor series to x^13 and x^14: errors below 7e-10 and 7e-11.
inline double sinSmall(double x)
{
    const double z = x * x;
    return x * (1 + z * (-1.0 / 6 + z * (1.0 / 120 + z * (-1.0 / 5040 + z * (1.0 / 362880 +
           z * (-1.0 / 39916800 + z * (1.0 / 6227020800.0)))))));
}
inline double cosSmall(double x)
{
    const double z = x * x;
    return 1 + z * (-1.0 / 2 + z * (1.0 / 24 + z * (-1.0 / 720 + z * (1.0 / 40320 + z * (-1.0 / 3628800 +
           z * (1.0 / 479001600.0 + z * (-1.0 / 87178291200.0)))))));
}

// s within [0, 1]: a hold (inv 0) and an infinite or NaN t give s = 0.
inline double fraction(double t, double t0, double inv)
{
    const double s = (t - t0) * inv;
    return std::min(s > 0 ? s : 0.0, 1.0);
}

// Lanes channels (Lanes 0: any number) read from their current records.
template <std::size_t Lanes>
void evaluatePoly(const PlaybackData& d, const PlaybackState& s, const std::vector<std::uint32_t>& channels,
                  double t, double* __restrict values)
{
    const double* payload = d.payload.data();
    for (std::uint32_t c : channels) {
        const PlaybackChannel& ch = d.channels[c];
        const double* p = payload + s.current[c];
        const double u = fraction(t, p[0], p[1]);
        double* out = values + ch.slot;
        const std::size_t lanes = Lanes ? Lanes : ch.lanes;
        if (p[2] == 0) {
            for (std::size_t l = 0; l < lanes; ++l) out[l] = p[3 + 4 * l] + u * p[4 + 4 * l];
            continue;
        }
        for (std::size_t l = 0; l < lanes; ++l) {
            const double* k = p + 3 + 4 * l;
            out[l] = k[0] + u * (k[1] + u * (k[2] + u * k[3]));
        }
    }
}

void evaluateSlerps(const PlaybackData& d, const PlaybackState& s, double t, double* __restrict values)
{
    const double* payload = d.payload.data();
    for (std::uint32_t c : d.slerp) {
        const double* p = payload + s.current[c];
        const double u = fraction(t, p[0], p[1]);
        const double* a = p + 2;
        const double* k = p + 6;
        double* q = values + 4 * std::size_t{d.channels[c].slot};
        if (p[11] == 0) {
            const double phi = u * p[10];
            const double co = cosSmall(phi), si = sinSmall(phi);
            for (int l = 0; l < 4; ++l) q[l] = a[l] * co + k[l] * si;
            continue;
        }
        // slerpFlat's lerp branch: k holds b - a.
        for (int l = 0; l < 4; ++l) q[l] = a[l] + u * k[l];
        const double f = 1 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (int l = 0; l < 4; ++l) q[l] *= f;
    }
}

// three.js Quaternion.normalize: a zero quaternion becomes the identity.
void normalise(double* q)
{
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (n == 0) {
        q[0] = q[1] = q[2] = 0;
        q[3] = 1;
        return;
    }
    const double f = 1 / n;
    for (int l = 0; l < 4; ++l) q[l] *= f;
}

}  // namespace

const double* samplePlayback(const PlaybackClip& clip, double t, PlaybackContext& context)
{
    const PlaybackData& d = clip.data();
    PlaybackState& s = context.state();
    if (s.built != d.built || context.values.size() != d.valueCount) resize(d, s, context.values);
    advance(d, t, s);
    double* values = context.values.data();
    evaluatePoly<1>(d, s, d.poly1, t, values);
    evaluatePoly<3>(d, s, d.poly3, t, values);
    evaluatePoly<0>(d, s, d.polyOther, t, values);
    evaluateSlerps(d, s, t, values + d.polyLanes);
    for (std::uint32_t lane : d.normalise) normalise(values + lane);
    for (const detail::PlaybackEuler& e : d.euler) {
        const double* a = values + e.angles;
        const Quat q = quatFromEuler({a[0], a[1], a[2]}, e.order);
        double* out = values + e.out;
        out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
    }
    return values;
}

void applyPlayback(const PlaybackClip& clip, const PlaybackContext& context, Pose& pose)
{
    const PlaybackData& d = clip.data();
    const double* v = context.values.data();
    const std::size_t nodes = pose.nodes.size();
    for (const detail::PlaybackApply& a : d.applyTrs) {
        if (a.node >= nodes) continue;
        NodePose& node = pose.nodes[a.node];
        const double* x = v + a.offset;
        if (a.kind == 1)
            node.rotation = {x[0], x[1], x[2], x[3]};
        else
            (a.kind == 0 ? node.translation : node.scale) = {x[0], x[1], x[2]};
    }
    for (std::uint32_t i : d.applyOther) {
        const PlaybackTrack& track = clip.tracks()[i];
        if (static_cast<std::size_t>(track.node) >= nodes) continue;
        NodePose& node = pose.nodes[static_cast<std::size_t>(track.node)];
        const double* x = v + track.offset;
        if (track.kind == TrackKind::Weights) {
            if (node.weights.size() < track.size) node.weights.resize(track.size, 0.0);
            std::copy(x, x + track.size, node.weights.begin());
            continue;
        }
        auto it = std::find_if(node.properties.begin(), node.properties.end(),
                               [&](const auto& p) { return p.first == track.property; });
        if (it == node.properties.end())
            node.properties.emplace_back(track.property, x[0]);
        else
            it->second = x[0];
    }
}

}  // namespace kinema
