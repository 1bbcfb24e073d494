#include "editor/graph_view.h"

#include <QContextMenuEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QPixmapCache>
#include <QGraphicsRectItem>
#include <QMimeData>
#include <QCursor>
#include <QGraphicsPathItem>
#include <QKeyEvent>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMouseEvent>
#include <QScrollBar>
#include <QToolTip>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "editor/document_model.h"
#include "editor/graph_bake.h"
#include "editor/graph_frames.h"
#include "editor/graph_items.h"
#include "editor/graph_layout.h"
#include "editor/graph_minimap.h"
#include "editor/outliner.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"

namespace kinema::editor {

namespace {
constexpr double kPortPickPixels = 9;
const char* const kMoveKey = "graph-view-move";
}  // namespace

GraphView::GraphView(DocumentModel& model, QWidget* parent) : QGraphicsView(parent), model_(model), actions_(this)
{
    // The node pictures of a steady pan live in QPixmapCache (drawBackground): room for a
    // few hundred nodes zoomed in (a few hundred KB each at 2x) beside Qt's own pixmaps, so
    // a pan does not evict and refill them (the default is 10 MB).
    if (QPixmapCache::cacheLimit() < 64 * 1024) QPixmapCache::setCacheLimit(64 * 1024);
    setScene(new QGraphicsScene(this));
    scene()->setSceneRect(-5000, -5000, 10000, 10000);
    setRenderHint(QPainter::Antialiasing);
    setBackgroundBrush(QColor(34, 34, 38));
    setTransformationAnchor(QGraphicsView::NoAnchor);
    viewport()->setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    actions_.add(tr("Add node..."), {Qt::Key_Tab}, [this] {
        // At the cursor (QCursor also knows it when no mouse move reached the view).
        const QPoint cursor = viewport()->mapFromGlobal(QCursor::pos());
        if (menuAt_) return openPalette(*menuAt_);
        openPalette(mapToScene(viewport()->rect().contains(cursor) ? cursor : lastMouse_));
    });
    actions_.add(tr("Delete"), {Qt::Key_Delete, Qt::Key_Backspace}, [this] { deleteSelection(); });
    actions_.add(tr("Frame all"), {Qt::Key_Home}, [this] { frameAll(); });
    actions_.add(tr("Frame selected"), {Qt::Key_F}, [this] { frameSelected(); });
    actions_.add(tr("Cut"), {QKeySequence::Cut}, [this] { cutSelection(); });
    actions_.add(tr("Copy"), {QKeySequence::Copy}, [this] { copySelection(); });
    actions_.add(tr("Paste"), {QKeySequence::Paste}, [this] { paste(); });
    actions_.add(tr("Duplicate"), {QKeySequence(Qt::CTRL | Qt::Key_D)}, [this] { duplicateSelection(); });
    actions_.add(tr("Auto-layout"), {Qt::Key_L}, [this] { autoLayout(); });
    actions_.add(tr("Add comment frame"), {Qt::Key_C}, [this] { addCommentFrame(); });
    actions_.add(tr("Watch node (solo its output)"), {Qt::Key_W}, [this] { toggleWatch(); });
    actions_.add(tr("Edit weight curve"), {QKeySequence(Qt::SHIFT | Qt::Key_E)}, [this] {
        if (selected_.size() == 1) editWeightCurve(*selected_.begin());
    });
    setAcceptDrops(true);
    bake_ = actions_.add(tr("Bake graph to clip"), {QKeySequence(Qt::CTRL | Qt::Key_B)}, [this] {
        const GraphBakeOutcome& o = lastBake_ = bakeCurrentGraph(model_, this);
        if (o.baked) emit edited(o.report);
        else emit reported(o.report);
    });
    // Only when the shown graph's value changed: a key drag in the curve editor shares it.
    connect(&model_, &DocumentModel::documentChanged, this, [this] {
        const int g = model_.currentGraphIndex();
        if (g >= 0 ? model_.document().graphs[static_cast<std::size_t>(g)].sharesWith(shownGraph_) : nodeItems_.empty()) {
            // The graph is the same, but clips it plays may have changed.
            overlay_.setGraph(model_.document(), g);
            return applyOverlay();
        }
        rebuild();
    });
    connect(&model_, &DocumentModel::timeChanged, this, [this](double t) {
        overlay_.setTime(t);
        applyOverlay();
    });
    connect(&model_, &DocumentModel::documentReset, this, [this] {
        selected_.clear();
        selectedFrames_.clear();
        selectedEdge_.reset();
        rebuild();
    });
    connect(&model_, &DocumentModel::currentGraphChanged, this, [this] {
        selected_.clear();
        selectedFrames_.clear();
        selectedEdge_.reset();
        rebuild();
    });
    connect(&model_, &DocumentModel::watchedGraphNodeChanged, this, [this] {
        for (NodeItem* n : nodeItems_) n->update();
    });
    // Another panel choosing the node (Properties, the Problems list) selects it here.
    connect(&model_, &DocumentModel::currentGraphNodeChanged, this, [this](GraphNodeId node) {
        if (node != 0 && !selected_.count(node)) select({node}, std::nullopt);
    });
    rebuild();
}

QPointF GraphView::shownPos(const GraphNode& node) const
{
    if (node.x != 0 || node.y != 0) return {node.x, node.y};
    for (const auto& [id, p] : layout_)
        if (id == node.id) return p;
    return {};
}

void GraphView::rebuild()
{
    nodesCached_ = false;  // the new items paint directly until the picture is steady again
    for (NodeItem* n : nodeItems_) delete n;
    for (EdgeItem* e : edgeItems_) delete e;
    for (FrameItem* f : frameItems_) delete f;
    nodeItems_.clear();
    edgeItems_.clear();
    frameItems_.clear();
    layout_.clear();
    const int index = model_.currentGraphIndex();
    shownGraph_ = index >= 0 ? model_.document().graphs[static_cast<std::size_t>(index)] : Cow<BlendGraph>();
    overlay_.setTime(model_.time());
    overlay_.setGraph(model_.document(), index);
    const BlendGraph* g = model_.graph();
    if (!g) return;
    std::erase_if(selected_, [&](GraphNodeId id) { return !g->find(id); });
    if (selectedEdge_ && std::find(g->edges.begin(), g->edges.end(), *selectedEdge_) == g->edges.end()) selectedEdge_.reset();
    std::erase_if(selectedFrames_, [&](CommentFrameId id) { return !g->findFrame(id); });
    for (std::size_t i = 0; i < g->frames.size(); ++i) {  // behind wires and nodes, in order
        auto* item = new FrameItem(model_, g->frames[i].id);
        item->setFlag(QGraphicsItem::ItemIsSelectable);
        item->setSelected(selectedFrames_.count(g->frames[i].id) > 0);
        item->setZValue(-1 - 1.0 / static_cast<double>(i + 2));
        scene()->addItem(item);
        frameItems_.push_back(item);
    }
    for (const LaidOutNode& l : layeredLayout(*g)) layout_.emplace_back(l.node, QPointF(l.x, l.y));
    for (const GraphNode& n : g->nodes) {
        auto* item = new NodeItem(model_, overlay_, n.id);
        item->setFlag(QGraphicsItem::ItemIsSelectable);
        item->setPos(shownPos(n));
        item->setSelected(selected_.count(n.id) > 0);
        item->setZValue(1);
        scene()->addItem(item);
        nodeItems_.push_back(item);
    }
    for (const Edge& e : g->edges) {
        auto* item = new EdgeItem(e);
        item->setPath(EdgeItem::wire(portPos(e.fromNode, true, e.fromPort), portPos(e.toNode, false, e.toPort)));
        scene()->addItem(item);
        edgeItems_.push_back(item);
    }
    // Room to pan around the whole graph however far it spreads (a 500-node layout is
    // 30,000 units tall), and never less than the initial ±5000.
    scene()->setSceneRect(QRectF(-5000, -5000, 10000, 10000) | scene()->itemsBoundingRect().adjusted(-2000, -2000, 2000, 2000));
    applyOverlay();
}

void GraphView::applyOverlay()
{
    ++overlayVersion_;
    const BlendGraph* g = model_.graph();
    for (EdgeItem* e : edgeItems_) {
        const auto w = overlay_.edgeWeight(e->edge());
        e->setPen(wirePen(w, selectedEdge_ && *selectedEdge_ == e->edge()));
        e->setToolTip(wireToolTip(w));
    }
    for (NodeItem* n : nodeItems_) {
        if (const GraphNode* node = g ? g->find(n->node()) : nullptr) n->setToolTip(nodeToolTip(overlay_, *node));
        n->update();
    }
}

EdgeItem* GraphView::edgeItem(const Edge& edge) const
{
    for (EdgeItem* e : edgeItems_)
        if (e->edge() == edge) return e;
    return nullptr;
}

NodeItem* GraphView::nodeItem(GraphNodeId node) const
{
    for (NodeItem* n : nodeItems_)
        if (n->node() == node) return n;
    return nullptr;
}

QPointF GraphView::portPos(GraphNodeId node, bool output, int port) const
{
    const BlendGraph* g = model_.graph();
    const GraphNode* n = g ? g->find(node) : nullptr;
    if (!n) return {};
    return shownPos(*n) + (output ? node_geometry::outputPort() : node_geometry::inputPort(port));
}

QPointF GraphView::nodePos(GraphNodeId node) const
{
    const BlendGraph* g = model_.graph();
    const GraphNode* n = g ? g->find(node) : nullptr;
    if (!n) return {};
    return shownPos(*n) + QPointF(node_geometry::kWidth / 2, node_geometry::kTitle / 2);
}

std::optional<GraphView::PortHit> GraphView::portAt(QPoint viewPos) const
{
    const BlendGraph* g = model_.graph();
    if (!g) return std::nullopt;
    const auto near = [&](QPointF scenePos) {
        const QPointF d = QPointF(mapFromScene(scenePos)) - QPointF(viewPos);
        return std::hypot(d.x(), d.y()) <= kPortPickPixels;
    };
    for (const GraphNode& n : g->nodes) {
        if (hasOutput(n.params) && near(portPos(n.id, true, 0))) return PortHit{n.id, true, 0};
        const auto ports = inputPorts(n.params);
        for (int i = 0; i < static_cast<int>(ports.size()); ++i)
            if (near(portPos(n.id, false, i))) return PortHit{n.id, false, i};
    }
    return std::nullopt;
}

GraphNodeId GraphView::nodeAt(QPointF scenePos) const
{
    const BlendGraph* g = model_.graph();
    if (!g) return 0;
    for (auto it = g->nodes.rbegin(); it != g->nodes.rend(); ++it)
        if (QRectF(shownPos(*it), node_geometry::size(*it)).contains(scenePos)) return it->id;
    return 0;
}

void GraphView::select(std::set<GraphNodeId> nodes, std::optional<Edge> edge, std::set<CommentFrameId> frames)
{
    selected_ = std::move(nodes);
    selectedEdge_ = edge;
    selectedFrames_ = std::move(frames);
    for (FrameItem* f : frameItems_) f->setSelected(selectedFrames_.count(f->frame()) > 0);
    for (NodeItem* n : nodeItems_) n->setSelected(selected_.count(n->node()) > 0);
    for (EdgeItem* e : edgeItems_) e->setPen(wirePen(overlay_.edgeWeight(e->edge()), selectedEdge_ && *selectedEdge_ == e->edge()));
    if (selected_.size() == 1) model_.setCurrentGraphNode(*selected_.begin());
}

void GraphView::mousePressEvent(QMouseEvent* event)
{
    const QPoint pos = event->position().toPoint();
    pressView_ = pos;
    pressScene_ = mapToScene(pos);
    if (event->button() == Qt::MiddleButton) {
        gesture_ = Gesture::Pan;
        return;
    }
    if (event->button() != Qt::LeftButton || !model_.graph()) return QGraphicsView::mousePressEvent(event);
    if (minimapRect().contains(QPointF(pos))) {
        gesture_ = Gesture::Minimap;
        return centerFromMinimap(QPointF(pos));
    }
    if (const auto port = portAt(pos)) {
        gesture_ = Gesture::Wire;
        wireFrom_ = *port;
        wire_ = scene()->addPath(QPainterPath(), QPen(QColor(255, 255, 255), 2, Qt::DashLine));
        wire_->setZValue(2);
        return;
    }
    if (GraphNodeId node = 0; const int control = controlAt(pressScene_, node)) {
        select({node}, std::nullopt);
        gesture_ = Gesture::Control;
        gestureStart_ = model_.document();
        moved_ = false;
        return pressControl(node, control);
    }
    if (GraphNodeId slider = 0; sliderAt(pressScene_, slider)) {
        select({slider}, std::nullopt);
        gesture_ = Gesture::Slider;
        sliderNode_ = slider;
        gestureStart_ = model_.document();
        moved_ = false;
        return;
    }
    if (const GraphNodeId node = nodeAt(pressScene_)) {
        const bool keepFrames = selected_.count(node) || (event->modifiers() & (Qt::ControlModifier | Qt::ShiftModifier));
        std::set<GraphNodeId> nodes = selected_;
        if (event->modifiers() & (Qt::ControlModifier | Qt::ShiftModifier)) {
            if (!nodes.erase(node)) nodes.insert(node);
        } else if (!nodes.count(node)) {
            nodes = {node};
        }
        select(nodes, std::nullopt, keepFrames ? selectedFrames_ : std::set<CommentFrameId>{});
        if (nodes.count(node)) {
            gesture_ = Gesture::Move;
            gestureStart_ = model_.document();
            moved_ = false;
            gatherMoved();
        }
        return;
    }
    for (EdgeItem* e : edgeItems_)
        if (e->shape().contains(pressScene_)) return select({}, e->edge());
    if (const auto hit = frameAt(pressScene_)) {
        gestureStart_ = model_.document();
        moved_ = false;
        gestureFrame_ = hit->frame;
        if (hit->grip) {
            select({}, std::nullopt, {hit->frame});
            gesture_ = Gesture::Resize;
            return;
        }
        std::set<CommentFrameId> frames = selectedFrames_;
        std::set<GraphNodeId> nodes;
        if (event->modifiers() & (Qt::ControlModifier | Qt::ShiftModifier)) {
            nodes = selected_;
            if (!frames.erase(hit->frame)) frames.insert(hit->frame);
        } else if (!frames.count(hit->frame)) {
            frames = {hit->frame};
        } else {
            nodes = selected_;
        }
        select(nodes, std::nullopt, frames);
        if (frames.count(hit->frame)) {
            gesture_ = Gesture::Move;
            gatherMoved();
        }
        return;
    }
    // Empty space: a box select, adding to the selection with Ctrl or Shift.
    bandBase_ = (event->modifiers() & (Qt::ControlModifier | Qt::ShiftModifier)) ? selected_ : std::set<GraphNodeId>{};
    select(bandBase_, std::nullopt);
    gesture_ = Gesture::Band;
    band_ = scene()->addRect(QRectF(pressScene_, pressScene_), QPen(QColor(255, 200, 60), 0, Qt::DashLine), QColor(255, 200, 60, 30));
    band_->setZValue(3);
}

void GraphView::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint pos = event->position().toPoint();
    lastMouse_ = pos;
    const QPointF scenePos = mapToScene(pos);
    if (gesture_ == Gesture::Pan) {
        const QPoint d = pos - pressView_;
        pressView_ = pos;
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
    } else if (gesture_ == Gesture::Wire && wire_) {
        const QPointF from = portPos(wireFrom_.node, wireFrom_.output, wireFrom_.port);
        wire_->setPath(wireFrom_.output ? EdgeItem::wire(from, scenePos) : EdgeItem::wire(scenePos, from));
        // Checked while dragging: over a port the wire turns green or red, and red says why.
        const auto to = portAt(pos);
        const bool self = to && to->node == wireFrom_.node && to->output == wireFrom_.output && to->port == wireFrom_.port;
        const QString why = to && !self ? wireCheck(*to, nullptr) : QString();
        if (why != wireHint_) {
            wireHint_ = why;
            if (why.isEmpty()) QToolTip::hideText();
            else QToolTip::showText(mapToGlobal(pos), why, this);
        }
        wire_->setPen(QPen(!to || self ? QColor(255, 255, 255) : why.isEmpty() ? QColor(90, 220, 120) : QColor(240, 70, 70), 2, Qt::DashLine));
    } else if (gesture_ == Gesture::Minimap) {
        centerFromMinimap(QPointF(pos));
    } else if (gesture_ == Gesture::Slider) {
        slideTo(scenePos);
    } else if (gesture_ == Gesture::Band && band_) {
        const QRectF box = QRectF(pressScene_, scenePos).normalized();
        band_->setRect(box);
        std::set<GraphNodeId> nodes = bandBase_;
        std::set<CommentFrameId> frames;
        if (const BlendGraph* g = model_.graph()) {
            for (const GraphNode& n : g->nodes)
                if (box.intersects(QRectF(shownPos(n), node_geometry::size(n)))) nodes.insert(n.id);
            for (const CommentFrame& f : g->frames)  // a frame only when wholly inside the box
                if (box.contains(frame_geometry::rect(f))) frames.insert(f.id);
        }
        if (nodes != selected_ || frames != selectedFrames_) select(nodes, std::nullopt, frames);
    } else if (gesture_ == Gesture::Move) {
        if (model_.currentGraphIndex() < 0) return;
        moved_ = true;
        model_.push(movedBy(scenePos - pressScene_), "Move graph nodes", {kMoveKey, false});
    } else if (gesture_ == Gesture::Resize) {
        resizeTo(scenePos);
    } else if (gesture_ == Gesture::Control) {
        dragControl(scenePos);
    }
    QGraphicsView::mouseMoveEvent(event);
}

void GraphView::mouseReleaseEvent(QMouseEvent* event)
{
    const Gesture g = gesture_;
    gesture_ = Gesture::None;
    if (g == Gesture::Move && moved_) {
        // One node dropped onto a wire goes into it, within the move's undo step.
        if (selected_.size() == 1 && movingFrames_.empty())
            if (const auto wire = wireUnder(*selected_.begin())) {
                try {
                    model_.push(insertOnWire(model_.document(), *selected_.begin(), *wire), "Move graph nodes", {kMoveKey, false});
                } catch (const EditError& e) {
                    emit reported(QString::fromStdString(e.what()));
                }
            }
        model_.commit();
    }
    if ((g == Gesture::Slider || g == Gesture::Resize || g == Gesture::Control) && moved_) model_.commit();
    if (g == Gesture::Band) {
        delete band_;
        band_ = nullptr;
    }
    if (g == Gesture::Wire) {
        wireHint_.clear();
        finishWire(event->position().toPoint());
    }
    if (g == Gesture::None) QGraphicsView::mouseReleaseEvent(event);
}

void GraphView::finishWire(QPoint viewPos)
{
    delete wire_;
    wire_ = nullptr;
    const auto to = portAt(viewPos);
    const int index = model_.currentGraphIndex();
    if (!to && index >= 0 && nodeAt(mapToScene(viewPos)) == 0 && (viewPos - pressView_).manhattanLength() > 8) {
        // Into empty space: add a node that fits the port, connected to it.
        const PortHit from = wireFrom_;
        openPalette(mapToScene(viewPos));
        paletteFor_ = from;
        if (paletteList_) {
            paletteList_->clear();
            paletteList_->addItems(paletteEntries({}));
            paletteList_->setCurrentRow(0);
        }
        return;
    }
    if (!to || index < 0 || (to->node == wireFrom_.node && to->output == wireFrom_.output && to->port == wireFrom_.port))
        return;
    Document next;
    const QString why = wireCheck(*to, &next);
    if (!why.isEmpty()) {
        lastRefusal_ = why;
        QToolTip::showText(mapToGlobal(viewPos), why, this);
        return;
    }
    lastRefusal_.clear();
    model_.push(std::move(next), "Connect graph nodes");
}

QString GraphView::wireCheck(const PortHit& to, Document* result) const
{
    if (to.output == wireFrom_.output)
        return to.output ? tr("Cannot connect an output to an output") : tr("Cannot connect an input to an input");
    const PortHit& out = to.output ? to : wireFrom_;
    const PortHit& in = to.output ? wireFrom_ : to;
    const Edge edge{out.node, out.port, in.node, in.port};
    const BlendGraph& graph = *model_.graph();
    if (const Edge* existing = graph.inputEdge(in.node, in.port)) {
        const auto ports = inputPorts(graph.find(in.node)->params);
        return tr("Input \"%1\" of %2 is connected already (to node %3): disconnect it first")
            .arg(QString::fromUtf8(ports[static_cast<std::size_t>(in.port)].data(),
                                   static_cast<int>(ports[static_cast<std::size_t>(in.port)].size())),
                 QString::fromStdString(describe(*graph.find(in.node))))
            .arg(existing->fromNode);
    }
    try {
        Document next = kinema::connect(model_.document(), static_cast<std::size_t>(model_.currentGraphIndex()), edge);
        if (result) *result = std::move(next);
        return {};
    } catch (const EditError& e) {
        return QString::fromStdString(e.what());
    }
}

void GraphView::deleteSelection()
{
    const int index = model_.currentGraphIndex();
    if (index < 0 || (selected_.empty() && !selectedEdge_ && selectedFrames_.empty())) return;
    const auto graph = static_cast<std::size_t>(index);
    Document doc = model_.document();
    if (!selected_.empty() || !selectedFrames_.empty()) {
        // A frame goes alone: the nodes inside it stay unless they are selected too.
        for (GraphNodeId id : selected_) doc = removeGraphNode(std::move(doc), graph, id);
        for (CommentFrameId id : selectedFrames_) doc = removeGraphFrame(std::move(doc), graph, id);
        model_.push(std::move(doc), selected_.empty() ? "Delete comment frames" : "Delete graph nodes");
    } else {
        model_.push(kinema::disconnect(std::move(doc), graph, *selectedEdge_), "Disconnect graph nodes");
    }
}

void GraphView::frameAll()
{
    QRectF all = graphBounds();
    if (!all.isEmpty()) fitInView(all.adjusted(-40, -40, 40, 40), Qt::KeepAspectRatio);
}

void GraphView::wheelEvent(QWheelEvent* event)
{
    // Zoom about the cursor: the scene point under it stays under it.
    const QPointF at = event->position();
    const QPointF before = mapToScene(at.toPoint());
    const double factor = std::pow(1.0015, event->angleDelta().y());
    scale(factor, factor);
    const QPointF after = mapToScene(at.toPoint());
    translate(after.x() - before.x(), after.y() - before.y());
}

void GraphView::keyPressEvent(QKeyEvent* event)
{
    if (!actions_.triggerShortcut(event)) QGraphicsView::keyPressEvent(event);
}

bool GraphView::focusNextPrevChild(bool) { return false; }  // Tab opens the palette

void GraphView::contextMenuEvent(QContextMenuEvent* event)
{
    QMenu menu(this);
    menuAt_ = mapToScene(event->pos());
    if (const auto hit = frameAt(*menuAt_)) frameMenu(menu, hit->frame);
    for (QAction* a : actions_.all()) menu.addAction(a);  // Add node from the menu adds where it was opened
    menu.exec(event->globalPos());
    menuAt_.reset();
}





QRectF GraphView::graphBounds() const
{
    QRectF all;
    for (NodeItem* n : nodeItems_) all |= n->sceneBoundingRect();
    for (FrameItem* f : frameItems_) all |= f->sceneBoundingRect();
    return all;
}

QRectF GraphView::minimapRect() const
{
    const QRectF all = graphBounds();
    if (all.isEmpty() || mapToScene(viewport()->rect()).boundingRect().contains(all)) return {};
    return minimap::rect(all, QRectF(viewport()->rect()));
}

void GraphView::centerFromMinimap(QPointF viewPos)
{
    const QTransform map = minimap::toMap(graphBounds(), QRectF(viewport()->rect()));
    centerOn(map.inverted().map(viewPos));
}

void GraphView::scrollContentsBy(int dx, int dy)
{
    QGraphicsView::scrollContentsBy(dx, dy);
    if (!minimapRect().isEmpty()) viewport()->update();  // the map stays put while the scene scrolls
}

// While the picture is steady (the same zoom and overlay as the last paint: a pan, a
// hover), nodes paint into a device-coordinate cache and a pan step blits them (a third of
// the work on the 25 x 20 grid, docs/PERFORMANCE.md). While zooming or playing every
// frame would repaint the cache and then blit it, which costs more than painting
// directly, so the cache is dropped. A node's own change (selection, update() from
// applyOverlay, a new item) invalidates its cached picture either way.
void GraphView::drawBackground(QPainter* painter, const QRectF& rect)
{
    const double scale = transform().m11();
    const bool steady = scale == paintedScale_ && overlayVersion_ == paintedOverlay_;
    paintedScale_ = scale;
    paintedOverlay_ = overlayVersion_;
    if (steady != nodesCached_) {
        nodesCached_ = steady;
        for (NodeItem* n : nodeItems_) n->setCacheMode(steady ? QGraphicsItem::DeviceCoordinateCache : QGraphicsItem::NoCache);
    }
    QGraphicsView::drawBackground(painter, rect);
}

void GraphView::drawForeground(QPainter* painter, const QRectF&)
{
    const QRectF map = minimapRect();
    if (map.isEmpty()) return;
    const QRectF all = graphBounds();
    const QTransform toMap = minimap::toMap(all, QRectF(viewport()->rect()));
    painter->save();
    painter->resetTransform();  // viewport pixels
    painter->setRenderHint(QPainter::Antialiasing, false);
    painter->setPen(QColor(90, 90, 100));
    painter->setBrush(QColor(20, 20, 24, 220));
    painter->drawRect(map.adjusted(-3, -3, 3, 3));
    painter->setPen(Qt::NoPen);
    const BlendGraph* g = model_.graph();
    for (NodeItem* n : nodeItems_) {
        const GraphNode* node = g ? g->find(n->node()) : nullptr;
        painter->setBrush(node ? kindColor(node->params) : QColor(120, 120, 120));
        painter->drawRect(toMap.mapRect(n->sceneBoundingRect()));
    }
    painter->setPen(QPen(QColor(255, 200, 60), 1));
    painter->setBrush(Qt::NoBrush);
    painter->drawRect(toMap.mapRect(mapToScene(viewport()->rect()).boundingRect()).intersected(map.adjusted(-3, -3, 3, 3)));
    painter->restore();
}

QPen GraphView::draggedWirePen() const { return wire_ ? wire_->pen() : QPen(); }
}  // namespace kinema::editor
