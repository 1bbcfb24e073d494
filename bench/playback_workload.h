#pragma once
// The playback benchmarks' workload (issue 13): a clip of 1,000 nodes x translation,
// rotation, scale x 100 keys (LINEAR curves and LINEAR quaternions, keys at 30 Hz,
// seeded smooth random walks, looping), and the straightforward evaluation the runtime
// is measured against. Shared by bench/playback.cpp (kinema-bench) and
// bench/playback_frames.cpp (a fixed number of frames, for callgrind).
#include <cstddef>
#include <vector>

#include "model/clip.h"
#include "model/pose.h"
#include "model/rotation.h"
#include "model/scene.h"

namespace kinema::bench {

constexpr std::size_t kPlaybackNodes = 1000;
constexpr std::size_t kPlaybackKeys = 100;
constexpr double kPlaybackKeySpacing = 1.0 / 30;
constexpr double kPlaybackFrame = 1.0 / 60;

struct PlaybackWorkload {
    explicit PlaybackWorkload(std::size_t nodes);
    Scene scene;
    Clip clip;
};

// The workload of 1,000 nodes, or of another size (built once per size asked).
const PlaybackWorkload& playbackWorkload(std::size_t nodes = kPlaybackNodes);

// The straightforward form: each channel's times and values in their own arrays.
struct NaiveClip {
    struct Scalars {
        int node = -1;
        TrackKind kind = TrackKind::Translation;
        std::vector<double> times[3], values[3];
    };
    struct Rotation {
        int node = -1;
        std::vector<double> times;
        std::vector<Quat> values;
    };
    std::vector<Scalars> vectors;
    std::vector<Rotation> rotations;
};

NaiveClip naiveClip(const Scene& scene, const Clip& clip);

// Per channel a binary search (std::upper_bound) for t, then lerp or three.js's
// slerpFlat, written into pose.
void sampleNaive(const NaiveClip& clip, double t, Pose& pose);

}  // namespace kinema::bench
