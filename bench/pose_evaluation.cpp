// Pose evaluation at playback: 1,000 nodes (and 10, a reference whose data fits in
// cache), each with translation, rotation and scale tracks of 100 keys per curve, played
// at 60 fps (t advances by 1/60 s and wraps at the clip duration). One iteration is one
// frame: applyClip over all nodes into a Pose that is reused, with the binding built once
// outside the loop, as a viewport would. The figure is per node-sample (one node's full
// TRS at one time); `allocs` is operator new calls per frame.
#include <benchmark/benchmark.h>

#include "bench/alloc_counter.h"
#include "bench/fixtures.h"
#include "model/evaluate.h"

namespace kinema::bench {
namespace {

constexpr std::size_t kKeys = 100;
constexpr double kKeySpacing = 1.0 / 30;
constexpr double kFrame = 1.0 / 60;

void BM_PoseEvaluation(benchmark::State& state, RotationTracks rotation)
{
    const auto nodes = static_cast<std::size_t>(state.range(0));
    const Scene scene = makeScene(nodes);
    const Clip clip = makeTrsClip(scene, kKeys, kKeySpacing, rotation, 7);
    const ClipBinding binding = bindClip(scene, clip);
    Pose pose = restPose(scene);
    double t = 0;
    AllocStats heap;  // a frame should not allocate: a viewport plays this every frame
    {
        AllocCounter counting(heap);
        for (auto _ : state) {
            applyClip(clip, binding, t, pose);
            benchmark::DoNotOptimize(pose.nodes.data());
            benchmark::ClobberMemory();
            t += kFrame;
            if (t > clip.duration) t -= clip.duration;
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(nodes));
    using benchmark::Counter;
    state.counters["per_node"] =
        Counter(static_cast<double>(nodes), Counter::kIsIterationInvariantRate | Counter::kInvert);
    state.counters["allocs"] = Counter(static_cast<double>(heap.allocations), Counter::kAvgIterations);
}

BENCHMARK_CAPTURE(BM_PoseEvaluation, quat_linear, RotationTracks::Quaternion)->ArgName("nodes")->Arg(1000)->Arg(10);
BENCHMARK_CAPTURE(BM_PoseEvaluation, euler_cubic, RotationTracks::Euler)->ArgName("nodes")->Arg(1000)->Arg(10);

}  // namespace
}  // namespace kinema::bench
