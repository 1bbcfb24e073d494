// Stable ids (model/ids.h, model/clip.h): assigned once, in order, to what has none; kept
// by edits that replace a track; new ones for what edits add.
#include "model/ids.h"

#include <gtest/gtest.h>

#include "model/blend_graph_edits.h"
#include "model/edits.h"

namespace kinema {
namespace {

Document twoClips()
{
    Document doc;
    Scene scene;
    scene.nodes.push_back(Node{1, "a", kNoNode, {}, {}, glm::dvec3(1), {}});
    doc.scene = scene;
    for (const char* name : {"walk", "run"}) {
        Clip clip;
        clip.name = name;
        clip.tracks = {makeTrack(1, TrackKind::Translation), makeTrack(1, TrackKind::Scale)};
        doc.clips.emplace_back(clip);  // no ids, as an older file or a glTF import gives
    }
    return doc;
}

TEST(Ids, MissingIdsAreGivenInOrderAndOnlyOnce)
{
    Document doc = twoClips();
    EXPECT_TRUE(assignMissingIds(doc));
    EXPECT_EQ(doc.clips[0]->id, 1u);
    EXPECT_EQ(doc.clips[1]->id, 2u);
    EXPECT_EQ(doc.clips[1]->tracks[0]->id, 1u);  // track ids are per clip
    EXPECT_EQ(doc.clips[1]->tracks[1]->id, 2u);
    const Document before = doc;
    EXPECT_FALSE(assignMissingIds(doc));
    EXPECT_TRUE(doc.clips[0].sharesWith(before.clips[0]));  // nothing copied when nothing changes
}

TEST(Ids, DuplicatesGetFreshIdsAboveTheHighest)
{
    Document doc = twoClips();
    doc.clips[0].edit().id = 7;
    doc.clips[1].edit().id = 7;
    assignMissingIds(doc);
    EXPECT_EQ(doc.clips[0]->id, 7u);
    EXPECT_EQ(doc.clips[1]->id, 8u);
}

TEST(Ids, AddedClipsAndTracksGetNewIdsAndRemovalDoesNotReuseAnEarlierOne)
{
    Document doc = twoClips();
    assignMissingIds(doc);
    Clip extra;
    extra.name = "jump";
    extra.id = 1;  // taken: replaced
    extra.tracks = {makeTrack(1, TrackKind::Translation)};
    doc = addClip(doc, extra);
    EXPECT_EQ(doc.clips[2]->id, 3u);
    EXPECT_EQ(doc.clips[2]->tracks[0]->id, 1u);
    doc = addTrack(doc, 2, makeTrack(1, TrackKind::Scale));
    EXPECT_EQ(doc.clips[2]->tracks[1]->id, 2u);
    doc = removeTrack(doc, {0, 0});
    EXPECT_EQ(doc.clips[0]->trackIndex(2), 0);  // the remaining track keeps its id
    EXPECT_EQ(doc.clips[0]->trackIndex(1), -1);
    EXPECT_EQ(doc.clipIndexOf(3), 2);
    EXPECT_EQ(doc.clipIndexOf(9), -1);
}

TEST(Ids, GraphsGetIds)
{
    Document doc = twoClips();
    BlendGraph g;
    g.name = "g";
    g.nodes = {GraphNode{1, "", OutputNode{}}};
    doc = addGraph(doc, g);
    g.name = "h";
    doc = addGraph(doc, g);
    EXPECT_EQ(doc.graphs[0]->id, 1u);
    EXPECT_EQ(doc.graphs[1]->id, 2u);
    EXPECT_EQ(doc.graphIndexOf(2), 1);
}

}  // namespace
}  // namespace kinema
