// The repair driver (model/repair_driver.h): a repair that refuses or throws part-way
// leaves nothing changed, and the report's deviation is measured, here against hand
// calculations.
#include "model/repair_driver.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "repair_docs.h"

namespace kinema {
namespace {

using namespace test;

// Five tracks: three translation tracks and two quaternion tracks, with ids 11..15.
Document fiveTracks()
{
    std::vector<Track> tracks;
    for (int i = 0; i < 3; ++i) {
        Track t = makeTrack(1, TrackKind::Translation);
        for (std::size_t c = 0; c < 3; ++c) {
            Curve curve;
            curve.keys = {key(0, i, Interpolation::Linear), key(1, i + 1.0 + static_cast<double>(c), Interpolation::Linear)};
            t.curves[c] = std::move(curve);
        }
        tracks.push_back(std::move(t));
    }
    for (int i = 0; i < 2; ++i) tracks.push_back(quatTrack(Interpolation::Linear, {qkey(0, {}), qkey(1, aboutZ(kPi / 2))}));
    Document doc = docWith(std::move(tracks));
    Clip& clip = doc.clips[0].edit();
    for (std::size_t t = 0; t < clip.tracks.size(); ++t) {
        Track track = *clip.tracks[t];
        track.id = static_cast<TrackId>(11 + t);
        clip.tracks[t] = std::move(track);
    }
    return doc;
}

bool any(const Track&) { return true; }

// Moves every value of a translation track by +0.25, and turns a quaternion track's keys
// by a further 30 degrees about Z.
TrackRepair shifted(const Track& before)
{
    Track track = before;
    if (track.kind == TrackKind::QuatRotation) {
        QuatCurve curve = *track.rotation;
        for (QuatKey& k : curve.keys) k.value = multiply(k.value, aboutZ(30 * kDeg));
        track.rotation = std::move(curve);
    } else {
        for (auto& c : track.curves) {
            Curve curve = *c;
            for (Key& k : curve.keys) k.value += 0.25;
            c = std::move(curve);
        }
    }
    return TrackRepair{std::move(track), {0, 1}, 0, [](double d) { return "moved by " + std::to_string(d); }};
}

TEST(RepairDriver, ARefusalOnTheThirdTrackLeavesTheDocumentAsItWas)
{
    const Document input = fiveTracks();
    int calls = 0;
    const auto transform = [&](const Document&, TrackRef, const Track& before) -> TrackOutcome {
        if (++calls == 3) return TrackOutcome::refuse("cannot repair this one");
        return shifted(before);
    };
    try {
        (void)runTrackRepair(input, {"test-repair", {}, any}, transform);
        FAIL() << "the refusal did not stop the repair";
    } catch (const EditError& e) {
        EXPECT_STREQ(e.what(), "test-repair: clip 0 track 2: cannot repair this one");
    }
    EXPECT_EQ(calls, 3);  // tracks 3 and 4 never reached
    // Compared with a document built anew, so values are compared, not shared pointers.
    EXPECT_EQ(input, fiveTracks());

    // Without the refusal the same transform does change the first two tracks: the test
    // above would see it had they been changed in place.
    calls = 10;
    const RepairResult done = runTrackRepair(input, {"test-repair", {}, any}, transform);
    ASSERT_EQ(done.changes.size(), 5u);
    EXPECT_NE(*done.doc.clips[0]->tracks[0], *input.clips[0]->tracks[0]);
    EXPECT_EQ(input, fiveTracks());
}

TEST(RepairDriver, AnExceptionFromATransformPassesThroughAndChangesNothing)
{
    const Document input = fiveTracks();
    int calls = 0;
    const auto transform = [&](const Document&, TrackRef, const Track& before) -> TrackOutcome {
        if (++calls == 3) throw std::runtime_error("out of something");
        return shifted(before);
    };
    EXPECT_THROW((void)runTrackRepair(input, {"test-repair", {}, any}, transform), std::runtime_error);
    EXPECT_EQ(calls, 3);
    EXPECT_EQ(input, fiveTracks());
}

TEST(RepairDriver, ANamedTrackItDoesNotApplyToIsRefusedBeforeAnyTransformRuns)
{
    const Document input = fiveTracks();
    int calls = 0;
    const auto transform = [&](const Document&, TrackRef, const Track& before) -> TrackOutcome {
        ++calls;
        return shifted(before);
    };
    const auto quat = [](const Track& t) { return t.kind == TrackKind::QuatRotation; };
    const std::vector<TrackRef> named = {{0, 3}, {0, 1}};
    try {
        (void)runTrackRepair(input, {"test-repair", named, quat}, transform);
        FAIL() << "track 1 is not a quaternion track";
    } catch (const EditError& e) {
        EXPECT_STREQ(e.what(), "test-repair: clip 0 track 1 is not a track this repair works on");
    }
    EXPECT_EQ(calls, 0);
}

TEST(RepairDriver, ReportsTheMeasuredDeviationAndKeepsTrackIds)
{
    const Document input = fiveTracks();
    const std::vector<TrackRef> named = {{0, 1}, {0, 4}};
    const RepairResult r = runTrackRepair(input, {"test-repair", named, any},
                                          [](const Document&, TrackRef, const Track& before) -> TrackOutcome { return shifted(before); });
    ASSERT_EQ(r.changes.size(), 2u);
    // Translation: every value moved by 0.25 units, so the curves differ by 0.25 everywhere.
    EXPECT_EQ(r.changes[0].track, (TrackRef{0, 1}));
    EXPECT_EQ(r.changes[0].operation, "test-repair");
    EXPECT_NEAR(r.changes[0].maxDeviation, 0.25, 1e-12);
    EXPECT_EQ(r.changes[0].message, "moved by " + std::to_string(r.changes[0].maxDeviation));
    EXPECT_EQ(r.changes[0].keys, (std::vector<std::size_t>{0, 1}));
    // Quaternion: both keys turned 30 degrees further about Z, and slerp between them too.
    EXPECT_EQ(r.changes[1].track, (TrackRef{0, 4}));
    EXPECT_NEAR(r.changes[1].maxDeviation, 30, 1e-6);
    // The repaired tracks keep their ids; the others are the input's, shared.
    EXPECT_EQ(r.doc.clips[0]->tracks[1]->id, 12u);
    EXPECT_EQ(r.doc.clips[0]->tracks[4]->id, 15u);
    EXPECT_DOUBLE_EQ(r.doc.clips[0]->tracks[1]->curves[0]->keys[1].value, 2.25);
    EXPECT_TRUE(r.doc.clips[0]->tracks[0].sharesWith(input.clips[0]->tracks[0]));
    EXPECT_TRUE(r.doc.clips[0]->tracks[3].sharesWith(input.clips[0]->tracks[3]));
}

TEST(RepairDriver, UnchangedTracksAreNotReportedAndATrackNamedTwiceIsRepairedTwice)
{
    const Document input = fiveTracks();
    const auto onlyTranslation = [](const Document&, TrackRef, const Track& before) -> TrackOutcome {
        if (before.kind != TrackKind::Translation) return {};
        return shifted(before);
    };
    const RepairResult all = runTrackRepair(input, {"test-repair", {}, any}, onlyTranslation);
    ASSERT_EQ(all.changes.size(), 3u);
    EXPECT_EQ(all.changes[2].track, (TrackRef{0, 2}));
    EXPECT_TRUE(all.doc.clips[0]->tracks[4].sharesWith(input.clips[0]->tracks[4]));

    const std::vector<TrackRef> twice = {{0, 0}, {0, 0}};
    const RepairResult r = runTrackRepair(input, {"test-repair", twice, any}, onlyTranslation);
    ASSERT_EQ(r.changes.size(), 2u);
    // 0 + 0.25 + 0.25: the second pass saw the first one's result.
    EXPECT_DOUBLE_EQ(r.doc.clips[0]->tracks[0]->curves[0]->keys[0].value, 0.5);
}

}  // namespace
}  // namespace kinema
