// GraphView's comment frames (graph_frames.h): adding, moving with the nodes inside,
// resizing, renaming and colouring, each one undo step.
#include <QAction>
#include <QCursor>
#include <QIcon>
#include <QLineEdit>
#include <QMenu>
#include <QPixmap>

#include <algorithm>

#include "editor/document_model.h"
#include "editor/graph_frames.h"
#include "editor/graph_items.h"
#include "editor/graph_view.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"

namespace kinema::editor {

namespace {
const char* const kResizeKey = "graph-view-frame-resize";
}

FrameItem* GraphView::frameItem(CommentFrameId frame) const
{
    for (FrameItem* f : frameItems_)
        if (f->frame() == frame) return f;
    return nullptr;
}

QPointF GraphView::frameTitlePos(CommentFrameId frame) const
{
    const BlendGraph* g = model_.graph();
    const CommentFrame* f = g ? g->findFrame(frame) : nullptr;
    return f ? frame_geometry::titleBar(*f).center() : QPointF();
}

QPointF GraphView::frameGripPos(CommentFrameId frame) const
{
    const BlendGraph* g = model_.graph();
    const CommentFrame* f = g ? g->findFrame(frame) : nullptr;
    return f ? frame_geometry::grip(*f).center() : QPointF();
}

std::optional<GraphView::FrameHit> GraphView::frameAt(QPointF scenePos) const
{
    const BlendGraph* g = model_.graph();
    if (!g) return std::nullopt;
    // The front-most frame first; only its title bar and grip take the mouse, so a box
    // select can start inside a frame.
    for (auto it = g->frames.rbegin(); it != g->frames.rend(); ++it) {
        if (frame_geometry::grip(*it).contains(scenePos)) return FrameHit{it->id, true};
        if (frame_geometry::titleBar(*it).contains(scenePos)) return FrameHit{it->id, false};
    }
    return std::nullopt;
}

void GraphView::gatherMoved()
{
    movingNodes_ = selected_;
    movingFrames_ = selectedFrames_;
    const BlendGraph* g = model_.graph();
    if (!g) return;
    // Frames inside a moved frame move too (containment is transitive: one pass over the
    // moved frames' rectangles suffices).
    std::vector<QRectF> moved;
    for (const CommentFrame& f : g->frames)
        if (movingFrames_.count(f.id)) moved.push_back(frame_geometry::rect(f));
    for (const CommentFrame& f : g->frames)
        if (std::any_of(moved.begin(), moved.end(), [&](const QRectF& r) { return frameHolds(r, frame_geometry::rect(f)); }))
            movingFrames_.insert(f.id);
    for (const CommentFrame& f : g->frames) {
        if (!movingFrames_.count(f.id)) continue;
        for (const GraphNode& n : g->nodes)
            if (frameHolds(frame_geometry::rect(f), QRectF(shownPos(n), node_geometry::size(n)))) movingNodes_.insert(n.id);
    }
}

Document GraphView::movedBy(QPointF d) const
{
    const auto index = static_cast<std::size_t>(model_.currentGraphIndex());
    const BlendGraph& g = *gestureStart_.graphs[index];
    // Nodes shown by the layout get the positions they are shown at, so nothing jumps.
    std::vector<GraphNodePosition> positions;
    for (const GraphNode& n : g.nodes) {
        const bool moving = movingNodes_.count(n.id) > 0;
        const QPointF p = shownPos(n) + (moving ? d : QPointF());
        if (moving || (n.x == 0 && n.y == 0)) positions.push_back({n.id, p.x(), p.y()});
    }
    Document doc = moveGraphNodes(gestureStart_, index, positions);
    for (const CommentFrame& f : g.frames) {
        if (!movingFrames_.count(f.id)) continue;
        CommentFrame moved = f;
        moved.x += d.x();
        moved.y += d.y();
        doc = setGraphFrame(std::move(doc), index, moved);
    }
    return doc;
}

void GraphView::resizeTo(QPointF scenePos)
{
    const int index = model_.currentGraphIndex();
    const CommentFrame* f = index < 0 ? nullptr : gestureStart_.graphs[static_cast<std::size_t>(index)]->findFrame(gestureFrame_);
    if (!f) return;
    CommentFrame sized = *f;
    const QPointF d = scenePos - pressScene_;
    sized.width = std::max(frame_geometry::kMinWidth, f->width + d.x());
    sized.height = std::max(frame_geometry::kMinHeight, f->height + d.y());
    moved_ = true;
    model_.push(setGraphFrame(gestureStart_, static_cast<std::size_t>(index), sized), "Resize comment frame", {kResizeKey, false});
}

void GraphView::addCommentFrame()
{
    const int index = model_.currentGraphIndex();
    const BlendGraph* g = model_.graph();
    if (!g) return;
    CommentFrame frame;
    frame.title = "Comment";
    QRectF around;
    for (const GraphNode& n : g->nodes)
        if (selected_.count(n.id)) around |= QRectF(shownPos(n), node_geometry::size(n));
    if (!around.isEmpty()) {
        around.adjust(-frame_geometry::kMargin, -frame_geometry::kMargin - frame_geometry::kTitle, frame_geometry::kMargin,
                      frame_geometry::kMargin);
    } else {
        const QPoint cursor = viewport()->mapFromGlobal(QCursor::pos());
        const QPointF at = menuAt_ ? *menuAt_ : mapToScene(viewport()->rect().contains(cursor) ? cursor : lastMouse_);
        around = QRectF(at, QSizeF(frame.width, frame.height));
    }
    frame.x = around.x();
    frame.y = around.y();
    frame.width = around.width();
    frame.height = around.height();
    const std::set<GraphNodeId> nodes = selected_;
    Document doc = addGraphFrame(model_.document(), static_cast<std::size_t>(index), frame);
    const CommentFrameId id = doc.graphs[static_cast<std::size_t>(index)]->frames.back().id;
    model_.push(std::move(doc), "Add comment frame");
    select(nodes, std::nullopt, {id});
    emit edited(tr("Added a comment frame: double-click its title to rename it"));
}

void GraphView::renameFrame(CommentFrameId frame)
{
    const BlendGraph* g = model_.graph();
    const CommentFrame* f = g ? g->findFrame(frame) : nullptr;
    if (!f) return;
    delete frameTitle_;
    frameTitle_ = new QLineEdit(QString::fromStdString(f->title), viewport());
    const QRect bar = mapFromScene(frame_geometry::titleBar(*f)).boundingRect();
    frameTitle_->setGeometry(bar.adjusted(4, 2, -4, -2));
    frameTitle_->selectAll();
    frameTitle_->show();
    frameTitle_->setFocus();
    // Enter commits (one undo step); Escape or leaving the field drops the text.
    connect(frameTitle_, &QLineEdit::returnPressed, this, [this, frame] {
        QLineEdit* editor = frameTitle_;
        frameTitle_ = nullptr;
        const std::string title = editor->text().toStdString();
        editor->deleteLater();
        const int index = model_.currentGraphIndex();
        const CommentFrame* current = model_.graph() ? model_.graph()->findFrame(frame) : nullptr;
        if (!current || current->title == title) return;
        CommentFrame renamed = *current;
        renamed.title = title;
        model_.push(setGraphFrame(model_.document(), static_cast<std::size_t>(index), renamed), "Rename comment frame");
        setFocus();
    });
    connect(frameTitle_, &QLineEdit::editingFinished, this, [this] {
        if (!frameTitle_ || frameTitle_->hasFocus()) return;
        frameTitle_->deleteLater();
        frameTitle_ = nullptr;
    });
}

void GraphView::frameMenu(QMenu& menu, CommentFrameId frame)
{
    connect(menu.addAction(tr("Rename frame")), &QAction::triggered, this, [this, frame] { renameFrame(frame); });
    QMenu* colours = menu.addMenu(tr("Frame colour"));
    for (std::uint32_t c : kFrameColours) {
        QPixmap swatch(16, 16);
        swatch.fill(QColor::fromRgb(static_cast<QRgb>(c)));
        QAction* pick = colours->addAction(QIcon(swatch), QStringLiteral("#%1").arg(c, 6, 16, QLatin1Char('0')));
        connect(pick, &QAction::triggered, this, [this, frame, c] {
            const CommentFrame* f = model_.graph() ? model_.graph()->findFrame(frame) : nullptr;
            if (!f || f->colour == c) return;
            CommentFrame coloured = *f;
            coloured.colour = c;
            model_.push(setGraphFrame(model_.document(), static_cast<std::size_t>(model_.currentGraphIndex()), coloured),
                        "Colour comment frame");
        });
    }
    connect(menu.addAction(tr("Delete frame")), &QAction::triggered, this, [this, frame] {
        model_.push(removeGraphFrame(model_.document(), static_cast<std::size_t>(model_.currentGraphIndex()), frame),
                    "Delete comment frames");
    });
    menu.addSeparator();
}

}  // namespace kinema::editor
