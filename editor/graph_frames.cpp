#include "editor/graph_frames.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include "editor/document_model.h"

namespace kinema::editor {

const CommentFrame* FrameItem::find() const
{
    const BlendGraph* g = model_.graph();
    return g ? g->findFrame(frame_) : nullptr;
}

QRectF FrameItem::boundingRect() const
{
    const CommentFrame* f = find();
    return f ? frame_geometry::rect(*f).adjusted(-2, -2, 2, 2) : QRectF();
}

void FrameItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    using namespace frame_geometry;
    const CommentFrame* f = find();
    if (!f) return;
    const bool selected = option->state & QStyle::State_Selected;
    const QColor c = frameColour(*f);
    QColor body = c;
    body.setAlpha(50);
    painter->setPen(QPen(selected ? QColor(255, 200, 60) : c.lighter(130), selected ? 2 : 1));
    painter->setBrush(body);
    painter->drawRoundedRect(rect(*f), 6, 6);
    QColor bar = c;
    bar.setAlpha(170);
    painter->setPen(Qt::NoPen);
    painter->setBrush(bar);
    painter->drawRect(titleBar(*f).adjusted(1, 1, -1, 0));
    if (option->levelOfDetailFromTransform(painter->worldTransform()) >= 0.3) {
        painter->setPen(Qt::white);
        QFont font = painter->font();
        font.setBold(true);
        painter->setFont(font);
        painter->drawText(titleBar(*f).adjusted(8, 0, -8, 0), Qt::AlignVCenter | Qt::AlignLeft,
                          f->title.empty() ? QStringLiteral("Comment") : QString::fromStdString(f->title));
    }
    // The resize grip: three short diagonal strokes in the corner.
    painter->setPen(QPen(c.lighter(160), 1.5));
    const QRectF g = grip(*f);
    for (int i = 1; i <= 3; ++i)
        painter->drawLine(QPointF(g.right() - 3.5 * i, g.bottom() - 1), QPointF(g.right() - 1, g.bottom() - 3.5 * i));
}

}  // namespace kinema::editor
