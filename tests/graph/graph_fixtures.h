#pragma once
// Small documents and graphs whose poses can be computed by hand.
//   scene: node 1 "a" (root), node 2 "b" (child of a), node 3 "c" (root); rest at 0.
//   "ramp": a.x = t over [0, 2] (LINEAR), D = 2.
//   "high": a.x = 10 and b.x = 5 (constant), D = 2.
//   "slow": a.x = t over [0, 4], D = 4.
//   "lift": a.y = 1 + t over [0, 2].
//   "turn": a rotation from identity to 90 degrees about Z over [0, 1] (LINEAR slerp).
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "model/blend_graph.h"
#include "model/document.h"

namespace kinema::testing {

inline Curve line(double t0, double v0, double t1, double v1)
{
    Curve c;
    Key a, b;
    a.time = t0;
    a.value = v0;
    b.time = t1;
    b.value = v1;
    a.interpolation = b.interpolation = Interpolation::Linear;
    a.tangentMode = b.tangentMode = TangentMode::Linear;
    c.keys = {a, b};
    return c;
}

inline Track translation(NodeId node, int axis, Curve c)
{
    Track t = makeTrack(node, TrackKind::Translation);
    t.curves[static_cast<std::size_t>(axis)] = std::move(c);
    return t;
}

inline Clip clip(std::string name, double duration, std::vector<Track> tracks)
{
    Clip c;
    c.name = std::move(name);
    c.duration = duration;
    for (Track& t : tracks) c.tracks.emplace_back(std::move(t));
    return c;
}

inline Quat aboutZ(double radians) { return {0, 0, std::sin(radians / 2), std::cos(radians / 2)}; }

inline Document handDoc()
{
    Document doc;
    Scene scene;
    scene.nodes.push_back({1, "a", kNoNode, {}, {}, {1, 1, 1}, {}});
    scene.nodes.push_back({2, "b", 1, {}, {}, {1, 1, 1}, {}});
    scene.nodes.push_back({3, "c", kNoNode, {}, {}, {1, 1, 1}, {}});
    doc.scene = scene;
    doc.clips.emplace_back(clip("ramp", 2, {translation(1, 0, line(0, 0, 2, 2))}));
    doc.clips.emplace_back(clip("high", 2, {translation(1, 0, line(0, 10, 2, 10)), translation(2, 0, line(0, 5, 2, 5))}));
    doc.clips.emplace_back(clip("slow", 4, {translation(1, 0, line(0, 0, 4, 4))}));
    doc.clips.emplace_back(clip("lift", 2, {translation(1, 1, line(0, 1, 2, 3))}));
    Track turn = makeTrack(1, TrackKind::QuatRotation);
    QuatCurve q;
    q.interpolation = Interpolation::Linear;
    q.keys = {{0, {}, {0, 0, 0, 0}, {0, 0, 0, 0}}, {1, aboutZ(std::numbers::pi / 2), {0, 0, 0, 0}, {0, 0, 0, 0}}};
    turn.rotation = q;
    doc.clips.emplace_back(clip("turn", 1, {turn}));
    return doc;
}

// Builds a graph node by node; edges with `in`.
class Build {
public:
    explicit Build(std::string name = "g") { g.name = std::move(name); }
    GraphNodeId add(GraphNodeParams p, std::string name = "")
    {
        const GraphNodeId id = g.nextFreeId();
        g.nodes.push_back({id, std::move(name), std::move(p)});
        return id;
    }
    GraphNodeId clip(std::string name, double start = 0, double speed = 1, LoopMode loop = LoopMode::Repeat)
    {
        ClipNode n;
        n.clip = std::move(name);
        n.start = start;
        n.speed = speed;
        n.loop = loop;
        return add(n);
    }
    GraphNodeId in(GraphNodeId node, GraphNodeId a, GraphNodeId b = 0)
    {
        g.edges.push_back({a, 0, node, 0});
        if (b) g.edges.push_back({b, 0, node, 1});
        return node;
    }
    GraphNodeId constant(double w, GraphNodeId a, GraphNodeId b)
    {
        CrossfadeNode n;
        n.weight = w;
        return in(add(n), a, b);
    }
    GraphNodeId timed(double start, double duration, bool warp, GraphNodeId a, GraphNodeId b)
    {
        CrossfadeNode n;
        n.mode = CrossfadeMode::Timed;
        n.start = start;
        n.duration = duration;
        n.warp = warp;
        return in(add(n), a, b);
    }
    GraphNodeId additive(double w, double reference, GraphNodeId base, GraphNodeId layer)
    {
        return in(add(AdditiveNode{w, reference}), base, layer);
    }
    BlendGraph out(GraphNodeId top)
    {
        in(add(OutputNode{}), top);
        return g;
    }
    BlendGraph g;
};

}  // namespace kinema::testing
