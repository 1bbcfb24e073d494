// Curve sampling: the cost of one evaluate(Curve, t) on a curve of n keys (1,000 is the
// headline; 10 and 100,000 show how the binary search scales), for cubic and linear
// segments, with times in playback order (60 fps over keys at 30 fps) and in random order.
// The times are generated before the timed loop, so neither the RNG nor the time step is
// measured. evaluate() keeps no cursor between calls, so playback order gains only from
// caches and branch prediction.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "bench/fixtures.h"
#include "model/curve.h"

namespace kinema::bench {
namespace {

constexpr double kKeySpacing = 1.0 / 30;
constexpr double kFrame = 1.0 / 60;

enum class Order { Playback, Random };

std::vector<double> sampleTimes(const Curve& curve, Order order, Rng& rng)
{
    const double first = curve.keys.front().time, last = curve.keys.back().time;
    std::vector<double> times;
    for (std::size_t i = 0;; ++i) {
        const double t = first + static_cast<double>(i) * kFrame;
        if (t >= last) break;
        times.push_back(t);
    }
    if (order == Order::Random) {
        std::uniform_real_distribution<double> anywhere(first, last);
        std::generate(times.begin(), times.end(), [&] { return anywhere(rng); });
    }
    return times;
}

void BM_CurveSample(benchmark::State& state, Interpolation interpolation, Order order)
{
    Rng rng(42);
    const Curve curve = makeCurve(static_cast<std::size_t>(state.range(0)), interpolation, kKeySpacing, rng);
    const std::vector<double> times = sampleTimes(curve, order, rng);
    for (auto _ : state) {
        for (double t : times) {
            double value = evaluate(curve, t);
            benchmark::DoNotOptimize(value);
        }
    }
    const auto samples = static_cast<double>(times.size());
    state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(times.size()));
    state.counters["per_sample"] =
        benchmark::Counter(samples, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void keyCounts(benchmark::internal::Benchmark* b) { b->Arg(10)->Arg(1000)->Arg(100000); }

BENCHMARK_CAPTURE(BM_CurveSample, cubic_playback, Interpolation::Cubic, Order::Playback)->Apply(keyCounts);
BENCHMARK_CAPTURE(BM_CurveSample, cubic_random, Interpolation::Cubic, Order::Random)->Apply(keyCounts);
BENCHMARK_CAPTURE(BM_CurveSample, linear_playback, Interpolation::Linear, Order::Playback)->Apply(keyCounts);
BENCHMARK_CAPTURE(BM_CurveSample, linear_random, Interpolation::Linear, Order::Random)->Apply(keyCounts);

}  // namespace
}  // namespace kinema::bench
