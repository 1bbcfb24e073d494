#pragma once
// The playback form of a clip: editable data (model/clip.h), then a builder, then this
// runtime form, as the fastest runtimes do (ozz: RawAnimation -> AnimationBuilder ->
// Animation, SamplingJob::Context). Evaluation equals model/evaluate.h's within 1e-6
// (tests/model/playback_test.cpp: 1e-8 in practice), and a frame costs a fraction of it.
//
// The layout (model/detail/playback_data.h):
// - Curves of one track that share their key times are one channel (3 lanes for a
//   vector, 4 for a quaternion). Every scalar segment is kept as its cubic in
//   s = (t - t_k) / (t_k+1 - t_k), stored power by power (linear and constant segments
//   without their zero square and cube terms); a hold before the first key or from the
//   last is a record with s = 0. A LINEAR quaternion segment is kept centred on its
//   middle, slerp(a, b, s) = m cos y + n sin y with y = (s - 1/2) theta, so that short
//   series give sin and cos (three.js slerpFlat's shortest path; its lerp-and-normalise
//   branch where the dot is 0.9995 or more is kept as such).
// - Channels with the same key times (every curve of a sampled or baked clip) form a
//   group: the records of one segment of all its channels lie side by side, and the
//   group has one cursor, one s per frame and one entry in the stream.
// - The groups' segments form one stream sorted by the time they start, as ozz sorts its
//   keys: playing forward reads the stream in order and moves each group that starts a
//   segment to it; a frame then evaluates every group's current records in memory order.
// - Going backward, or jumping far, reseeks: each group finds its segment through a
//   table of one entry per key interval (O(1) for evenly spaced keys).
//
// A PlaybackClip is immutable and shared; each playing instance owns a PlaybackContext,
// so one clip plays on any number of threads. A curve without keys takes the bound
// node's rest value, as evaluate.h's fallback does when a clip is applied over the rest
// pose; a track without any key changes nothing. Where an earlier track of the clip
// animates the same property (validate() allows it, glTF does not), the curve without
// keys takes the earlier track's value instead, as applyClip leaves it (an Euler angle:
// the earlier rotation's, in this track's order).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/clip.h"
#include "model/pose.h"
#include "model/scene.h"
#include "model/track.h"

namespace kinema {

namespace detail {
struct PlaybackData;
struct PlaybackState;
}  // namespace detail

// Where one track's value lands in PlaybackContext::values: translation and scale 3
// doubles, rotation 4 (x, y, z, w), weights one per curve, a property 1.
struct PlaybackTrack {
    std::uint32_t offset = 0;
    std::uint32_t size = 0;
    int node = -1;  // scene index; -1: the track's node is not in the scene
    TrackKind kind = TrackKind::Translation;
    std::string property;  // Property tracks
    bool keyed = true;     // false: no curve has a key, so applyPlayback leaves the pose alone
};

class PlaybackClip {
public:
    PlaybackClip();
    // The builder: binds the clip's tracks to the scene and lays out their keys.
    PlaybackClip(const Scene& scene, const Clip& clip);

    const std::vector<PlaybackTrack>& tracks() const { return tracks_; }
    std::size_t valueCount() const;
    std::size_t channelCount() const;
    const detail::PlaybackData& data() const { return *data_; }

private:
    std::shared_ptr<const detail::PlaybackData> data_;
    std::vector<PlaybackTrack> tracks_;
};

// One playing instance: the segments its channels are in, and the sampled values.
class PlaybackContext {
public:
    PlaybackContext();
    ~PlaybackContext();
    PlaybackContext(PlaybackContext&&) noexcept;
    PlaybackContext& operator=(PlaybackContext&&) noexcept;

    std::vector<double> values;
    detail::PlaybackState& state() { return *state_; }

private:
    std::unique_ptr<detail::PlaybackState> state_;
};

// Samples every track at t into context.values (sized on first use; no allocation
// after that). Returns context.values.data().
const double* samplePlayback(const PlaybackClip& clip, double t, PlaybackContext& context);

// Writes the sampled values into pose as applyClip does: every keyed, bound track
// replaces the property it animates.
void applyPlayback(const PlaybackClip& clip, const PlaybackContext& context, Pose& pose);

}  // namespace kinema
