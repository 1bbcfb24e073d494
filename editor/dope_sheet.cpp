#include "editor/dope_sheet.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "editor/curve_edits.h"
#include "editor/document_model.h"
#include "editor/dope_painter.h"

namespace kinema::editor {

namespace {
constexpr double kHitRadius = 6;       // pixels either side of a mark
constexpr double kFrameMargin = 24;    // pixels either side of the framed clip
constexpr double kDragThreshold = 3;   // pixels before a press becomes a drag
constexpr double kWheelStep = 1.0015;  // zoom per wheel unit (120 units per notch: x1.2), as the curve view
const char* const kRetimeMerge = "dope-sheet.retime";
}  // namespace

DopeSheet::DopeSheet(DocumentModel& model, QWidget* parent) : QWidget(parent), model_(model)
{
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(360, 120);
    setAttribute(Qt::WA_OpaquePaintEvent);
    buildActions();
    connect(&model_, &DocumentModel::documentReset, this, [this] {
        // Nothing of the previous document carries over; currentClipChanged follows.
        collapsed_.clear();
        selection_.clear();
        clipboard_ = {};
        clip_ = 0;
        rows_.clear();
    });
    connect(&model_, &DocumentModel::currentClipChanged, this, &DopeSheet::showClip);
    connect(&model_, &DocumentModel::documentChanged, this, &DopeSheet::documentChanged);
    connect(&model_, &DocumentModel::timeChanged, this, [this] { update(); });
    showClip(model_.currentClip());
}

const Document& DopeSheet::doc() const { return model_.document(); }

const Clip* DopeSheet::currentClip() const
{
    const int index = clip_ == 0 ? -1 : doc().clipIndexOf(clip_);
    return index < 0 ? nullptr : &*doc().clips[static_cast<std::size_t>(index)];
}

double DopeSheet::fps() const
{
    const Clip* c = currentClip();
    return c && c->fps > 0 ? c->fps : 30;
}

void DopeSheet::showClip(ClipId clip)
{
    clip_ = clip;
    selection_.clear();
    scroll_ = 0;
    rebuildRows();
    frameClip();
    autoFrame_ = true;
    emit selectionChanged();
}

void DopeSheet::rebuildRows()
{
    rows_ = buildRows(doc(), clip_, collapsed_);
    scrollBy(0);  // fewer rows (a collapse, a deleted track) may leave it past the end
}

void DopeSheet::scrollBy(double pixels)
{
    const double content = static_cast<double>(rows_.size()) * kDopeRowHeight;
    scroll_ = std::clamp(scroll_ + pixels, 0.0, std::max(0.0, content - (height() - kDopeRulerHeight)));
}

void DopeSheet::documentChanged()
{
    rebuildRows();
    // Marks whose keys are gone (an undo, another panel's edit) are no longer selected.
    // During a retime the selection is set after each push, so this keeps nothing stale.
    MarkSet kept = existingMarks(doc(), clip_, selection_);
    const bool changed = kept != selection_;
    selection_ = std::move(kept);
    update();
    if (changed) emit selectionChanged();
}

int DopeSheet::rowOfNode(NodeId node) const
{
    for (std::size_t i = 0; i < rows_.size(); ++i)
        if (rows_[i].kind == DopeRow::Kind::Node && rows_[i].node == node) return static_cast<int>(i);
    return -1;
}

int DopeSheet::rowOfTrack(TrackId track) const
{
    for (std::size_t i = 0; i < rows_.size(); ++i)
        if (rows_[i].kind == DopeRow::Kind::Track && rows_[i].track == track) return static_cast<int>(i);
    return -1;
}

double DopeSheet::yOfRow(std::size_t row) const { return dopeRowTop(row, scroll_) + kDopeRowHeight / 2.0; }

void DopeSheet::setSelection(MarkSet selection)
{
    selection_ = std::move(selection);
    update();
    emit selectionChanged();
}

void DopeSheet::selectAll()
{
    MarkSet all;
    for (const DopeRow& row : rows_) all.insert(row.marks.begin(), row.marks.end());
    setSelection(std::move(all));
}

void DopeSheet::selectNone() { setSelection({}); }

void DopeSheet::setCollapsed(NodeId node, bool collapsed)
{
    if (collapsed)
        collapsed_.insert(node);
    else
        collapsed_.erase(node);
    rebuildRows();
    update();
}

void DopeSheet::setViewTransform(const ViewTransform& view)
{
    view_ = view;
    autoFrame_ = false;
    update();
}

void DopeSheet::frameClip()
{
    const Clip* c = currentClip();
    const double end = c ? std::max(c->duration, lastKeyTime(*c)) : 1;
    const QRectF area(kDopeLabelWidth + kFrameMargin, 0, std::max(1.0, width() - kDopeLabelWidth - 2 * kFrameMargin), 1);
    view_.frame(0, end, 0, 1, area);
    update();
}

void DopeSheet::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    DopeScene scene;
    scene.rows = &rows_;
    scene.selection = &selection_;
    scene.view = view_;
    scene.scroll = scroll_;
    scene.playhead = model_.time();
    scene.fps = fps();
    if (const Clip* c = currentClip()) scene.duration = c->duration;
    scene.box = box_;
    paintDopeSheet(p, rect(), scene);
}

DopeSheet::Hit DopeSheet::hitTest(QPointF pos) const
{
    Hit hit;
    const double fromTop = pos.y() - kDopeRulerHeight + scroll_;
    if (pos.y() < kDopeRulerHeight || fromTop < 0) return hit;
    const auto row = static_cast<std::size_t>(fromTop / kDopeRowHeight);
    if (row >= rows_.size()) return hit;
    hit.row = static_cast<int>(row);
    if (pos.x() < kDopeLabelWidth) return hit;
    double best = kHitRadius;
    for (double t : rows_[row].times) {
        const double d = std::abs(view_.x(t) - pos.x());
        if (d <= best) {
            best = d;
            hit.time = t;
        }
    }
    return hit;
}

// Click semantics shared by marks and boxes: ctrl toggles (all off when all are selected,
// else all on), shift adds, a plain click replaces.
void DopeSheet::select(const std::vector<KeyMark>& marks, Qt::KeyboardModifiers modifiers)
{
    MarkSet next = selection_;
    if (modifiers & Qt::ControlModifier) {
        const bool all = std::all_of(marks.begin(), marks.end(), [&](const KeyMark& m) { return next.count(m) > 0; });
        for (const KeyMark& m : marks)
            if (all)
                next.erase(m);
            else
                next.insert(m);
    } else if (modifiers & Qt::ShiftModifier) {
        next.insert(marks.begin(), marks.end());
    } else {
        next = MarkSet(marks.begin(), marks.end());
    }
    setSelection(std::move(next));
}

void DopeSheet::scrubTo(double x)
{
    double t = view_.timeAt(x);
    if (snap_) t = std::round(t * fps()) / fps();  // the playhead sits on frames
    model_.setTime(t);
}

void DopeSheet::mousePressEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    pressPos_ = lastPos_ = pos;
    pressModifiers_ = event->modifiers();
    dragStarted_ = dragPushed_ = false;
    gesture_ = Gesture::None;
    if (event->button() == Qt::MiddleButton) {
        gesture_ = Gesture::Pan;
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    if (pos.y() < kDopeRulerHeight) {
        if (pos.x() < kDopeLabelWidth) return;
        gesture_ = Gesture::Scrub;
        scrubTo(pos.x());
        return;
    }
    const Hit hit = hitTest(pos);
    if (hit.row >= 0 && pos.x() < kDopeLabelWidth) {
        const DopeRow& row = rows_[static_cast<std::size_t>(hit.row)];
        if (row.kind == DopeRow::Kind::Node && pos.x() < kDopeTriangleWidth)
            setCollapsed(row.node, !row.collapsed);
        else
            select(row.marks, pressModifiers_);  // a label selects its row's keys
        return;
    }
    if (!hit.time) {
        gesture_ = Gesture::Box;
        box_ = QRectF(pos, pos);
        return;
    }
    grabbed_ = marksAt(rows_[static_cast<std::size_t>(hit.row)], *hit.time);
    const bool wasSelected =
        std::all_of(grabbed_.begin(), grabbed_.end(), [&](const KeyMark& m) { return selection_.count(m) > 0; });
    // A plain press on a selected mark keeps the selection, so the drag moves all of it.
    if (pressModifiers_ & (Qt::ShiftModifier | Qt::ControlModifier) || !wasSelected) select(grabbed_, pressModifiers_);
    if (!std::all_of(grabbed_.begin(), grabbed_.end(), [&](const KeyMark& m) { return selection_.count(m) > 0; }))
        return;  // ctrl took it out of the selection: nothing to drag
    gesture_ = Gesture::Marks;
    grabTime_ = *hit.time;
    dragStart_ = doc();
    dragMarks_ = selection_;
}

void DopeSheet::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    const QPointF total = pos - pressPos_;
    if (!dragStarted_ && std::abs(total.x()) + std::abs(total.y()) >= kDragThreshold) dragStarted_ = true;
    switch (gesture_) {
    case Gesture::None: return;
    case Gesture::Pan: {
        autoFrame_ = false;
        const QPointF d = pos - lastPos_;
        view_.panBy(QPointF(d.x(), 0));
        scrollBy(-d.y());
        update();
        break;
    }
    case Gesture::Scrub: scrubTo(pos.x()); break;
    case Gesture::Box:
        box_ = QRectF(pressPos_, pos).normalized();
        update();
        break;
    case Gesture::Marks: {
        if (!dragStarted_) break;
        // The curve editor's offset and frame snapping, for x only: the grabbed mark lands
        // on a frame and every other selected key moves by the same amount.
        SnapOptions snap;
        snap.time = snap_ && !((event->modifiers() | pressModifiers_) & Qt::AltModifier);
        snap.fps = fps();
        const double dt = dragOffset(QPointF(total.x(), 0), view_, false, snap, grabTime_, 0).dt;
        try {
            // Always from the start document: dragging past a neighbour and back restores it.
            MarkEdit moved = retimeMarks(dragStart_, clip_, dragMarks_, dt);
            if (!dragPushed_ && moved.doc == doc()) break;  // not moved yet: no undo entry
            push(std::move(moved.doc), tr("Retime keys"), kRetimeMerge);
            dragPushed_ = true;
            setSelection(std::move(moved.marks));
        } catch (const EditError&) {
            break;
        }
        break;
    }
    }
    lastPos_ = pos;
}

void DopeSheet::mouseReleaseEvent(QMouseEvent* event)
{
    const Gesture g = gesture_;
    gesture_ = Gesture::None;
    if (g == Gesture::Marks) {
        if (dragPushed_) {
            model_.commit();
        } else if (!dragStarted_ && !(pressModifiers_ & (Qt::ShiftModifier | Qt::ControlModifier))) {
            // A plain click on one of several selected marks selects only it (Blender, Maya).
            setSelection(MarkSet(grabbed_.begin(), grabbed_.end()));
        }
        dragPushed_ = false;
        dragStart_ = {};
        return;
    }
    if (g != Gesture::Box) return;
    box_.reset();
    std::vector<KeyMark> inside;
    if (dragStarted_) {
        const QRectF box = QRectF(pressPos_, event->position()).normalized();
        for (std::size_t i = 0; i < rows_.size(); ++i) {
            if (!box.contains(QPointF(box.center().x(), yOfRow(i)))) continue;
            for (const KeyMark& m : rows_[i].marks)
                if (box.left() <= view_.x(m.time) && view_.x(m.time) <= box.right()) inside.push_back(m);
        }
    }
    if (!(pressModifiers_ & Qt::ControlModifier)) return select(inside, pressModifiers_);
    // Ctrl toggles each mark in the box, as the curve editor's box does. A node row and its
    // track rows name the same keys: each is toggled once.
    MarkSet next = selection_;
    for (const KeyMark& m : MarkSet(inside.begin(), inside.end()))
        if (!next.erase(m)) next.insert(m);
    setSelection(std::move(next));
}

void DopeSheet::wheelEvent(QWheelEvent* event)
{
    event->accept();
    if (event->position().x() < kDopeLabelWidth) {
        // Over the labels the wheel scrolls the rows: three rows a notch, as list views do.
        scrollBy(-event->angleDelta().y() / 120.0 * 3 * kDopeRowHeight);
        update();
        return;
    }
    autoFrame_ = false;
    view_.zoomAt(event->position(), std::pow(kWheelStep, event->angleDelta().y()), 1);
    update();
}

void DopeSheet::resizeEvent(QResizeEvent*)
{
    if (autoFrame_) frameClip();
}

}  // namespace kinema::editor
