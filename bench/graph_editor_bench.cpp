// The graph editor's repaint while panning and zooming a 500-node graph, driving the real
// widget (editor/GraphView on its QGraphicsScene, items painting from the model and the
// live overlay) offscreen: each iteration changes the view transform as a pan or zoom
// step does and paints the viewport's content into a 1600x1000 QImage with
// QGraphicsView::render (background, items, the same paint code paintEvent runs; without
// the platform's backing-store flush, which differs per platform).
//   BM_GraphEditorPan/z/l   a 24-pixel pan step at zoom z/100 (100: 1:1, 35: zoomed out)
//   BM_GraphEditorZoom/l    a wheel step (x1.0015^120 in, then out)
//   BM_GraphEditorLive/l    a timeline tick: the live trace at a new time and the repaint
// The graph: 250 Clip nodes into a balanced tree of 249 constant crossfades into the
// Output (500 nodes, 499 wires), every node valid, so the live weights and three.js
// badges are drawn. Layout l = 0: as the editor's auto-layout (L) places it, columns by
// depth, the view at the top left where the clips and first crossfades crowd; l = 1: a
// stress case, the nodes on a 25 x 20 grid in creation order (5,500 x 2,400 units), every
// part of the view full of nodes and long crossing wires.
// CPU time is the process's (all threads): Qt's raster engine hands large fills to
// worker threads.
// Run: build/bin/kinema-editor-bench --benchmark_filter=GraphEditor (docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <QScrollBar>

#include <cmath>

#include "bench/fixtures.h"
#include "editor/document_model.h"
#include "editor/graph_layout.h"
#include "editor/graph_view.h"

namespace kinema::bench {
namespace {

using namespace kinema::editor;

constexpr int kWidth = 1600, kHeight = 1000;

Document makeGraphDocument(bool grid)
{
    Document doc = makeDocument(10, 20, 30, 11);  // 10 clips of 20 nodes' TRS, 30 keys per curve
    BlendGraph g;
    g.name = "bench";
    std::vector<GraphNodeId> layer;
    for (std::size_t i = 0; i < 250; ++i) {
        ClipNode c;
        c.clip = doc.clips[i % doc.clips.size()]->name;
        g.nodes.push_back({g.nextFreeId(), "", c});
        layer.push_back(g.nodes.back().id);
    }
    while (layer.size() > 1) {
        std::vector<GraphNodeId> next;
        for (std::size_t i = 0; i + 1 < layer.size(); i += 2) {
            CrossfadeNode f;
            f.weight = 0.3;
            const GraphNodeId id = g.nextFreeId();
            g.nodes.push_back({id, "", f});
            g.edges.push_back({layer[i], 0, id, 0});
            g.edges.push_back({layer[i + 1], 0, id, 1});
            next.push_back(id);
        }
        if (layer.size() % 2) next.push_back(layer.back());
        layer = std::move(next);
    }
    const GraphNodeId out = g.nextFreeId();
    g.nodes.push_back({out, "", OutputNode{}});
    g.edges.push_back({layer[0], 0, out, 0});
    if (!grid) {
        for (const LaidOutNode& l : layeredLayout(g)) {
            GraphNode& n = g.nodes[static_cast<std::size_t>(g.indexOf(l.node))];
            n.x = l.x + 40;  // what autoLayout (L) writes
            n.y = l.y + 40;
        }
    }
    for (std::size_t i = 0; grid && i < g.nodes.size(); ++i) {
        g.nodes[i].x = 40 + 220.0 * static_cast<double>(i % 25);
        g.nodes[i].y = 40 + 120.0 * static_cast<double>(i / 25);
    }
    doc.graphs.emplace_back(g);
    return doc;
}

struct Fixture {
    DocumentModel model;
    GraphView* view = nullptr;
    bool grid;
    explicit Fixture(bool g) : grid(g)
    {
        model.reset(makeGraphDocument(g));
        model.setCurrentGraph(model.document().graphs[0]->id);
        view = new GraphView(model);
        view->resize(kWidth, kHeight);
        view->show();
        view->frameAll();
        QApplication::processEvents();
    }
    ~Fixture() { delete view; }
    QImage image{kWidth, kHeight, QImage::Format_ARGB32_Premultiplied};
    void paint()
    {
        QPainter p(&image);
        view->render(&p, QRectF(image.rect()), view->viewport()->rect());
    }
    void zoomTo(double z)
    {
        view->resetTransform();
        view->scale(z, z);
        const QRectF all = view->scene()->itemsBoundingRect();
        const QSizeF shown = view->mapToScene(view->viewport()->rect()).boundingRect().size();
        view->centerOn(grid ? all.center() : all.topLeft() + QPointF(shown.width() / 2, shown.height() / 2));
        paint();  // warm: glyphs rasterised, as in a window that has painted before
    }
};

Fixture& fixture(bool grid)
{
    // Never destroyed: their widgets must not outlive QApplication.
    static Fixture* laidOut = new Fixture(false);
    static Fixture* spread = new Fixture(true);
    return grid ? *spread : *laidOut;
}

void BM_GraphEditorPan(benchmark::State& state)
{
    Fixture& f = fixture(state.range(1) != 0);
    f.zoomTo(static_cast<double>(state.range(0)) / 100);
    QScrollBar* h = f.view->horizontalScrollBar();
    QScrollBar* v = f.view->verticalScrollBar();
    const int h0 = h->value(), v0 = v->value();
    int step = 0;
    for (auto _ : state) {
        // Back and forth about the start, 20 steps of 24 pixels each way (12 down).
        const int k = step++ % 40, at = k < 20 ? k : 40 - k;
        h->setValue(h0 + 24 * at);
        v->setValue(v0 + 12 * at);
        f.paint();
    }
    h->setValue(h0);
    v->setValue(v0);
    state.counters["nodes"] = static_cast<double>(f.model.graph()->nodes.size());
    state.counters["visible"] = static_cast<double>(f.view->items(f.view->viewport()->rect()).size());
}
BENCHMARK(BM_GraphEditorPan)->Args({100, 0})->Args({35, 0})->Args({100, 1})->Args({35, 1})->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

void BM_GraphEditorZoom(benchmark::State& state)
{
    Fixture& f = fixture(state.range(0) != 0);
    f.zoomTo(0.5);
    int step = 0;
    for (auto _ : state) {
        const double factor = std::pow(1.0015, (step++ / 8) % 2 ? -120 : 120);  // 8 wheel steps in, 8 out (about the centre)
        f.view->scale(factor, factor);
        f.paint();
    }
    state.counters["nodes"] = static_cast<double>(f.model.graph()->nodes.size());
}
BENCHMARK(BM_GraphEditorZoom)->Arg(0)->Arg(1)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

void BM_GraphEditorLive(benchmark::State& state)
{
    Fixture& f = fixture(state.range(0) != 0);
    f.zoomTo(0.35);
    double t = 0;
    for (auto _ : state) {
        t += 1.0 / 60;
        f.model.setTime(t);
        f.paint();
    }
}
BENCHMARK(BM_GraphEditorLive)->Arg(0)->Arg(1)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kinema::bench
