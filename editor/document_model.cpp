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
    nodes_.clear();
    time_ = 0;
    emit documentReset();
    emit currentClipChanged(clip_);
    emit currentGraphChanged(graph_);
    emit nodeSelectionChanged();
    emit timeChanged(time_);
    emit historyChanged();
    emit modifiedChanged();
}

void DocumentModel::push(Document doc, const std::string& label, HistoryPush options)
{
    const bool wasModified = isModified();
    assignMissingIds(doc);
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
    const NodeLookup lookup(*d.scene);
    const auto stale = std::remove_if(nodes_.begin(), nodes_.end(), [&](NodeId n) { return lookup.indexOf(n) < 0; });
    if (stale != nodes_.end()) {
        nodes_.erase(stale, nodes_.end());
        emit nodeSelectionChanged();
    }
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

void DocumentModel::setCurrentClip(ClipId clip)
{
    if (clip != 0 && document().clipIndexOf(clip) < 0) clip = 0;
    if (clip == clip_) return;
    clip_ = clip;
    emit currentClipChanged(clip_);
}

void DocumentModel::setCurrentGraph(GraphId graph)
{
    if (graph != 0 && document().graphIndexOf(graph) < 0) graph = 0;
    if (graph == graph_) return;
    graph_ = graph;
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
