// Track (model/track.h): kinds, curve counts, key counts.
#include "model/track.h"

#include <gtest/gtest.h>

namespace kinema {
namespace {

TEST(Track, KindNamesRoundTrip)
{
    for (TrackKind kind : {TrackKind::Translation, TrackKind::Scale, TrackKind::EulerRotation,
                           TrackKind::QuatRotation, TrackKind::Weights, TrackKind::Property})
        EXPECT_EQ(trackKindFromString(toString(kind)), kind);
    EXPECT_EQ(toString(TrackKind::QuatRotation), "rotation");
    EXPECT_EQ(trackKindFromString("Translation"), std::nullopt);
    EXPECT_EQ(trackKindFromString(""), std::nullopt);
}

TEST(Track, RequiredCurveCounts)
{
    EXPECT_EQ(requiredCurveCount(TrackKind::Translation), 3u);
    EXPECT_EQ(requiredCurveCount(TrackKind::Scale), 3u);
    EXPECT_EQ(requiredCurveCount(TrackKind::EulerRotation), 3u);
    EXPECT_EQ(requiredCurveCount(TrackKind::QuatRotation), 0u);
    EXPECT_EQ(requiredCurveCount(TrackKind::Property), 1u);
    EXPECT_EQ(requiredCurveCount(TrackKind::Weights), std::nullopt);
}

TEST(Track, MakeTrackHasTheCurvesItsKindNeeds)
{
    const Track t = makeTrack(7, TrackKind::EulerRotation);
    EXPECT_EQ(t.node, 7u);
    EXPECT_EQ(t.kind, TrackKind::EulerRotation);
    EXPECT_EQ(t.curves.size(), 3u);
    EXPECT_EQ(t.keyCount(), 0u);
    EXPECT_EQ(makeTrack(1, TrackKind::QuatRotation).curves.size(), 0u);
    EXPECT_EQ(makeTrack(1, TrackKind::Property).curves.size(), 1u);
    EXPECT_EQ(makeTrack(1, TrackKind::Weights, 4).curves.size(), 4u);
    // The curves are separate: editing one leaves the others empty.
    Track w = makeTrack(1, TrackKind::Weights, 2);
    w.curves[0].edit().keys.push_back(Key{});
    EXPECT_EQ(w.curves[1]->keys.size(), 0u);
}

TEST(Track, KeyCountAddsCurvesAndQuaternionKeys)
{
    Track t = makeTrack(1, TrackKind::Translation);
    t.curves[0].edit().keys = {Key{}, Key{}};
    t.curves[2].edit().keys = {Key{}};
    EXPECT_EQ(t.keyCount(), 3u);
    Track q = makeTrack(1, TrackKind::QuatRotation);
    q.rotation.edit().keys = {QuatKey{}, QuatKey{}, QuatKey{}, QuatKey{}};
    EXPECT_EQ(q.keyCount(), 4u);
}

}  // namespace
}  // namespace kinema
