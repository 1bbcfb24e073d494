#include "editor/document_model.h"

#include <QFileInfo>

#include <algorithm>
#include <cmath>

#include "model/ids.h"

namespace kinema::editor {

DocumentModel::DocumentModel(QObject* parent) : QObject(parent) {}

void DocumentModel::reset(Document doc, const QString& path, bool saved)
{
    assignMissingIds(doc);
    history_ = History(std::move(doc));
    if (!saved) history_.markDirty();
    path_ = path;
    const Document& d = history_.current();
    clip_ = d.clips.empty() ? 0 : d.clips.front()->id;
    graph_ = 0;
    graphNode_ = 0;
    weightCurve_ = {};
    watched_ = 0;
    nodes_.clear();
    checkedScene_ = history_.current().scene;
    time_ = 0;
    emit documentReset();
    emit currentClipChanged(clip_);
    emit currentGraphChanged(graph_);
    emit weightCurveChanged();
    emit watchedGraphNodeChanged(watched_);
    emit nodeSelectionChanged();
    emit timeChanged(time_);
    emit historyChanged();
    emit modifiedChanged();
}

namespace {
// Whether an edit left anything without an id. Only what the edit changed is looked at
// (unchanged clips are shared with the previous value), and no memory is allocated: a drag
// pushes on every mouse move. Duplicates cannot come from an edit (addClip, addTrack and
// addGraph give fresh ids), so 0 is all there is to look for.
bool lacksIds(const Document& doc, const Document& previous)
{
    for (const auto& clip : doc.clips) {
        const bool shared = std::any_of(previous.clips.begin(), previous.clips.end(), [&](const Cow<Clip>& p) { return p.sharesWith(clip); });
        if (shared) continue;
        if (clip->id == 0) return true;
        for (const auto& track : clip->tracks)
            if (track->id == 0) return true;
    }
    return std::any_of(doc.graphs.begin(), doc.graphs.end(), [](const Cow<BlendGraph>& g) { return g->id == 0; });
}
}  // namespace

void DocumentModel::push(Document doc, const std::string& label, HistoryPush options)
{
    const bool wasModified = isModified();
    if (lacksIds(doc, document())) assignMissingIds(doc);
    history_.push(std::move(doc), label, std::move(options));
    changed(wasModified);
}

void DocumentModel::commit()
{
    history_.commit();
    emit historyChanged();
}

bool DocumentModel::undo()
{
    const bool wasModified = isModified();
    if (!history_.undo()) return false;
    changed(wasModified);
    return true;
}

bool DocumentModel::redo()
{
    const bool wasModified = isModified();
    if (!history_.redo()) return false;
    changed(wasModified);
    return true;
}

bool DocumentModel::goTo(std::size_t entry)
{
    const bool wasModified = isModified();
    if (!history_.goTo(entry)) return false;
    changed(wasModified);
    return true;
}

void DocumentModel::changed(bool wasModified)
{
    dropStale();
    emit documentChanged();
    emit historyChanged();
    if (wasModified != isModified()) emit modifiedChanged();
}

// A clip, graph or node that the new value no longer has is no longer selected.
void DocumentModel::dropStale()
{
    const Document& d = document();
    if (clip_ != 0 && d.clipIndexOf(clip_) < 0) {
        clip_ = 0;
        emit currentClipChanged(clip_);
    }
    if (graph_ != 0 && d.graphIndexOf(graph_) < 0) {
        graph_ = 0;
        emit currentGraphChanged(graph_);
    }
    if (graphNode_ != 0 && (!graph() || !graph()->find(graphNode_))) {
        graphNode_ = 0;
        emit currentGraphNodeChanged(graphNode_);
    }
    if (weightCurve_.node != 0) {
        const int g = weightCurveGraphIndex();
        const GraphNode* n = g < 0 ? nullptr : d.graphs[static_cast<std::size_t>(g)]->find(weightCurve_.node);
        const auto* fade = n ? std::get_if<CrossfadeNode>(&n->params) : nullptr;
        if (!fade || fade->mode != CrossfadeMode::Curve) {
            weightCurve_ = {};
            emit weightCurveChanged();
        }
    }
    if (watched_ != 0 && (!graph() || !graph()->find(watched_))) {
        watched_ = 0;
        emit watchedGraphNodeChanged(watched_);
    }
    // Selected nodes can only go when the scene changed (most edits share it).
    if (!nodes_.empty() && !d.scene.sharesWith(checkedScene_)) {
        const NodeLookup lookup(*d.scene);
        const auto stale = std::remove_if(nodes_.begin(), nodes_.end(), [&](NodeId n) { return lookup.indexOf(n) < 0; });
        if (stale != nodes_.end()) {
            nodes_.erase(stale, nodes_.end());
            emit nodeSelectionChanged();
        }
    }
    checkedScene_ = d.scene;
}

QString DocumentModel::displayName() const { return path_.isEmpty() ? tr("untitled") : QFileInfo(path_).fileName(); }

void DocumentModel::markSaved(const QString& path)
{
    history_.markClean();
    path_ = path;
    emit historyChanged();
    emit modifiedChanged();
}

int DocumentModel::currentClipIndex() const { return clip_ == 0 ? -1 : document().clipIndexOf(clip_); }
int DocumentModel::currentGraphIndex() const { return graph_ == 0 ? -1 : document().graphIndexOf(graph_); }

const Clip* DocumentModel::clip() const
{
    const int i = currentClipIndex();
    return i < 0 ? nullptr : &*document().clips[static_cast<std::size_t>(i)];
}

const BlendGraph* DocumentModel::graph() const
{
    const int i = currentGraphIndex();
    return i < 0 ? nullptr : &*document().graphs[static_cast<std::size_t>(i)];
}

int DocumentModel::weightCurveGraphIndex() const
{
    return weightCurve_.graph == 0 ? -1 : document().graphIndexOf(weightCurve_.graph);
}

void DocumentModel::setWeightCurve(WeightCurve curve)
{
    const int g = curve.graph == 0 ? -1 : document().graphIndexOf(curve.graph);
    const GraphNode* n = g < 0 ? nullptr : document().graphs[static_cast<std::size_t>(g)]->find(curve.node);
    const auto* fade = n ? std::get_if<CrossfadeNode>(&n->params) : nullptr;
    if (!fade || fade->mode != CrossfadeMode::Curve) curve = {};
    if (curve == weightCurve_) return;
    weightCurve_ = curve;
    emit weightCurveChanged();
}

void DocumentModel::setWatchedGraphNode(GraphNodeId node)
{
    if (node != 0 && (!graph() || !graph()->find(node))) node = 0;
    if (node == watched_) return;
    watched_ = node;
    emit watchedGraphNodeChanged(watched_);
}

void DocumentModel::setCurrentClip(ClipId clip)
{
    setWeightCurve({});  // choosing a clip shows its curves again
    if (clip != 0 && document().clipIndexOf(clip) < 0) clip = 0;
    const bool changed = clip != clip_;
    clip_ = clip;
    // One clip or one graph is shown: choosing a clip ends the graph's turn (clip_ is set
    // first, so what follows currentGraphChanged already sees the clip).
    if (clip != 0) setCurrentGraph(0);
    if (changed) emit currentClipChanged(clip_);
}

void DocumentModel::setCurrentGraph(GraphId graph)
{
    if (graph != 0 && document().graphIndexOf(graph) < 0) graph = 0;
    if (graph == graph_) return;
    graph_ = graph;
    setWatchedGraphNode(0);  // a watch belongs to its graph
    emit currentGraphChanged(graph_);
    const BlendGraph* g = this->graph();
    setCurrentGraphNode(g && !g->nodes.empty() ? g->nodes.front().id : 0);
}

void DocumentModel::setCurrentGraphNode(GraphNodeId node)
{
    if (node != 0 && (!graph() || !graph()->find(node))) node = 0;
    if (node == graphNode_) return;
    graphNode_ = node;
    emit currentGraphNodeChanged(graphNode_);
}

void DocumentModel::setSelectedNodes(std::vector<NodeId> nodes)
{
    if (nodes == nodes_) return;
    nodes_ = std::move(nodes);
    emit nodeSelectionChanged();
}

void DocumentModel::setTime(double seconds)
{
    if (!std::isfinite(seconds) || seconds == time_) return;
    time_ = seconds;
    emit timeChanged(time_);
}

}  // namespace kinema::editor
