#pragma once
// The blend-graph node editor: shows the document's current graph (DocumentModel::graph())
// as nodes and wires on a QGraphicsScene, rebuilt from the model whenever the document or
// the current graph changes. Gestures become model edits (model/blend_graph_edits.h):
//   drag nodes: one undo step "Move graph nodes" (merged while dragging, committed on release);
//   drag from a port to a port: connect, refused (nothing changes, lastRefusal() says why)
//     for a cycle, an input to an input, an output to an output, or an input already fed;
//     checked while dragging: over a port the wire is green or red with the reason;
//   Tab / right click > Add node: a search palette of node kinds and "Clip: <name>";
//   Delete: the selected nodes (and their edges) or the selected edge; Home frames all;
//   wheel zooms about the cursor, middle-drag pans;
//   Ctrl+B: bake the graph into a new clip (editor/graph_bake.h);
//   drag on empty space: box select (Ctrl/Shift adds); Ctrl+X/C/V/D: cut, copy, paste at the
//     cursor, duplicate (editor/graph_clipboard.h); F frames the selection; L lays the
//     graph out left to right (graph_layout.h), one step;
//   drop a node onto a wire: inserted there (input 0 and output), in the move's one step;
//   drag from a port into empty space: the palette, filtered to kinds that fit the port,
//     adds the node there already connected;
//   a minimap (graph_minimap.h) when some node is out of view: click or drag in it to go there;
//   drop a clip from the Outliner (kClipIdMime): a Clip node for it;
//   drag across a node's parameter row: its weight (Crossfade constant, Additive) or speed
//     (Clip) as a slider, one undo step per drag.
//   comment frames (graph_frames.h): C adds one around the selection (or at the cursor);
//     drag its title bar to move it with the nodes inside it, its corner grip to resize it,
//     double-click the title to rename it, right click for its colour; each one step;
//   double-click a crossfade in Curve mode (or its context menu entry): its weight curve
//     in the curve editor (DocumentModel::weightCurve);
//   on the node: a Clip node's loop chip cycles once / repeat / ping-pong; a timed
//     crossfade's row holds start and duration (drag across) and a warp toggle (click);
//   watch (W, or the eye in a node's title): the viewport shows that node's output
//     (DocumentModel::watchedGraphNode), W again or on the Output shows the graph's.
// Nodes never placed (at (0, 0), from older files) are shown where graph_layout.h puts
// them; the first move stores the positions shown.
#include <QGraphicsView>
#include <QPen>
#include <QPointF>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <optional>
#include <set>
#include <vector>

#include "editor/graph_bake.h"
#include "editor/graph_overlay.h"
#include "editor/view_actions.h"
#include "model/blend_graph.h"
#include "model/document.h"

class QAction;
class QGraphicsPathItem;
class QGraphicsRectItem;
class QLineEdit;
class QMenu;
class QListWidget;

namespace kinema::editor {

class DocumentModel;
class NodeItem;
class EdgeItem;
class FrameItem;

class GraphView : public QGraphicsView {
    Q_OBJECT
public:
    explicit GraphView(DocumentModel& model, QWidget* parent = nullptr);

    // Scene positions, for tests: a port's centre; the middle of a node's title bar.
    QPointF portPos(GraphNodeId node, bool output, int port = 0) const;
    QPointF nodePos(GraphNodeId node) const;
    // Why the last connection was refused ("" when the last one was made).
    const QString& lastRefusal() const { return lastRefusal_; }
    // While a wire is dragged over a port it may not join: why (shown at the cursor).
    const QString& wireHint() const { return wireHint_; }
    QPen draggedWirePen() const;
    const std::set<GraphNodeId>& selectedNodes() const { return selected_; }
    const std::set<CommentFrameId>& selectedFrames() const { return selectedFrames_; }
    FrameItem* frameItem(CommentFrameId frame) const;
    // Scene positions, for tests: the middle of a frame's title bar, its resize grip.
    QPointF frameTitlePos(CommentFrameId frame) const;
    QPointF frameGripPos(CommentFrameId frame) const;
    // The inline title editor (nullptr unless a frame is being renamed).
    QLineEdit* frameTitleEditor() const { return frameTitle_; }
    // Scene positions of the on-node controls, for tests: a Clip node's loop chip, a timed
    // crossfade's start and duration fields and warp toggle, a node's watch eye.
    QPointF controlPos(GraphNodeId node, int control) const;
    const std::optional<Edge>& selectedEdge() const { return selectedEdge_; }
    // The Add palette (nullptr unless open): a QLineEdit and a QListWidget.
    QWidget* palette() const { return palette_; }
    const ViewActions& actions() const { return actions_; }
    // Bake graph to clip (editor/graph_bake.h), for the Animation menu too.
    QAction* bakeAction() const { return bake_; }
    const GraphBakeOutcome& lastBake() const { return lastBake_; }
    // Problems, three.js status and the live trace the items show.
    const GraphOverlay& overlay() const { return overlay_; }
    EdgeItem* edgeItem(const Edge& edge) const;
    NodeItem* nodeItem(GraphNodeId node) const;

    // The minimap's rectangle in viewport pixels; empty while every node is in view.
    QRectF minimapRect() const;
    // The palette's entries matching `filter` as a subsequence, case-insensitively (opened
    // from a port: only kinds that fit it).
    QStringList paletteEntries(const QString& filter) const;

signals:
    // An edit made here, or a command that changed nothing, for the status bar.
    void edited(const QString& report);
    void reported(const QString& report);

public slots:
    void deleteSelection();
    void frameAll();
    void frameSelected();
    void copySelection();
    void cutSelection();
    void paste();
    void duplicateSelection();
    void autoLayout();
    void openPalette(QPointF scenePos);
    // A comment frame around the selected nodes, or at the cursor when none is selected.
    void addCommentFrame();
    void renameFrame(CommentFrameId frame);
    // The selected crossfade's weight curve in the curve editor (it must be in Curve mode).
    void editWeightCurve(GraphNodeId node);
    // Watch the selected node's output, or stop watching (the graph's output again).
    void toggleWatch();

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dragMoveEvent(QDragMoveEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void drawBackground(QPainter* painter, const QRectF& rect) override;
    void drawForeground(QPainter* painter, const QRectF& rect) override;
    void scrollContentsBy(int dx, int dy) override;
    bool focusNextPrevChild(bool next) override;

private:
    struct PortHit {
        GraphNodeId node = 0;
        bool output = false;
        int port = 0;
    };
    void rebuild();
    // The overlay's figures onto the items: wire pens and tooltips, node tooltips, repaint.
    void applyOverlay();
    void select(std::set<GraphNodeId> nodes, std::optional<Edge> edge, std::set<CommentFrameId> frames = {});
    QPointF shownPos(const GraphNode& node) const;
    std::optional<PortHit> portAt(QPoint viewPos) const;
    GraphNodeId nodeAt(QPointF scenePos) const;
    void finishWire(QPoint viewPos);
    // "" when the dragged wire may join `to` (then *result, if given, is the connected
    // document), else why not.
    QString wireCheck(const PortHit& to, Document* result) const;
    void addFromPalette(const QString& entry);
    void closePalette();
    // Edits of graph_view_edit.cpp.
    std::optional<Edge> wireUnder(GraphNodeId node) const;
    Document insertOnWire(Document doc, GraphNodeId node, const Edge& wire) const;
    void pasteFragment(const BlendGraph& fragment, QPointF at, const std::string& label);
    bool sliderAt(QPointF scenePos, GraphNodeId& node) const;
    void slideTo(QPointF scenePos);
    // Frames (graph_view_frames.cpp).
    struct FrameHit {
        CommentFrameId frame = 0;
        bool grip = false;
    };
    std::optional<FrameHit> frameAt(QPointF scenePos) const;
    // What a move of the selection takes along: the selected nodes and frames, the frames
    // inside those, and every node inside a moved frame (as shown at the gesture's start).
    void gatherMoved();
    Document movedBy(QPointF d) const;
    void resizeTo(QPointF scenePos);
    void frameMenu(QMenu& menu, CommentFrameId frame);
    // On-node controls (graph_view_frames.cpp): 0 none, else the control pressed.
    int controlAt(QPointF scenePos, GraphNodeId& node) const;
    void pressControl(GraphNodeId node, int control);
    void dragControl(QPointF scenePos);

    DocumentModel& model_;
    ViewActions actions_;
    GraphOverlay overlay_;
    QAction* bake_ = nullptr;
    GraphBakeOutcome lastBake_;
    std::vector<NodeItem*> nodeItems_;
    Cow<BlendGraph> shownGraph_;  // the value the items show
    // drawBackground's steady-picture check: the zoom and overlay of the last paint.
    double paintedScale_ = 0;
    std::uint64_t overlayVersion_ = 0, paintedOverlay_ = 0;
    bool nodesCached_ = false;
    std::vector<EdgeItem*> edgeItems_;
    std::vector<FrameItem*> frameItems_;
    std::set<CommentFrameId> selectedFrames_;
    std::set<GraphNodeId> movingNodes_;
    std::set<CommentFrameId> movingFrames_;
    CommentFrameId gestureFrame_ = 0;
    GraphNodeId controlNode_ = 0;
    int control_ = 0;
    QLineEdit* frameTitle_ = nullptr;
    std::vector<std::pair<GraphNodeId, QPointF>> layout_;  // where unplaced nodes are shown
    std::set<GraphNodeId> selected_;
    std::optional<Edge> selectedEdge_;
    QString lastRefusal_;
    QString wireHint_;

    enum class Gesture { None, Move, Wire, Pan, Band, Slider, Minimap, Resize, Control };
    QRectF graphBounds() const;
    void centerFromMinimap(QPointF viewPos);
    Gesture gesture_ = Gesture::None;
    QPointF pressScene_;
    QPoint pressView_;
    Document gestureStart_;
    bool moved_ = false;
    PortHit wireFrom_;
    QGraphicsPathItem* wire_ = nullptr;
    QGraphicsRectItem* band_ = nullptr;
    std::set<GraphNodeId> bandBase_;  // selected before a Ctrl/Shift box select
    GraphNodeId sliderNode_ = 0;
    std::optional<PortHit> paletteFor_;  // the palette adds a node connected to this port
    QPoint lastMouse_;
    std::optional<QPointF> menuAt_;

    QWidget* palette_ = nullptr;
    QLineEdit* paletteFilter_ = nullptr;
    QListWidget* paletteList_ = nullptr;
    QPointF paletteAt_;
};

}  // namespace kinema::editor
