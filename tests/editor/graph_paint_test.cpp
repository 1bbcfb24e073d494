// The graph editor's drawing shortcuts change no pixel that matters. A wire paints only the
// part of its curve that can show (EdgeItem::paint): compared with Qt stroking the whole
// path with the same pen and transform (QPainter::drawPath, an independent rendering), for
// a wire that crosses the view, one inside it and one outside it. While the picture is
// steady, nodes paint into a device-coordinate cache (GraphView::drawBackground): after the
// time or the graph changes, and after a pan, a view that has cached its nodes shows what
// a new view shows.
#include <QImage>
#include <QPainter>
#include <QScrollBar>
#include <QStyleOptionGraphicsItem>
#include <QtTest>

#include <algorithm>
#include <cstdlib>

#include "editor/document_model.h"
#include "editor/graph_items.h"
#include "editor/graph_view.h"
#include "graph_test_document.h"
#include "model/blend_graph_edits.h"

using namespace kinema;
using namespace kinema::editor;
using namespace kinema::editor::test;

namespace {

constexpr int kW = 400, kH = 300;

QImage blank()
{
    QImage image(kW, kH, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::black);
    return image;
}

struct Difference {
    int largest = 0;    // the largest channel difference of any pixel
    int pixels = 0;     // pixels differing by more than 16 in some channel
    int lit = 0;        // pixels of `a` that are not black
    double inkA = 0, inkB = 0;  // the sums of each image's brightest channel
};

Difference compare(const QImage& a, const QImage& b)
{
    Difference d;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            const int m = std::max({std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)), std::abs(qBlue(p) - qBlue(q))});
            d.largest = std::max(d.largest, m);
            d.pixels += m > 16;
            d.lit += (p & 0xffffff) != 0;
            d.inkA += std::max({qRed(p), qGreen(p), qBlue(p)});
            d.inkB += std::max({qRed(q), qGreen(q), qBlue(q)});
        }
    return d;
}

// The wire from `from` to `to` with a 6-unit pen, under `transform`, by EdgeItem and by
// QPainter::drawPath of the whole curve.
Difference wireAgainstWholeStroke(QPointF from, QPointF to, const QTransform& transform)
{
    const QPen pen(QColor(200, 220, 255), 6);
    QImage item = blank(), whole = blank();
    {
        EdgeItem edge({1, 0, 2, 0});
        edge.setPath(EdgeItem::wire(from, to));
        edge.setPen(pen);
        QPainter p(&item);
        p.setRenderHint(QPainter::Antialiasing);
        p.setWorldTransform(transform);
        QStyleOptionGraphicsItem option;
        edge.paint(&p, &option, nullptr);
    }
    {
        QPainter p(&whole);
        p.setRenderHint(QPainter::Antialiasing);
        p.setWorldTransform(transform);
        p.setPen(pen);
        p.setBrush(Qt::NoBrush);
        p.drawPath(EdgeItem::wire(from, to));
    }
    return compare(whole, item);
}

}  // namespace

class GraphPaintTest : public QObject {
    Q_OBJECT

private slots:
    void aLongWireDrawsTheSamePixelsAsItsWholeStroke()
    {
        // 6,000 units long, the view 400 pixels wide at its middle: most of it is culled.
        const QTransform view = QTransform::fromTranslate(200, 0);
        const Difference d = wireAgainstWholeStroke({-3000, 40}, {3000, 260}, view);
        QVERIFY2(d.lit > 400, qPrintable(QString("only %1 pixels lit").arg(d.lit)));  // the wire crosses the view
        QVERIFY2(d.pixels <= 4 && d.largest <= 80, qPrintable(QString("%1 pixels differ, by up to %2").arg(d.pixels).arg(d.largest)));
        // Zoomed out (0.1): a 0.6-pixel line, where Qt flattening the part and the whole curve
        // differently moves antialiased levels by up to ~35 along it; a missing or extra
        // piece would differ by the line's full level and change the ink.
        const Difference out = wireAgainstWholeStroke({-3000, 40}, {3000, 2000}, QTransform(0.1, 0, 0, 0.1, 200, 20));
        QVERIFY(out.lit > 100);
        QVERIFY2(out.largest <= 48 && std::abs(out.inkA - out.inkB) <= 0.03 * out.inkA,
                 qPrintable(QString("up to %1 apart, ink %2 vs %3").arg(out.largest).arg(out.inkA).arg(out.inkB)));
        // Zoomed in (4): the same as at 1:1.
        const Difference in = wireAgainstWholeStroke({-300, 10}, {400, 60}, QTransform(4, 0, 0, 4, 100, 0));
        QVERIFY(in.lit > 400);
        QVERIFY2(in.pixels <= 8 && in.largest <= 64 && std::abs(in.inkA - in.inkB) <= 0.02 * in.inkA,
                 qPrintable(QString("%1 pixels differ, by up to %2; ink %3 vs %4").arg(in.pixels).arg(in.largest).arg(in.inkA).arg(in.inkB)));
    }
    void aWireInsideOrOutsideTheViewIsUnchanged()
    {
        const Difference inside = wireAgainstWholeStroke({20, 40}, {360, 250}, QTransform());
        QVERIFY(inside.lit > 300);
        QCOMPARE(inside.largest, 0);  // drawn whole, exactly as drawPath
        const Difference outside = wireAgainstWholeStroke({-3000, 900}, {3000, 1200}, QTransform());
        QCOMPARE(outside.lit, 0);
        QCOMPARE(outside.largest, 0);
    }

    void cachedNodesShowTheNewTimeTheGraphAndThePan()
    {
        CrossfadeNode fade;
        fade.mode = CrossfadeMode::Timed;
        fade.start = 1;
        fade.duration = 2;
        BlendGraph g;
        g.name = "fade";
        g.nodes = {placed(1, clipNode("walk"), 10, 10), placed(2, clipNode("run"), 10, 200), placed(3, fade, 300, 80),
                   placed(4, OutputNode{}, 560, 80)};
        g.edges = {{1, 0, 3, 0}, {2, 0, 3, 1}, {3, 0, 4, 0}};
        DocumentModel model;
        model.reset(clipsAndGraph({{"walk", 3.0}, {"run", 1.5}}, g));
        GraphView* cached = showGraphView(model, QSize(900, 500));
        // Three paints: the first after a change paints directly, the second (steady)
        // fills the node cache, the third blits from it.
        auto settled = [&] {
            QImage image;
            for (int i = 0; i < 3; ++i) image = cached->viewport()->grab().toImage();
            return image;
        };
        auto afresh = [&] {
            GraphView fresh(model);
            fresh.resize(cached->size());
            fresh.show();
            if (!QTest::qWaitForWindowExposed(&fresh)) qWarning("not exposed");
            fresh.setTransform(cached->transform());
            fresh.horizontalScrollBar()->setValue(cached->horizontalScrollBar()->value());
            fresh.verticalScrollBar()->setValue(cached->verticalScrollBar()->value());
            return fresh.viewport()->grab().toImage();
        };
        auto same = [](const QImage& a, const QImage& b) {
            const Difference d = compare(a, b);
            if (d.pixels > 0) qWarning("%d pixels differ, by up to %d", d.pixels, d.largest);
            return d.pixels == 0;
        };
        const QImage before = settled();
        QVERIFY(same(before, afresh()));
        // Time 2: the clip bars and the fade's progress move.
        model.setTime(2);
        const QImage atTwo = settled();
        QVERIFY(!same(atTwo, before));
        QVERIFY(same(atTwo, afresh()));
        // A graph edit: the fade starts at 0.5.
        fade.start = 0.5;
        model.push(setGraphNodeParams(model.document(), 0, 3, fade), "Set start");
        const QImage edited = settled();
        QVERIFY(!same(edited, atTwo));
        QVERIFY(same(edited, afresh()));
        // A pan of 37 and 23 pixels with the nodes cached.
        cached->horizontalScrollBar()->setValue(cached->horizontalScrollBar()->value() + 37);
        cached->verticalScrollBar()->setValue(cached->verticalScrollBar()->value() + 23);
        const QImage panned = cached->viewport()->grab().toImage();
        QVERIFY(!same(panned, edited));
        QVERIFY(same(panned, afresh()));
        delete cached;
    }
};

QTEST_MAIN(GraphPaintTest)
#include "graph_paint_test.moc"
