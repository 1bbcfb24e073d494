#include "editor/dope_painter.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "editor/curve_painter.h"

namespace kinema::editor {

namespace {

const QColor kBackground(40, 40, 40), kOutside(0, 0, 0, 70), kGrid(55, 55, 55), kRuler(30, 30, 30),
    kText(190, 190, 190), kNodeBand(52, 54, 62), kTrackBand(44, 44, 44), kLabels(34, 34, 34),
    kTrackMark(205, 205, 205), kNodeMark(140, 165, 225), kSelected(255, 160, 40), kPlayhead(230, 70, 70);

void diamond(QPainter& p, QPointF c, double r, const QColor& fill)
{
    const QPointF points[] = {{c.x(), c.y() - r}, {c.x() + r, c.y()}, {c.x(), c.y() + r}, {c.x() - r, c.y()}};
    p.setBrush(fill);
    p.drawPolygon(points, 4);
}

// Time steps of the grid and ruler: whole frames at least, labels some 60 pixels apart.
double timeStep(const DopeScene& s)
{
    double step = niceStep(60 / s.view.sx);
    if (s.fps > 0 && step < 1) step = frameStep(60 / s.view.sx * s.fps, s.fps) / s.fps;
    return step;
}

// Each row's band (node rows darker), drawn under the grid.
void paintBands(QPainter& p, QRect area, const DopeScene& s)
{
    const auto& rows = *s.rows;
    p.setPen(QPen(QColor(20, 20, 20), 1));
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double top = dopeRowTop(i, s.scroll);
        if (top + kDopeRowHeight < kDopeRulerHeight || top > area.height()) continue;
        const bool node = rows[i].kind == DopeRow::Kind::Node;
        QColor band = node ? kNodeBand : kTrackBand;
        if (!node && i % 2) band = band.lighter(108);
        p.fillRect(QRectF(kDopeLabelWidth, top, area.width() - kDopeLabelWidth, kDopeRowHeight), band);
        p.drawLine(QPointF(kDopeLabelWidth, top + kDopeRowHeight), QPointF(area.width(), top + kDopeRowHeight));
    }
}

void paintMarks(QPainter& p, QRect area, const DopeScene& s)
{
    const auto& rows = *s.rows;
    p.setPen(QPen(QColor(15, 15, 15), 1));
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double top = dopeRowTop(i, s.scroll);
        if (top + kDopeRowHeight < kDopeRulerHeight || top > area.height()) continue;
        const DopeRow& row = rows[i];
        const bool node = row.kind == DopeRow::Kind::Node;
        const double y = top + kDopeRowHeight / 2.0;
        const double r = node ? 6 : 5;
        // markSelected for every time at once: one pass over the row's marks, not one per time.
        std::map<double, bool> selected;
        for (const KeyMark& m : row.marks) {
            const auto it = selected.try_emplace(m.time, true).first;
            if (!s.selection->count(m)) it->second = false;
        }
        // Marks less than half a diamond apart would cover each other's fill with their
        // dark outlines: a mocap row (a key a frame, a tenth of a pixel apart at the clip's
        // zoom) would look empty. Such a run, all selected or none, is one bar of its
        // colour with a diamond at each end.
        std::vector<std::pair<double, bool>> shown;  // x, selected; ascending in x
        for (const auto& [t, on] : selected) {
            const double x = s.view.x(t);
            if (x >= kDopeLabelWidth - r && x <= area.width() + r) shown.emplace_back(x, on);
        }
        for (std::size_t a = 0; a < shown.size();) {
            std::size_t b = a;
            while (b + 1 < shown.size() && shown[b + 1].second == shown[a].second && shown[b + 1].first - shown[b].first < r) ++b;
            const QColor fill = shown[a].second ? kSelected : node ? kNodeMark : kTrackMark;
            if (b > a) {
                p.setBrush(fill);
                p.drawRect(QRectF(shown[a].first, y - r * 0.6, shown[b].first - shown[a].first, r * 1.2));
                diamond(p, {shown[b].first, y}, r, fill);
            }
            diamond(p, {shown[a].first, y}, r, fill);
            a = b + 1;
        }
    }
}

void paintLabels(QPainter& p, QRect area, const DopeScene& s)
{
    p.fillRect(QRect(0, kDopeRulerHeight, kDopeLabelWidth, area.height()), kLabels);
    const auto& rows = *s.rows;
    QFont font = p.font();
    font.setPixelSize(12);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double top = dopeRowTop(i, s.scroll);
        if (top + kDopeRowHeight < kDopeRulerHeight || top > area.height()) continue;
        const DopeRow& row = rows[i];
        const bool node = row.kind == DopeRow::Kind::Node;
        font.setBold(node);
        p.setFont(font);
        if (node) {
            // The collapse triangle: right when collapsed, down when open.
            const double cx = kDopeTriangleWidth / 2.0, cy = top + kDopeRowHeight / 2.0;
            QPainterPath tri;
            if (row.collapsed) {
                tri.moveTo(cx - 3, cy - 5);
                tri.lineTo(cx + 4, cy);
                tri.lineTo(cx - 3, cy + 5);
            } else {
                tri.moveTo(cx - 5, cy - 3);
                tri.lineTo(cx + 5, cy - 3);
                tri.lineTo(cx, cy + 4);
            }
            tri.closeSubpath();
            p.fillPath(tri, kText);
        }
        p.setPen(kText);
        const double indent = node ? kDopeTriangleWidth : kDopeTriangleWidth + 10;
        p.drawText(QRectF(indent, top, kDopeLabelWidth - indent - 4, kDopeRowHeight), Qt::AlignLeft | Qt::AlignVCenter,
                   row.label);
    }
}

void paintRuler(QPainter& p, QRect area, const DopeScene& s, double step)
{
    const ViewTransform& v = s.view;
    p.fillRect(QRect(0, 0, area.width(), kDopeRulerHeight), kRuler);
    QFont font = p.font();
    font.setPixelSize(11);
    font.setBold(false);
    p.setFont(font);
    p.setPen(kText);
    for (double t = std::floor(v.timeAt(kDopeLabelWidth) / step) * step; v.x(t) < area.width(); t += step) {
        const double x = v.x(t);
        if (x < kDopeLabelWidth) continue;
        p.drawLine(QPointF(x, kDopeRulerHeight - 6), QPointF(x, kDopeRulerHeight));
        p.drawText(QPointF(x + 3, kDopeRulerHeight - 8), timeLabel(std::abs(t) < step * 1e-6 ? 0 : t, s.fps));
    }
    const double px = v.x(s.playhead);
    if (px < kDopeLabelWidth || px > area.width()) return;
    p.setPen(QPen(kPlayhead, 1.5));
    p.drawLine(QPointF(px, 0), QPointF(px, area.height()));
    const QRectF tag(px - 16, 0, 32, 14);
    p.fillRect(tag, kPlayhead);
    p.setPen(Qt::white);
    p.drawText(tag, Qt::AlignCenter, playheadLabel(s.playhead, s.fps));
}

}  // namespace

bool markSelected(const DopeRow& row, double time, const MarkSet& selection)
{
    bool any = false;
    for (const KeyMark& m : row.marks) {
        if (m.time != time) continue;
        if (!selection.count(m)) return false;
        any = true;
    }
    return any;
}

void paintDopeSheet(QPainter& p, QRect area, const DopeScene& s)
{
    const ViewTransform& v = s.view;
    p.save();
    p.setClipRect(area);
    p.fillRect(area, kBackground);
    const double step = timeStep(s);
    if (s.rows) paintBands(p, area, s);
    // Outside the clip's range [0, duration] the bands are dimmed.
    const double start = std::clamp(v.x(0), double(kDopeLabelWidth), double(area.width()));
    const double end = std::clamp(v.x(s.duration), start, double(area.width()));
    p.fillRect(QRectF(QPointF(kDopeLabelWidth, kDopeRulerHeight), QPointF(start, area.height())), kOutside);
    p.fillRect(QRectF(QPointF(end, kDopeRulerHeight), QPointF(area.width(), area.height())), kOutside);
    p.setPen(QPen(kGrid, 1));
    for (double t = std::floor(v.timeAt(kDopeLabelWidth) / step) * step; v.x(t) < area.width(); t += step)
        if (v.x(t) >= kDopeLabelWidth) p.drawLine(QPointF(v.x(t), kDopeRulerHeight), QPointF(v.x(t), area.height()));
    if (s.rows && s.selection) {
        p.setRenderHint(QPainter::Antialiasing, true);
        paintMarks(p, area, s);
        p.setRenderHint(QPainter::Antialiasing, false);
    }
    if (s.rows) paintLabels(p, area, s);
    paintRuler(p, area, s, step);
    if (s.box) {
        p.setPen(QPen(QColor(255, 255, 255, 180), 1, Qt::DashLine));
        p.setBrush(QColor(255, 255, 255, 25));
        p.drawRect(*s.box);
    }
    p.restore();
}

}  // namespace kinema::editor
