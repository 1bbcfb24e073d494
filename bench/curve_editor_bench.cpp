// The curve editor's two hot paths, driving the code the widget runs (editor/curve_painter,
// editor/curve_edits) on a QImage offscreen:
//   BM_CurveEditorPaint  one repaint of a 1600x1000 view with every key visible
//                        (10 curves x 10,000 cubic keys = 100,000 keys, framed like Home)
//   BM_CurveEditorDrag   one mouse move of a drag of 10,000 selected keys (every 10th
//                        key of each curve): KeyDrag::apply from the start document plus
//                        the total offset, the History push with the drag's merge key, the
//                        selection update; /1 adds the repaint the move triggers.
//   BM_CurveFormsBuild   what a drag move adds: the runtime forms of the 10 moved curves
//                        built again (editor/curve_forms.h); and, for the decision in
//                        model/playback_curve.h, the same curves as one-track PlaybackClips.
// Run: build/bin/kinema-editor-bench (docs/PERFORMANCE.md has the figures and flags).
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <QPainter>

#include <cstdlib>

#include "bench/fixtures.h"
#include "editor/channels.h"
#include "editor/curve_edits.h"
#include "editor/curve_forms.h"
#include "editor/curve_geometry.h"
#include "editor/curve_painter.h"
#include "model/history.h"
#include "model/playback.h"
#include "model/track.h"

namespace kinema::bench {
namespace {

using namespace kinema::editor;

constexpr std::size_t kCurves = 10;
constexpr int kWidth = 1600, kHeight = 1000;

Document makeEditorDocument(std::size_t keysPerCurve)
{
    Rng rng(7);
    Document doc;
    doc.scene = makeScene(1);
    Clip clip;
    clip.name = "bench";
    clip.fps = 30;
    Track track = makeTrack(1, TrackKind::Weights, kCurves);
    for (auto& curve : track.curves) curve = makeCurve(keysPerCurve, Interpolation::Cubic, 1.0 / 30, rng);
    clip.tracks.push_back(track);
    clip.duration = lastKeyTime(clip);
    doc.clips.push_back(clip);
    return doc;
}

struct Fixture {
    Document doc;
    std::vector<Channel> channels;
    std::vector<char> shown;
    ViewTransform view;
    // The view's cache of runtime forms (editor/curve_forms.h): a repaint of an unchanged
    // document reuses them, a drag move rebuilds the moved curves, as in the widget.
    mutable CurveForms forms;

    explicit Fixture(std::size_t keysPerCurve) : doc(makeEditorDocument(keysPerCurve))
    {
        channels = buildChannels(doc, 0);
        shown = shownChannels(channels);
        QRectF bounds;
        keyBounds(doc, channels, shown, nullptr, bounds);
        view.frame(bounds.left(), bounds.right(), bounds.top(), bounds.bottom(),
                   QRectF(kValueRulerWidth + 24, kTimeRulerHeight + 24, kWidth - kValueRulerWidth - 48,
                          kHeight - kTimeRulerHeight - 48));
    }

    void paint(QImage& image, const Selection& selection) const
    {
        CurveScene scene;
        scene.doc = &doc;
        scene.channels = &channels;
        scene.shown = &shown;
        scene.selection = &selection;
        scene.view = view;
        scene.duration = clipAt(doc, 0).duration;
        scene.forms = &forms;
        QPainter p(&image);
        paintCurves(p, image.rect(), scene);
    }
};

Selection everyTenthKey(const Fixture& f)
{
    std::vector<KeyId> ids;
    for (std::size_t c = 0; c < f.channels.size(); ++c) {
        const std::size_t n = ChannelKeys(f.doc, f.channels[c]).size();
        for (std::size_t k = 0; k < n; k += 10) ids.push_back({c, k, KeyPart::Key});
    }
    Selection s;
    s.set(std::move(ids));
    return s;
}

void BM_CurveEditorPaint(benchmark::State& state)
{
    const Fixture f(static_cast<std::size_t>(state.range(0)));
    const Selection selection = state.range(1) ? everyTenthKey(f) : Selection{};
    QImage image(kWidth, kHeight, QImage::Format_ARGB32_Premultiplied);
    f.paint(image, selection);  // the first paint rasterises the ruler's glyphs, later ones reuse them
    for (auto _ : state) {
        f.paint(image, selection);
        benchmark::DoNotOptimize(image.constBits());
    }
    state.counters["keys"] = static_cast<double>(state.range(0)) * kCurves;
    state.counters["selected"] = static_cast<double>(selection.size());
}
// (keys per curve, selected): 100,000 keys visible, none or 10,000 selected.
BENCHMARK(BM_CurveEditorPaint)->Args({10'000, 0})->Args({10'000, 1})->Args({1'000, 0})->Unit(benchmark::kMillisecond);

void BM_CurveEditorDrag(benchmark::State& state)
{
    const Fixture f(10'000);
    const Selection start = everyTenthKey(f);
    History history(f.doc);
    const KeyDrag drag(f.doc, f.channels, start);
    QImage image(kWidth, kHeight, QImage::Format_ARGB32_Premultiplied);
    Fixture shown = f;  // the view's state while dragging
    Selection selection = start;
    shown.paint(image, selection);  // glyphs rasterised, as in a window that has painted before
    int move = 0;
    for (auto _ : state) {
        // Small moves, as a mouse makes; keys never pass a neighbour (1/30 s apart).
        const QPointF pixels(static_cast<double>(move % 7), -static_cast<double>(move % 11));
        ++move;
        const DragOffset offset = dragOffset(pixels, f.view, false, {}, 0, 0);
        Selection moved;
        history.push(drag.apply(offset, &moved), "Move keys", HistoryPush{"drag", false});
        selection = std::move(moved);
        if (state.range(0)) {
            shown.doc = history.current();
            shown.paint(image, selection);
        }
    }
    history.commit();
    state.counters["selected"] = static_cast<double>(start.size());
    state.counters["entries"] = static_cast<double>(history.size());
}
BENCHMARK(BM_CurveEditorDrag)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// What a drag move adds to the repaint: the moved curves' runtime forms built again (10
// curves x 10,000 keys, all changed), into the buffers of the forms they replace.
// Alternates between the document and a dragged copy so that every update rebuilds all 10.
void BM_CurveFormsBuild(benchmark::State& state)
{
    const Fixture f(10'000);
    const KeyDrag drag(f.doc, f.channels, everyTenthKey(f));
    const Document moved = drag.apply(dragOffset(QPointF(3, -2), f.view, false, {}, 0, 0), nullptr);
    CurveForms forms;
    bool odd = false;
    for (auto _ : state) {
        forms.update(odd ? moved : f.doc, f.channels, f.shown);
        odd = !odd;
    }
    state.counters["builds"] = static_cast<double>(forms.builds());
}
BENCHMARK(BM_CurveFormsBuild)->Unit(benchmark::kMillisecond);

// The alternative not taken (model/playback_curve.h): each curve as a one-track
// PlaybackClip, as export's deviation sampling plays a track.
void BM_CurveFormsAsPlaybackClips(benchmark::State& state)
{
    const Fixture f(10'000);
    Scene scene;
    Node node;
    node.id = 1;
    scene.nodes.push_back(node);
    const Track& weights = *clipAt(f.doc, 0).tracks[0];
    for (auto _ : state) {
        for (const auto& curve : weights.curves) {
            Clip clip;
            Track property = makeTrack(1, TrackKind::Property);
            property.property = ".p";
            property.curves[0] = curve;
            clip.tracks.push_back(property);
            const PlaybackClip playback(scene, clip);
            benchmark::DoNotOptimize(playback.valueCount());
        }
    }
}
BENCHMARK(BM_CurveFormsAsPlaybackClips)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kinema::bench

int main(int argc, char** argv)
{
    // Painting text needs a QGuiApplication, the graph editor's widget a QApplication;
    // offscreen, so the benchmark needs no display.
    if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
