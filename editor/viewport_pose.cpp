#include "editor/viewport_pose.h"

#include <exception>

#include "graph/branch.h"

namespace kinema::editor {

void PoseSource::setContent(const Document& doc, int clip, int graph, GraphNodeId watch)
{
    if (valid_ && doc == doc_ && clip == clip_ && graph == graph_ && watch == watch_) return;  // Cow parts compare by pointer first
    doc_ = doc;
    clip_ = clip;
    graph_ = graph;
    watch_ = watch;
    valid_ = true;
    graphEval_.reset();
    problem_.clear();
    playback_ = {};
    if (graph >= 0 && static_cast<std::size_t>(graph) < doc.graphs.size()) {
        try {
            const BlendGraph& g = *doc.graphs[static_cast<std::size_t>(graph)];
            graphEval_ = std::make_unique<GraphEvaluator>(doc, watch != 0 ? branchGraph(g, watch) : g);
        } catch (const std::exception& e) {
            problem_ = e.what();
        }
    } else if (clip >= 0 && static_cast<std::size_t>(clip) < doc.clips.size()) {
        playback_ = PlaybackClip(*doc.scene, *doc.clips[static_cast<std::size_t>(clip)]);
    }
}

Pose PoseSource::at(double t) const
{
    if (graphEval_) {
        Pose out;
        graphEval_->evaluate(t, scratch_, out);
        return out;
    }
    Pose pose = restPose(*doc_.scene);
    if (graph_ < 0 && clip_ >= 0 && static_cast<std::size_t>(clip_) < doc_.clips.size()) {
        samplePlayback(playback_, t, context_);
        applyPlayback(playback_, context_, pose);
    }
    return pose;
}

}  // namespace kinema::editor

namespace kinema::editor {

double PoseSource::end() const
{
    if (graphEval_) return graphEval_->naturalDuration();
    if (graph_ < 0 && clip_ >= 0 && static_cast<std::size_t>(clip_) < doc_.clips.size()) return doc_.clips[static_cast<std::size_t>(clip_)]->duration;
    return 0;
}

}  // namespace kinema::editor
