// Blend-graph evaluation at playback (issue 5): two clips crossfading (a timed fade over
// the whole clip, so both always contribute) plus an additive layer, over 1,000 nodes with
// translation, rotation and scale tracks of 100 keys per curve (bench/graph_fixture.h),
// at 60 fps. One iteration is one frame: GraphEvaluator::evaluate into a reused Pose with
// a reused GraphScratch. Beside it the same evaluator on a one-Clip graph, and
// BM_PoseEvaluation (pose_evaluation.cpp) for applyClip alone. The figure is per
// node-sample (one node's full TRS at one time, all three clips blended).
#include <benchmark/benchmark.h>

#include "bench/alloc_counter.h"
#include "bench/graph_fixture.h"
#include "graph/evaluate_graph.h"

namespace kinema::bench {
namespace {

constexpr double kFrame = 1.0 / 60;

void run(benchmark::State& state, const Document& doc)
{
    const auto nodes = static_cast<std::size_t>(state.range(0));
    const GraphEvaluator graph(doc, *doc.graphs[0]);
    const double duration = doc.clips[0]->duration;
    GraphScratch scratch;
    Pose pose;
    graph.evaluate(0, scratch, pose);  // buffers sized once, as a viewport would
    double t = 0;
    AllocStats heap;
    {
        AllocCounter counting(heap);
        for (auto _ : state) {
            graph.evaluate(t, scratch, pose);
            benchmark::DoNotOptimize(pose.nodes.data());
            benchmark::ClobberMemory();
            t += kFrame;
            if (t > duration) t -= duration;
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(nodes));
    using benchmark::Counter;
    state.counters["per_node"] = Counter(static_cast<double>(nodes), Counter::kIsIterationInvariantRate | Counter::kInvert);
    state.counters["allocs"] = Counter(static_cast<double>(heap.allocations), Counter::kAvgIterations);
}

void BM_GraphCrossfadeAdditive(benchmark::State& state)
{
    run(state, makeGraphDocument(static_cast<std::size_t>(state.range(0))));
}

void BM_GraphSingleClip(benchmark::State& state)
{
    run(state, makeSingleClipGraphDocument(static_cast<std::size_t>(state.range(0))));
}

BENCHMARK(BM_GraphCrossfadeAdditive)->ArgName("nodes")->Arg(1000);
BENCHMARK(BM_GraphSingleClip)->ArgName("nodes")->Arg(1000);

}  // namespace
}  // namespace kinema::bench
