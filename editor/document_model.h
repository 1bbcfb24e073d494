#pragma once
// The editor's one observable document: owns the History, the file it belongs to, what is
// selected (clip or graph, scene nodes) and the current time, and says when any of them
// changes. Every panel is given this object and connects to its signals in its own
// constructor; nothing refreshes a panel by hand.
//
// Panels refer to clips, tracks, graphs and nodes by id (model/clip.h), never by index:
// every document this object takes gets ids first (model/ids.h).
#include <QObject>
#include <QString>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "model/history.h"

namespace kinema::editor {

class DocumentModel : public QObject {
    Q_OBJECT
public:
    explicit DocumentModel(QObject* parent = nullptr);

    const Document& document() const { return history_.current(); }
    const History& history() const { return history_; }

    // A new document (New, Open): a fresh history, nothing selected, time 0. `path` is the
    // file it was opened from ("" for none); `saved` says whether that file holds exactly
    // this document (false for an imported glTF or a recovered autosave).
    void reset(Document doc, const QString& path = {}, bool saved = true);

    // Edits. Each emits documentChanged (a push in the middle of a gesture too).
    void push(Document doc, const std::string& label, HistoryPush options = {});
    void commit();
    bool undo();
    bool redo();
    bool goTo(std::size_t entry);

    // The file: its path ("" when never saved) and whether the document differs from it.
    const QString& path() const { return path_; }
    bool isModified() const { return !history_.isClean(); }
    // The file name, or "untitled".
    QString displayName() const;
    // After a save to `path`: the current entry is the saved one.
    void markSaved(const QString& path);

    // What the views show: one clip or one graph (0: none). The graph, when there is one,
    // is what the views play; choosing a clip (non-zero) makes the current graph 0, while
    // choosing a graph keeps the current clip for when the graph is left.
    ClipId currentClip() const { return clip_; }
    GraphId currentGraph() const { return graph_; }
    // -1 when there is none (or it was deleted).
    int currentClipIndex() const;
    int currentGraphIndex() const;
    const Clip* clip() const;
    const BlendGraph* graph() const;
    void setCurrentClip(ClipId clip);
    void setCurrentGraph(GraphId graph);

    // The node of the current graph that Properties shows (0: none); a later graph editor
    // selects it too.
    GraphNodeId currentGraphNode() const { return graphNode_; }
    void setCurrentGraphNode(GraphNodeId node);

    // The crossfade (graph id, node id) whose weight curve the curve editor shows instead of
    // the current clip's curves, after "Edit weight curve" in the graph editor; {0, 0}: none.
    // Cleared when a clip is made current, and when the node is gone or leaves Curve mode.
    struct WeightCurve {
        GraphId graph = 0;
        GraphNodeId node = 0;
        bool operator==(const WeightCurve&) const = default;
    };
    const WeightCurve& weightCurve() const { return weightCurve_; }
    // The graph's index in the document, -1 when none is shown.
    int weightCurveGraphIndex() const;
    void setWeightCurve(WeightCurve curve);

    // Watch (solo a branch): the node of the current graph whose output the viewport shows
    // instead of the graph's output (0: the output). One at a time; a view state, neither
    // saved nor an undo step; cleared when the current graph changes or the node is gone.
    GraphNodeId watchedGraphNode() const { return watched_; }
    void setWatchedGraphNode(GraphNodeId node);

    // Selected scene nodes, in selection order; the last one is the active node.
    const std::vector<NodeId>& selectedNodes() const { return nodes_; }
    NodeId activeNode() const { return nodes_.empty() ? kNoNode : nodes_.back(); }
    void setSelectedNodes(std::vector<NodeId> nodes);

    // The current time in seconds (the playhead of every view).
    double time() const { return time_; }
    void setTime(double seconds);

signals:
    // A different document (New, Open): views drop all their state, then read it afresh.
    void documentReset();
    // The document value changed (an edit, undo, redo, a History jump).
    void documentChanged();
    // The history's entries, current entry or saved entry changed.
    void historyChanged();
    // The unsaved mark or the file name changed.
    void modifiedChanged();
    void currentClipChanged(kinema::ClipId clip);
    void currentGraphChanged(kinema::GraphId graph);
    void currentGraphNodeChanged(kinema::GraphNodeId node);
    void weightCurveChanged();
    void watchedGraphNodeChanged(kinema::GraphNodeId node);
    void nodeSelectionChanged();
    void timeChanged(double seconds);

private:
    // After any change of the value: ids, stale selection, signals.
    void changed(bool wasModified);
    void dropStale();

    History history_;
    QString path_;
    ClipId clip_ = 0;
    GraphId graph_ = 0;
    GraphNodeId graphNode_ = 0;
    WeightCurve weightCurve_;
    GraphNodeId watched_ = 0;
    std::vector<NodeId> nodes_;
    Cow<Scene> checkedScene_;  // the scene nodes_ was last checked against
    double time_ = 0;
};

}  // namespace kinema::editor
