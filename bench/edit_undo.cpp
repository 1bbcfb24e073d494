// Edit + undo on a document of exactly 1,000,000 keys: the time of one key edit, its
// History::push and History::undo, and what a history entry costs in heap bytes next to
// the whole document, which shows the structural sharing of model/cow.h at work.
//
// Two layouts of the same 1,000,000 keys (10 curves x 100 keys per node): one clip over
// 1,000 nodes, and 10 clips over a 100-node scene. An edit copies its curve, its track
// and its clip's vector of track handles, so the layouts show what the entry's size
// depends on.
//
// Counters (bytes are heap bytes requested through operator new, bench/alloc_counter.h):
//   doc_bytes   the whole document
//   curve_bytes one curve of 100 keys, shared handle included
//   entry_bytes allocated by one edit + push (temporaries included)
//   entry_kept  still alive per entry in a history of 100 edits without undo
//   allocs      operator new calls per edit + push
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench/alloc_counter.h"
#include "bench/fixtures.h"
#include "model/edits.h"
#include "model/history.h"

namespace kinema::bench {
namespace {

constexpr std::size_t kTotalKeys = 1'000'000;
constexpr std::size_t kNodes = 1000;
constexpr std::size_t kKeysPerCurve = 100;
constexpr std::size_t kCurvesPerNode = 10;
constexpr std::size_t kKeptEntries = 100;
static_assert(kNodes * kCurvesPerNode * kKeysPerCurve == kTotalKeys);

enum class Edit { SetKeyValue, MoveKey };

// One edit's address and arguments, drawn before the timed loop.
struct Target {
    CurveRef curve;
    std::size_t key = 0;
    double value = 0;
};

struct Fixture {
    Document doc;
    std::size_t keys = 0;
    double docBytes = 0;
    double curveBytes = 0;
    std::vector<Target> targets;
};

const Fixture& fixture(std::size_t clips)
{
    static std::map<std::size_t, std::unique_ptr<Fixture>> built;
    auto& slot = built[clips];
    if (slot) return *slot;
    slot = std::make_unique<Fixture>();
    Fixture& f = *slot;
    AllocStats docStats;
    {
        AllocCounter counting(docStats);
        f.doc = makeDocument(clips, kNodes / clips, kKeysPerCurve, 1);
    }
    f.docBytes = docStats.retained();
    f.keys = keyCount(f.doc);

    AllocStats curveStats;
    {
        AllocCounter counting(curveStats);
        const Cow<Curve> copy(curveAt(f.doc, {0, 0, 0}));
        benchmark::DoNotOptimize(copy);
    }
    f.curveBytes = static_cast<double>(curveStats.allocated);

    // Random curves anywhere in the document, interior keys, so the caches see what an
    // animator clicking around would give them.
    Rng rng(2);
    std::uniform_int_distribution<std::size_t> clip(0, clips - 1), track(0, 4 * (kNodes / clips) - 1);
    std::uniform_int_distribution<std::size_t> key(1, kKeysPerCurve - 2);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    f.targets.resize(1024);
    for (Target& target : f.targets) {
        target.curve.clip = clip(rng);
        target.curve.track = track(rng);
        const std::size_t curves = trackAt(f.doc, target.curve.trackRef()).curves.size();
        target.curve.curve = std::uniform_int_distribution<std::size_t>(0, curves - 1)(rng);
        target.key = key(rng);
        target.value = value(rng);
    }
    return f;
}

Document apply(Edit edit, const Document& doc, const Target& target)
{
    switch (edit) {
    case Edit::SetKeyValue: return setKeyValue(doc, target.curve, target.key, target.value);
    case Edit::MoveKey:
        // A small drag step: a fraction of the key spacing in time, so the key keeps its
        // place, and some value.
        return moveKeys(doc, target.curve, {target.key}, 0.001, 0.01 * target.value).doc;
    }
    return doc;
}

const char* label(Edit edit) { return edit == Edit::SetKeyValue ? "Set key value" : "Move key"; }

void BM_EditPushUndo(benchmark::State& state, Edit edit)
{
    const Fixture& f = fixture(static_cast<std::size_t>(state.range(0)));
    if (f.keys != kTotalKeys) {
        state.SkipWithError(("the document has " + std::to_string(f.keys) + " keys, not 1,000,000").c_str());
        return;
    }
    History history(f.doc);
    AllocStats perEdit;
    std::size_t i = 0;
    for (auto _ : state) {
        const Target& target = f.targets[i++ % f.targets.size()];
        {
            AllocCounter counting(perEdit);
            history.push(apply(edit, history.current(), target), label(edit));
        }
        history.undo();
    }
    if (history.current() != f.doc) state.SkipWithError("undo did not give the original document back");

    // Memory that stays per entry: a history of edits one after another, never undone.
    AllocStats kept;
    {
        History growing(f.doc);
        {
            AllocCounter counting(kept);
            for (std::size_t e = 0; e < kKeptEntries; ++e)
                growing.push(apply(edit, growing.current(), f.targets[e]), label(edit));
        }
    }

    using benchmark::Counter;
    state.counters["doc_bytes"] = f.docBytes;
    state.counters["curve_bytes"] = f.curveBytes;
    state.counters["entry_bytes"] = Counter(static_cast<double>(perEdit.allocated), Counter::kAvgIterations);
    state.counters["entry_kept"] = kept.retained() / static_cast<double>(kKeptEntries);
    state.counters["allocs"] = Counter(static_cast<double>(perEdit.allocations), Counter::kAvgIterations);
}

BENCHMARK_CAPTURE(BM_EditPushUndo, set_key_value, Edit::SetKeyValue)->ArgName("clips")->Arg(1)->Arg(10);
BENCHMARK_CAPTURE(BM_EditPushUndo, move_key, Edit::MoveKey)->ArgName("clips")->Arg(1)->Arg(10);

}  // namespace
}  // namespace kinema::bench
