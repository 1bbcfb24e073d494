// GraphView's controls on the nodes (graph_items.h node_geometry::Control): a Clip node's
// loop chip, a timed crossfade's start, duration and warp, every node's watch eye; and the
// two commands that show a node elsewhere: Edit weight curve and Watch.
#include <QMouseEvent>

#include <algorithm>
#include <cmath>

#include "editor/document_model.h"
#include "editor/graph_items.h"
#include "editor/graph_view.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"

namespace kinema::editor {

namespace {
const char* const kControlKey = "graph-view-control";

LoopMode nextLoop(LoopMode loop)
{
    return loop == LoopMode::Once ? LoopMode::Repeat : loop == LoopMode::Repeat ? LoopMode::PingPong : LoopMode::Once;
}
}  // namespace

QPointF GraphView::controlPos(GraphNodeId node, int control) const
{
    const BlendGraph* g = model_.graph();
    const GraphNode* n = g ? g->find(node) : nullptr;
    return n ? shownPos(*n) + node_geometry::controlRect(control).center() : QPointF();
}

int GraphView::controlAt(QPointF scenePos, GraphNodeId& node) const
{
    using namespace node_geometry;
    const BlendGraph* g = model_.graph();
    if (!g) return kNoControl;
    for (auto it = g->nodes.rbegin(); it != g->nodes.rend(); ++it) {
        const QPointF at = scenePos - shownPos(*it);
        if (!QRectF(QPointF(0, 0), node_geometry::size(*it)).contains(at)) continue;
        for (int c : {kWatch, kLoop, kFadeStart, kFadeDuration, kFadeWarp})
            if (hasControl(it->params, c) && controlRect(c).contains(at)) {
                node = it->id;
                return c;
            }
        return kNoControl;  // the front-most node under the cursor decides
    }
    return kNoControl;
}

void GraphView::pressControl(GraphNodeId node, int control)
{
    using namespace node_geometry;
    const auto index = static_cast<std::size_t>(model_.currentGraphIndex());
    const GraphNode* n = model_.graph()->find(node);
    controlNode_ = node;
    control_ = control;
    if (control == kFadeStart || control == kFadeDuration) return;  // a drag: dragControl
    gesture_ = Gesture::None;  // a click: done here
    if (control == kWatch) return model_.setWatchedGraphNode(model_.watchedGraphNode() == node ? 0 : node);
    GraphNodeParams params = n->params;
    std::string label;
    if (auto* clip = std::get_if<ClipNode>(&params); clip && control == kLoop) {
        clip->loop = nextLoop(clip->loop);
        label = "Set loop mode";
    } else if (auto* fade = std::get_if<CrossfadeNode>(&params); fade && control == kFadeWarp) {
        fade->warp = !fade->warp;
        label = "Set crossfade warp";
    } else {
        return;
    }
    try {
        model_.push(setGraphNodeParams(model_.document(), index, node, params), label);
    } catch (const EditError& e) {
        emit reported(QString::fromStdString(e.what()));
    }
}

void GraphView::dragControl(QPointF scenePos)
{
    using namespace node_geometry;
    const int index = model_.currentGraphIndex();
    const GraphNode* n = index < 0 ? nullptr : gestureStart_.graphs[static_cast<std::size_t>(index)]->find(controlNode_);
    const auto* fade = n ? std::get_if<CrossfadeNode>(&n->params) : nullptr;
    if (!fade) return;
    // As the speed slider: 0.01 s per scene unit dragged from the press, in steps of 0.01 s;
    // a duration stays at least 0.01 s (it must be > 0).
    const double delta = (scenePos.x() - pressScene_.x()) * 0.01;
    CrossfadeNode changed = *fade;
    if (control_ == kFadeStart) changed.start = std::round((fade->start + delta) * 100) / 100;
    else changed.duration = std::max(0.01, std::round((fade->duration + delta) * 100) / 100);
    moved_ = true;
    try {
        model_.push(setGraphNodeParams(gestureStart_, static_cast<std::size_t>(index), controlNode_, changed),
                    control_ == kFadeStart ? "Set crossfade start" : "Set crossfade duration", {kControlKey, false});
    } catch (const EditError& e) {
        emit reported(QString::fromStdString(e.what()));
    }
}

void GraphView::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton || !model_.graph()) return QGraphicsView::mouseDoubleClickEvent(event);
    const QPointF at = mapToScene(event->position().toPoint());
    if (GraphNodeId none = 0; controlAt(at, none)) return;  // a second click on a control is a click
    if (const GraphNodeId node = nodeAt(at)) {
        if (std::holds_alternative<CrossfadeNode>(model_.graph()->find(node)->params)) editWeightCurve(node);
        return;
    }
    if (const auto hit = frameAt(at); hit && !hit->grip) renameFrame(hit->frame);
}

void GraphView::editWeightCurve(GraphNodeId node)
{
    const BlendGraph* g = model_.graph();
    const GraphNode* n = g ? g->find(node) : nullptr;
    const auto* fade = n ? std::get_if<CrossfadeNode>(&n->params) : nullptr;
    if (!fade) return;
    if (fade->mode != CrossfadeMode::Curve) {
        lastRefusal_ = tr("%1 has no weight curve: set its mode to Curve in Properties first")
                           .arg(QString::fromStdString(describe(*n)));
        return emit reported(lastRefusal_);
    }
    model_.setWeightCurve({g->id, node});
    emit reported(tr("The curve editor shows the weight curve of %1").arg(QString::fromStdString(describe(*n))));
}

void GraphView::toggleWatch()
{
    const BlendGraph* g = model_.graph();
    if (!g) return;
    GraphNodeId node = selected_.size() == 1 ? *selected_.begin() : 0;
    const GraphNode* n = g->find(node);
    if (!n || !hasOutput(n->params) || model_.watchedGraphNode() == node) node = 0;  // the Output: the graph's own
    model_.setWatchedGraphNode(node);
    emit reported(node ? tr("Watching %1: the viewport shows its output").arg(QString::fromStdString(describe(*n)))
                       : tr("Watching the graph's output"));
}

}  // namespace kinema::editor
