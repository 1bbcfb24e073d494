#pragma once
// Paints the dope sheet and holds its layout: the ruler along the top, the row labels
// down the left, one band per row (dope_rows.h) with a diamond per mark, the clip range,
// frame grid, playhead and the box being dragged. The widget hit-tests with the same
// layout functions, so what is drawn is what a click finds.
#include <QRect>
#include <QRectF>

#include <optional>
#include <vector>

#include "editor/dope_rows.h"
#include "editor/view_transform.h"

class QPainter;

namespace kinema::editor {

inline constexpr int kDopeRulerHeight = 24;
inline constexpr int kDopeLabelWidth = 200;
inline constexpr int kDopeRowHeight = 20;
inline constexpr int kDopeTriangleWidth = 18;  // a node row's collapse triangle, from x = 0

// Pixel y of the top of row `row` when the rows are scrolled up by `scroll` pixels.
inline double dopeRowTop(std::size_t row, double scroll)
{
    return kDopeRulerHeight + static_cast<double>(row) * kDopeRowHeight - scroll;
}

struct DopeScene {
    const std::vector<DopeRow>* rows = nullptr;
    const MarkSet* selection = nullptr;
    ViewTransform view;  // x only: time <-> pixels
    double scroll = 0;
    double playhead = 0;
    double duration = 0;
    double fps = 30;
    std::optional<QRectF> box;  // rubber band, pixels
};

void paintDopeSheet(QPainter& painter, QRect area, const DopeScene& scene);

// Whether row `row`'s mark at `time` shows as selected: all the keys it stands for are.
bool markSelected(const DopeRow& row, double time, const MarkSet& selection);

}  // namespace kinema::editor
