// What a history entry costs (model/history.h, model/cow_vector.h): the heap bytes that a
// one-key edit and its History::push keep alive, counted by a replacement operator new
// (bench/alloc_counter.cpp, linked into this executable only). Issue 13 asks that an entry
// cost at most twice the edited curve whatever the number of tracks in its clip; before the
// clip's tracks were shared in chunks it was 68 KB for a 4,000-track clip (docs/PERFORMANCE.md).
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "bench/alloc_counter.h"
#include "model/edits.h"
#include "model/history.h"

namespace kinema {
namespace {

constexpr std::size_t kKeys = 100;
// The edited curve by hand: 100 keys of 4 doubles and 2 one-byte enums, padded to 8 bytes
// (40 bytes each), in a vector of exactly that size.
constexpr double kCurveBytes = kKeys * (4 * 8 + 8);

// One curve of kKeys keys that every track shares (so that 40,000 tracks build in
// milliseconds); an edit still copies the curve it changes, as Cow::edit always copies.
const Cow<Curve>& sharedCurve()
{
    static const Cow<Curve> curve = [] {
        Curve c;
        c.keys.reserve(kKeys);
        for (std::size_t k = 0; k < kKeys; ++k)
            c.keys.push_back({static_cast<double>(k) / 30, static_cast<double>(k % 7), 0, 0, Interpolation::Cubic,
                              TangentMode::Free});
        return Cow<Curve>(std::move(c));
    }();
    return curve;
}

Track curveTrack(NodeId node, TrackKind kind)
{
    Track track = makeTrack(node, kind);
    for (auto& curve : track.curves) curve = sharedCurve();
    return track;
}

// `nodes` nodes, each with translation, Euler rotation, scale and an opacity curve: the
// layout of bench/edit_undo.cpp, 4 tracks per node in one clip.
Document document(std::size_t nodes)
{
    Document doc;
    Scene scene;
    for (std::size_t n = 0; n < nodes; ++n) {
        Node node;
        node.id = static_cast<NodeId>(n + 1);
        node.name = "n" + std::to_string(n);
        scene.nodes.push_back(std::move(node));
    }
    doc.scene = Cow<Scene>(std::move(scene));
    Clip clip;
    clip.id = 1;
    clip.name = "take";
    clip.duration = static_cast<double>(kKeys - 1) / 30;
    for (std::size_t n = 0; n < nodes; ++n) {
        const auto node = static_cast<NodeId>(n + 1);
        for (TrackKind kind : {TrackKind::Translation, TrackKind::EulerRotation, TrackKind::Scale})
            clip.tracks.emplace_back(curveTrack(node, kind));
        Track opacity = curveTrack(node, TrackKind::Property);
        opacity.property = ".material.opacity";
        clip.tracks.emplace_back(std::move(opacity));
    }
    doc.clips.emplace_back(std::move(clip));
    return doc;
}

// Bytes still alive after `edits` one-key edits pushed one after the other, per entry.
double keptPerEntry(const Document& doc, std::size_t track, std::size_t edits)
{
    History history(doc);
    bench::AllocStats kept;
    {
        bench::AllocCounter counting(kept);
        for (std::size_t e = 0; e < edits; ++e)
            history.push(setKeyValue(history.current(), {0, track + e, 0}, 50, 0.5 + static_cast<double>(e)),
                         "Set key value");
    }
    EXPECT_EQ(history.size(), edits + 1);
    return kept.retained() / static_cast<double>(edits);
}

TEST(HistoryMemory, OneKeyEditOf4000TrackClipCostsAtMostTwiceTheCurve)
{
    const Document doc = document(1000);
    ASSERT_EQ(doc.clips[0]->tracks.size(), 4000u);
    // Tracks in the middle of the clip, one per entry.
    const double entry = keptPerEntry(doc, 1990, 10);
    EXPECT_LE(entry, 2 * kCurveBytes) << "bytes kept per history entry";
    EXPECT_GE(entry, kCurveBytes) << "an entry must hold at least its new curve";
    std::cout << "bytes kept per entry, 4,000 tracks: " << entry << " (curve " << kCurveBytes << ")\n";
}

TEST(HistoryMemory, EntryCostDoesNotGrowWithTheClip)
{
    // 40 tracks against 4,000 and 40,000: the entry grows only by one more level of the
    // tree of track handles (model/cow_vector.h): an inner node of at most 32 handles of 16
    // bytes, 512 bytes, per factor 32.
    const double small = keptPerEntry(document(10), 20, 10);
    const double large = keptPerEntry(document(1000), 1990, 10);
    const double huge = keptPerEntry(document(10000), 19990, 10);
    EXPECT_LE(large - small, 2 * 512.0) << "small " << small << ", large " << large;
    EXPECT_LE(huge, 2 * kCurveBytes) << "40,000 tracks";
    std::cout << "bytes kept per entry: 40 tracks " << small << ", 4,000 " << large << ", 40,000 " << huge << "\n";
}

TEST(HistoryMemory, UndoGivesTheSharedOriginalBack)
{
    const Document doc = document(100);
    History history(doc);
    history.push(setKeyValue(history.current(), {0, 7, 0}, 3, 9.0), "Set key value");
    EXPECT_NE(history.current(), doc);
    // The edited clip shares the track handles of every leaf but the one holding track 7.
    const auto& before = doc.clips[0]->tracks;
    const auto& after = history.current().clips[0]->tracks;
    EXPECT_FALSE(after.sharesStorageAt(before, 7));
    EXPECT_FALSE(after.sharesStorageAt(before, 31));  // the same leaf of 32
    EXPECT_TRUE(after.sharesStorageAt(before, 32));
    EXPECT_TRUE(after.sharesStorageAt(before, 399));
    EXPECT_TRUE(after[70].sharesWith(before[70]));
    EXPECT_FALSE(after[7].sharesWith(before[7]));
    ASSERT_TRUE(history.undo());
    EXPECT_EQ(history.current(), doc);
    EXPECT_EQ(history.current().clips[0]->tracks[7]->curves[0]->keys[3].value, 3.0);  // 3 % 7, as built
}

}  // namespace
}  // namespace kinema
