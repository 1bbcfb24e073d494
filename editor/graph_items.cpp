#include "editor/graph_items.h"

#include <QPainter>
#include <QFontMetrics>
#include <QPainterPathStroker>
#include <QStaticText>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "editor/document_model.h"
#include "editor/graph_overlay.h"

namespace kinema::editor {

namespace node_geometry {
QSizeF size(const GraphNode& node)
{
    const auto inputs = static_cast<double>(std::max<std::size_t>(1, inputPorts(node.params).size()));
    return {kWidth, kTitle + kParam + inputs * kPortRow + 6 + kLive};
}
QRectF liveRow(const GraphNode& node)
{
    const QSizeF s = size(node);
    return {6, s.height() - kLive, kWidth - 12, kLive - 4};
}
QRectF parameterRow() { return {6, kTitle, kWidth - 12, kParam}; }
QRectF badge() { return {kWidth - kBadge - 4, 4, kBadge, kTitle - 8}; }
QRectF controlRect(int control)
{
    const double row = kTitle + 2, h = kParam - 4;
    switch (control) {
    case kWatch: return {kWidth - kBadge - 26, 4, 20, kTitle - 8};
    case kLoop: return {kWidth - 6 - 64, row, 64, h};
    case kFadeStart: return {6, row, 62, h};
    case kFadeDuration: return {70, row, 62, h};
    case kFadeWarp: return {134, row, kWidth - 6 - 134, h};
    default: return {};
    }
}
bool hasControl(const GraphNodeParams& params, int control)
{
    const auto* fade = std::get_if<CrossfadeNode>(&params);
    switch (control) {
    case kWatch: return hasOutput(params);
    case kLoop: return std::holds_alternative<ClipNode>(params);
    case kFadeStart:
    case kFadeDuration:
    case kFadeWarp: return fade && fade->mode == CrossfadeMode::Timed;
    default: return false;
    }
}
QPointF inputPort(int port) { return {0, kTitle + kParam + kPortRow * (port + 0.5)}; }
QPointF outputPort() { return {kWidth, kTitle + kParam + kPortRow * 0.5}; }
}  // namespace node_geometry

QString mainParameter(const GraphNodeParams& params)
{
    const auto number = [](double v) { return QString::number(v, 'g', 3); };
    if (const auto* c = std::get_if<ClipNode>(&params)) return QString::fromStdString(c->clip);
    if (const auto* f = std::get_if<CrossfadeNode>(&params)) {
        if (f->mode == CrossfadeMode::Timed) return QStringLiteral("timed %1 s").arg(number(f->duration));
        if (f->mode == CrossfadeMode::Curve) return QStringLiteral("weight curve");
        return QStringLiteral("weight %1").arg(number(f->weight));
    }
    if (const auto* a = std::get_if<AdditiveNode>(&params)) return QStringLiteral("weight %1").arg(number(a->weight));
    if (const auto* t = std::get_if<TimeScaleNode>(&params)) return QStringLiteral("scale %1").arg(number(t->scale));
    if (const auto* m = std::get_if<MaskNode>(&params)) return QStringLiteral("%1 masked").arg(m->entries.size());
    return {};
}

QString loopName(LoopMode loop)
{
    return loop == LoopMode::Once ? QStringLiteral("once") : loop == LoopMode::Repeat ? QStringLiteral("repeat") : QStringLiteral("ping-pong");
}

QString kindTitle(const GraphNodeParams& params)
{
    static const char* const titles[] = {"Clip", "Crossfade", "Additive", "Mask", "Time scale", "Output"};
    return QString::fromLatin1(titles[params.index()]);
}

namespace {
// drawText lays out and shapes its text on every call, which dominated a 500-node repaint;
// QStaticText keeps the layout. Texts are elided to their row once, when first cached;
// the cache is small (titles, parameters, port names, live figures) and is emptied when
// it grows past a few thousand entries.
void drawCachedText(QPainter* painter, const QRectF& row, const QString& text, bool centred)
{
    struct Key {
        QString text;
        int width;
        QFont font;
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const { return qHash(k.text) ^ (static_cast<std::size_t>(k.width) << 1) ^ qHash(k.font.key()); }
    };
    static std::unordered_map<Key, QStaticText, KeyHash> cache;
    const QFont font = painter->font();
    Key key{text, static_cast<int>(row.width()), font};
    auto it = cache.find(key);
    if (it == cache.end()) {
        if (cache.size() > 4000) cache.clear();
        QStaticText st(QFontMetrics(font).elidedText(text, Qt::ElideRight, key.width));
        st.setTextFormat(Qt::PlainText);
        st.prepare(QTransform(), font);
        it = cache.emplace(std::move(key), std::move(st)).first;
    }
    const QSizeF size = it->second.size();
    const double x = centred ? row.center().x() - size.width() / 2 : row.left();
    painter->drawStaticText(QPointF(x, row.center().y() - size.height() / 2), it->second);
}

QString number(double v, int decimals) { return QString::number(v, 'f', decimals); }
QString lines(const std::vector<std::string>& texts)
{
    QStringList out;
    for (const std::string& t : texts) out << QString::fromStdString(t);
    return out.join(QLatin1Char('\n'));
}
}  // namespace

QString nodeToolTip(const GraphOverlay& overlay, const GraphNode& node)
{
    QStringList parts;
    parts << kindTitle(node.params) + (node.name.empty() ? QString() : QStringLiteral(" \"%1\"").arg(QString::fromStdString(node.name)));
    if (const auto problems = overlay.problemsOn(node.id, -1, true); !problems.empty())
        parts << QStringLiteral("Problems:\n") + lines(problems);
    switch (overlay.threeStatus(node.id)) {
    case GraphOverlay::Three::Live: parts << QStringLiteral("three.js: plays live from the recipe"); break;
    case GraphOverlay::Three::BakeNode:
        parts << QStringLiteral("three.js: must be baked:\n") + lines(overlay.threeReasons(node.id));
        break;
    case GraphOverlay::Three::BakeGraph:
        parts << QStringLiteral("three.js: this node plays live, but the graph must be baked:\n") + lines(overlay.threeReasons(node.id));
        break;
    case GraphOverlay::Three::Unknown: break;
    }
    if (const ClipTrace* c = overlay.clip(node.id))
        parts << QStringLiteral("clip time %1 of %2 s, weight %3").arg(number(c->time, 3), number(c->duration, 3), number(c->weight, 3));
    if (const auto p = overlay.fadeProgress(node.id)) parts << QStringLiteral("fade %1%").arg(number(*p * 100, 1));
    return parts.join(QStringLiteral("\n\n"));
}

QPen wirePen(std::optional<double> weight, bool selected)
{
    if (selected) return QPen(QColor(255, 200, 60), 3);
    if (!weight) return QPen(QColor(200, 200, 200), 2);
    // Width and opacity grow with the weight flowing through; a wire carrying 0 stays
    // visible, thin and faint.
    const double w = std::clamp(*weight, 0.0, 1.0);
    return QPen(QColor(200, 220, 255, static_cast<int>(60 + 195 * w)), 1 + 5 * w);
}

QString wireToolTip(std::optional<double> weight)
{
    return weight ? QStringLiteral("weight %1").arg(number(*weight, 3)) : QString();
}

QColor kindColor(const GraphNodeParams& params)
{
    static const QColor colors[] = {QColor(70, 120, 190), QColor(190, 130, 50), QColor(90, 160, 90),
                                    QColor(150, 90, 170), QColor(60, 150, 160), QColor(170, 70, 70)};
    return colors[params.index()];
}

const GraphNode* NodeItem::find() const
{
    const BlendGraph* g = model_.graph();
    return g ? g->find(node_) : nullptr;
}

QRectF NodeItem::boundingRect() const
{
    const GraphNode* n = find();
    if (!n) return {};
    const double r = node_geometry::kPortRadius + 1;
    return QRectF(QPointF(0, 0), node_geometry::size(*n)).adjusted(-r, -r, r, r);
}

void NodeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    using namespace node_geometry;
    const GraphNode* n = find();
    if (!n) return;
    const QRectF body(QPointF(0, 0), size(*n));
    const bool selected = option->state & QStyle::State_Selected;
    const bool problem = overlay_.hasProblem(node_);
    // Zoomed out far enough that text is a few pixels high, it is skipped: shapes, colours
    // and bars still tell the nodes apart, and a large graph pans and zooms smoothly.
    const bool text = option->levelOfDetailFromTransform(painter->worldTransform()) >= 0.45;
    painter->setRenderHint(QPainter::Antialiasing);
    // Nodes no path reaches at this time carry no weight: dimmed while live.
    if (const auto w = overlay_.nodeWeight(node_); w && *w == 0) painter->setOpacity(0.55);
    QPen outline(selected ? QColor(255, 200, 60) : problem ? QColor(230, 50, 50) : QColor(20, 20, 20), selected || problem ? 2 : 1);
    if (problem && selected) outline.setStyle(Qt::DashLine);
    painter->setPen(outline);
    painter->setBrush(QColor(48, 48, 52));
    painter->drawRoundedRect(body, 4, 4);
    painter->setBrush(kindColor(n->params));
    painter->drawRect(QRectF(0, 0, kWidth, kTitle));
    painter->setPen(Qt::white);
    QString title = kindTitle(n->params);
    if (!n->name.empty()) title += QStringLiteral(": ") + QString::fromStdString(n->name);
    if (text) drawCachedText(painter, QRectF(6, 0, kWidth - 16 - kBadge - (hasControl(n->params, kWatch) ? 24 : 0), kTitle), title, false);
    const GraphOverlay::Three three = overlay_.threeStatus(node_);
    if (three != GraphOverlay::Three::Unknown) {
        const bool live = three == GraphOverlay::Three::Live;
        painter->setPen(Qt::NoPen);
        painter->setBrush(live ? QColor(40, 150, 70) : three == GraphOverlay::Three::BakeNode ? QColor(210, 110, 30) : QColor(120, 110, 60));
        painter->drawRoundedRect(badge(), 3, 3);
        painter->setPen(Qt::white);
        if (text) drawCachedText(painter, badge(), live ? QStringLiteral("3js") : QStringLiteral("bake"), true);
    }
    std::optional<double> slider;
    if (const auto* f = std::get_if<CrossfadeNode>(&n->params); f && f->mode == CrossfadeMode::Constant) slider = f->weight;
    if (const auto* a = std::get_if<AdditiveNode>(&n->params)) slider = a->weight;
    if (slider) {  // a weight is a slider: drag across the row to set it
        const QRectF row = parameterRow().adjusted(0, 3, 0, -3);
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(70, 70, 78));
        painter->drawRect(row);
        painter->setBrush(kindColor(n->params).darker(130));
        painter->drawRect(QRectF(row.topLeft(), QSizeF(row.width() * std::clamp(*slider, 0.0, 1.0), row.height())));
    }
    painter->setPen(QColor(210, 210, 210));
    const auto* fade = std::get_if<CrossfadeNode>(&n->params);
    if (fade && fade->mode == CrossfadeMode::Timed) {
        paintFadeControls(painter, *fade, text);
    } else if (const auto* clip = std::get_if<ClipNode>(&n->params)) {
        const QRectF name = parameterRow().adjusted(0, 0, -controlRect(kLoop).width() - 4, 0);
        if (text) drawCachedText(painter, name, mainParameter(n->params), false);
        paintChip(painter, controlRect(kLoop), loopName(clip->loop), clip->loop != LoopMode::Once, text);
    } else if (text) {
        drawCachedText(painter, parameterRow(), mainParameter(n->params), false);
    }
    if (hasControl(n->params, kWatch)) paintEye(painter, controlRect(kWatch), model_.watchedGraphNode() == node_);
    const auto ports = inputPorts(n->params);
    for (std::size_t i = 0; i < ports.size(); ++i) {
        const QPointF p = inputPort(static_cast<int>(i));
        painter->setPen(QColor(210, 210, 210));
        if (text)
            drawCachedText(painter, QRectF(p.x() + 10, p.y() - kPortRow / 2, kWidth / 2, kPortRow),
                           QString::fromUtf8(ports[i].data(), static_cast<int>(ports[i].size())), false);
        const bool bad = !overlay_.problemsOn(node_, static_cast<int>(i)).empty();
        painter->setPen(bad ? QPen(QColor(230, 50, 50), 2.5) : QPen(Qt::black));
        painter->setBrush(bad ? QColor(240, 120, 120) : QColor(230, 230, 120));
        painter->drawEllipse(p, kPortRadius, kPortRadius);
    }
    paintLive(painter, *n, text);
    if (model_.watchedGraphNode() == node_) {  // watched: its output is what the viewport shows
        painter->setPen(QPen(QColor(80, 230, 230), 3));
        painter->setBrush(Qt::NoBrush);
        painter->drawRoundedRect(body.adjusted(-4, -4, 4, 4), 6, 6);
    }
    if (hasOutput(n->params)) {
        painter->setPen(Qt::black);
        painter->setBrush(QColor(120, 230, 230));
        painter->drawEllipse(outputPort(), kPortRadius, kPortRadius);
    }
}

void NodeItem::paintChip(QPainter* painter, const QRectF& rect, const QString& label, bool on, bool withText)
{
    painter->setPen(QPen(QColor(20, 20, 24), 1));
    painter->setBrush(on ? QColor(70, 100, 140) : QColor(62, 62, 70));
    painter->drawRoundedRect(rect, 3, 3);
    painter->setPen(QColor(230, 230, 230));
    if (withText) drawCachedText(painter, rect, label, true);
}

void NodeItem::paintFadeControls(QPainter* painter, const CrossfadeNode& fade, bool withText)
{
    using namespace node_geometry;
    paintChip(painter, controlRect(kFadeStart), QStringLiteral("at %1 s").arg(QString::number(fade.start, 'f', 2)), false, withText);
    paintChip(painter, controlRect(kFadeDuration), QStringLiteral("%1 s").arg(QString::number(fade.duration, 'f', 2)), false, withText);
    paintChip(painter, controlRect(kFadeWarp), QStringLiteral("warp"), fade.warp, withText);
}

void NodeItem::paintEye(QPainter* painter, const QRectF& rect, bool on)
{
    // An eye: an almond outline with a pupil, filled while the node is watched.
    QPainterPath eye;
    const QPointF l(rect.left() + 1, rect.center().y()), r(rect.right() - 1, rect.center().y());
    eye.moveTo(l);
    eye.quadTo(QPointF(rect.center().x(), rect.top() - 2), r);
    eye.quadTo(QPointF(rect.center().x(), rect.bottom() + 2), l);
    painter->setPen(QPen(on ? QColor(80, 230, 230) : QColor(235, 235, 235, 150), 1.5));
    painter->setBrush(on ? QColor(20, 60, 70) : Qt::NoBrush);
    painter->drawPath(eye);
    painter->setBrush(on ? QColor(80, 230, 230) : QColor(235, 235, 235, 150));
    painter->drawEllipse(rect.center(), 2.5, 2.5);
}

void NodeItem::paintLive(QPainter* painter, const GraphNode& n, bool withText) const
{
    using namespace node_geometry;
    const QRectF row = liveRow(n);
    std::optional<double> fraction;
    QString text;
    if (const ClipTrace* c = overlay_.clip(node_)) {
        fraction = c->duration > 0 ? c->time / c->duration : 0.0;
        text = QStringLiteral("%1 / %2 s").arg(number(c->time, 2), number(c->duration, 2));
    } else if (const auto p = overlay_.fadeProgress(node_)) {
        fraction = *p;
        text = QStringLiteral("fade %1%").arg(number(*p * 100, 0));
    }  // other nodes: their wires say what flows (a sum over a mask's two sides would mislead)
    if (fraction) {
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(30, 30, 34));
        painter->drawRect(row);
        painter->setBrush(QColor(90, 170, 230));
        painter->drawRect(QRectF(row.topLeft(), QSizeF(row.width() * std::clamp(*fraction, 0.0, 1.0), row.height())));
    }
    if (withText && !text.isEmpty()) {
        QFont f = painter->font();
        f.setPointSizeF(f.pointSizeF() * 0.85);
        painter->setFont(f);
        painter->setPen(QColor(235, 235, 235));
        drawCachedText(painter, row, text, true);
    }
}

QPainterPath EdgeItem::shape() const
{
    QPainterPathStroker stroker;
    stroker.setWidth(10);
    return stroker.createStroke(path());
}

namespace {
QPointF lerp(QPointF a, QPointF b, double t) { return a + (b - a) * t; }

// de Casteljau: the cubic c split at t; the left half into l, the right into r.
void splitCubic(const QPointF (&c)[4], double t, QPointF (&l)[4], QPointF (&r)[4])
{
    const QPointF a = lerp(c[0], c[1], t), b = lerp(c[1], c[2], t), d = lerp(c[2], c[3], t);
    const QPointF e = lerp(a, b, t), f = lerp(b, d, t), g = lerp(e, f, t);
    l[0] = c[0], l[1] = a, l[2] = e, l[3] = g;
    r[0] = g, r[1] = f, r[2] = d, r[3] = c[3];
}
}  // namespace

void EdgeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    painter->setPen(pen());
    painter->setBrush(Qt::NoBrush);
    const QPainterPath& p = path();
    const QPaintDevice* device = painter->device();
    const bool cubic = p.elementCount() == 4 && p.elementAt(1).type == QPainterPath::CurveToElement;
    bool invertible = false;
    const QTransform toScene = painter->worldTransform().inverted(&invertible);
    if (!cubic || !device || !invertible) return painter->drawPath(p);
    // What can show, in scene units, widened by the pen and the chords' sag below.
    const double margin = pen().widthF() + 12;
    const QRectF visible = toScene.mapRect(QRectF(0, 0, device->width(), device->height())).adjusted(-margin, -margin, margin, margin);
    if (visible.contains(p.controlPointRect())) return painter->drawPath(p);
    const QPointF c[4] = {p.elementAt(0), p.elementAt(1), p.elementAt(2), p.elementAt(3)};
    // The first and last of 32 chords whose box meets the visible rectangle.
    constexpr int kChords = 32;
    int first = -1, last = -1;
    QPointF previous = c[0];
    for (int i = 1; i <= kChords; ++i) {
        const double t = static_cast<double>(i) / kChords, u = 1 - t;
        const QPointF q = c[0] * (u * u * u) + c[1] * (3 * u * u * t) + c[2] * (3 * u * t * t) + c[3] * (t * t * t);
        if (QRectF(previous, q).normalized().adjusted(-1, -1, 1, 1).intersects(visible)) {
            if (first < 0) first = i - 1;
            last = i;
        }
        previous = q;
    }
    if (first < 0) return;
    const double t0 = static_cast<double>(first) / kChords, t1 = static_cast<double>(last) / kChords;
    QPointF left[4], right[4], part[4];
    splitCubic(c, t1, left, right);                 // [0, t1]
    splitCubic(left, t1 > 0 ? t0 / t1 : 0, right, part);  // its [t0, t1]
    QPainterPath shown(part[0]);
    shown.cubicTo(part[1], part[2], part[3]);
    painter->drawPath(shown);
}

QPainterPath EdgeItem::wire(QPointF from, QPointF to)
{
    const double dx = std::max(40.0, std::abs(to.x() - from.x()) / 2);
    QPainterPath p(from);
    p.cubicTo(from + QPointF(dx, 0), to - QPointF(dx, 0), to);
    return p;
}

}  // namespace kinema::editor
