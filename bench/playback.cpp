// The playback runtime (model/playback.h) against a straightforward evaluation, on the
// issue's workload: one iteration is one 60 fps frame of a clip of 1,000 nodes x
// translation, rotation, scale x 100 keys (LINEAR, keys at 30 Hz, seeded smooth random
// walks, looping), single-threaded, written into a Pose that is reused.
//   BM_PlaybackNaive: a binary search per channel per sample, then lerp or slerp
//     (three.js's slerpFlat), from plain per-curve arrays of times and values.
//   BM_PlaybackRuntime: samplePlayback + applyPlayback with one context.
//   BM_PlaybackSampleOnly: samplePlayback alone, for 1,000 nodes and for 10 (in cache).
//   BM_PlaybackScrub: the runtime at random times (a user dragging the playhead).
//   BM_PlaybackCharacters: 100 characters playing the same clip at different times, one
//     context each, on 1 or 2 threads (model/worker_pool.h).
// Figures per node-sample (one node's TRS) in docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include "bench/fixtures.h"
#include "model/evaluate.h"
#include "model/playback.h"
#include "model/worker_pool.h"

namespace kinema::bench {
namespace {

constexpr std::size_t kNodes = 1000;
constexpr std::size_t kKeys = 100;
constexpr double kKeySpacing = 1.0 / 30;
constexpr double kFrame = 1.0 / 60;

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

struct Workload {
    explicit Workload(std::size_t nodes) : scene(makeScene(nodes)) {}
    Scene scene;
    Clip clip = makeTrsClip(scene, kKeys, kKeySpacing, RotationTracks::Quaternion, 7, Interpolation::Linear);
};

const Workload& workload(std::size_t nodes = kNodes)
{
    static const Workload big(kNodes), small(10);
    return nodes == kNodes ? big : small;
}

void perNode(benchmark::State& state, std::size_t nodes)
{
    state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(nodes));
    using benchmark::Counter;
    state.counters["per_node"] =
        Counter(static_cast<double>(nodes), Counter::kIsIterationInvariantRate | Counter::kInvert);
}

void BM_PlaybackNaive(benchmark::State& state)
{
    const Workload& w = workload();
    const NaiveClip naive = naiveClip(w.scene, w.clip);
    Pose pose = restPose(w.scene);
    double t = 0;
    for (auto _ : state) {
        sampleNaive(naive, t, pose);
        benchmark::DoNotOptimize(pose.nodes.data());
        benchmark::ClobberMemory();
        t += kFrame;
        if (t > w.clip.duration) t -= w.clip.duration;
    }
    perNode(state, kNodes);
}

void BM_PlaybackRuntime(benchmark::State& state)
{
    const Workload& w = workload();
    const PlaybackClip playback(w.scene, w.clip);
    PlaybackContext context;
    Pose pose = restPose(w.scene);
    double t = 0;
    for (auto _ : state) {
        samplePlayback(playback, t, context);
        applyPlayback(playback, context, pose);
        benchmark::DoNotOptimize(pose.nodes.data());
        benchmark::ClobberMemory();
        t += kFrame;
        if (t > w.clip.duration) t -= w.clip.duration;
    }
    perNode(state, kNodes);
}

void BM_PlaybackScrub(benchmark::State& state)
{
    const Workload& w = workload();
    const PlaybackClip playback(w.scene, w.clip);
    PlaybackContext context;
    Pose pose = restPose(w.scene);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> time(0, w.clip.duration);
    std::vector<double> times(4096);
    for (double& t : times) t = time(rng);
    std::size_t i = 0;
    for (auto _ : state) {
        samplePlayback(playback, times[i++ & 4095], context);
        applyPlayback(playback, context, pose);
        benchmark::DoNotOptimize(pose.nodes.data());
        benchmark::ClobberMemory();
    }
    perNode(state, kNodes);
}

void BM_PlaybackCharacters(benchmark::State& state)
{
    constexpr std::size_t kCharacters = 100;
    const Workload& w = workload();
    const PlaybackClip playback(w.scene, w.clip);
    std::vector<PlaybackContext> contexts(kCharacters);
    std::vector<Pose> poses(kCharacters, restPose(w.scene));
    WorkerPool pool(static_cast<unsigned>(state.range(0)));
    double t = 0;
    for (auto _ : state) {
        pool.run(kCharacters, [&](std::size_t c) {
            // Each character is a quarter second behind the one before it.
            double local = t + 0.25 * static_cast<double>(c);
            local -= w.clip.duration * std::floor(local / w.clip.duration);
            samplePlayback(playback, local, contexts[c]);
            applyPlayback(playback, contexts[c], poses[c]);
        });
        benchmark::ClobberMemory();
        t += kFrame;
        if (t > w.clip.duration) t -= w.clip.duration;
    }
    perNode(state, kNodes * kCharacters);
}

void BM_PlaybackSampleOnly(benchmark::State& state)
{
    const Workload& w = workload(static_cast<std::size_t>(state.range(0)));
    const PlaybackClip playback(w.scene, w.clip);
    PlaybackContext context;
    double t = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(samplePlayback(playback, t, context));
        benchmark::ClobberMemory();
        t += kFrame;
        if (t > w.clip.duration) t -= w.clip.duration;
    }
    perNode(state, w.scene.nodes.size());
}
BENCHMARK(BM_PlaybackNaive);
BENCHMARK(BM_PlaybackRuntime);
BENCHMARK(BM_PlaybackSampleOnly)->ArgName("nodes")->Arg(1000)->Arg(10);
BENCHMARK(BM_PlaybackScrub);
BENCHMARK(BM_PlaybackCharacters)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime();

}  // namespace
}  // namespace kinema::bench
