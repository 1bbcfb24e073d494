// GraphView's editing commands: clipboard, duplicate, frame selected, auto-layout, insert
// on a wire, parameter sliders (graph_view.cpp has the gestures that call them).
#include <QApplication>
#include <QClipboard>
#include <QCursor>
#include <QMimeData>

#include <algorithm>
#include <cmath>
#include <limits>

#include "editor/document_model.h"
#include "editor/graph_clipboard.h"
#include "editor/graph_items.h"
#include "editor/graph_layout.h"
#include "editor/graph_view.h"
#include "io/kinema_file.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"

namespace kinema::editor {

namespace {
const char* const kSliderKey = "graph-view-slider";
}

void GraphView::frameSelected()
{
    QRectF box;
    for (NodeItem* n : nodeItems_)
        if (selected_.count(n->node())) box |= n->sceneBoundingRect();
    if (box.isEmpty()) return frameAll();
    fitInView(box.adjusted(-60, -60, 60, 60), Qt::KeepAspectRatio);
}

void GraphView::copySelection()
{
    const BlendGraph* g = model_.graph();
    if (!g || (selected_.empty() && selectedFrames_.empty())) return;
    gatherMoved();  // a selected frame takes the nodes inside it along
    BlendGraph piece = copyNodes(*g, movingNodes_, movingFrames_);
    for (GraphNode& n : piece.nodes) {  // where they are shown, laid out or placed
        const QPointF p = shownPos(n);
        n.x = p.x();
        n.y = p.y();
    }
    auto* mime = new QMimeData;
    mime->setData(QString::fromLatin1(kGraphNodesMime), QByteArray::fromStdString(fragmentText(piece)));
    QApplication::clipboard()->setMimeData(mime);
}

void GraphView::cutSelection()
{
    if (selected_.empty() && selectedFrames_.empty()) return;
    copySelection();
    const int index = model_.currentGraphIndex();
    Document doc = model_.document();
    for (GraphNodeId id : movingNodes_) doc = removeGraphNode(std::move(doc), static_cast<std::size_t>(index), id);
    for (CommentFrameId id : movingFrames_) doc = removeGraphFrame(std::move(doc), static_cast<std::size_t>(index), id);
    model_.push(std::move(doc), "Cut graph nodes");
}

void GraphView::paste()
{
    const QMimeData* mime = QApplication::clipboard()->mimeData();
    if (!mime || !mime->hasFormat(QString::fromLatin1(kGraphNodesMime))) return;
    try {
        const BlendGraph piece = parseFragment(mime->data(QString::fromLatin1(kGraphNodesMime)).toStdString());
        const QPoint cursor = viewport()->mapFromGlobal(QCursor::pos());
        pasteFragment(piece, mapToScene(viewport()->rect().contains(cursor) ? cursor : lastMouse_), "Paste graph nodes");
    } catch (const LoadError& e) {
        lastRefusal_ = QString::fromStdString(e.what());
        emit reported(lastRefusal_);
    }
}

void GraphView::duplicateSelection()
{
    const BlendGraph* g = model_.graph();
    if (!g || (selected_.empty() && selectedFrames_.empty())) return;
    gatherMoved();
    BlendGraph piece = copyNodes(*g, movingNodes_, movingFrames_);
    QPointF topLeft(std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
    for (GraphNode& n : piece.nodes) {
        const QPointF p = shownPos(n);
        n.x = p.x();
        n.y = p.y();
        topLeft = QPointF(std::min(topLeft.x(), p.x()), std::min(topLeft.y(), p.y()));
    }
    for (const CommentFrame& f : piece.frames) topLeft = QPointF(std::min(topLeft.x(), f.x), std::min(topLeft.y(), f.y));
    pasteFragment(piece, topLeft + QPointF(30, 30), "Duplicate graph nodes");
}

void GraphView::pasteFragment(const BlendGraph& piece, QPointF at, const std::string& label)
{
    const int index = model_.currentGraphIndex();
    if (index < 0 || (piece.nodes.empty() && piece.frames.empty())) return;
    // The piece's top-left corner (of its nodes and frames) goes to `at`.
    double left = std::numeric_limits<double>::max(), top = left;
    for (const GraphNode& n : piece.nodes) {
        left = std::min(left, n.x);
        top = std::min(top, n.y);
    }
    for (const CommentFrame& f : piece.frames) {
        left = std::min(left, f.x);
        top = std::min(top, f.y);
    }
    try {
        PastedNodes pasted = pasteNodes(model_.document(), static_cast<std::size_t>(index), piece, at.x() - left, at.y() - top);
        model_.push(std::move(pasted.doc), label);
        select({pasted.ids.begin(), pasted.ids.end()}, std::nullopt, {pasted.frames.begin(), pasted.frames.end()});
        lastRefusal_.clear();
    } catch (const EditError& e) {
        lastRefusal_ = QString::fromStdString(e.what());
        emit reported(lastRefusal_);
    }
}

void GraphView::autoLayout()
{
    const int index = model_.currentGraphIndex();
    const BlendGraph* g = model_.graph();
    if (!g || g->nodes.empty()) return;
    LayoutOptions options;
    std::vector<GraphNodePosition> positions;
    // Columns start at x = 40 so that no node lands on (0, 0), which means "never placed".
    for (const LaidOutNode& l : layeredLayout(*g, options)) positions.push_back({l.node, l.x + 40, l.y + 40});
    model_.push(moveGraphNodes(model_.document(), static_cast<std::size_t>(index), positions), "Lay out graph");
    frameAll();
}

std::optional<Edge> GraphView::wireUnder(GraphNodeId node) const
{
    const BlendGraph* g = model_.graph();
    const GraphNode* n = g ? g->find(node) : nullptr;
    if (!n || inputPorts(n->params).empty() || !hasOutput(n->params) || g->inputEdge(node, 0)) return std::nullopt;
    for (const Edge& e : g->edges)
        if (e.fromNode == node || e.toNode == node) return std::nullopt;  // only a loose node is inserted
    const QRectF body(shownPos(*n), node_geometry::size(*n));
    for (EdgeItem* e : edgeItems_)
        if (e->shape().intersects(body)) return e->edge();
    return std::nullopt;
}

Document GraphView::insertOnWire(Document doc, GraphNodeId node, const Edge& wire) const
{
    const auto graph = static_cast<std::size_t>(model_.currentGraphIndex());
    doc = kinema::disconnect(std::move(doc), graph, wire);
    doc = kinema::connect(std::move(doc), graph, {wire.fromNode, wire.fromPort, node, 0});
    return kinema::connect(std::move(doc), graph, {node, 0, wire.toNode, wire.toPort});
}

bool GraphView::sliderAt(QPointF scenePos, GraphNodeId& node) const
{
    const BlendGraph* g = model_.graph();
    if (!g) return false;
    for (auto it = g->nodes.rbegin(); it != g->nodes.rend(); ++it) {
        const QPointF p = shownPos(*it);
        const QRectF row(p + node_geometry::parameterRow().topLeft(), node_geometry::parameterRow().size());
        if (!row.contains(scenePos)) continue;
        const auto* fade = std::get_if<CrossfadeNode>(&it->params);
        if ((fade && fade->mode == CrossfadeMode::Constant) || std::holds_alternative<AdditiveNode>(it->params) ||
            std::holds_alternative<ClipNode>(it->params)) {
            node = it->id;
            return true;
        }
    }
    return false;
}

void GraphView::slideTo(QPointF scenePos)
{
    const int index = model_.currentGraphIndex();
    const BlendGraph& g = *gestureStart_.graphs[static_cast<std::size_t>(index)];
    const GraphNode* n = g.find(sliderNode_);
    if (!n) return;
    const QRectF row = node_geometry::parameterRow().translated(shownPos(*n));
    // Weights: the fraction across the row, in steps of 0.01. Speed: 0.01 per scene unit
    // dragged from where the drag began, never below 0.
    const double fraction = std::clamp((scenePos.x() - row.left()) / row.width(), 0.0, 1.0);
    const double weight = std::round(fraction * 100) / 100;
    GraphNodeParams params = n->params;
    if (auto* fade = std::get_if<CrossfadeNode>(&params)) fade->weight = weight;
    else if (auto* add = std::get_if<AdditiveNode>(&params)) add->weight = weight;
    else if (auto* clip = std::get_if<ClipNode>(&params))
        clip->speed = std::max(0.0, std::round((clip->speed + (scenePos.x() - pressScene_.x()) * 0.01) * 100) / 100);
    moved_ = true;
    model_.push(setGraphNodeParams(gestureStart_, static_cast<std::size_t>(index), sliderNode_, params), "Set graph node parameter",
                {kSliderKey, false});
}

}  // namespace kinema::editor
