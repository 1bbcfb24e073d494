// The viewport's frame (docs/PERFORMANCE.md, "Viewport"): evaluate the pose, world and joint
// matrices, upload them and draw, then glFinish, through Viewport::renderFrame — what a
// repaint during playback does. Needs a GL: run under xvfb-run with QT_QPA_PLATFORM=xcb
// (Mesa llvmpipe renders on the CPU, so the draw part is a software figure).
#include <QApplication>
#include <QTest>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include "editor/document_model.h"
#include "editor/viewport.h"
#include "editor/viewport_frame.h"
#include "editor/viewport_pose.h"
#include "fixtures.h"
#include "io/document_file.h"

namespace kinema::bench {
namespace {

Document rig() { return openDocumentFile(KINEMA_SHARED_DIR "/assets/khronos-samples/rigged_figure.glb").doc; }

// 100 nodes in a binary tree, every one animated (translation, Euler rotation, scale).
Document hundredNodes() { return makeDocument(1, 100, 20, 7); }

Document fixture(int which) { return which == 0 ? rig() : hundredNodes(); }

struct Window {
    editor::DocumentModel model;
    std::unique_ptr<editor::Viewport> view;
    explicit Window(Document doc)
    {
        model.reset(std::move(doc));
        model.setCurrentClip(model.document().clips[0]->id);
        view = std::make_unique<editor::Viewport>(model);
        view->resize(1280, 720);
        view->show();
        if (!QTest::qWaitForWindowExposed(view.get())) std::abort();
        view->frameAll();
    }
};

void BM_ViewportFrame(benchmark::State& state)
{
    Window w(fixture(static_cast<int>(state.range(0))));
    const double duration = w.model.document().clips[0]->duration;
    double t = 0;
    w.view->renderFrame();  // the first frame uploads the meshes
    for (auto _ : state) {
        t += 1.0 / 60.0;
        if (t > duration) t = 0;
        w.model.setTime(t);
        w.view->renderFrame();
    }
    state.SetLabel(state.range(0) == 0 ? "rigged_figure" : "100 nodes");
}
// Wall time: llvmpipe draws on its own threads, which CPU time of this one does not see.
BENCHMARK(BM_ViewportFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The CPU part alone: the pose (model/evaluate.h) and the world and joint matrices.
void BM_ViewportEvaluate(benchmark::State& state)
{
    const Document doc = fixture(static_cast<int>(state.range(0)));
    const RenderAsset asset = renderAsset(*doc.source, *doc.scene);
    editor::PoseSource poses;
    poses.setContent(doc, 0, -1);
    const double duration = doc.clips[0]->duration;
    double t = 0;
    for (auto _ : state) {
        t += 1.0 / 60.0;
        if (t > duration) t = 0;
        editor::FrameData f = editor::frameData(*doc.scene, asset, poses.at(t));
        benchmark::DoNotOptimize(f);
    }
    state.SetLabel(state.range(0) == 0 ? "rigged_figure" : "100 nodes");
}
BENCHMARK(BM_ViewportEvaluate)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace kinema::bench

int main(int argc, char** argv)
{
    if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "xcb", 1);
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
