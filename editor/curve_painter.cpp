#include "editor/curve_painter.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

#include "editor/curve_forms.h"
#include "editor/curve_geometry.h"
#include "editor/transport.h"

namespace kinema::editor {

namespace {

const QColor kBackground(40, 40, 40), kClipRange(52, 52, 52), kGrid(62, 62, 62), kGridText(160, 160, 160),
    kKey(225, 225, 225), kSelected(255, 160, 40), kHandleLine(200, 200, 200), kPlayhead(80, 150, 255),
    kRuler(30, 30, 30);

// One polyline per curve (curvePoints: from the curve's runtime form, one point per column).
void paintCurve(QPainter& p, const CurveScene& s, const Channel& ch, const PlaybackCurve* form, int width,
                std::vector<QPointF>& points)
{
    curvePoints(s, ch, form, width, points);
    // Width 1: the raster engine's fast cosmetic stroker; a wider pen goes through the
    // general stroker and costs about 30x more on a curve with many keys per pixel.
    QPen pen(ch.locked ? ch.colour.darker(160) : ch.colour, 1);
    pen.setCosmetic(true);
    if (ch.sampled) pen.setStyle(Qt::DashLine);  // a graph's evaluated output: read only
    p.setPen(pen);
    // Antialiasing where it shows: a curve with several keys per pixel column is a band of
    // vertical extents, where smoothing costs 3x the time and is not seen.
    p.setRenderHint(QPainter::Antialiasing, points.size() < 2 * static_cast<std::size_t>(width));
    p.drawPolyline(points.data(), static_cast<int>(points.size()));
}

// Squares with a dark outline, as two fill-only batches (no pen: the raster engine fills
// spans directly, which is far cheaper than stroking 100,000 outlines).
// Integer rectangles: the raster engine fills them without the transform and
// normalisation QRectF takes per rectangle (half the cost of painting 100,000 keys).
// Beyond this many squares the keys form a band where outlines are noise: one pass only.
constexpr std::size_t kOutlinedSquares = 4000;

void fillSquares(QPainter& p, std::vector<QRect>& rects, const QColor& colour)
{
    p.setPen(Qt::NoPen);
    if (rects.size() <= kOutlinedSquares) {
        p.setBrush(QColor(10, 10, 10));
        p.drawRects(rects.data(), static_cast<int>(rects.size()));
        for (QRect& r : rects) r.adjust(1, 1, -1, -1);
    }
    p.setBrush(colour);
    p.drawRects(rects.data(), static_cast<int>(rects.size()));
}

// A square of side `size` centred on pixel (x, y), on whole pixels.
QRect square(double x, double y, int size)
{
    return QRect(static_cast<int>(std::lround(x)) - size / 2, static_cast<int>(std::lround(y)) - size / 2, size, size);
}

// Keys as small squares, drawn in one batch. A key whose 3x3-pixel cell already holds a
// drawn key is skipped (an occupancy bitmap): its 5-pixel square would sit mostly under
// that one. So 100,000 keys cost at most one square per cell, and sparse keys are still
// drawn at their exact positions.
constexpr int kKeyCell = 4;

class CellGrid {
public:
    explicit CellGrid(QRect area)
        : w_(area.width() / kKeyCell + 1), h_(area.height() / kKeyCell + 1),
          used_(static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_), 0)
    {
    }
    // True the first time a point of this cell is offered.
    bool take(double x, double y)
    {
        const int ix = std::clamp(static_cast<int>(x) / kKeyCell, 0, w_ - 1);
        const int iy = std::clamp(static_cast<int>(y) / kKeyCell, 0, h_ - 1);
        unsigned char& cell = used_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(ix)];
        if (cell) return false;
        cell = 1;
        return true;
    }

private:
    int w_, h_;
    std::vector<unsigned char> used_;
};

void paintKeys(QPainter& p, const CurveScene& s, QRect area)
{
    CellGrid grid(area);
    std::vector<QRect> sparse, dense;
    const double tLo = s.view.timeAt(-4), tHi = s.view.timeAt(area.width() + 4);
    for (std::size_t c = 0; c < s.channels->size(); ++c) {
        if (!(*s.shown)[c]) continue;
        const Channel& channel = (*s.channels)[c];
        const ChannelKeys keys(*s.doc, channel);
        const std::size_t first = keys.lowerBound(tLo), last = keys.lowerBound(tHi);
        // More than one key per 4 pixels of width: the keys would hide their curve, so
        // they become small dots in the curve's colour (zoom in to see them as keys).
        const bool crowded = (last - first) * 4 > static_cast<std::size_t>(area.width());
        std::vector<QRect>& out = crowded ? dense : sparse;
        for (std::size_t k = first; k < keys.size() && keys.time(k) <= tHi; ++k) {
            const double x = s.view.x(keys.time(k)), y = s.view.y(channel.toDisplay(keys.value(k)));
            if (y < -4 || y > area.height() + 4) continue;
            if (grid.take(x, y)) out.push_back(square(x, y, crowded ? 3 : 5));
        }
        if (crowded) {
            p.setPen(Qt::NoPen);
            p.setBrush(channel.colour.lighter(140));
            p.drawRects(dense.data(), static_cast<int>(dense.size()));
            dense.clear();
        }
    }
    fillSquares(p, sparse, kKey);
}

// Selected keys, and the handles of keys that show them, with the same per-cell culling
// as the keys: 10,000 selected keys have 20,000 handles.
void paintSelection(QPainter& p, const CurveScene& s, QRect area)
{
    CellGrid keyCells(area), handleCells(area);
    const QRectF visible = QRectF(area).adjusted(-8, -8, 8, 8);
    std::vector<QRect> keysSel, handles, handlesSel;
    std::vector<QLineF> lines;
    const std::vector<KeyId> keys = s.selection->items();
    std::size_t lastChannel = static_cast<std::size_t>(-1);
    std::optional<ChannelKeys> data;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const KeyId& id = keys[i];
        if (id.channel >= s.channels->size() || !(*s.shown)[id.channel]) continue;
        const Channel& ch = (*s.channels)[id.channel];
        if (id.channel != lastChannel) {
            data.emplace(*s.doc, ch);
            lastChannel = id.channel;
        }
        if (id.key >= data->size()) continue;
        const QPointF kp = s.view.toPixel(data->time(id.key), ch.toDisplay(data->value(id.key)));
        if (id.part == KeyPart::Key && visible.contains(kp) && keyCells.take(kp.x(), kp.y()))
            keysSel.push_back(square(kp.x(), kp.y(), 7));
        // Handles once per key: at its first item.
        if (i > 0 && keys[i - 1].channel == id.channel && keys[i - 1].key == id.key) continue;
        for (KeyPart side : {KeyPart::InHandle, KeyPart::OutHandle}) {
            const auto h = handlePosition(*data, ch, id.key, side);
            if (!h) continue;
            const QPointF hp = s.view.toPixel(h->x(), h->y());
            if (!visible.contains(hp) && !visible.contains(kp)) continue;
            // A handle within 2 pixels of its key is hidden under it and cannot be grabbed
            // apart from it (zoomed out over thousands of keys): skip it.
            if ((hp - kp).manhattanLength() < 2) continue;
            if (!handleCells.take(hp.x(), hp.y())) continue;
            lines.emplace_back(kp, hp);
            (s.selection->contains({id.channel, id.key, side}) ? handlesSel : handles)
                .push_back(square(hp.x(), hp.y(), 5));
        }
    }
    // Batches without antialiasing: with 10,000 selected keys there are 20,000 handles.
    p.setPen(QPen(kHandleLine, 0));
    p.drawLines(lines.data(), static_cast<int>(lines.size()));
    fillSquares(p, handles, kHandleLine);
    fillSquares(p, handlesSel, kSelected);
    fillSquares(p, keysSel, kSelected);
}

void paintRulers(QPainter& p, const CurveScene& s, QRect area, double tStep, double vStep)
{
    const ViewTransform& v = s.view;
    p.setPen(Qt::NoPen);
    p.setBrush(kRuler);
    p.drawRect(QRect(0, 0, area.width(), kTimeRulerHeight));
    p.drawRect(QRect(0, 0, kValueRulerWidth, area.height()));
    QFont font = p.font();
    font.setPixelSize(11);
    p.setFont(font);
    p.setPen(kGridText);
    for (double t = std::floor(v.timeAt(kValueRulerWidth) / tStep) * tStep; v.x(t) < area.width(); t += tStep) {
        const double x = v.x(t);
        if (x < kValueRulerWidth) continue;
        p.drawLine(QPointF(x, kTimeRulerHeight - 6), QPointF(x, kTimeRulerHeight));
        const double shown = std::abs(t) < tStep * 1e-6 ? 0 : t;
        p.drawText(QPointF(x + 3, kTimeRulerHeight - 10), timeLabel(shown, s.fps));
    }
    for (double val = std::floor(v.valueAt(area.height()) / vStep) * vStep; v.y(val) > kTimeRulerHeight; val += vStep) {
        const double y = v.y(val);
        if (y > area.height()) continue;
        p.drawLine(QPointF(kValueRulerWidth - 6, y), QPointF(kValueRulerWidth, y));
        const double shown = std::abs(val) < vStep * 1e-6 ? 0 : val;
        p.drawText(QRectF(2, y - 8, kValueRulerWidth - 10, 16), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(shown, 'g', 5));
    }
    // Playhead: a line through the view and its frame in the ruler.
    const double px = v.x(s.playhead);
    if (px >= kValueRulerWidth && px <= area.width()) {
        p.setPen(QPen(kPlayhead, 1.5));
        p.drawLine(QPointF(px, 0), QPointF(px, area.height()));
        const QString label = playheadLabel(s.playhead, s.fps);
        const QRectF tag(px - 16, 0, 32, 14);
        p.setPen(Qt::NoPen);
        p.setBrush(kPlayhead);
        p.drawRect(tag);
        p.setPen(Qt::white);
        p.drawText(tag, Qt::AlignCenter, label);
    }
}

}  // namespace

// Frames, with the seconds at whole seconds: "12f", "1s 24f". Without a frame rate, seconds.
QString timeLabel(double t, double fps)
{
    if (!(fps > 0)) return QStringLiteral("%1s").arg(QString::number(t, 'g', 4));
    const long long frame = std::llround(t * fps);
    const double seconds = static_cast<double>(frame) / fps;
    if (std::abs(seconds - std::round(seconds)) < 1e-9)
        return QStringLiteral("%1s %2f").arg(std::llround(seconds)).arg(frame);
    return QStringLiteral("%1f").arg(frame);
}

QString playheadLabel(double t, double fps) { return fps > 0 ? QString::number(frameAt(t, fps)) : QString(); }

// Below a second the grid steps in whole frames that divide the second when the frame
// rate is whole (24 fps: 1, 2, 3, 4, 6, 8, 12), so every second gets its label.
double frameStep(double minimumFrames, double fps)
{
    const double whole = std::round(fps);
    if (std::abs(fps - whole) < 1e-9)
        for (double d = 1; d < whole; ++d)
            if (d >= minimumFrames && std::fmod(whole, d) == 0) return d;
    return std::max(1.0, std::ceil(minimumFrames));
}

double niceStep(double minimum)
{
    if (!(minimum > 0) || !std::isfinite(minimum)) return 1;
    const double p10 = std::pow(10.0, std::floor(std::log10(minimum)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p10 >= minimum) return m * p10;
    return 10 * p10;
}

// The columns are increasing times, so the form's cursor steps forward.
void curvePoints(const CurveScene& s, const Channel& ch, const PlaybackCurve* form, int width, std::vector<QPointF>& points)
{
    const ChannelKeys keys(*s.doc, ch);
    PlaybackCurveCursor cursor;
    auto valueAt = [&](double t) { return form ? form->sample(t, cursor) : keys.evaluate(t); };
    const ViewTransform& v = s.view;
    points.clear();
    std::size_t k = keys.lowerBound(v.timeAt(0));
    for (int x = 0; x <= width; ++x) {
        const double tA = v.timeAt(x), tB = v.timeAt(x + 1);
        points.emplace_back(x, v.y(ch.toDisplay(valueAt(tA))));
        if (k >= keys.size() || keys.time(k) >= tB) continue;
        const std::size_t first = k;
        double lo = keys.value(k), hi = lo;
        for (; k < keys.size() && keys.time(k) < tB; ++k) {
            const double value = keys.value(k);
            lo = std::min(lo, value);
            hi = std::max(hi, value);
        }
        if (k - first == 1) {
            // A jump (constant segment) happens at the key: show it there.
            const double kx = v.x(keys.time(first));
            points.emplace_back(kx, v.y(ch.toDisplay(valueAt(std::nextafter(keys.time(first), -1e300)))));
            points.emplace_back(kx, v.y(ch.toDisplay(keys.value(first))));
        } else {
            // Several keys in one column: its vertical extent, from the end nearer the
            // column's first value, so the line does not double back.
            const double firstValue = keys.value(first);
            const bool down = std::abs(firstValue - lo) < std::abs(firstValue - hi);
            points.emplace_back(x + 0.5, v.y(ch.toDisplay(down ? lo : hi)));
            points.emplace_back(x + 0.5, v.y(ch.toDisplay(down ? hi : lo)));
        }
    }
}

void paintCurves(QPainter& p, QRect area, const CurveScene& s)
{
    const ViewTransform& v = s.view;
    p.save();
    p.setClipRect(area);
    p.fillRect(area, kBackground);
    p.fillRect(QRectF(QPointF(v.x(0), 0), QPointF(v.x(s.duration), area.height())), kClipRange);

    // Grid: time steps of whole frames at least, values at "nice" steps.
    double tStep = niceStep(90 / v.sx);
    if (s.fps > 0 && tStep < 1) tStep = frameStep(90 / v.sx * s.fps, s.fps) / s.fps;
    const double vStep = niceStep(40 / v.sy);
    p.setPen(QPen(kGrid, 1));
    for (double t = std::floor(v.timeAt(0) / tStep) * tStep; v.x(t) < area.width(); t += tStep)
        p.drawLine(QPointF(v.x(t), 0), QPointF(v.x(t), area.height()));
    for (double val = std::floor(v.valueAt(area.height()) / vStep) * vStep; v.y(val) > 0; val += vStep)
        p.drawLine(QPointF(0, v.y(val)), QPointF(area.width(), v.y(val)));
    p.setPen(QPen(kGrid.lighter(140), 1));
    p.drawLine(QPointF(0, v.y(0)), QPointF(area.width(), v.y(0)));

    if (s.doc && s.channels && s.shown && s.selection) {
        CurveForms local;  // without the view's cache: built for this paint
        CurveForms& forms = s.forms ? *s.forms : local;
        forms.update(*s.doc, *s.channels, *s.shown);
        std::vector<QPointF> points;
        points.reserve(static_cast<std::size_t>(area.width()) * 3 + 8);
        for (std::size_t c = 0; c < s.channels->size(); ++c)
            if ((*s.shown)[c]) paintCurve(p, s, (*s.channels)[c], forms.form(c), area.width(), points);
        p.setRenderHint(QPainter::Antialiasing, false);
        paintKeys(p, s, area);
        paintSelection(p, s, area);
    }
    if (s.box) {
        p.setPen(QPen(QColor(255, 255, 255, 180), 1, Qt::DashLine));
        p.setBrush(QColor(255, 255, 255, 25));
        p.drawRect(*s.box);
    }
    paintRulers(p, s, area, tStep, vStep);
    if (!s.banner.isEmpty()) {
        p.setPen(kGridText);
        p.drawText(QRectF(kValueRulerWidth + 8, kTimeRulerHeight + 4, area.width() - kValueRulerWidth - 16, 18),
                   Qt::AlignLeft | Qt::AlignVCenter, s.banner);
    }
    p.restore();
}

}  // namespace kinema::editor
