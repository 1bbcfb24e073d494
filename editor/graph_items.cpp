#include "editor/graph_items.h"

#include <QPainter>
#include <QPainterPathStroker>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>

#include "editor/document_model.h"

namespace kinema::editor {

namespace node_geometry {
QSizeF size(const GraphNode& node)
{
    const auto inputs = static_cast<double>(std::max<std::size_t>(1, inputPorts(node.params).size()));
    return {kWidth, kTitle + kParam + inputs * kPortRow + 6};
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

QString kindTitle(const GraphNodeParams& params)
{
    static const char* const titles[] = {"Clip", "Crossfade", "Additive", "Mask", "Time scale", "Output"};
    return QString::fromLatin1(titles[params.index()]);
}

namespace {
QColor kindColor(const GraphNodeParams& params)
{
    static const QColor colors[] = {QColor(70, 120, 190), QColor(190, 130, 50), QColor(90, 160, 90),
                                    QColor(150, 90, 170), QColor(60, 150, 160), QColor(170, 70, 70)};
    return colors[params.index()];
}
}  // namespace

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
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setPen(QPen(selected ? QColor(255, 200, 60) : QColor(20, 20, 20), selected ? 2 : 1));
    painter->setBrush(QColor(48, 48, 52));
    painter->drawRoundedRect(body, 4, 4);
    painter->setBrush(kindColor(n->params));
    painter->drawRect(QRectF(0, 0, kWidth, kTitle));
    painter->setPen(Qt::white);
    QString title = kindTitle(n->params);
    if (!n->name.empty()) title += QStringLiteral(": ") + QString::fromStdString(n->name);
    painter->drawText(QRectF(6, 0, kWidth - 12, kTitle), Qt::AlignVCenter | Qt::AlignLeft, title);
    painter->setPen(QColor(210, 210, 210));
    painter->drawText(QRectF(6, kTitle, kWidth - 12, kParam), Qt::AlignVCenter | Qt::AlignLeft, mainParameter(n->params));
    const auto ports = inputPorts(n->params);
    for (std::size_t i = 0; i < ports.size(); ++i) {
        const QPointF p = inputPort(static_cast<int>(i));
        painter->setPen(QColor(210, 210, 210));
        painter->drawText(QRectF(p.x() + 10, p.y() - kPortRow / 2, kWidth / 2, kPortRow), Qt::AlignVCenter | Qt::AlignLeft,
                          QString::fromUtf8(ports[i].data(), static_cast<int>(ports[i].size())));
        painter->setPen(Qt::black);
        painter->setBrush(QColor(230, 230, 120));
        painter->drawEllipse(p, kPortRadius, kPortRadius);
    }
    if (hasOutput(n->params)) {
        painter->setPen(Qt::black);
        painter->setBrush(QColor(120, 230, 230));
        painter->drawEllipse(outputPort(), kPortRadius, kPortRadius);
    }
}

QPainterPath EdgeItem::shape() const
{
    QPainterPathStroker stroker;
    stroker.setWidth(10);
    return stroker.createStroke(path());
}

QPainterPath EdgeItem::wire(QPointF from, QPointF to)
{
    const double dx = std::max(40.0, std::abs(to.x() - from.x()) / 2);
    QPainterPath p(from);
    p.cubicTo(from + QPointF(dx, 0), to - QPointF(dx, 0), to);
    return p;
}

}  // namespace kinema::editor
