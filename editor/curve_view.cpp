#include "editor/curve_view.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <cmath>

#include "editor/curve_geometry.h"
#include "editor/document_model.h"
#include "editor/curve_painter.h"

namespace kinema::editor {

namespace {
constexpr double kHitRadius = 6;
constexpr double kFrameMargin = 40;  // pixels around framed keys, room for their handles
constexpr double kDragThreshold = 3;  // pixels before a press becomes a drag
constexpr double kWheelStep = 1.0015;
constexpr double kDragZoom = 1.01;  // per pixel of a zoom drag  // zoom per wheel unit (120 units per notch: x1.2)
const char* const kKeyDragMerge = "curve-view.drag-keys";
const char* const kHandleDragMerge = "curve-view.drag-handle";
}  // namespace

CurveView::CurveView(DocumentModel& model, QWidget* parent) : QWidget(parent), model_(model)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setMinimumSize(320, 200);
    setAttribute(Qt::WA_OpaquePaintEvent);
    buildActions();
    connect(&model_, &DocumentModel::documentReset, this, [this] {
        channels_.clear();  // nothing of the previous document's view carries over
        clip_ = 0;
    });
    connect(&model_, &DocumentModel::currentClipChanged, this, &CurveView::showClip);
    // "Edit weight curve" in the graph editor, or back to the clip: shown and framed afresh.
    connect(&model_, &DocumentModel::weightCurveChanged, this, [this] { showClip(model_.currentClip()); });
    // A graph picked, or a node of it watched: its output, shown and framed afresh.
    connect(&model_, &DocumentModel::currentGraphChanged, this, [this] { showClip(model_.currentClip()); });
    connect(&model_, &DocumentModel::watchedGraphNodeChanged, this, [this] { showClip(model_.currentClip()); });
    connect(&model_, &DocumentModel::documentChanged, this, &CurveView::documentChanged);
    connect(&model_, &DocumentModel::timeChanged, this, &CurveView::showTime);
    playhead_ = model_.time();
    showClip(model_.currentClip());
}

const Document& CurveView::doc() const { return model_.document(); }

bool CurveView::showsGraphOutput() const { return model_.weightCurve().node == 0 && model_.currentGraphIndex() >= 0; }

const Clip* CurveView::currentClip() const
{
    if (clipIndex_ < 0 || model_.weightCurve().node != 0) return nullptr;  // a weight curve is shown instead
    if (showsGraphOutput()) return nullptr;
    return &*doc().clips[static_cast<std::size_t>(clipIndex_)];
}

void CurveView::showClip(ClipId clip)
{
    clip_ = clip;
    clipIndex_ = clip == 0 ? -1 : doc().clipIndexOf(clip);
    selection_.clear();
    channels_.clear();
    rebuildChannels();
    if (const Clip* c = currentClip()) snap_.fps = c->fps;
    if (showsGraphOutput()) snap_.fps = graphOutput_.fps();
    frameAll();
    autoFrame_ = true;
    emit selectionChanged();
}

void CurveView::setEulerInDegrees(bool on)
{
    if (on == degrees_) return;
    degrees_ = on;
    rebuildChannels();
    frameAll();
}

void CurveView::rebuildChannels()
{
    std::vector<Channel> fresh;
    if (const int graph = model_.weightCurveGraphIndex(); graph >= 0)
        fresh = buildWeightChannel(doc(), static_cast<std::size_t>(graph), model_.weightCurve().node);
    else if (showsGraphOutput())
        fresh = graphOutput_.channels(doc(), static_cast<std::size_t>(model_.currentGraphIndex()), model_.watchedGraphNode());
    else if (currentClip())
        fresh = buildChannels(doc(), static_cast<std::size_t>(clipIndex_));
    if (!degrees_)
        for (Channel& ch : fresh) ch.unit = 1;  // Euler channels show their stored radians
    keepToggles(fresh, channels_);
    channels_ = std::move(fresh);
    normalise(channels_, doc(), normalised_);
    shown_ = shownChannels(channels_);
    emit channelsRebuilt();
}

void CurveView::documentChanged()
{
    clipIndex_ = clip_ == 0 ? -1 : doc().clipIndexOf(clip_);
    if (gesture_ != Gesture::None && dragStarted_) {
        update();  // our own drag: same channels, normalisation frozen until release
        return;
    }
    rebuildChannels();
    dropStaleSelection();
    update();
    emit selectionChanged();
}

void CurveView::channelsChanged()
{
    shown_ = shownChannels(channels_);
    update();
}

void CurveView::dropStaleSelection()
{
    std::vector<KeyId> kept;
    for (const KeyId& id : selection_.items())
        if (id.channel < channels_.size() && id.key < ChannelKeys(doc(), channels_[id.channel]).size()) kept.push_back(id);
    selection_.set(std::move(kept));
}

void CurveView::setSelection(Selection selection)
{
    selection_ = std::move(selection);
    update();
    emit selectionChanged();
}

void CurveView::setViewTransform(const ViewTransform& view)
{
    view_ = view;
    autoFrame_ = false;
    update();
}

void CurveView::setPlayhead(double t) { model_.setTime(t); }

void CurveView::showTime(double t)
{
    if (t == playhead_) return;
    playhead_ = t;
    update();
    emit playheadChanged(t);
}

void CurveView::setNormalised(bool on)
{
    normalised_ = on;
    normalise(channels_, doc(), on);
    frameAll();
}

QRectF CurveView::plotArea() const
{
    return QRectF(kValueRulerWidth, kTimeRulerHeight, width() - kValueRulerWidth, height() - kTimeRulerHeight)
        .adjusted(kFrameMargin, kFrameMargin, -kFrameMargin, -kFrameMargin);
}

void CurveView::frameAll()
{
    QRectF b;
    if (keyBounds(doc(), channels_, shown_, nullptr, b)) {
        view_.frame(b.left(), b.right(), b.top(), b.bottom(), plotArea());
    } else if (double t0 = 0, t1 = 0, v0 = 0, v1 = 0; sampledBounds(channels_, shown_, t0, t1, v0, v1)) {
        view_.frame(t0, t1, v0, v1, plotArea());
    } else if (const Clip* c = currentClip()) {
        view_.frame(0, c->duration, -1, 1, plotArea());
    }
    update();
}

void CurveView::frameSelection()
{
    const std::vector<KeyId> keys = selectedKeys(selection_);
    QRectF b;
    if (keys.empty() || !keyBounds(doc(), channels_, shown_, &keys, b)) return frameAll();
    view_.frame(b.left(), b.right(), b.top(), b.bottom(), plotArea());
    update();
}

void CurveView::selectAll()
{
    std::vector<KeyId> all;
    for (std::size_t c = 0; c < channels_.size(); ++c) {
        if (!shown_[c]) continue;
        const std::size_t n = ChannelKeys(doc(), channels_[c]).size();
        for (std::size_t k = 0; k < n; ++k) all.push_back({c, k, KeyPart::Key});
    }
    Selection s;
    s.set(std::move(all));
    setSelection(std::move(s));
}

void CurveView::selectNone() { setSelection({}); }

void CurveView::push(Document next, const QString& label, const char* mergeKey)
{
    if (next == doc() && !mergeKey) return;  // nothing changed: no undo entry
    model_.push(std::move(next), label.toStdString(),
                HistoryPush{mergeKey ? std::string(mergeKey) : std::string(), mergeKey == nullptr});
    emit edited();
}

void CurveView::deleteSelection()
{
    if (selection_.empty()) return;
    push(deleteSelected(doc(), channels_, selection_), tr("Delete keys"));
    rebuildChannels();
    selection_.clear();
    emit selectionChanged();
}

void CurveView::copySelection() { clipboard_ = copySelected(doc(), channels_, selection_); }

void CurveView::paste()
{
    if (clipboard_.keys.empty()) return;
    push(pasteKeys(doc(), channels_, clipboard_, playhead_), tr("Paste keys"));
    rebuildChannels();
    selection_.clear();
    emit selectionChanged();
}

void CurveView::setInterpolation(Interpolation interpolation)
{
    push(setSelectedInterpolation(doc(), channels_, selection_, interpolation), tr("Set interpolation"));
}

void CurveView::setTangentMode(TangentMode mode)
{
    push(setSelectedTangentMode(doc(), channels_, selection_, mode), tr("Set tangent mode"));
}

void CurveView::setFields(const KeyFields& fields, const QString& label)
{
    try {
        push(setSelectedFields(doc(), channels_, selection_, fields), label);
    } catch (const EditError&) {
        return;  // a bad number: the document is unchanged
    }
    dropStaleSelection();
    emit selectionChanged();
}

void CurveView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    CurveScene scene;
    scene.doc = &doc();
    scene.channels = &channels_;
    scene.shown = &shown_;
    scene.selection = &selection_;
    scene.view = view_;
    scene.playhead = playhead_;
    if (const Clip* c = currentClip()) {
        scene.duration = c->duration;
        scene.fps = c->fps;
    }
    if (showsGraphOutput()) {
        scene.duration = graphOutput_.duration();
        scene.fps = graphOutput_.fps();
        scene.banner = graphOutput_.title();
    }
    scene.box = box_;
    scene.forms = &forms_;
    paintCurves(p, rect(), scene);
}

void CurveView::scrubTo(double x)
{
    double t = view_.timeAt(x);
    if (snap_.fps > 0) t = std::round(t * snap_.fps) / snap_.fps;  // the playhead sits on frames
    setPlayhead(t);
}

void CurveView::mousePressEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    pressPos_ = lastPos_ = pos;
    pressModifiers_ = event->modifiers();
    dragStarted_ = false;
    gesture_ = Gesture::None;
    const bool alt = event->modifiers() & Qt::AltModifier;
    const bool blender = navigation_ == Navigation::Blender;
    const bool zoom = blender ? event->button() == Qt::MiddleButton && (event->modifiers() & Qt::ControlModifier)
                              : event->button() == Qt::RightButton && alt;
    if (zoom) {
        gesture_ = Gesture::Zoom;
        zoomStart_ = view_;
        return;
    }
    if (event->button() == Qt::MiddleButton || (blender && event->button() == Qt::LeftButton && alt)) {
        gesture_ = Gesture::Pan;
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    if (pos.y() < kTimeRulerHeight) {
        gesture_ = Gesture::Scrub;
        scrubTo(pos.x());
        return;
    }
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    const bool ctrl = event->modifiers() & Qt::ControlModifier;
    const Hit hit = hitTest(doc(), channels_, shown_, selection_, view_, pos, kHitRadius);
    switch (hit.kind) {
    case Hit::Kind::Handle:
    case Hit::Kind::Key: {
        // Ctrl on a handle means "break the tangent" (see the move), not "toggle".
        if (ctrl && hit.kind == Hit::Kind::Key)
            selection_.toggle(hit.id);
        else if (shift)
            selection_.add(hit.id);
        else if (!selection_.contains(hit.id)) {
            // A handle keeps its key's handles shown; a key replaces the selection.
            if (hit.kind == Hit::Kind::Key) selection_.clear();
            selection_.add(hit.id);
        }
        emit selectionChanged();
        update();
        if (!selection_.contains(hit.id)) return;
        grabbed_ = hit.id;
        const Channel& ch = channels_[hit.id.channel];
        const ChannelKeys keys(doc(), ch);
        grabTime_ = keys.time(hit.id.key);
        grabValue_ = ch.toDisplay(keys.value(hit.id.key));
        if (hit.kind == Hit::Kind::Handle) {
            gesture_ = Gesture::Handle;
            handleStart_ = doc();
        } else {
            gesture_ = Gesture::Keys;
            keyDrag_.emplace(doc(), channels_, selection_);
        }
        return;
    }
    case Hit::Kind::Curve:
        if (ctrl) {
            try {
                push(insertKeyAt(doc(), channels_[hit.id.channel], hit.time), tr("Insert key"));
            } catch (const EditError&) {
                return;
            }
            const ChannelKeys keys(doc(), channels_[hit.id.channel]);
            const std::size_t k = keys.lowerBound(hit.time);
            selection_.clear();
            if (k < keys.size()) selection_.add({hit.id.channel, k, KeyPart::Key});
            emit selectionChanged();
            return;
        }
        [[fallthrough]];
    case Hit::Kind::None:
        gesture_ = Gesture::Box;
        box_ = QRectF(pos, pos);
        return;
    }
}

void CurveView::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    const QPointF total = pos - pressPos_;
    if (!dragStarted_ && std::abs(total.x()) + std::abs(total.y()) >= kDragThreshold) dragStarted_ = true;
    switch (gesture_) {
    case Gesture::None: return;
    case Gesture::Pan:
        autoFrame_ = false;
        view_.panBy(pos - lastPos_);
        update();
        break;
    case Gesture::Zoom:
        autoFrame_ = false;
        view_ = zoomStart_;
        view_.zoomAt(pressPos_, std::pow(kDragZoom, total.x()), std::pow(kDragZoom, -total.y()));
        update();
        break;
    case Gesture::Scrub: scrubTo(pos.x()); break;
    case Gesture::Box:
        box_ = QRectF(pressPos_, pos).normalized();
        update();
        break;
    case Gesture::Keys: {
        if (!dragStarted_ || !keyDrag_ || keyDrag_->empty()) break;
        // Shift held at the press (Maya) or during the move (Blender) constrains.
        const bool constrain = (event->modifiers() | pressModifiers_) & Qt::ShiftModifier;
        const DragOffset offset = dragOffset(total, view_, constrain, snap_, grabTime_, grabValue_);
        Selection moved;
        try {
            Document next = keyDrag_->apply(offset, &moved);
            push(std::move(next), tr("Move keys"), kKeyDragMerge);
        } catch (const EditError&) {
            break;
        }
        selection_ = std::move(moved);
        emit selectionChanged();
        break;
    }
    case Gesture::Handle: {
        const Channel& ch = channels_[grabbed_.channel];
        if (!dragStarted_ || !ch.editable()) break;  // a locked channel's handle: no undo entry
        const bool broken = (event->modifiers() | pressModifiers_) & Qt::ControlModifier;
        const QPointF to(view_.timeAt(pos.x()), view_.valueAt(pos.y()));
        try {
            push(dragHandle(handleStart_, ch, grabbed_.key, grabbed_.part, to, broken, 1 / view_.sx), tr("Drag tangent"),
                 kHandleDragMerge);
        } catch (const EditError&) {
            break;
        }
        emit selectionChanged();
        break;
    }
    }
    lastPos_ = pos;
}

void CurveView::mouseReleaseEvent(QMouseEvent* event)
{
    const Gesture g = gesture_;
    gesture_ = Gesture::None;
    if (g == Gesture::Keys || g == Gesture::Handle) {
        keyDrag_.reset();
        // A plain click on a key that was already selected (kept for a possible drag of
        // the whole selection) selects only it, as in Blender and Maya.
        if (!dragStarted_ && g == Gesture::Keys && !(pressModifiers_ & (Qt::ShiftModifier | Qt::ControlModifier))) {
            selection_.clear();
            selection_.add(grabbed_);
            emit selectionChanged();
        }
        if (dragStarted_) {
            model_.commit();
            documentChanged();  // channels and normalisation, frozen during the drag
            emit edited();
        }
        update();
        return;
    }
    if (g == Gesture::Box) {
        const std::vector<KeyId> inside =
            dragStarted_ ? keysInRect(doc(), channels_, shown_, view_, QRectF(pressPos_, event->position()))
                         : std::vector<KeyId>{};
        if (pressModifiers_ & Qt::ControlModifier)
            selection_.toggleAll(inside);
        else if (pressModifiers_ & Qt::ShiftModifier)
            selection_.addAll(inside);
        else
            selection_.set(inside);
        box_.reset();
        update();
        emit selectionChanged();
    }
}

void CurveView::wheelEvent(QWheelEvent* event)
{
    const double f = std::pow(kWheelStep, event->angleDelta().y());
    const bool timeOnly = event->modifiers() & Qt::ControlModifier;
    const bool valueOnly = event->modifiers() & Qt::ShiftModifier;
    autoFrame_ = false;
    view_.zoomAt(event->position(), valueOnly ? 1 : f, timeOnly ? 1 : f);
    update();
    event->accept();
}

void CurveView::keyPressEvent(QKeyEvent* event)
{
    if (!actions_.keys.triggerShortcut(event)) QWidget::keyPressEvent(event);
}

void CurveView::resizeEvent(QResizeEvent*)
{
    if (autoFrame_) frameAll();
}

void CurveView::buildActions()
{
    auto add = [this](const QString& text, std::initializer_list<QKeySequence> keys, auto slot) {
        return actions_.keys.add(text, keys, std::move(slot));
    };
    using K = QKeySequence;
    actions_.interpolation = {add(tr("Constant"), {K(Qt::ALT | Qt::Key_1)}, [this] { setInterpolation(Interpolation::Constant); }),
                              add(tr("Linear"), {K(Qt::ALT | Qt::Key_2)}, [this] { setInterpolation(Interpolation::Linear); }),
                              add(tr("Cubic"), {K(Qt::ALT | Qt::Key_3)}, [this] { setInterpolation(Interpolation::Cubic); })};
    actions_.tangents = {add(tr("Auto"), {K(Qt::Key_1)}, [this] { setTangentMode(TangentMode::Auto); }),
                         add(tr("Auto clamped"), {K(Qt::Key_2)}, [this] { setTangentMode(TangentMode::AutoClamped); }),
                         add(tr("Flat"), {K(Qt::Key_3)}, [this] { setTangentMode(TangentMode::Flat); }),
                         add(tr("Linear"), {K(Qt::Key_4)}, [this] { setTangentMode(TangentMode::Linear); }),
                         add(tr("Free"), {K(Qt::Key_5)}, [this] { setTangentMode(TangentMode::Free); }),
                         add(tr("Broken"), {K(Qt::Key_6)}, [this] { setTangentMode(TangentMode::Broken); })};
    actions_.copy = add(tr("Copy keys"), {K(Qt::CTRL | Qt::Key_C)}, [this] { copySelection(); });
    actions_.paste = add(tr("Paste keys at playhead"), {K(Qt::CTRL | Qt::Key_V)}, [this] { paste(); });
    actions_.remove = add(tr("Delete keys"), {K(Qt::Key_Delete), K(Qt::Key_Backspace)}, [this] { deleteSelection(); });
    actions_.selectAll = add(tr("Select all"), {K(Qt::Key_A), K(Qt::CTRL | Qt::Key_A)}, [this] { selectAll(); });
    actions_.selectNone = add(tr("Select none"), {K(Qt::ALT | Qt::Key_A), K(Qt::CTRL | Qt::SHIFT | Qt::Key_A)}, [this] { selectNone(); });
    actions_.frameAll = add(tr("Frame all"), {K(Qt::Key_Home)}, [this] { frameAll(); });
    actions_.frameSelection = add(tr("Frame selection"), {K(Qt::Key_F)}, [this] { frameSelection(); });
}

void CurveView::contextMenuEvent(QContextMenuEvent* event)
{
    if (navigation_ == Navigation::Maya && (event->modifiers() & Qt::AltModifier)) return;  // Alt+right drag zooms
    QMenu menu(this);
    const bool any = !selection_.empty();
    QMenu* interp = menu.addMenu(tr("Interpolation"));
    for (QAction* a : actions_.interpolation) interp->addAction(a);
    QMenu* tangents = menu.addMenu(tr("Tangent mode"));
    for (QAction* a : actions_.tangents) tangents->addAction(a);
    interp->setEnabled(any);
    tangents->setEnabled(any);
    menu.addSeparator();
    menu.addAction(actions_.copy);
    menu.addAction(actions_.paste);
    menu.addAction(actions_.remove);
    actions_.copy->setEnabled(any);
    actions_.remove->setEnabled(any);
    actions_.paste->setEnabled(!clipboard_.keys.empty());
    menu.addSeparator();
    for (QAction* a : {actions_.selectAll, actions_.selectNone, actions_.frameAll, actions_.frameSelection}) menu.addAction(a);
    menu.exec(event->globalPos());
    // Enabled again for the keys: each slot checks what it needs itself.
    for (QAction* a : {actions_.copy, actions_.remove, actions_.paste}) a->setEnabled(true);
}

}  // namespace kinema::editor
