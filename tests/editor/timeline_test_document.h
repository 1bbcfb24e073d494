#pragma once
// A small document for the timeline's tests, with key times chosen by hand:
// - scene nodes 1 "hips" and 2 "head";
// - clip "walk" (30 fps, duration 2): node 1's translation has x keys at 0, 0.5, 2 and a
//   y key at 1; node 2's quaternion rotation has keys at 0.25 and 1.5;
// - clip "run" (24 fps, duration 1, no tracks);
// - graph "g": one Clip node playing "walk" from graph time 0.5 at speed 2 into the
//   Output, so it ends at 0.5 + 2 / 2 = 1.5 s.
#include "model/blend_graph_edits.h"
#include "model/edits.h"
#include "model/ids.h"

namespace kinema::editor::test {

inline Key timelineKey(double t)
{
    Key k;
    k.time = t;
    return k;
}

inline Document makeTimelineDocument()
{
    Document doc;
    Scene scene;
    Node hips;
    hips.id = 1;
    hips.name = "hips";
    Node head;
    head.id = 2;
    head.name = "head";
    head.parent = 1;
    scene.nodes = {hips, head};
    doc.scene = scene;

    Clip walk;
    walk.name = "walk";
    walk.duration = 2;
    walk.fps = 30;
    Track translation = makeTrack(1, TrackKind::Translation);
    Curve x, y;
    x.keys = {timelineKey(0), timelineKey(0.5), timelineKey(2)};
    y.keys = {timelineKey(1)};
    translation.curves[0] = x;
    translation.curves[1] = y;
    Track rotation = makeTrack(2, TrackKind::QuatRotation);
    QuatCurve q;
    q.keys = {QuatKey{0.25, Quat{0, 0, 0, 1}, {}, {}}, QuatKey{1.5, Quat{0, 0, 0, 1}, {}, {}}};
    rotation.rotation = q;
    walk.tracks = {translation, rotation};
    doc = addClip(doc, walk);

    Clip run;
    run.name = "run";
    run.duration = 1;
    run.fps = 24;
    doc = addClip(doc, run);

    BlendGraph g;
    g.name = "g";
    GraphNode clipNode;
    clipNode.id = 1;
    ClipNode params;
    params.clip = "walk";
    params.start = 0.5;
    params.speed = 2;
    clipNode.params = params;
    GraphNode output;
    output.id = 2;
    output.params = OutputNode{};
    g.nodes = {clipNode, output};
    g.edges = {Edge{1, 0, 2, 0}};
    doc = addGraph(doc, g);
    assignMissingIds(doc);
    return doc;
}

}  // namespace kinema::editor::test
