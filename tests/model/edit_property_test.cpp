// Never lose work (docs/RELIABILITY.md), edits and undo at scale: random valid edits of
// every kind in model/edits.h and model/blend_graph_edits.h (keys inserted, moved, deleted,
// slopes, tangent modes, interpolation, quaternion keys, tracks and clips added, renamed
// and removed, clip fps, scene nodes, graphs, graph nodes, parameters, positions and
// edges) go through History with random undo, redo and goTo in between. A separately kept
// list of deep-copied snapshots is the reference: after every step the history's current
// document equals the snapshot the list says, value for value (operator== on copies that
// share nothing), and at the end of each sequence undoing everything gives back the
// initial document exactly and redoing everything the final one.
//
// Size: 100,000 edits by default (the count; about 0.9 s here), in which every edit kind
// takes part hundreds of times; 500,000 with KINEMA_STRESS=1. The seed is printed on
// failure; KINEMA_SEED=<n> repeats a run.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "model/history.h"
#include "model/validate.h"
#include "tests/model/random_edits.h"

namespace kinema {
namespace {

using namespace kinema::testing;

bool stress() { return std::getenv("KINEMA_STRESS") && std::string(std::getenv("KINEMA_STRESS")) == "1"; }

unsigned seedFromEnvironment()
{
    if (const char* s = std::getenv("KINEMA_SEED")) return static_cast<unsigned>(std::strtoul(s, nullptr, 0));
    return std::random_device{}();
}

// The reference: a list of snapshots and the index of the current one, with the rules of a
// history without gestures (every push commits): a push drops what is after the current
// entry and appends.
struct Snapshots {
    std::vector<Document> docs;
    std::size_t index = 0;
};

TEST(EditPropertyAtScale, RandomEditsWithUndoRedoAndGoToMatchTheSnapshots)
{
    const unsigned seed = seedFromEnvironment();
    const int totalEdits = stress() ? 500000 : 100000;
    SCOPED_TRACE("seed " + std::to_string(seed) + " (KINEMA_SEED=" + std::to_string(seed) + " repeats this run)");
    Rng r(seed);
    std::array<int, kEditKinds> used{};
    int edits = 0, undos = 0, redos = 0, jumps = 0, sequences = 0;
    while (edits < totalEdits) {
        SCOPED_TRACE("sequence " + std::to_string(sequences) + ", after " + std::to_string(edits) + " edits");
        ++sequences;
        const Document original = randomDoc(r);
        History history(original);
        Snapshots ref{{deepClone(original)}, 0};
        // Long sequences, so documents grow (clips, tracks, graphs) and undo reaches far.
        const int steps = r.between(100, 400);
        for (int step = 0; step < steps && edits < totalEdits; ++step) {
            const int op = r.between(0, 9);
            if (op < 6) {
                std::string label;
                Document next = randomEdit(history.current(), r, used, label);
                const auto problems = validate(next);
                ASSERT_TRUE(problems.empty()) << "step " << step << " (" << label << "): " << problems[0].where << ": "
                                              << problems[0].what;
                ref.docs.resize(ref.index + 1);
                ref.docs.push_back(deepClone(next));
                ++ref.index;
                history.push(std::move(next), label);
                ++edits;
            } else if (op < 8) {
                ASSERT_EQ(history.undo(), ref.index > 0) << "step " << step;
                if (ref.index > 0) --ref.index;
                ++undos;
            } else if (op < 9) {
                ASSERT_EQ(history.redo(), ref.index + 1 < ref.docs.size()) << "step " << step;
                if (ref.index + 1 < ref.docs.size()) ++ref.index;
                ++redos;
            } else {
                const std::size_t to = r.index(ref.docs.size());
                ASSERT_EQ(history.goTo(to), to != ref.index) << "step " << step << ": goTo(" << to << ") from " << ref.index;
                ref.index = to;
                ++jumps;
            }
            ASSERT_EQ(history.size(), ref.docs.size()) << "step " << step;
            ASSERT_EQ(history.index(), ref.index) << "step " << step;
            ASSERT_EQ(history.current(), ref.docs[ref.index]) << "step " << step;
        }
        // Undo everything: the initial document, exactly; redo everything: the final one.
        while (history.undo()) {
        }
        ASSERT_EQ(history.index(), 0u);
        ASSERT_EQ(history.current(), deepClone(original));
        for (std::size_t i = 1; i < ref.docs.size(); ++i) {
            ASSERT_TRUE(history.redo());
            ASSERT_EQ(history.current(), ref.docs[i]) << "redo " << i;
        }
        ASSERT_FALSE(history.redo());
        ASSERT_EQ(history.current(), ref.docs.back());
    }
    EXPECT_EQ(edits, totalEdits);
    EXPECT_GT(undos + redos + jumps, totalEdits / 3);
    // Every kind of edit took part, many times (each is drawn with probability 1/33 when it
    // applies; graph edits need a graph, which half the documents start with, and connect
    // also an edge that makes no cycle: it comes about a fifth as often as the others).
    for (int k = 0; k < kEditKinds; ++k)
        EXPECT_GT(used[static_cast<std::size_t>(k)], totalEdits / kEditKinds / 10) << kEditNames[k];
    std::printf("[ figures  ] seed %u: %d edits in %d sequences, %d undos, %d redos, %d jumps\n", seed, edits, sequences, undos,
                redos, jumps);
}

}  // namespace
}  // namespace kinema
