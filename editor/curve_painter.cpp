#include "editor/curve_painter.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

#include "editor/curve_geometry.h"

namespace kinema::editor {

namespace {

const QColor kBackground(40, 40, 40), kClipRange(52, 52, 52), kGrid(62, 62, 62), kGridText(160, 160, 160),
    kKey(225, 225, 225), kSelected(255, 160, 40), kHandleLine(200, 200, 200), kPlayhead(80, 150, 255),
    kRuler(30, 30, 30);

// One polyline per curve, one point per pixel column from the model's evaluation, plus
// the keys that fall in a column (their min and max when several), so a curve with many
// keys per pixel still shows every spike and a step shows its jump.
void paintCurve(QPainter& p, const CurveScene& s, const Channel& ch, int width, std::vector<QPointF>& points)
{
    const ChannelKeys keys(*s.doc, ch);
    const ViewTransform& v = s.view;
    points.clear();
    std::size_t k = keys.lowerBound(v.timeAt(0));
    for (int x = 0; x <= width; ++x) {
        const double tA = v.timeAt(x), tB = v.timeAt(x + 1);
        points.emplace_back(x, v.y(ch.toDisplay(keys.evaluate(tA))));
        if (k >= keys.size() || keys.time(k) >= tB) continue;
        const std::size_t first = k;
        double lo = keys.value(k), hi = lo;
        for (; k < keys.size() && keys.time(k) < tB; ++k) {
            lo = std::min(lo, keys.value(k));
            hi = std::max(hi, keys.value(k));
        }
        if (k - first == 1) {
            // A jump (constant segment) happens at the key: show it there.
            const double kx = v.x(keys.time(first));
            points.emplace_back(kx, v.y(ch.toDisplay(keys.evaluate(std::nextafter(keys.time(first), -1e300)))));
            points.emplace_back(kx, v.y(ch.toDisplay(keys.value(first))));
        } else {
            points.emplace_back(x + 0.5, v.y(ch.toDisplay(lo)));
            points.emplace_back(x + 0.5, v.y(ch.toDisplay(hi)));
            points.emplace_back(x + 0.5, v.y(ch.toDisplay(keys.evaluate(v.timeAt(x + 0.5)))));
        }
    }
    QPen pen(ch.locked ? ch.colour.darker(160) : ch.colour, 1.5);
    p.setPen(pen);
    p.drawPolyline(points.data(), static_cast<int>(points.size()));
}

// Keys as small squares, drawn in one call. Keys that land on a pixel already drawn are
// skipped (an occupancy bitmap), so 100,000 keys cost at most one square per pixel.
void paintKeys(QPainter& p, const CurveScene& s, QRect area)
{
    const int w = area.width(), h = area.height();
    std::vector<unsigned char> used(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    std::vector<QRectF> rects;
    const double tLo = s.view.timeAt(-4), tHi = s.view.timeAt(w + 4);
    for (std::size_t c = 0; c < s.channels->size(); ++c) {
        if (!(*s.shown)[c]) continue;
        const Channel& ch = (*s.channels)[c];
        const ChannelKeys keys(*s.doc, ch);
        for (std::size_t k = keys.lowerBound(tLo); k < keys.size() && keys.time(k) <= tHi; ++k) {
            const double x = s.view.x(keys.time(k)), y = s.view.y(ch.toDisplay(keys.value(k)));
            if (y < -4 || y > h + 4) continue;
            const int ix = std::clamp(static_cast<int>(x), 0, w - 1), iy = std::clamp(static_cast<int>(y), 0, h - 1);
            unsigned char& cell = used[static_cast<std::size_t>(iy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(ix)];
            if (cell) continue;
            cell = 1;
            rects.emplace_back(x - 2.5, y - 2.5, 5, 5);
        }
    }
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(kKey);
    p.drawRects(rects.data(), static_cast<int>(rects.size()));
}

void paintSelection(QPainter& p, const CurveScene& s)
{
    std::vector<QRectF> keysSel, handles, handlesSel;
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
        if (id.part == KeyPart::Key) keysSel.emplace_back(kp.x() - 3, kp.y() - 3, 6, 6);
        // Handles once per key: at its first item.
        if (i > 0 && keys[i - 1].channel == id.channel && keys[i - 1].key == id.key) continue;
        for (KeyPart side : {KeyPart::InHandle, KeyPart::OutHandle}) {
            const auto h = handlePosition(*data, ch, id.key, side);
            if (!h) continue;
            const QPointF hp = s.view.toPixel(h->x(), h->y());
            lines.emplace_back(kp, hp);
            (s.selection->contains({id.channel, id.key, side}) ? handlesSel : handles)
                .emplace_back(hp.x() - 2.5, hp.y() - 2.5, 5, 5);
        }
    }
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setPen(QPen(kHandleLine, 1));
    p.drawLines(lines.data(), static_cast<int>(lines.size()));
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(kHandleLine);
    for (const QRectF& r : handles) p.drawEllipse(r);
    p.setBrush(kSelected);
    for (const QRectF& r : handlesSel) p.drawEllipse(r);
    p.setRenderHint(QPainter::Antialiasing, false);
    p.drawRects(keysSel.data(), static_cast<int>(keysSel.size()));
}

QString timeLabel(double t, double fps)
{
    return QStringLiteral("%1s %2f").arg(QString::number(t, 'g', 4)).arg(std::llround(t * fps));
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
        const QString label = QString::number(std::llround(s.playhead * s.fps));
        const QRectF tag(px - 16, 0, 32, 14);
        p.setPen(Qt::NoPen);
        p.setBrush(kPlayhead);
        p.drawRect(tag);
        p.setPen(Qt::white);
        p.drawText(tag, Qt::AlignCenter, label);
    }
}

}  // namespace

double niceStep(double minimum)
{
    if (!(minimum > 0) || !std::isfinite(minimum)) return 1;
    const double p10 = std::pow(10.0, std::floor(std::log10(minimum)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p10 >= minimum) return m * p10;
    return 10 * p10;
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
    if (s.fps > 0 && tStep < 1 / s.fps) tStep = 1 / s.fps;
    if (s.fps > 0 && tStep < 1) tStep = std::max(1.0, std::round(tStep * s.fps)) / s.fps;
    const double vStep = niceStep(40 / v.sy);
    p.setPen(QPen(kGrid, 1));
    for (double t = std::floor(v.timeAt(0) / tStep) * tStep; v.x(t) < area.width(); t += tStep)
        p.drawLine(QPointF(v.x(t), 0), QPointF(v.x(t), area.height()));
    for (double val = std::floor(v.valueAt(area.height()) / vStep) * vStep; v.y(val) > 0; val += vStep)
        p.drawLine(QPointF(0, v.y(val)), QPointF(area.width(), v.y(val)));
    p.setPen(QPen(kGrid.lighter(140), 1));
    p.drawLine(QPointF(0, v.y(0)), QPointF(area.width(), v.y(0)));

    if (s.doc && s.channels && s.shown && s.selection) {
        p.setRenderHint(QPainter::Antialiasing, true);
        std::vector<QPointF> points;
        points.reserve(static_cast<std::size_t>(area.width()) * 3 + 8);
        for (std::size_t c = 0; c < s.channels->size(); ++c)
            if ((*s.shown)[c]) paintCurve(p, s, (*s.channels)[c], area.width(), points);
        p.setRenderHint(QPainter::Antialiasing, false);
        paintKeys(p, s, area);
        paintSelection(p, s);
    }
    if (s.box) {
        p.setPen(QPen(QColor(255, 255, 255, 180), 1, Qt::DashLine));
        p.setBrush(QColor(255, 255, 255, 25));
        p.drawRect(*s.box);
    }
    paintRulers(p, s, area, tStep, vStep);
    p.restore();
}

}  // namespace kinema::editor
