#include "editor/graph_minimap.h"

#include <algorithm>

namespace kinema::editor::minimap {

QRectF rect(const QRectF& graph, const QRectF& viewport)
{
    if (graph.isEmpty()) return {};
    const double s = std::min(kMaxWidth / graph.width(), kMaxHeight / graph.height());
    const QSizeF size(graph.width() * s, graph.height() * s);
    return {viewport.right() - kMargin - size.width(), viewport.bottom() - kMargin - size.height(), size.width(), size.height()};
}

QTransform toMap(const QRectF& graph, const QRectF& viewport)
{
    const QRectF r = rect(graph, viewport);
    if (r.isEmpty()) return {};
    const double s = r.width() / graph.width();
    return QTransform::fromTranslate(-graph.left(), -graph.top()) * QTransform::fromScale(s, s) * QTransform::fromTranslate(r.left(), r.top());
}

}  // namespace kinema::editor::minimap
