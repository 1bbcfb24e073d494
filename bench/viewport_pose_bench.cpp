// The viewport following a curve drag on a large clip (docs/PERFORMANCE.md, "Viewport",
// "Following a drag on a large clip"). Qt-free code (editor/viewport_pose.h), in
// kinema-editor-bench because PoseSource lives in kinema_editor.
//
//   BM_ViewportPoseDrag/K  one mouse move of a drag of one key: moveKeys from the drag's
//                          start document plus the total offset (what KeyDrag::apply does,
//                          so the new document shares every other clip part, track and
//                          curve with the start's), then PoseSource::setContent and at(t),
//                          what the viewport's repaint asks. The clip: 1,000 nodes x
//                          translation, quaternion rotation, scale, K keys per curve
//                          (K = 100: 0.7 M keys; K = 1,000: 7 M keys).
//   BM_ViewportPoseDragRebuild/K  the same move with PoseSource::settle() after
//                          setContent: the full rebuild every move cost before the
//                          overlay, measured by the same binary.
//   .../0                  (both drag benchmarks) the glTF named by $KINEMA_DRAG_GLTF
//                          instead, e.g. bench/make_large_gltf.py's "21 MB glTF" (30 nodes
//                          x TRS x 18,000 keys, 1.6 M keys); skipped when it is not set.
//   BM_ViewportPoseFrame/N one frame (at(t), 1/60 s on) of that clip (K = 1,000) with N
//                          translation tracks edited since the runtime form was built: the cost of
//                          the overlay (editor/viewport_pose.h) per frame.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>
#include <memory>

#include "bench/fixtures.h"
#include "editor/viewport_pose.h"
#include "io/document_file.h"
#include "model/edits.h"

namespace kinema::bench {
namespace {

constexpr std::size_t kDragNodes = 1000;

// Built once per key count: the 7 M-key one takes seconds.
const Document& largeDocument(std::size_t keys)
{
    static std::map<std::size_t, std::unique_ptr<Document>> made;
    auto& doc = made[keys];
    if (!doc) {
        doc = std::make_unique<Document>();
        doc->scene = makeScene(kDragNodes);
        doc->clips.push_back(makeTrsClip(*doc->scene, keys, 1.0 / 30, RotationTracks::Quaternion, 11));
    }
    return *doc;
}

const Document* dragGltf()
{
    static const std::unique_ptr<Document> doc = [] {
        const char* path = std::getenv("KINEMA_DRAG_GLTF");
        return path ? std::make_unique<Document>(openDocumentFile(path).doc) : nullptr;
    }();
    return doc.get();
}

void drag(benchmark::State& state, bool rebuild)
{
    const std::size_t keys = static_cast<std::size_t>(state.range(0));
    const Document* start = keys == 0 ? dragGltf() : &largeDocument(keys);
    if (!start) {
        state.SkipWithError("KINEMA_DRAG_GLTF is not set");
        return;
    }
    editor::PoseSource poses;
    poses.setContent(*start, 0, -1);
    // The translation x curve of a node in the middle of the list (the file's first
    // translation track), a key in its middle.
    std::size_t track = 3 * (kDragNodes / 2);
    if (keys == 0)
        for (track = 0; start->clips[0]->tracks[track]->kind != TrackKind::Translation;) ++track;
    const CurveRef ref{0, track, 0};
    const Curve& curve = curveAt(*start, ref);
    const std::size_t key = curve.keys.size() / 2;
    const double t = curve.keys[key].time;
    double offset = 0;
    for (auto _ : state) {
        offset += 0.01;
        const Document moved = moveKeys(*start, ref, {key}, 0, offset).doc;
        poses.setContent(moved, 0, -1);
        if (rebuild && !poses.settle()) state.SkipWithError("the move was not overlaid");
        Pose pose = poses.at(t);
        benchmark::DoNotOptimize(pose);
    }
    state.SetLabel(std::to_string(keyCount(*start)) + " keys");
}

void BM_ViewportPoseDrag(benchmark::State& state) { drag(state, false); }
void BM_ViewportPoseDragRebuild(benchmark::State& state) { drag(state, true); }
BENCHMARK(BM_ViewportPoseDrag)->Arg(100)->Arg(1000)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ViewportPoseDragRebuild)->Arg(100)->Arg(1000)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_ViewportPoseFrame(benchmark::State& state)
{
    constexpr std::size_t keys = 1000;
    const std::size_t edited = static_cast<std::size_t>(state.range(0));
    Document doc = largeDocument(keys);
    editor::PoseSource poses;
    poses.setContent(doc, 0, -1);
    // One key moved on each of `edited` tracks spread over the clip.
    for (std::size_t i = 0; i < edited; ++i)
        doc = moveKeys(doc, CurveRef{0, 3 * ((i * 37) % kDragNodes), 0}, {keys / 2}, 0, 0.01).doc;
    poses.setContent(doc, 0, -1);
    const double duration = doc.clips[0]->duration;
    double t = 0;
    for (auto _ : state) {
        t += 1.0 / 60.0;
        if (t > duration) t = 0;
        Pose pose = poses.at(t);
        benchmark::DoNotOptimize(pose);
    }
}
BENCHMARK(BM_ViewportPoseFrame)->Arg(0)->Arg(1)->Arg(16)->Arg(64)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace kinema::bench
