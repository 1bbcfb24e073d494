#include "bench/gltf_fixture.h"

#include "bench/fixtures.h"
#include "io/gltf_export.h"
#include "model/tangents.h"

namespace kinema::bench {

namespace {

// Per frame, rotations turn by Euler angles of standard deviation 0.01 rad (about 1 degree
// per frame, 60 degrees per second), as captured motion does; translations and scales
// step by 0.2 units per frame (bench/fixtures.h).
constexpr double kRotationStep = 0.01;

// A LINEAR curve as the importer makes one (tangent mode Linear), values offset by `base`.
Curve linearCurve(double base, Rng& rng)
{
    Curve curve = makeCurve(kGltfKeysPerTrack, Interpolation::Linear, 1 / kGltfFps, rng);
    for (Key& key : curve.keys) {
        key.value += base;
        key.tangentMode = TangentMode::Linear;
    }
    updateTangents(curve);
    return curve;
}

Track vectorTrack(NodeId node, TrackKind kind, double base, Rng& rng)
{
    Track track = makeTrack(node, kind);
    for (auto& curve : track.curves) curve = linearCurve(base, rng);
    return track;
}

}  // namespace

Document makeGltfBenchDocument()
{
    Rng rng(2026);
    Document doc;
    doc.scene = makeScene(kGltfNodes);
    Clip clip;
    clip.name = "take";
    clip.duration = kGltfSeconds;
    clip.tracks.reserve(3 * kGltfNodes);
    for (const Node& node : doc.scene->nodes) {
        clip.tracks.emplace_back(vectorTrack(node.id, TrackKind::Translation, 0.0, rng));
        Track rotation = makeTrack(node.id, TrackKind::QuatRotation);
        rotation.rotation = makeQuatCurve(kGltfKeysPerTrack, Interpolation::Linear, 1 / kGltfFps, rng, kRotationStep);
        clip.tracks.emplace_back(std::move(rotation));
        clip.tracks.emplace_back(vectorTrack(node.id, TrackKind::Scale, 1.0, rng));
    }
    doc.clips.emplace_back(std::move(clip));
    return doc;
}

std::size_t gltfKeyCount(const Document& doc)
{
    std::size_t keys = 0;
    for (const auto& clip : doc.clips)
        for (const auto& track : clip->tracks)
            keys += track->kind == TrackKind::QuatRotation ? track->rotation->keys.size()
                    : track->curves.empty()                 ? 0
                                                            : track->curves.front()->keys.size();
    return keys;
}

void writeGltfBenchFile(const Document& doc, const std::string& path) { exportGltf(doc, path); }

}  // namespace kinema::bench
