// Clip (model/clip.h): lastKeyTime as three.js AnimationClip.resetDuration.
#include "model/clip.h"

#include <gtest/gtest.h>

namespace kinema {
namespace {

Key at(double t)
{
    Key k;
    k.time = t;
    return k;
}

TEST(Clip, LastKeyTimeIsTheMaximumOverAllTracks)
{
    Clip clip;
    EXPECT_EQ(lastKeyTime(clip), 0.0);
    Track a = makeTrack(1, TrackKind::Translation);
    a.curves[0].edit().keys = {at(0), at(1.5)};
    a.curves[1].edit().keys = {at(0.2), at(2.25)};
    clip.tracks.emplace_back(a);
    EXPECT_EQ(lastKeyTime(clip), 2.25);
    Track q = makeTrack(2, TrackKind::QuatRotation);
    QuatKey k;
    k.time = 3.5;
    q.rotation.edit().keys = {k};
    clip.tracks.emplace_back(q);
    EXPECT_EQ(lastKeyTime(clip), 3.5);
}

TEST(Clip, LastKeyTimeIgnoresEmptyCurvesAndNeverGoesNegative)
{
    // three.js clips start at 0: a clip whose keys all lie before 0 has duration 0.
    Clip clip;
    Track a = makeTrack(1, TrackKind::Property);
    a.curves[0].edit().keys = {at(-3), at(-1)};
    clip.tracks.emplace_back(a);
    clip.tracks.emplace_back(makeTrack(1, TrackKind::Scale));
    EXPECT_EQ(lastKeyTime(clip), 0.0);
}

}  // namespace
}  // namespace kinema
