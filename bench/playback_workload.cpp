// The playback benchmarks' workload and naive evaluation (bench/playback_workload.h).
#include "bench/playback_workload.h"

#include <algorithm>
#include <map>

#include "bench/fixtures.h"
#include "model/evaluate.h"

namespace kinema::bench {

PlaybackWorkload::PlaybackWorkload(std::size_t nodes)
    : scene(makeScene(nodes)),
      clip(makeTrsClip(scene, kPlaybackKeys, kPlaybackKeySpacing, RotationTracks::Quaternion, 7, Interpolation::Linear))
{
}

const PlaybackWorkload& playbackWorkload(std::size_t nodes)
{
    static std::map<std::size_t, PlaybackWorkload> built;  // benchmarks run on one thread
    auto it = built.find(nodes);
    if (it == built.end()) it = built.emplace(nodes, PlaybackWorkload(nodes)).first;
    return it->second;
}

NaiveClip naiveClip(const Scene& scene, const Clip& clip)
{
    NaiveClip naive;
    const ClipBinding binding = bindClip(scene, clip);
    for (std::size_t i = 0; i < clip.tracks.size(); ++i) {
        const Track& track = *clip.tracks[i];
        if (track.kind == TrackKind::QuatRotation) {
            NaiveClip::Rotation r{binding.nodeIndex[i], {}, {}};
            for (const QuatKey& k : track.rotation->keys) {
                r.times.push_back(k.time);
                r.values.push_back(k.value);
            }
            naive.rotations.push_back(std::move(r));
            continue;
        }
        NaiveClip::Scalars s;
        s.node = binding.nodeIndex[i];
        s.kind = track.kind;
        for (int c = 0; c < 3; ++c)
            for (const Key& k : track.curves[static_cast<std::size_t>(c)]->keys) {
                s.times[c].push_back(k.time);
                s.values[c].push_back(k.value);
            }
        naive.vectors.push_back(std::move(s));
    }
    return naive;
}

namespace {

// The segment holding t and the fraction along it, by binary search; false outside.
bool locate(const std::vector<double>& times, double t, std::size_t& k, double& s)
{
    if (!(t > times.front()) || t >= times.back()) {
        k = t >= times.back() ? times.size() - 1 : 0;
        return false;
    }
    k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    s = (t - times[k]) / (times[k + 1] - times[k]);
    return true;
}

}  // namespace

void sampleNaive(const NaiveClip& clip, double t, Pose& pose)
{
    for (const auto& v : clip.vectors) {
        glm::dvec3 x;
        for (int c = 0; c < 3; ++c) {
            std::size_t k;
            double s;
            x[c] = locate(v.times[c], t, k, s) ? v.values[c][k] * (1 - s) + v.values[c][k + 1] * s : v.values[c][k];
        }
        NodePose& node = pose.nodes[static_cast<std::size_t>(v.node)];
        (v.kind == TrackKind::Scale ? node.scale : node.translation) = x;
    }
    for (const auto& r : clip.rotations) {
        std::size_t k;
        double s;
        pose.nodes[static_cast<std::size_t>(r.node)].rotation =
            locate(r.times, t, k, s) ? slerpFlat(r.values[k], r.values[k + 1], s) : r.values[k];
    }
}

}  // namespace kinema::bench
