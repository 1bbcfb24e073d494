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
#include <cmath>
#include <random>

#include "bench/playback_workload.h"
#include "model/playback.h"
#include "model/worker_pool.h"

namespace kinema::bench {
namespace {

constexpr std::size_t kNodes = kPlaybackNodes;
constexpr double kFrame = kPlaybackFrame;

const PlaybackWorkload& workload(std::size_t nodes = kNodes) { return playbackWorkload(nodes); }

void perNode(benchmark::State& state, std::size_t nodes)
{
    state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(nodes));
    using benchmark::Counter;
    state.counters["per_node"] =
        Counter(static_cast<double>(nodes), Counter::kIsIterationInvariantRate | Counter::kInvert);
}

void BM_PlaybackNaive(benchmark::State& state)
{
    const PlaybackWorkload& w = workload();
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
    const PlaybackWorkload& w = workload();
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
    const PlaybackWorkload& w = workload();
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
    const PlaybackWorkload& w = workload();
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
    const PlaybackWorkload& w = workload(static_cast<std::size_t>(state.range(0)));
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
