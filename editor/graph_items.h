#pragma once
// The graph editor's items: they hold ids and paint from the model (nothing of the graph is
// copied into them); GraphView places them and turns mouse events into edits.
#include <QGraphicsPathItem>
#include <QGraphicsItem>
#include <QPointF>
#include <QSizeF>
#include <QPen>
#include <QString>

#include <optional>

#include "model/blend_graph.h"

namespace kinema::editor {

class DocumentModel;
class GraphOverlay;

// Node geometry in scene units, relative to the node's top-left.
namespace node_geometry {
constexpr double kWidth = 170;
constexpr double kTitle = 24;     // kind and name
constexpr double kParam = 20;     // the main parameter
constexpr double kPortRow = 20;   // one input port per row
constexpr double kPortRadius = 5;
constexpr double kLive = 18;      // the live row: a clip's time bar, a fade's progress
constexpr double kBadge = 34;     // three.js status badge, right of the title
QSizeF size(const GraphNode& node);
// Input `port` on the left edge; the output on the right edge, level with input 0.
QPointF inputPort(int port);
QPointF outputPort();
QRectF liveRow(const GraphNode& node);
QRectF parameterRow();  // the main parameter; a slider for weights and speed
QRectF badge();
// Controls on the node, in node coordinates: the watch eye in the title bar (every node
// but Output), a Clip node's loop chip at the right of its parameter row, a timed
// crossfade's start, duration and warp across its parameter row.
enum Control { kNoControl = 0, kWatch, kLoop, kFadeStart, kFadeDuration, kFadeWarp };
QRectF controlRect(int control);
bool hasControl(const GraphNodeParams& params, int control);
}  // namespace node_geometry

// "once", "repeat", "ping-pong"; the loop chip's text.
QString loopName(LoopMode loop);

// The text of a node's tooltip: its problems, its three.js status and its live figures.
QString nodeToolTip(const GraphOverlay& overlay, const GraphNode& node);
// A wire's pen for the weight flowing through it (none: not evaluable), and its tooltip.
QPen wirePen(std::optional<double> weight, bool selected);
QString wireToolTip(std::optional<double> weight);

// "walk" for a clip, "weight 0.50" or "timed 1 s" for a crossfade, "scale 2" ...
QString mainParameter(const GraphNodeParams& params);
// "Clip", "Crossfade", "Additive", "Mask", "Time scale", "Output".
QString kindTitle(const GraphNodeParams& params);
QColor kindColor(const GraphNodeParams& params);

class NodeItem : public QGraphicsItem {
public:
    NodeItem(const DocumentModel& model, const GraphOverlay& overlay, GraphNodeId node)
        : model_(model), overlay_(overlay), node_(node) {}
    GraphNodeId node() const { return node_; }
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    const GraphNode* find() const;
    void paintLive(QPainter* painter, const GraphNode& n, bool withText) const;
    static void paintChip(QPainter* painter, const QRectF& rect, const QString& label, bool on, bool withText);
    static void paintFadeControls(QPainter* painter, const CrossfadeNode& fade, bool withText);
    static void paintEye(QPainter* painter, const QRectF& rect, bool on);
    const DocumentModel& model_;
    const GraphOverlay& overlay_;
    GraphNodeId node_;
};

// A curve from an output port to an input port; hit-tested on a thick stroke. It paints
// only the part of its curve that can show on the painter's device (the exact sub-curve),
// so a wire crossing far beyond the view is not stroked along its whole length.
class EdgeItem : public QGraphicsPathItem {
public:
    explicit EdgeItem(Edge edge) : edge_(edge) {}
    const Edge& edge() const { return edge_; }
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    static QPainterPath wire(QPointF from, QPointF to);

private:
    Edge edge_;
};

}  // namespace kinema::editor
