// Import into (model/import_clips.h): clips of another document bound by node name, keys
// copied exactly, what cannot be bound reported.
#include "model/import_clips.h"

#include <gtest/gtest.h>

#include "model/edits.h"
#include "model/evaluate.h"

namespace kinema {
namespace {

Scene scene(std::vector<std::pair<NodeId, std::string>> nodes)
{
    Scene s;
    for (auto& [id, name] : nodes) s.nodes.push_back(Node{id, name, kNoNode, {}, {}, glm::dvec3(1), {}});
    return s;
}

Track translation(NodeId node, double x0, double x1)
{
    Track t = makeTrack(node, TrackKind::Translation);
    Curve x;
    x.keys = {Key{0, x0, 0, 0, Interpolation::Linear, TangentMode::Linear}, Key{1, x1, 0, 0, Interpolation::Linear, TangentMode::Linear}};
    t.curves[0] = x;
    return t;
}

TEST(ImportClips, BindsByNodeNameAndKeepsKeysExactly)
{
    Document into;
    into.scene = scene({{1, "hips"}, {2, "arm"}});
    Clip idle;
    idle.name = "idle";
    into = addClip(into, idle);

    Document from;
    from.scene = scene({{5, "arm"}, {6, "tail"}, {7, "hips"}});
    Clip walk;
    walk.name = "idle";  // taken in `into`
    walk.duration = 1;
    walk.tracks = {translation(5, 0, 2), translation(6, 1, 3), translation(7, -1, 1)};
    from = addClip(from, walk);

    const ClipImport r = importClips(into, from);
    ASSERT_EQ(r.doc.clips.size(), 2u);
    const Clip& added = *r.doc.clips[1];
    EXPECT_EQ(added.name, "idle_1");
    ASSERT_EQ(added.tracks.size(), 2u);
    EXPECT_EQ(added.tracks[0]->node, 2u);  // "arm"
    EXPECT_EQ(added.tracks[1]->node, 1u);  // "hips"
    EXPECT_EQ(*added.tracks[0]->curves[0], *walk.tracks[0]->curves[0]);
    EXPECT_EQ(*added.tracks[1]->curves[0], *walk.tracks[2]->curves[0]);
    EXPECT_EQ(r.clipsAdded, 1u);
    EXPECT_EQ(r.tracksAdded, 2u);
    EXPECT_EQ(r.tracksLeftOut, 1u);
    ASSERT_EQ(r.report.size(), 2u);
    EXPECT_EQ(r.report[0], "clip \"idle\" added as \"idle_1\": the name is taken");
    EXPECT_EQ(r.report[1], "clip \"idle_1\": 1 track of node \"tail\" left out: no node of that name here");
    // The first clip is untouched and shared.
    EXPECT_TRUE(r.doc.clips[0].sharesWith(into.clips[0]));
    EXPECT_NE(added.id, r.doc.clips[0]->id);
}

TEST(ImportClips, AWeightsTrackThatDoesNotFitIsLeftOutWithTheReason)
{
    Document into;
    into.scene = scene({{1, "face"}});
    Document from;
    from.scene = scene({{1, "face"}});
    Clip c;
    c.name = "smile";
    Track w = makeTrack(1, TrackKind::Weights, 1);
    w.curves.clear();  // no curve: not a valid weights track
    c.tracks = {w};
    from.clips.emplace_back(c);
    const ClipImport r = importClips(into, from);
    ASSERT_EQ(r.doc.clips.size(), 1u);
    EXPECT_TRUE(r.doc.clips[0]->tracks.empty());
    EXPECT_EQ(r.tracksLeftOut, 1u);
    ASSERT_EQ(r.report.size(), 1u);
    EXPECT_NE(r.report[0].find("left out"), std::string::npos);
}

}  // namespace
}  // namespace kinema
