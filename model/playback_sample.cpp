// Sampling of model/playback.h: start the stream's blocks up to t (or reseek), then
// evaluate every group's current block, its records in memory order.
#include <algorithm>
#include <cmath>
#include <limits>

#include "model/detail/playback_data.h"
#include "model/playback.h"

namespace kinema {

using detail::PlaybackData;
using detail::PlaybackGroup;
using detail::PlaybackState;

PlaybackContext::PlaybackContext() : state_(std::make_unique<PlaybackState>()) {}
PlaybackContext::~PlaybackContext() = default;
PlaybackContext::PlaybackContext(PlaybackContext&&) noexcept = default;
PlaybackContext& PlaybackContext::operator=(PlaybackContext&&) noexcept = default;

namespace {

void resize(const PlaybackData& d, PlaybackState& s, std::vector<double>& values)
{
    s.current.assign(d.groups.size(), 0);
    values.assign(d.valueCount, 0.0);
    s.seeked = false;
    s.built = d.built;
}

// The block of group ch in effect at t (model/detail/playback_data.h numbers them).
std::size_t blockAt(const PlaybackData& d, const PlaybackGroup& ch, double t)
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
    for (std::size_t g = 0; g < d.groups.size(); ++g) {
        const PlaybackGroup& group = d.groups[g];
        s.current[g] = d.blockData[group.firstBlock + blockAt(d, group, t)];
    }
    const double at = t >= -std::numeric_limits<double>::infinity() ? t : -std::numeric_limits<double>::infinity();
    s.next = static_cast<std::size_t>(std::upper_bound(d.streamStart.begin(), d.streamStart.end(), at) - d.streamStart.begin());
    s.time = at;
    s.seeked = true;
}

// Playing forward: starts the blocks that start by t, in stream order; a jump that would
// start more blocks than there are groups reseeks instead (streamStart's +infinity at
// the end stops both tests).
void advance(const PlaybackData& d, double t, PlaybackState& s)
{
    if (!s.seeked || !(t >= s.time)) return reseek(d, t, s);
    const double* start = d.streamStart.data();  // ends with +infinity
    const std::size_t records = d.stream.size();
    const std::size_t budget = s.next + d.groups.size();
    if (start[budget < records ? budget : records] <= t) return reseek(d, t, s);
    std::size_t end = s.next;
    while (start[end] <= t) ++end;
    const detail::PlaybackData::StreamRecord* stream = d.stream.data();
    std::uint32_t* current = s.current.data();
    for (std::size_t r = s.next; r < end; ++r) current[stream[r].group] = stream[r].data;
    s.next = end;
    s.time = t;
}

// The records of a group's Poly members [begin, end) of `Lanes` lanes (0: each its own
// number), from p; returns the record after them. Their coefficients are stored power by
// power, so each power's lanes are adjacent.
template <std::size_t Lanes>
const double* evaluatePoly(const PlaybackData& d, const double* p, std::uint32_t begin, std::uint32_t end, double u,
                           double* __restrict values)
{
    const std::uint32_t* slots = d.memberSlot.data();
    for (std::uint32_t i = begin; i < end; ++i) {
        double* __restrict out = values + slots[i];
        const std::size_t lanes = Lanes ? Lanes : d.memberLanes[i];
        const double* c = p + 1;
        if (p[0] == 0) {
            for (std::size_t l = 0; l < lanes; ++l) out[l] = c[l] + u * c[lanes + l];
            p = c + 2 * lanes;
            continue;
        }
        for (std::size_t l = 0; l < lanes; ++l)
            out[l] = c[l] + u * (c[lanes + l] + u * (c[2 * lanes + l] + u * c[3 * lanes + l]));
        p = c + 4 * lanes;
    }
    return p;
}

// Two doubles in one SSE register (GCC's vector extension): sin and cos side by side.
typedef double Double2 __attribute__((vector_size(16)));

// (sin y, cos y) for |y| <= pi/4 (the centred slerp's angle) by their Taylor series to
// y^11 and y^10: errors below 7e-12 and 1.1e-10, in one Horner pass for both.
inline Double2 sinCos(double y)
{
    const double z = y * y;
    const Double2 zz = {z, z};
    Double2 r = Double2{-1.0 / 39916800, -1.0 / 3628800};
    r = r * zz + Double2{1.0 / 362880, 1.0 / 40320};
    r = r * zz + Double2{-1.0 / 5040, -1.0 / 720};
    r = r * zz + Double2{1.0 / 120, 1.0 / 24};
    r = r * zz + Double2{-1.0 / 6, -1.0 / 2};
    r = r * zz + Double2{1.0, 1.0};
    return r * Double2{y, 1.0};
}

void evaluateSlerps(const PlaybackData& d, const double* p, std::uint32_t begin, std::uint32_t end, double u,
                    double* __restrict values)
{
    const std::uint32_t* slots = d.memberSlot.data();
    for (std::uint32_t i = begin; i < end; ++i, p += 10) {
        const double* m = p;
        const double* n = p + 4;
        double* __restrict q = values + slots[i];
        if (p[9] == 0) {
            const Double2 sc = sinCos((u - 0.5) * p[8]);
            for (int l = 0; l < 4; ++l) q[l] = m[l] * sc[1] + n[l] * sc[0];
            continue;
        }
        // slerpFlat's lerp branch: m holds a, n holds b - a.
        for (int l = 0; l < 4; ++l) q[l] = m[l] + u * n[l];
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

// One loop per kind, without a branch on it; Checked for a pose smaller than the scene
// the clip was built for (a node past its end is left out).
template <bool Checked>
void applyTrs(const PlaybackData& d, const double* v, Pose& pose)
{
    const std::size_t nodes = pose.nodes.size();
    NodePose* out = pose.nodes.data();
    for (const detail::PlaybackApply& a : d.applyTranslation) {
        if (Checked && a.node >= nodes) continue;
        const double* x = v + a.offset;
        out[a.node].translation = {x[0], x[1], x[2]};
    }
    for (const detail::PlaybackApply& a : d.applyRotation) {
        if (Checked && a.node >= nodes) continue;
        const double* x = v + a.offset;
        out[a.node].rotation = {x[0], x[1], x[2], x[3]};
    }
    for (const detail::PlaybackApply& a : d.applyScale) {
        if (Checked && a.node >= nodes) continue;
        const double* x = v + a.offset;
        out[a.node].scale = {x[0], x[1], x[2]};
    }
}

}  // namespace

const double* samplePlayback(const PlaybackClip& clip, double t, PlaybackContext& context)
{
    const PlaybackData& d = clip.data();
    PlaybackState& s = context.state();
    // NaN plays as before the first key (recordAt), infinities as the ends; finite, so
    // that a hold's s = (t - 0) * 0 is 0.
    constexpr double kMax = std::numeric_limits<double>::max();
    t = t >= -kMax ? std::min(t, kMax) : -kMax;
    if (s.built != d.built || context.values.size() != d.valueCount) resize(d, s, context.values);
    advance(d, t, s);
    double* values = context.values.data();
    const double* payload = d.payload.data();
    for (std::size_t g = 0; g < d.groups.size(); ++g) {
        const std::uint32_t* m = d.groups[g].members;
        const double* p = payload + s.current[g];
        // s along the group's current segment, from its block's t_k and 1 / (t_k+1 - t_k).
        // No clamp: the current block always holds t
        // (t_k <= t < t_k+1, up to the rounding of the reciprocal), and a hold has 0 for
        // the reciprocal, so s = 0 for any finite t.
        const double u = (t - p[0]) * p[1];
        p += 2;
        p = evaluatePoly<1>(d, p, m[0], m[1], u, values);
        p = evaluatePoly<3>(d, p, m[1], m[2], u, values);
        p = evaluatePoly<0>(d, p, m[2], m[3], u, values);
        evaluateSlerps(d, p, m[3], m[4], u, values);
    }
    for (std::uint32_t lane : d.normalise) normalise(values + lane);
    for (const detail::PlaybackCopy& c : d.copies) values[c.to] = values[c.from];
    for (const detail::PlaybackEuler& e : d.euler) {
        double* a = values + e.angles;
        if (e.fromCurrent != 0) {
            const double* c = values + e.current;
            const glm::dvec3 current = eulerFromQuat({c[0], c[1], c[2], c[3]}, e.order);
            for (int i = 0; i < 3; ++i)
                if (e.fromCurrent & (1u << i)) a[i] = current[i];
        }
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
    if (nodes >= d.applyNodes)
        applyTrs<false>(d, v, pose);
    else
        applyTrs<true>(d, v, pose);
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
