// The viewport's mouse and keys: navigation, picking and gizmo drags (editor/viewport.h).
#include <QAction>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

#include "editor/document_model.h"
#include "editor/pose_edits.h"
#include "editor/viewport.h"
#include "model/edits.h"

namespace kinema::editor {

namespace {

constexpr const char* kGizmoMerge = "viewport-gizmo";

PosePart partOf(GizmoMode mode)
{
    return mode == GizmoMode::Translate ? PosePart::Translation : mode == GizmoMode::Rotate ? PosePart::Rotation : PosePart::Scale;
}

}  // namespace

void Viewport::setGizmoMode(GizmoMode mode)
{
    gizmo_.mode = mode;
    showGizmo_ = true;
    update();
}

void Viewport::setGizmoLocal(bool local)
{
    gizmo_.local = local;
    update();
}

std::optional<QPointF> Viewport::gizmoHandle(int axis)
{
    const int active = model_.document().scene->indexOf(model_.activeNode());
    if (active < 0 || axis < 0 || axis > 2 || !showGizmo_) return std::nullopt;
    const glm::dmat4 world = frame().world[static_cast<std::size_t>(active)];
    const double length = gizmoLength();
    const auto axes = gizmoAxes(world, gizmo_.local && gizmo_.mode != GizmoMode::Scale);
    const glm::dvec3 origin(world[3]);
    const glm::dvec3 u = axes[static_cast<std::size_t>((axis + 1) % 3)], v = axes[static_cast<std::size_t>((axis + 2) % 3)];
    const auto points = handlePoints(gizmo_.mode, origin, axes[static_cast<std::size_t>(axis)], u, v, length);
    // The arrow's or scale handle's tip, or the ring point farthest from the centre on screen
    // (a ring seen edge-on is a line through it).
    glm::dvec2 best = project(points.back());
    if (gizmo_.mode == GizmoMode::Rotate) {
        const glm::dvec2 centre = project(origin);
        for (const glm::dvec3& p : points)
            if (glm::length(project(p) - centre) > glm::length(best - centre)) best = project(p);
    } else {
        best = project(points.front() + (points.back() - points.front()) * 0.85);
    }
    return QPointF(best.x, best.y);
}

bool Viewport::startGizmo(QPoint at)
{
    const Document& doc = model_.document();
    const int active = doc.scene->indexOf(model_.activeNode());
    if (active < 0 || !showGizmo_) return false;
    const FrameData& f = frame();
    const glm::dmat4 world = f.world[static_cast<std::size_t>(active)];
    const double length = gizmoLength();
    const bool local = gizmo_.local && gizmo_.mode != GizmoMode::Scale;
    const Projector proj = [this](const glm::dvec3& p) { return project(p); };
    const int axis = hitHandle(gizmo_.mode, world, local, length, proj, glm::dvec2(at.x(), at.y()));
    if (axis < 0) return false;
    const bool keying = autoKey_ && autoKey_->isChecked();
    if (keying && model_.currentClipIndex() < 0) {
        emit reported(tr("Auto-key is on but no clip is shown: pick a clip to key into"));
        return true;  // the press is the gizmo's all the same
    }
    const Node& node = doc.scene->nodes[static_cast<std::size_t>(active)];
    gizmo_.axis = axis;
    gizmo_.node = node.id;
    gizmo_.length = length;
    gizmo_.origin = glm::dvec3(world[3]);
    gizmo_.axisDir = gizmoAxes(world, local)[static_cast<std::size_t>(axis)];
    gizmo_.pressAt = glm::dvec2(at.x(), at.y());
    const int parent = doc.scene->indexOf(node.parent);
    gizmo_.parentWorld = parent >= 0 ? f.world[static_cast<std::size_t>(parent)] : glm::dmat4(1.0);
    if (keying) {
        gizmo_.start = f.pose.nodes[static_cast<std::size_t>(active)];  // what is shown at the playhead
    } else {
        gizmo_.start = NodePose{};
        gizmo_.start.translation = node.translation;
        gizmo_.start.rotation = node.rotation;
        gizmo_.start.scale = node.scale;
    }
    dragStart_ = doc;
    drag_ = Drag::Gizmo;
    update();
    return true;
}

void Viewport::dragGizmo(QPoint at)
{
    if (gizmo_.axis < 0) return;
    const Projector proj = [this](const glm::dvec3& p) { return project(p); };
    const double amount = dragAmount(gizmo_, proj, camera_.eye(), glm::dvec2(at.x(), at.y()));
    const NodePose value = dragged(gizmo_, amount);
    const PosePart part = partOf(gizmo_.mode);
    const bool keying = autoKey_ && autoKey_->isChecked();
    try {
        Document next = keying ? keyPosePart(dragStart_, static_cast<std::size_t>(model_.currentClipIndex()), gizmo_.node, model_.time(), part, value)
                               : setRestPart(dragStart_, gizmo_.node, part, value);
        const QString label = gizmo_.mode == GizmoMode::Translate ? tr("Move") : gizmo_.mode == GizmoMode::Rotate ? tr("Rotate") : tr("Scale");
        const QString full = keying ? tr("%1 (key)").arg(label) : tr("%1 (rest)").arg(label);
        model_.push(std::move(next), full.toStdString(), HistoryPush{kGizmoMerge, false});
        gizmoPushed_ = true;
    } catch (const EditError& e) {
        emit reported(QString::fromStdString(e.what()));
    }
}

void Viewport::endGizmo()
{
    if (gizmoPushed_) {
        model_.commit();
        emit edited(QString::fromStdString(model_.history().undoLabel()));
    }
    gizmoPushed_ = false;
    gizmo_.axis = -1;
    dragStart_ = Document{};
    update();
}

void Viewport::mousePressEvent(QMouseEvent* event)
{
    setFocus(Qt::MouseFocusReason);
    pressAt_ = lastAt_ = event->position().toPoint();
    pressModifiers_ = event->modifiers();
    const bool alt = event->modifiers() & Qt::AltModifier;
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    const bool ctrl = event->modifiers() & Qt::ControlModifier;
    const Qt::MouseButton b = event->button();
    drag_ = Drag::None;
    if (navigation_ == Navigation::Maya) {
        if (alt && b == Qt::LeftButton) drag_ = Drag::Orbit;
        else if (b == Qt::MiddleButton) drag_ = Drag::Pan;
        else if (alt && b == Qt::RightButton) drag_ = Drag::Zoom;
    } else {
        if (b == Qt::MiddleButton) drag_ = shift ? Drag::Pan : ctrl ? Drag::Zoom : Drag::Orbit;
        else if (alt && b == Qt::LeftButton) drag_ = shift ? Drag::Pan : Drag::Orbit;
    }
    if (drag_ == Drag::None && b == Qt::LeftButton) {
        if (!startGizmo(pressAt_)) drag_ = Drag::Click;
    }
    event->accept();
}

void Viewport::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint at = event->position().toPoint();
    const QPoint d = at - lastAt_;
    lastAt_ = at;
    switch (drag_) {
    case Drag::Orbit: camera_.orbit(d.x(), d.y()); break;
    case Drag::Pan: camera_.pan(d.x(), d.y(), height()); break;
    case Drag::Zoom: camera_.zoom((d.x() - d.y()) * 0.05); break;
    case Drag::Gizmo: dragGizmo(at); break;
    case Drag::Click:
    case Drag::None: return;
    }
    update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* event)
{
    if (drag_ == Drag::Gizmo) endGizmo();
    if (drag_ == Drag::Click && (event->position().toPoint() - pressAt_).manhattanLength() <= 4) {
        const NodeId hit = nodeAt(pressAt_);
        std::vector<NodeId> nodes;
        if (pressModifiers_ & Qt::ShiftModifier) {
            nodes = model_.selectedNodes();
            if (hit != kNoNode) {
                nodes.erase(std::remove(nodes.begin(), nodes.end(), hit), nodes.end());
                nodes.push_back(hit);
            }
        } else if (hit != kNoNode) {
            nodes.push_back(hit);
        }
        model_.setSelectedNodes(std::move(nodes));
    }
    drag_ = Drag::None;
    update();
}

void Viewport::wheelEvent(QWheelEvent* event)
{
    camera_.zoom(event->angleDelta().y() / 120.0);
    update();
    event->accept();
}

void Viewport::keyPressEvent(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_F: frameSelected(); break;
    case Qt::Key_Home: frameAll(); break;
    case Qt::Key_Q: setShowGizmo(false); break;
    case Qt::Key_P: setShowPaths(!showPaths_); break;
    case Qt::Key_W: setGizmoMode(GizmoMode::Translate); break;
    case Qt::Key_E: setGizmoMode(GizmoMode::Rotate); break;
    case Qt::Key_R: setGizmoMode(GizmoMode::Scale); break;
    case Qt::Key_T: setGizmoLocal(!gizmo_.local); break;
    default: QOpenGLWidget::keyPressEvent(event); return;
    }
    event->accept();
}

}  // namespace kinema::editor
