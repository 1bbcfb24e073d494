#pragma once
// The layout behind model/playback.h.
//
// A channel's records, j = 0 .. keyCount: j = 0 holds the first key (before t_0),
// j = k + 1 is segment k (from t_k), j = keyCount holds the last key (from t_n-1).
// Record payloads (in a block, t_k and 1 / (t_k+1 - t_k) come once, before its records;
// a hold has t_k = 0 and 1 / (t_k+1 - t_k) = 0):
//   Poly (lanes L): cubic (0: every c2 and c3 is 0), then the coefficients by power, L of
//     each: c0[L], c1[L], c2[L], c3[L] (so that the lanes of one power are adjacent and
//     the compiler pairs them), c2 and c3 left out when cubic is 0 (linear and constant
//     segments: 1 + 2L values, not 1 + 4L).
//   Slerp: m (4), n (4), theta, lerp. The slerp is centred on
//     the segment's middle: with y = (s - 1/2) theta, q = m cos y + n sin y, where m is
//     the slerp at s = 1/2 and n its orthogonal unit direction, so |y| <= theta / 2 <=
//     pi / 4 and short series for sin and cos are exact to 1e-10. lerp 1 is three.js
//     slerpFlat's branch for near-equal ends: q = normalise(m + s n), m = a, n = b - a.
//
// Channels whose key times are the same (the curves of a sampled export, every track of
// a baked clip) form one group: a group's block j is t_k and 1 / (t_k+1 - t_k), then the
// records j of its channels side by side, so one cursor, one s and one stream entry serve
// them all. (The builder keeps both in every record until it lays out the blocks: 16
// bytes a record that playback, bound by reading the blocks, no longer reads.) The stream lists the
// blocks j >= 1 of every group by start time (ties in group, then segment order), so the
// latest started block of a group is its current one.
#include <cstdint>
#include <vector>

#include "model/rotation.h"

namespace kinema::detail {

enum class PlaybackMode : std::uint8_t { Poly, Slerp };

struct PlaybackChannel {
    PlaybackMode mode = PlaybackMode::Poly;
    std::uint32_t lanes = 1;      // Poly: lanes from `slot`; Slerp: 1 quaternion
    std::uint32_t slot = 0;       // Poly: first lane; Slerp: index of the quaternion
    std::uint32_t firstKey = 0;   // into times and lookup
    std::uint32_t keyCount = 0;   // 0: a constant (only record 0)
    double lookupScale = 0;       // lookup entries per second
};

// Channels with the same key times. Its members are [members[0], members[4]) of
// PlaybackData's member arrays, by shape: Poly of 1 lane up to members[1], of 3 up to
// members[2], of other counts up to members[3], then Slerp; so are its blocks' records.
struct PlaybackGroup {
    std::uint32_t firstKey = 0;    // its first channel's times and lookup
    std::uint32_t keyCount = 0;
    double lookupScale = 0;
    std::uint32_t firstBlock = 0;  // into blockData: keyCount + 1 blocks
    std::uint32_t members[5] = {};
};

struct PlaybackEuler {
    std::uint32_t angles = 0;  // first of 3 poly lanes: x, y, z
    std::uint32_t out = 0;     // value slot of the quaternion
    EulerOrder order = EulerOrder::XYZ;
    // An earlier track of the clip rotates the same node and this one misses components
    // (bit i: angle i has no curve with keys): those angles are the earlier rotation's in
    // this order, taken from its quaternion at `current` (rotationAt's rule, whose rest is
    // the pose as the earlier track left it).
    std::uint8_t fromCurrent = 0;
    std::uint32_t current = 0;
};

// A value slot that takes another's value after sampling: a component with no keys of a
// track whose property an earlier track of the clip also animates (applyTrack's
// fallback is the pose as the earlier track left it, not the rest).
struct PlaybackCopy {
    std::uint32_t from = 0, to = 0;
};

// A keyed, bound translation, rotation or scale track, for applyPlayback's loops.
struct PlaybackApply {
    std::uint32_t node = 0;
    std::uint32_t offset = 0;
};

struct PlaybackData {
    std::uint64_t built = 0;  // unique per built clip (so a context never trusts stale cursors)
    std::vector<PlaybackChannel> channels;
    std::vector<double> times;            // each channel's key times
    std::vector<std::uint32_t> lookup;    // per key interval: the segment its start is in
    std::vector<PlaybackGroup> groups;
    std::vector<double> payload;          // blocks, the stream's in stream order
    std::vector<std::uint32_t> blockData;   // per group block: offset into payload
    struct StreamRecord {
        std::uint32_t data = 0;     // offset into payload
        std::uint32_t group = 0;
    };
    std::vector<double> streamStart;      // the stream's records: start time, ascending; then +inf
    std::vector<StreamRecord> stream;
    // Per group member (a channel), in block order: the first value slot it writes and
    // its lanes (4 for a Slerp).
    std::vector<std::uint32_t> memberSlot, memberLanes;
    std::vector<std::uint32_t> normalise;   // first lanes of cubic quaternions
    std::vector<PlaybackCopy> copies;       // in track order, before the Euler tracks
    std::vector<PlaybackEuler> euler;
    std::vector<PlaybackApply> applyTranslation, applyRotation, applyScale;
    std::size_t applyNodes = 0;             // 1 + the largest node they write
    std::vector<std::uint32_t> applyOther;  // indices of the other keyed, bound tracks
    std::uint32_t polyLanes = 0;   // value slots [0, polyLanes)
    std::uint32_t slerps = 0;      // then 4 slots per slerped quaternion
    std::uint32_t valueCount = 0;  // then 4 per Euler track's quaternion
};

// A context's cursors: where each group's current block is.
struct PlaybackState {
    std::uint64_t built = 0;  // PlaybackData::built of the clip the cursors are for
    double time = 0;
    bool seeked = false;
    std::size_t next = 0;  // the first stream record not started at `time`
    std::vector<std::uint32_t> current;  // per group: offset of its current block in payload
};

}  // namespace kinema::detail
