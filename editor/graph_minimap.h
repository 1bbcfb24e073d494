#pragma once
// The graph editor's minimap: when some node is outside the view, a small map of the whole
// graph in the view's bottom-right corner (every node a rectangle in its kind's colour, the
// visible part framed); a click or drag in it centres the view there.
#include <QRectF>
#include <QTransform>

namespace kinema::editor::minimap {

constexpr double kMaxWidth = 200, kMaxHeight = 140, kMargin = 10;

// The map's rectangle in viewport pixels for a graph spanning `graph` (scene units) in a
// viewport of `viewport`; empty for an empty graph.
QRectF rect(const QRectF& graph, const QRectF& viewport);
// Scene -> map pixels (maps `graph` onto `rect(graph, viewport)`, aspect kept).
QTransform toMap(const QRectF& graph, const QRectF& viewport);

}  // namespace kinema::editor::minimap
