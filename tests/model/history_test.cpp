// Undo history (model/history.h): a property test over random edit sequences drawn from
// all of model/edits.h, a reference model of gestures and the clean marker, and the
// individual rules.
#include "model/history.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <string>

#include "model/blend_graph_edits.h"
#include "model/edits.h"
#include "model/tangents.h"
#include "model/validate.h"
#include "tests/model/random_edits.h"

namespace kinema {
namespace {

using namespace kinema::testing;

// ---------------------------------------------------------------------------------------

TEST(HistoryProperty, UndoingEverythingGivesBackTheOriginalAndRedoingTheFinal)
{
    Rng r(0x5eed);
    std::array<int, kEditKinds> used{};
    constexpr int kSequences = 10000;
    int totalEdits = 0;
    for (int seq = 0; seq < kSequences; ++seq) {
        const Document original = randomDoc(r);
        ASSERT_EQ(validate(original), std::vector<Problem>{}) << "sequence " << seq;
        History history(original);
        std::vector<Document> states{deepClone(original)};
        std::vector<std::string> labels{""};
        const int n = r.between(1, 8);
        for (int i = 0; i < n; ++i) {
            std::string label;
            Document next = randomEdit(history.current(), r, used, label);
            // An edit with valid arguments keeps the document valid.
            ASSERT_TRUE(validate(next).empty()) << "sequence " << seq << ", edit " << i << " (" << label << "): "
                                                << validate(next)[0].where << ": " << validate(next)[0].what;
            states.push_back(deepClone(next));
            labels.push_back(label);
            history.push(std::move(next), label);
        }
        totalEdits += n;
        ASSERT_EQ(history.size(), static_cast<std::size_t>(n + 1));
        ASSERT_EQ(history.current(), states.back());
        for (int i = n; i > 0; --i) {
            ASSERT_EQ(history.undoLabel(), labels[static_cast<std::size_t>(i)]);
            ASSERT_TRUE(history.undo());
            ASSERT_EQ(history.current(), states[static_cast<std::size_t>(i - 1)])
                << "sequence " << seq << ", undo " << i;
        }
        ASSERT_FALSE(history.undo());
        ASSERT_EQ(history.current(), deepClone(original)) << "sequence " << seq;
        for (int i = 1; i <= n; ++i) {
            ASSERT_TRUE(history.redo());
            ASSERT_EQ(history.current(), states[static_cast<std::size_t>(i)]) << "sequence " << seq << ", redo " << i;
        }
        ASSERT_FALSE(history.redo());
        ASSERT_EQ(history.current(), states.back()) << "sequence " << seq;
    }
    EXPECT_GT(totalEdits, 3 * kSequences);
    // Every edit of edits.h took part, many times (connect, the rarest, some 250 times).
    for (int k = 0; k < kEditKinds; ++k) EXPECT_GT(used[static_cast<std::size_t>(k)], 150) << kEditNames[k];
}

// A reference model of the rules in history.h, to run random operations against.
struct HistoryModel {
    std::vector<Document> docs;
    std::vector<std::string> labels, keys;
    std::size_t index = 0;
    bool open = false;  // only the current entry can be open
    long clean = 0;

    explicit HistoryModel(const Document& d) : docs{deepClone(d)}, labels{""}, keys{""} {}

    void push(const Document& d, const std::string& label, const std::string& key, bool commit)
    {
        if (index + 1 < docs.size()) {
            docs.resize(index + 1);
            labels.resize(index + 1);
            keys.resize(index + 1);
            if (clean > static_cast<long>(index)) clean = -1;
        }
        if (index > 0 && open && !key.empty() && keys[index] == key) {
            docs[index] = deepClone(d);
            labels[index] = label;
            if (clean == static_cast<long>(index)) clean = -1;
        } else {
            docs.push_back(deepClone(d));
            labels.push_back(label);
            keys.push_back(key);
            ++index;
        }
        open = !commit;
    }
    void undo()
    {
        if (index == 0) return;
        open = false;
        --index;
    }
    void redo()
    {
        if (index + 1 == docs.size()) return;
        open = false;
        ++index;
    }
};

TEST(HistoryProperty, GesturesUndoRedoAndTheCleanMarkerFollowTheRules)
{
    Rng r(42);
    const std::array<std::string, 3> mergeKeys = {"", "drag", "scrub"};
    for (int seq = 0; seq < 1000; ++seq) {
        const Document start = randomDoc(r);
        History history(start);
        HistoryModel model(start);
        std::array<int, kEditKinds> used{};
        for (int step = 0; step < 30; ++step) {
            const int op = r.between(0, 9);
            if (op < 5) {
                std::string label;
                const Document next = randomEdit(history.current(), r, used, label);
                const std::string& key = mergeKeys[r.index(mergeKeys.size())];
                const bool commit = r.chance(0.3);
                history.push(next, label, key, commit);
                model.push(next, label, key, commit);
            } else if (op == 5) {
                EXPECT_EQ(history.undo(), model.index > 0);
                model.undo();
            } else if (op == 6) {
                EXPECT_EQ(history.redo(), model.index + 1 < model.docs.size());
                model.redo();
            } else if (op == 7) {
                history.commit();
                model.open = false;
            } else {
                history.markClean();
                model.clean = static_cast<long>(model.index);
            }
            ASSERT_EQ(history.size(), model.docs.size()) << "sequence " << seq << ", step " << step;
            ASSERT_EQ(history.index(), model.index) << "sequence " << seq << ", step " << step;
            ASSERT_EQ(history.current(), model.docs[model.index]) << "sequence " << seq << ", step " << step;
            ASSERT_EQ(history.isClean(), model.clean == static_cast<long>(model.index))
                << "sequence " << seq << ", step " << step;
            ASSERT_EQ(history.canUndo(), model.index > 0);
            ASSERT_EQ(history.canRedo(), model.index + 1 < model.docs.size());
            ASSERT_EQ(history.undoLabel(), model.index > 0 ? model.labels[model.index] : "");
            ASSERT_EQ(history.redoLabel(), model.index + 1 < model.docs.size() ? model.labels[model.index + 1] : "");
        }
    }
}

// ---------------------------------------------------------------------------------------
// The rules one by one, on documents that differ in one clip duration.

Document docWithDuration(double duration)
{
    Document doc;
    Clip c;
    c.name = "c";
    c.duration = duration;
    doc.clips.emplace_back(c);
    return doc;
}

double durationOf(const Document& doc) { return doc.clips.at(0)->duration; }

TEST(History, StartsWithTheInitialDocument)
{
    History empty;
    EXPECT_EQ(empty.size(), 1u);
    EXPECT_EQ(empty.current(), Document{});
    EXPECT_FALSE(empty.canUndo());
    EXPECT_FALSE(empty.canRedo());
    EXPECT_FALSE(empty.undo());
    EXPECT_FALSE(empty.redo());
    EXPECT_TRUE(empty.isClean());
    EXPECT_EQ(empty.undoLabel(), "");
    EXPECT_EQ(empty.redoLabel(), "");
    History h(docWithDuration(1));
    EXPECT_EQ(durationOf(h.current()), 1.0);
}

TEST(History, PushUndoRedoWithLabels)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "one");
    h.push(docWithDuration(2), "two");
    EXPECT_EQ(h.size(), 3u);
    EXPECT_EQ(h.label(1), "one");
    EXPECT_EQ(h.label(2), "two");
    EXPECT_EQ(h.undoLabel(), "two");
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(durationOf(h.current()), 1.0);
    EXPECT_EQ(h.undoLabel(), "one");
    EXPECT_EQ(h.redoLabel(), "two");
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(durationOf(h.current()), 0.0);
    EXPECT_FALSE(h.undo());
    EXPECT_TRUE(h.redo());
    EXPECT_TRUE(h.redo());
    EXPECT_FALSE(h.redo());
    EXPECT_EQ(durationOf(h.current()), 2.0);
}

TEST(History, AMergedGestureIsOneEntry)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "drag", "move-key", false);
    h.push(docWithDuration(2), "drag", "move-key", false);
    h.push(docWithDuration(3), "drag", "move-key", false);
    h.commit();
    EXPECT_EQ(h.size(), 2u);
    EXPECT_EQ(durationOf(h.current()), 3.0);
    EXPECT_EQ(h.undoLabel(), "drag");
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(durationOf(h.current()), 0.0);
    EXPECT_TRUE(h.redo());
    EXPECT_EQ(durationOf(h.current()), 3.0);
}

TEST(History, AGestureMayEndWithACommittingPush)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "drag", "k", false);
    h.push(docWithDuration(2), "drag end", "k", true);  // merges, then closes
    EXPECT_EQ(h.size(), 2u);
    EXPECT_EQ(h.undoLabel(), "drag end");
    h.push(docWithDuration(3), "drag", "k", false);  // a new gesture
    EXPECT_EQ(h.size(), 3u);
}

TEST(History, TwoGesturesWithTheSameKeyAreTwoEntries)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "drag", "move-key", false);
    h.push(docWithDuration(2), "drag", "move-key", false);
    h.commit();
    h.push(docWithDuration(3), "drag", "move-key", false);
    h.push(docWithDuration(4), "drag", "move-key", false);
    h.commit();
    EXPECT_EQ(h.size(), 3u);
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(durationOf(h.current()), 2.0);
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(durationOf(h.current()), 0.0);
}

TEST(History, OnlyAnOpenEntryWithTheSameKeyMerges)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "a", "k", false);
    h.push(docWithDuration(2), "b", "other", false);  // a different key: new entry
    EXPECT_EQ(h.size(), 3u);
    h.push(docWithDuration(3), "c", "", false);  // an empty key never merges
    h.push(docWithDuration(4), "d", "", false);
    EXPECT_EQ(h.size(), 5u);
    h.push(docWithDuration(5), "e", "k", true);  // committed: closed at once
    h.push(docWithDuration(6), "f", "k", false);
    EXPECT_EQ(h.size(), 7u);
}

TEST(History, UndoClosesTheGesture)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "drag", "k", false);
    EXPECT_TRUE(h.undo());
    EXPECT_TRUE(h.redo());
    h.push(docWithDuration(2), "drag", "k", false);
    EXPECT_EQ(h.size(), 3u);
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(durationOf(h.current()), 1.0);
}

TEST(History, APushAfterUndoDropsTheRedoBranch)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "one");
    h.push(docWithDuration(2), "two");
    h.push(docWithDuration(3), "three");
    h.undo();
    h.undo();
    h.push(docWithDuration(9), "nine");
    EXPECT_EQ(h.size(), 3u);
    EXPECT_FALSE(h.canRedo());
    EXPECT_FALSE(h.redo());
    EXPECT_EQ(durationOf(h.current()), 9.0);
    EXPECT_EQ(h.label(2), "nine");
    h.undo();
    EXPECT_EQ(durationOf(h.current()), 1.0);
    h.undo();
    EXPECT_EQ(durationOf(h.current()), 0.0);
}

TEST(History, APushAfterUndoNeverMergesIntoTheDroppedEntry)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "one");
    h.push(docWithDuration(2), "drag", "k", false);
    h.undo();
    h.push(docWithDuration(3), "drag", "k", false);
    EXPECT_EQ(h.size(), 3u);
    h.undo();
    EXPECT_EQ(durationOf(h.current()), 1.0);  // entry "one" was not overwritten
}

TEST(History, CleanMarkerThroughUndoRedoAndPush)
{
    History h(docWithDuration(0));
    EXPECT_TRUE(h.isClean());
    h.push(docWithDuration(1), "one");
    EXPECT_FALSE(h.isClean());
    h.undo();
    EXPECT_TRUE(h.isClean());
    h.redo();
    h.markClean();
    EXPECT_TRUE(h.isClean());
    h.push(docWithDuration(2), "two");
    EXPECT_FALSE(h.isClean());
    h.undo();
    EXPECT_TRUE(h.isClean());
    h.undo();
    EXPECT_FALSE(h.isClean());
    // Pushing from here drops the saved entry: nothing is clean any more.
    h.push(docWithDuration(5), "five");
    EXPECT_FALSE(h.isClean());
    h.undo();
    EXPECT_FALSE(h.isClean());
    h.redo();
    EXPECT_FALSE(h.isClean());
    h.markClean();
    EXPECT_TRUE(h.isClean());
}

TEST(History, CleanMarkerAndMerging)
{
    History h(docWithDuration(0));
    h.push(docWithDuration(1), "drag", "k", false);
    h.markClean();  // saved mid-gesture
    EXPECT_TRUE(h.isClean());
    h.push(docWithDuration(2), "drag", "k", false);  // the saved state is replaced
    EXPECT_FALSE(h.isClean());
    h.commit();
    h.undo();
    EXPECT_FALSE(h.isClean());
    h.redo();
    EXPECT_FALSE(h.isClean());

    History g(docWithDuration(0));
    g.push(docWithDuration(1), "drag", "k", false);
    g.commit();
    g.markClean();
    g.push(docWithDuration(2), "drag", "k", false);  // a new entry: the clean one survives
    EXPECT_FALSE(g.isClean());
    g.undo();
    EXPECT_TRUE(g.isClean());
}

TEST(History, SnapshotsShareUnchangedParts)
{
    // History keeps what edits return; an edit shares what it did not touch, so consecutive
    // entries share storage.
    Rng r(7);
    const Document start = randomDoc(r);
    History h(start);
    Clip extra;
    extra.name = freshClipName(r, start);
    h.push(addClip(h.current(), extra), "add clip");
    const Document& now = h.current();
    h.undo();
    const Document& before = h.current();
    EXPECT_TRUE(now.scene.sharesWith(before.scene));
    for (std::size_t c = 0; c < before.clips.size(); ++c) EXPECT_TRUE(now.clips[c].sharesWith(before.clips[c]));
}

}  // namespace
}  // namespace kinema
