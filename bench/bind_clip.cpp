// Binding a clip to a scene (bindClip): done once per (scene, clip) so that playback never
// searches node ids, but redone whenever the scene or the clip's tracks change. Three TRS
// tracks per node; the figure to watch is how it grows with the node count.
#include <benchmark/benchmark.h>

#include "bench/fixtures.h"
#include "model/evaluate.h"

namespace kinema::bench {
namespace {

void BM_BindClip(benchmark::State& state)
{
    const auto nodes = static_cast<std::size_t>(state.range(0));
    const Scene scene = makeScene(nodes);
    const Clip clip = makeTrsClip(scene, 2, 1.0 / 30, RotationTracks::Quaternion, 3);
    for (auto _ : state) {
        ClipBinding binding = bindClip(scene, clip);
        benchmark::DoNotOptimize(binding.nodeIndex.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(clip.tracks.size()));
    state.counters["per_track"] = benchmark::Counter(static_cast<double>(clip.tracks.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

BENCHMARK(BM_BindClip)->ArgName("nodes")->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace kinema::bench
