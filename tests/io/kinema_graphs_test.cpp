// Blend graphs in .kinema files (format version 3): every node kind round-trips, version 2
// files load with no graphs, and errors name the JSON path, the graph and the node.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "io/kinema_file.h"

namespace kinema {
namespace {

nlohmann::json withGraph()
{
    return nlohmann::json::parse(R"({
      "format": "kinema", "version": 3,
      "scene": {"nodes": [{"id": 1, "name": "root"}, {"id": 2, "name": "arm", "parent": 1}]},
      "clips": [{"name": "a", "duration": 1, "tracks": []}, {"name": "b", "duration": 2, "tracks": []}],
      "graphs": [{"name": "blend", "nodes": [
          {"id": 1, "kind": "clip", "clip": "a", "start": 0.5, "speed": 2, "loop": "ping-pong", "trim": [0, 0.5]},
          {"id": 2, "kind": "clip", "clip": "b", "loop": "once"},
          {"id": 3, "name": "fade", "kind": "crossfade", "mode": "timed", "start": 1, "duration": 0.5, "warp": true},
          {"id": 4, "kind": "crossfade", "mode": "curve", "curve": {"keys": [{"time": 0, "value": 0}, {"time": 1, "value": 1}]}},
          {"id": 5, "kind": "additive", "weight": 0.5, "referenceTime": 0.25},
          {"id": 6, "kind": "mask", "entries": [{"node": 2, "subtree": true}]},
          {"id": 7, "kind": "time-scale", "scale": 0.5},
          {"id": 8, "kind": "output"}],
        "edges": [{"from": 1, "to": 3, "toPort": 0}, {"from": 2, "fromPort": 0, "to": 3, "toPort": 1},
                  {"from": 3, "to": 7}, {"from": 7, "to": 8}]}]
    })");
}

std::string errorOf(const std::string& text)
{
    try {
        parseKinema(text, "bad.kinema");
    } catch (const LoadError& e) {
        return e.what();
    }
    return "(loaded)";
}

TEST(KinemaGraphs, EveryNodeKindRoundTrips)
{
    const Document doc = parseKinema(withGraph().dump(), "g.kinema");
    ASSERT_EQ(doc.graphs.size(), 1u);
    const BlendGraph& g = *doc.graphs[0];
    ASSERT_EQ(g.nodes.size(), 8u);
    const auto& clip = std::get<ClipNode>(g.nodes[0].params);
    EXPECT_EQ(clip.loop, LoopMode::PingPong);
    EXPECT_EQ(clip.trim, (TrimRange{0, 0.5}));
    EXPECT_TRUE(std::get<CrossfadeNode>(g.nodes[2].params).warp);
    EXPECT_EQ(std::get<CrossfadeNode>(g.nodes[3].params).curve.keys.size(), 2u);
    EXPECT_EQ(std::get<MaskNode>(g.nodes[5].params).entries[0], (MaskEntry{2, true}));
    EXPECT_EQ(g.edges[2], (Edge{3, 0, 7, 0}));
    EXPECT_EQ(parseKinema(toKinemaJson(doc), "again.kinema"), doc);
}

TEST(KinemaGraphs, Version2FilesLoadWithoutGraphs)
{
    nlohmann::json j = withGraph();
    j["version"] = 2;
    j.erase("graphs");
    EXPECT_TRUE(parseKinema(j.dump(), "old.kinema").graphs.empty());
}

TEST(KinemaGraphs, ErrorsNameThePathTheGraphAndTheNode)
{
    nlohmann::json j = withGraph();
    j["graphs"][0]["nodes"][4]["weight"] = 2;
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: graphs[0].nodes[4]: graph \"blend\", node 5 (additive): weight 2.000000 is not in [0, 1]");
    j = withGraph();
    j["graphs"][0]["nodes"][6]["kind"] = "blend";
    EXPECT_EQ(errorOf(j.dump()),
              "bad.kinema: graphs[0].nodes[6].kind: graph \"blend\": \"blend\" is not one of clip, crossfade, additive, mask, time-scale, output");
    j = withGraph();
    j["graphs"][0]["edges"][0]["to"] = 9;
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: graphs[0].edges[0].to: graph \"blend\": no node 9");
    j = withGraph();
    j["graphs"][0]["edges"][1]["toPort"] = 0;
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: graphs[0].edges[1]: graph \"blend\", node 3 \"fade\" (crossfade): input 0 is connected twice");
    j = withGraph();
    j["graphs"][0]["nodes"][1]["id"] = 1;
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: graphs[0].nodes[1].id: graph \"blend\": node id 1 is used twice");
    j = withGraph();
    j["graphs"][0]["nodes"][2]["warp"] = "yes";
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: graphs[0].nodes[2].warp: expected a boolean, got a string");
}

TEST(KinemaGraphs, PositionsRoundTripAndAreWrittenOnlyWhenNotTheOrigin)
{
    nlohmann::json j = withGraph();
    j["graphs"][0]["nodes"][2]["position"] = {120.5, -40};
    const Document doc = parseKinema(j.dump(), "g.kinema");
    const BlendGraph& g = *doc.graphs[0];
    EXPECT_EQ(g.nodes[2].x, 120.5);
    EXPECT_EQ(g.nodes[2].y, -40);
    EXPECT_EQ(g.nodes[0].x, 0);
    EXPECT_EQ(g.nodes[0].y, 0);
    const nlohmann::json written = nlohmann::json::parse(toKinemaJson(doc));
    EXPECT_EQ(written["graphs"][0]["nodes"][2]["position"], nlohmann::json::array({120.5, -40}));
    EXPECT_FALSE(written["graphs"][0]["nodes"][0].contains("position"));
    EXPECT_EQ(parseKinema(toKinemaJson(doc), "again.kinema"), doc);
}

TEST(KinemaGraphs, ABadPositionNamesItsPath)
{
    nlohmann::json j = withGraph();
    j["graphs"][0]["nodes"][1]["position"] = {1};
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: graphs[0].nodes[1].position: expected an array of 2 numbers (x, y)");
    j["graphs"][0]["nodes"][1]["position"] = "here";
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: graphs[0].nodes[1].position: expected an array of 2 numbers (x, y)");
    j["graphs"][0]["nodes"][1]["position"] = {1, "y"};
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: graphs[0].nodes[1].position[1]: expected a number, got a string");
}

// The frame written by hand here is the independent source: the reader must give exactly
// these numbers, title and colour, and writing it back must read the same again.
TEST(KinemaGraphs, CommentFramesRoundTrip)
{
    nlohmann::json j = withGraph();
    j["graphs"][0]["frames"] = nlohmann::json::parse(R"([
        {"id": 4, "title": "Locomotion", "rect": [-40.5, 20, 360, 210.25], "colour": "#3366cc"},
        {"id": 9, "rect": [500, 0, 100, 80]}])");
    const Document doc = parseKinema(j.dump(), "g.kinema");
    const BlendGraph& g = *doc.graphs[0];
    ASSERT_EQ(g.frames.size(), 2u);
    EXPECT_EQ(g.frames[0], (CommentFrame{4, "Locomotion", -40.5, 20, 360, 210.25, 0x3366cc}));
    EXPECT_EQ(g.frames[1].title, "");
    EXPECT_EQ(g.frames[1].colour, CommentFrame{}.colour);  // the default when none is written
    const std::string text = toKinemaJson(doc);
    EXPECT_NE(text.find("\"#3366cc\""), std::string::npos);
    EXPECT_EQ(parseKinema(text, "again.kinema"), doc);
}

TEST(KinemaGraphs, GraphsWithoutFramesLoadAndWriteNoFramesField)
{
    const Document doc = parseKinema(withGraph().dump(), "g.kinema");
    EXPECT_TRUE(doc.graphs[0]->frames.empty());
    EXPECT_EQ(toKinemaJson(doc).find("\"frames\""), std::string::npos);
}

TEST(KinemaGraphs, BadFramesNameTheirPath)
{
    const auto with = [](const char* frame) {
        nlohmann::json j = withGraph();
        j["graphs"][0]["frames"] = nlohmann::json::array({nlohmann::json::parse(frame)});
        return j.dump();
    };
    EXPECT_EQ(errorOf(with(R"({"id": 1, "rect": [0, 0, 0, 10]})")),
              "bad.kinema: graphs[0].frames[0]: graph \"blend\", frame 1: width and height must be positive");
    EXPECT_EQ(errorOf(with(R"({"id": 1, "rect": [0, 0, 10]})")),
              "bad.kinema: graphs[0].frames[0].rect: expected an array of 4 numbers (x, y, width, height)");
    EXPECT_EQ(errorOf(with(R"({"id": 1, "rect": [0, 0, 10, 10], "colour": "red"})")),
              "bad.kinema: graphs[0].frames[0].colour: expected a colour \"#rrggbb\", got \"red\"");
    EXPECT_EQ(errorOf(with(R"({"id": 0, "rect": [0, 0, 10, 10]})")), "bad.kinema: graphs[0].frames[0].id: graph \"blend\": frame ids start at 1");
    nlohmann::json twice = withGraph();
    twice["graphs"][0]["frames"] = nlohmann::json::parse(R"([{"id": 2, "rect": [0, 0, 1, 1]}, {"id": 2, "rect": [0, 0, 1, 1]}])");
    EXPECT_EQ(errorOf(twice.dump()), "bad.kinema: graphs[0].frames[1].id: graph \"blend\": frame id 2 is used twice");
}

}  // namespace
}  // namespace kinema
