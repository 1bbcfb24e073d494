#pragma once
// A small document for the curve editor's unit tests: one node; clip 0 holds an Euler
// rotation track whose x curve has Broken keys at 0, 1 (0.5 rad) and 3 with slopes -2 in
// and 1.5 out, and a quaternion rotation track with keys at 0 (identity) and 1 (90
// degrees about Y).
#include <cmath>

#include "model/edits.h"

namespace kinema::editor::test {

inline Document makeDocument()
{
    Document doc;
    Scene scene;
    Node node;
    node.id = 1;
    node.name = "arm";
    scene.nodes.push_back(node);
    doc.scene = scene;
    Clip clip;
    clip.name = "c";
    clip.duration = 4;
    Track rotation = makeTrack(1, TrackKind::EulerRotation);
    Curve x;
    for (double t : {0.0, 1.0, 3.0}) {
        Key k;
        k.time = t;
        k.value = t == 1 ? 0.5 : 0;
        k.inSlope = -2;
        k.outSlope = 1.5;
        k.tangentMode = TangentMode::Broken;
        x.keys.push_back(k);
    }
    rotation.curves[0] = x;
    clip.tracks = {rotation};
    Track q = makeTrack(1, TrackKind::QuatRotation);
    QuatCurve qc;
    qc.keys = {QuatKey{0, Quat{0, 0, 0, 1}, {}, {}}, QuatKey{1, Quat{0, std::sqrt(0.5), 0, std::sqrt(0.5)}, {}, {}}};
    q.rotation = qc;
    clip.tracks.push_back(q);
    return addClip(doc, clip);
}

}  // namespace kinema::editor::test
