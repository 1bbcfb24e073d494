// The builder of model/playback.h: a clip's curves as channels of records, channels with
// the same key times as groups, and the groups' blocks as one stream in start-time order
// (model/detail/playback_data.h).
#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>

#include "model/detail/playback_data.h"
#include "model/detail/playback_segments.h"
#include "model/playback.h"

namespace kinema {

namespace {

using detail::centredSlerp;
using detail::hermiteCoefficients;
using detail::PlaybackChannel;
using detail::PlaybackData;
using detail::PlaybackGroup;
using detail::PlaybackMode;

std::uint32_t narrow(std::size_t n)
{
    if (n > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("clip too large to play");
    return static_cast<std::uint32_t>(n);
}

bool sameTimes(const Curve& a, const Curve& b)
{
    if (a.keys.size() != b.keys.size()) return false;
    for (std::size_t k = 0; k < a.keys.size(); ++k)
        if (a.keys[k].time != b.keys[k].time) return false;
    return true;
}

// Cubic coefficients in s of segment k (glTF 2.0 Appendix C's Hermite expanded: the
// tangents scale by t_d).
void appendSegment(const std::vector<Key>& keys, std::size_t k, std::vector<double>& out)
{
    const Key& a = keys[k];
    const Key& b = keys[k + 1];
    switch (a.interpolation) {
    case Interpolation::Constant: out.insert(out.end(), {a.value, 0.0, 0.0, 0.0}); return;
    case Interpolation::Linear: out.insert(out.end(), {a.value, b.value - a.value, 0.0, 0.0}); return;
    case Interpolation::Cubic: {
        double r[4];
        hermiteCoefficients(a.value, a.outSlope, b.value, b.inSlope, b.time - a.time, r);
        out.insert(out.end(), r, r + 4);
        return;
    }
    }
}

void appendHermite(double v0, double outTangent, double v1, double inTangent, double td, std::vector<double>& out)
{
    double r[4];
    hermiteCoefficients(v0, outTangent, v1, inTangent, td, r);
    out.insert(out.end(), r, r + 4);
}

void appendQuat(const Quat& q, std::vector<double>& out) { out.insert(out.end(), {q.x, q.y, q.z, q.w}); }
double component(const Quat& q, int i) { return i == 0 ? q.x : i == 1 ? q.y : i == 2 ? q.z : q.w; }

// A record holding q: theta 0 gives y = 0 and m cos 0 + n sin 0 = m, unnormalised as
// three.js holds the end keys (and slerpFlat returns a when a == b).
void appendSlerpHold(const Quat& q, std::vector<double>& out)
{
    out.insert(out.end(), {0.0, 0.0});
    appendQuat(q, out);
    out.insert(out.end(), {0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
}

// three.js slerpFlat(a, b, s), centred (model/detail/playback_segments.h).
void appendSlerpSegment(double t0, double t1, const Quat& a, const Quat& b, std::vector<double>& out)
{
    double r[10];
    centredSlerp(a, b, r);
    out.insert(out.end(), {t0, 1 / (t1 - t0)});
    out.insert(out.end(), r, r + 10);
}

class Builder {
public:
    PlaybackData d;
    std::vector<double> payload;  // in channel order; sorted into d.payload by finish()
    std::vector<std::uint32_t> recordData;   // per channel record: offset into payload
    std::vector<std::uint32_t> firstRecord;  // per channel: its record 0 in recordData

    std::uint32_t allocateLanes(std::size_t n)
    {
        const std::uint32_t first = d.polyLanes;
        d.polyLanes = narrow(d.polyLanes + n);
        return first;
    }

    // A Poly record is built lane by lane (c0 c1 c2 c3 of each lane); the stored order is
    // power by power, and without c2 and c3 when they are all 0 (model/detail/playback_data.h).
    void byPower(std::size_t header, std::size_t lanes)
    {
        double* k = payload.data() + header + 3;
        std::vector<double> lane(k, k + 4 * lanes);
        for (std::size_t l = 0; l < lanes; ++l)
            for (std::size_t p = 0; p < 4; ++p) k[p * lanes + l] = lane[4 * l + p];
        if (payload[header + 2] == 0) payload.resize(header + 3 + 2 * lanes);
    }

    void constant(std::uint32_t lane, double value)
    {
        begin(PlaybackMode::Poly, 1, lane, 0);
        recordData.push_back(narrow(payload.size()));
        payload.insert(payload.end(), {0.0, 0.0, 0.0, value, 0.0});
    }

    // Scalar curves on consecutive lanes from `lane`; empty ones hold `fallback`.
    void scalars(const std::vector<const Curve*>& curves, const std::vector<double>& fallback, std::uint32_t lane)
    {
        for (std::size_t i = 0; i < curves.size();) {
            if (curves[i]->keys.empty()) {
                constant(narrow(lane + i), fallback[i]);
                ++i;
                continue;
            }
            std::size_t end = i + 1;
            while (end < curves.size() && !curves[end]->keys.empty() && sameTimes(*curves[i], *curves[end])) ++end;
            poly(curves, i, end, narrow(lane + i));
            i = end;
        }
    }

    // A quaternion curve: LINEAR slerps; CUBICSPLINE is 4 Hermite lanes, normalised;
    // STEP is 4 constant lanes.
    void quat(const QuatCurve& curve, std::uint32_t slerpIndex, std::uint32_t lane)
    {
        const auto& keys = curve.keys;
        const bool slerp = curve.interpolation == Interpolation::Linear;
        PlaybackChannel& ch = begin(slerp ? PlaybackMode::Slerp : PlaybackMode::Poly, slerp ? 1 : 4,
                                    slerp ? slerpIndex : lane, keys.size());
        for (const QuatKey& k : keys) d.times.push_back(k.time);
        auto hold = [&](const Quat& q) {
            if (slerp) return appendSlerpHold(q, payload);
            const std::size_t header = payload.size();
            payload.insert(payload.end(), {0.0, 0.0, 0.0});
            for (int l = 0; l < 4; ++l) payload.insert(payload.end(), {component(q, l), 0.0, 0.0, 0.0});
            byPower(header, 4);
        };
        record([&] { hold(keys.front().value); });
        for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
            const QuatKey& a = keys[k];
            const QuatKey& b = keys[k + 1];
            record([&] {
                if (slerp) return appendSlerpSegment(a.time, b.time, a.value, b.value, payload);
                const double td = b.time - a.time;
                const std::size_t header = payload.size();
                payload.insert(payload.end(), {a.time, 1 / td, 0.0});
                for (int l = 0; l < 4; ++l) {
                    if (curve.interpolation == Interpolation::Constant)
                        payload.insert(payload.end(), {component(a.value, l), 0.0, 0.0, 0.0});
                    else
                        appendHermite(component(a.value, l), component(a.outTangent, l), component(b.value, l),
                                      component(b.inTangent, l), td, payload);
                }
                markCubic(header, 4);
                byPower(header, 4);
            });
        }
        record([&] { hold(keys.back().value); });
        finishLookup(ch);
        if (curve.interpolation == Interpolation::Cubic) d.normalise.push_back(lane);
    }

    // Groups the channels by key times, and lays out each group's blocks: the stream's
    // by start time, then every group's block 0 (never streamed) after them.
    PlaybackData finish()
    {
        const std::vector<std::uint32_t> members = makeGroups();
        struct Block {
            double start;
            std::uint32_t group, j;
        };
        std::vector<Block> blocks;
        std::uint32_t blockCount = 0;
        for (std::uint32_t g = 0; g < d.groups.size(); ++g) {
            PlaybackGroup& group = d.groups[g];
            group.firstBlock = blockCount;
            blockCount = narrow(blockCount + group.keyCount + std::size_t{1});
            for (std::uint32_t j = 1; j <= group.keyCount; ++j) blocks.push_back({d.times[group.firstKey + j - 1], g, j});
        }
        std::stable_sort(blocks.begin(), blocks.end(), [](const Block& a, const Block& b) { return a.start < b.start; });
        d.blockData.assign(blockCount, 0);
        d.payload.reserve(payload.size());
        auto emit = [&](std::uint32_t g, std::uint32_t j) {
            const PlaybackGroup& group = d.groups[g];
            const std::uint32_t offset = narrow(d.payload.size());
            // The block's t_k and 1 / (t_k+1 - t_k) once, from its first record (its
            // channels share their key times, so every record has the same two), then
            // each record without them.
            if (group.members[0] == group.members[4]) {
                d.payload.insert(d.payload.end(), {0.0, 0.0});
            } else {
                const std::uint32_t first = recordData[firstRecord[members[group.members[0]]] + j];
                d.payload.insert(d.payload.end(), {payload[first], payload[first + 1]});
            }
            for (std::uint32_t m = group.members[0]; m < group.members[4]; ++m) {
                const std::uint32_t c = members[m];
                const std::uint32_t from = recordData[firstRecord[c] + j];
                d.payload.insert(d.payload.end(), payload.begin() + from + 2,
                                 payload.begin() + static_cast<std::ptrdiff_t>(from + recordSize(d.channels[c], from)));
            }
            d.blockData[group.firstBlock + j] = offset;
            return offset;
        };
        for (const Block& b : blocks) {
            d.streamStart.push_back(b.start);
            d.stream.push_back({emit(b.group, b.j), b.group});
        }
        d.streamStart.push_back(std::numeric_limits<double>::infinity());  // advance's sentinel
        for (std::uint32_t g = 0; g < d.groups.size(); ++g) emit(g, 0);
        return std::move(d);
    }

private:
    // The groups of channels with the same key times, in order of their first channel, and
    // each group's members by shape (model/detail/playback_data.h). Returns the channel of
    // each member.
    std::vector<std::uint32_t> makeGroups()
    {
        // Groups by a hash of their times (no copy of them: a large clip's times are
        // hundreds of megabytes), compared in full on a match.
        std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> byHash;
        std::vector<std::vector<std::uint32_t>> channelsOf;
        for (std::uint32_t c = 0; c < d.channels.size(); ++c) {
            const PlaybackChannel& ch = d.channels[c];
            const double* first = d.times.data() + ch.firstKey;
            std::uint64_t hash = ch.keyCount;
            for (std::uint32_t k = 0; k < ch.keyCount; ++k)
                hash = (hash ^ std::bit_cast<std::uint64_t>(first[k])) * 0x100000001b3ull;  // FNV-1a style
            std::vector<std::uint32_t>& candidates = byHash[hash];
            std::uint32_t g = 0;
            for (; g < candidates.size(); ++g) {
                const PlaybackGroup& group = d.groups[candidates[g]];
                if (group.keyCount == ch.keyCount && std::equal(first, first + ch.keyCount, d.times.data() + group.firstKey)) break;
            }
            if (g == candidates.size()) {
                PlaybackGroup group;
                group.firstKey = ch.firstKey;
                group.keyCount = ch.keyCount;
                group.lookupScale = ch.lookupScale;
                candidates.push_back(narrow(d.groups.size()));
                d.groups.push_back(group);
                channelsOf.emplace_back();
            }
            channelsOf[candidates[g]].push_back(c);
        }
        auto shape = [](const PlaybackChannel& ch) {
            return ch.mode == PlaybackMode::Slerp ? 3 : ch.lanes == 1 ? 0 : ch.lanes == 3 ? 1 : 2;
        };
        std::vector<std::uint32_t> members;
        for (std::size_t g = 0; g < d.groups.size(); ++g) {
            PlaybackGroup& group = d.groups[g];
            group.members[0] = narrow(members.size());
            for (int sh = 0; sh < 4; ++sh) {
                for (std::uint32_t c : channelsOf[g]) {
                    const PlaybackChannel& ch = d.channels[c];
                    if (shape(ch) != sh) continue;
                    members.push_back(c);
                    // A Slerp's slot is the index of its quaternion after the lanes.
                    d.memberSlot.push_back(sh == 3 ? narrow(d.polyLanes + 4 * std::size_t{ch.slot}) : ch.slot);
                    d.memberLanes.push_back(sh == 3 ? 4 : ch.lanes);
                }
                group.members[sh + 1] = narrow(members.size());
            }
        }
        return members;
    }

    // The size of the record at `offset` of the unsorted payload.
    std::size_t recordSize(const PlaybackChannel& ch, std::size_t offset) const
    {
        if (ch.mode == PlaybackMode::Slerp) return 12;
        return 3 + (payload[offset + 2] != 0 ? 4 : 2) * std::size_t{ch.lanes};
    }

    // A poly record's third header value: 1 when some lane has a square or cube term, so
    // that linear and constant segments skip them.
    void markCubic(std::size_t header, std::size_t lanes)
    {
        for (std::size_t l = 0; l < lanes; ++l) {
            const double* k = payload.data() + header + 3 + 4 * l;
            if (k[2] != 0 || k[3] != 0) payload[header + 2] = 1;
        }
    }

    PlaybackChannel& begin(PlaybackMode mode, std::size_t lanes, std::uint32_t slot, std::size_t keyCount)
    {
        PlaybackChannel ch;
        ch.mode = mode;
        ch.lanes = narrow(lanes);
        ch.slot = slot;
        ch.firstKey = narrow(d.times.size());
        ch.keyCount = narrow(keyCount);
        firstRecord.push_back(narrow(recordData.size()));
        d.channels.push_back(ch);
        return d.channels.back();
    }

    // The next record of the channel begun last.
    template <class Append>
    void record(Append append)
    {
        recordData.push_back(narrow(payload.size()));
        append();
    }

    void poly(const std::vector<const Curve*>& curves, std::size_t first, std::size_t end, std::uint32_t lane)
    {
        const auto& keys = curves[first]->keys;
        PlaybackChannel& ch = begin(PlaybackMode::Poly, end - first, lane, keys.size());
        for (const Key& k : keys) d.times.push_back(k.time);
        auto hold = [&](bool last) {
            const std::size_t header = payload.size();
            payload.insert(payload.end(), {0.0, 0.0, 0.0});
            for (std::size_t i = first; i < end; ++i)
                payload.insert(payload.end(), {last ? curves[i]->keys.back().value : curves[i]->keys.front().value, 0.0, 0.0, 0.0});
            byPower(header, end - first);
        };
        record([&] { hold(false); });
        for (std::size_t k = 0; k + 1 < keys.size(); ++k)
            record([&] {
                const std::size_t header = payload.size();
                payload.insert(payload.end(), {keys[k].time, 1 / (keys[k + 1].time - keys[k].time), 0.0});
                for (std::size_t i = first; i < end; ++i) appendSegment(curves[i]->keys, k, payload);
                markCubic(header, end - first);
                byPower(header, end - first);
            });
        record([&] { hold(true); });
        finishLookup(ch);
    }

    // One lookup entry per key interval: the segment holding the entry's start time.
    void finishLookup(PlaybackChannel& ch)
    {
        const double* t = d.times.data() + ch.firstKey;
        const std::size_t n = ch.keyCount;
        const std::size_t entries = n > 1 ? n - 1 : 1;
        const double span = t[n - 1] - t[0];
        const double scale = static_cast<double>(entries) / span;
        ch.lookupScale = span > 0 && std::isfinite(scale) ? scale : 0.0;
        std::size_t k = 0;
        for (std::size_t e = 0; e < n; ++e) {
            if (ch.lookupScale > 0) {
                const double start = t[0] + static_cast<double>(std::min(e, entries)) / ch.lookupScale;
                while (k + 2 < n && t[k + 1] <= start) ++k;
            }
            d.lookup.push_back(narrow(k));
        }
    }
};

double restWeight(const Node* node, std::size_t i)
{
    return node && i < node->weights.size() ? node->weights[i] : 0.0;
}

}  // namespace

namespace {

// Where two tracks of the clip animate the same property (validate() allows it; glTF does
// not), applyClip applies them in order and a later track's component without keys keeps
// what the earlier left: its fallback is the pose, not the rest. The builder gave such
// components the rest value; here they take the earlier value instead, by a copy of its
// slot after sampling (translation, scale, weights, properties) or, for an Euler track's
// angle, from the earlier rotation in the Euler loop.
void linkSharedTargets(const Clip& clip, const std::vector<PlaybackTrack>& tracks, detail::PlaybackData& d)
{
    // (node, kind, component or weight index) and (node, property) -> the slot holding the
    // value the latest keyed track left; rotations by node -> its quaternion's slot.
    std::map<std::tuple<int, int, std::size_t>, std::uint32_t> lanes;
    std::map<std::pair<int, std::string>, std::uint32_t> properties;
    std::map<int, std::uint32_t> rotations;
    const auto keyless = [](const Track& track, std::size_t i) {
        return i >= track.curves.size() || track.curves[i]->keys.empty();
    };
    for (std::size_t k = 0; k < tracks.size(); ++k) {
        const PlaybackTrack& t = tracks[k];
        const Track& track = *clip.tracks[k];
        if (t.node < 0 || !t.keyed) continue;  // applyPlayback leaves the pose alone
        switch (t.kind) {
        case TrackKind::Translation:
        case TrackKind::Scale:
        case TrackKind::Weights: {
            const std::size_t n = t.kind == TrackKind::Weights ? t.size : 3;
            // evaluate3: fewer than 3 curves hold the whole value.
            const bool whole = t.kind != TrackKind::Weights && track.curves.size() < 3;
            for (std::size_t i = 0; i < n; ++i) {
                const auto key = std::make_tuple(t.node, static_cast<int>(t.kind), i);
                const std::uint32_t slot = t.offset + static_cast<std::uint32_t>(i);
                const auto earlier = lanes.find(key);
                if ((whole || keyless(track, i)) && earlier != lanes.end()) d.copies.push_back({earlier->second, slot});
                lanes[key] = slot;
            }
            break;
        }
        case TrackKind::Property: {
            if (t.size == 0) break;
            const auto key = std::make_pair(t.node, t.property);
            const auto earlier = properties.find(key);
            if (keyless(track, 0) && earlier != properties.end()) d.copies.push_back({earlier->second, t.offset});
            properties[key] = t.offset;
            break;
        }
        case TrackKind::QuatRotation: rotations[t.node] = t.offset; break;
        case TrackKind::EulerRotation: {
            const auto earlier = rotations.find(t.node);
            if (earlier != rotations.end()) {
                detail::PlaybackEuler& e = d.euler[(t.offset - d.euler.front().out) / 4];
                // rotationAt: fewer than 3 curves hold all three angles, else each angle
                // without keys holds its own.
                std::uint8_t mask = 0;
                for (std::size_t i = 0; i < 3; ++i)
                    if (track.curves.size() < 3 || keyless(track, i)) mask = static_cast<std::uint8_t>(mask | (1u << i));
                e.fromCurrent = mask;
                e.current = earlier->second;
            }
            rotations[t.node] = t.offset;
            break;
        }
        }
    }
}

}  // namespace

PlaybackClip::PlaybackClip()  // built 0: no channels
{
    auto d = std::make_shared<PlaybackData>();
    d->streamStart.push_back(std::numeric_limits<double>::infinity());
    data_ = std::move(d);
}

std::size_t PlaybackClip::valueCount() const { return data_->valueCount; }
std::size_t PlaybackClip::channelCount() const { return data_->channels.size(); }

PlaybackClip::PlaybackClip(const Scene& scene, const Clip& clip)
{
    Builder b;
    const NodeLookup nodes(scene);
    enum class Space { Lanes, Slerps, Euler };
    std::vector<Space> spaces;
    tracks_.reserve(clip.tracks.size());
    for (const auto& trackCow : clip.tracks) {
        const Track& track = *trackCow;
        PlaybackTrack pt;
        pt.kind = track.kind;
        pt.node = nodes.indexOf(track.node);
        pt.keyed = track.keyCount() > 0 || track.kind == TrackKind::Weights || track.kind == TrackKind::Property;
        const Node* node = pt.node >= 0 ? &scene.nodes[static_cast<std::size_t>(pt.node)] : nullptr;
        const Node rest = node ? *node : Node{};
        std::vector<const Curve*> curves;
        for (const auto& c : track.curves) curves.push_back(&*c);
        Space space = Space::Lanes;
        switch (track.kind) {
        case TrackKind::Translation:
        case TrackKind::Scale: {
            pt.size = 3;
            const glm::dvec3 r = track.kind == TrackKind::Scale ? rest.scale : rest.translation;
            pt.offset = b.allocateLanes(3);
            if (curves.size() < 3) {  // evaluate3's rule: such a track holds the rest value
                for (std::uint32_t i = 0; i < 3; ++i) b.constant(pt.offset + i, r[static_cast<int>(i)]);
            } else {
                curves.resize(3);
                b.scalars(curves, {r.x, r.y, r.z}, pt.offset);
            }
            break;
        }
        case TrackKind::QuatRotation:
            pt.size = 4;
            if (track.rotation->keys.empty()) {
                pt.offset = b.allocateLanes(4);
                for (std::uint32_t i = 0; i < 4; ++i) b.constant(pt.offset + i, component(rest.rotation, static_cast<int>(i)));
            } else if (track.rotation->interpolation == Interpolation::Linear) {
                space = Space::Slerps;
                pt.offset = b.d.slerps++;
                b.quat(*track.rotation, pt.offset, 0);
            } else {
                pt.offset = b.allocateLanes(4);
                b.quat(*track.rotation, 0, pt.offset);
            }
            break;
        case TrackKind::EulerRotation: {
            pt.size = 4;
            // rotationAt's rule: a missing component takes the rest rotation's angle.
            const glm::dvec3 restAngles = eulerFromQuat(rest.rotation, track.order);
            const std::uint32_t angles = b.allocateLanes(3);
            if (curves.size() < 3) {
                for (std::uint32_t i = 0; i < 3; ++i) b.constant(angles + i, restAngles[static_cast<int>(i)]);
            } else {
                curves.resize(3);
                b.scalars(curves, {restAngles.x, restAngles.y, restAngles.z}, angles);
            }
            space = Space::Euler;
            pt.offset = narrow(b.d.euler.size());
            b.d.euler.push_back({angles, 0, track.order});
            break;
        }
        case TrackKind::Weights: {
            pt.size = narrow(curves.size());
            pt.offset = b.allocateLanes(curves.size());
            std::vector<double> fallback;
            for (std::size_t i = 0; i < curves.size(); ++i) fallback.push_back(restWeight(node, i));
            b.scalars(curves, fallback, pt.offset);
            break;
        }
        case TrackKind::Property:
            pt.size = curves.empty() ? 0 : 1;  // applyTrack leaves a property with no curve alone
            pt.property = track.property;
            pt.offset = b.allocateLanes(pt.size);
            if (!curves.empty()) {
                curves.resize(1);
                b.scalars(curves, {0.0}, pt.offset);
            }
            break;
        }
        spaces.push_back(space);
        tracks_.push_back(std::move(pt));
    }
    // Value slots: the lanes, then the slerped quaternions, then the Euler tracks'.
    PlaybackData& d = b.d;
    const std::uint32_t eulerBase = narrow(d.polyLanes + 4 * std::size_t{d.slerps});
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
        if (spaces[i] == Space::Slerps) tracks_[i].offset = d.polyLanes + 4 * tracks_[i].offset;
        if (spaces[i] == Space::Euler) {
            d.euler[tracks_[i].offset].out = eulerBase + 4 * tracks_[i].offset;
            tracks_[i].offset = eulerBase + 4 * tracks_[i].offset;
        }
    }
    d.valueCount = narrow(eulerBase + 4 * d.euler.size());
    linkSharedTargets(clip, tracks_, d);
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
        const PlaybackTrack& t = tracks_[i];
        if (t.node < 0 || t.size == 0 || !t.keyed) continue;
        const bool rotation = t.kind == TrackKind::QuatRotation || t.kind == TrackKind::EulerRotation;
        const detail::PlaybackApply apply{static_cast<std::uint32_t>(t.node), t.offset};
        if (rotation || t.kind == TrackKind::Translation || t.kind == TrackKind::Scale)
            d.applyNodes = std::max(d.applyNodes, std::size_t{apply.node} + 1);
        if (rotation)
            d.applyRotation.push_back(apply);
        else if (t.kind == TrackKind::Translation)
            d.applyTranslation.push_back(apply);
        else if (t.kind == TrackKind::Scale)
            d.applyScale.push_back(apply);
        else
            d.applyOther.push_back(narrow(i));
    }
    static std::atomic<std::uint64_t> builds{0};
    b.d.built = ++builds;
    data_ = std::make_shared<PlaybackData>(b.finish());
}

}  // namespace kinema
