#pragma once
// What the viewport poses the scene with: the current graph when there is one, else the
// current clip, else the rest pose — what the timeline plays (editor/timeline.h). A clip
// plays through the playback runtime (model/playback.h, equal to model/evaluate.h within
// 1e-9), a graph through graph/evaluate_graph.h, which samples its clips the same way. No
// Qt: the clip's and the graph's runtime forms are built once per document value and
// reused every frame, with their cursors (the context) kept between frames.
#include <memory>
#include <string>

#include "graph/evaluate_graph.h"
#include "model/document.h"
#include "model/evaluate.h"
#include "model/playback.h"

namespace kinema::editor {

class PoseSource {
public:
    // `clip` / `graph`: indices in doc, -1 for none; `watch`: a node of the graph whose
    // output is shown instead of the graph's (graph/branch.h; 0: the graph's output).
    // Rebuilds only when something changed.
    void setContent(const Document& doc, int clip, int graph, GraphNodeId watch = 0);
    Pose at(double t) const;
    // Where what is shown ends: the clip's duration, the graph's natural duration, 0.
    double end() const;
    // Why the graph cannot be played ("" when it can); the rest pose is shown then.
    const std::string& problem() const { return problem_; }

private:
    Document doc_;
    int clip_ = -1, graph_ = -1;
    GraphNodeId watch_ = 0;
    bool valid_ = false;
    PlaybackClip playback_;
    mutable PlaybackContext context_;
    std::unique_ptr<GraphEvaluator> graphEval_;
    mutable GraphScratch scratch_;
    std::string problem_;
};

}  // namespace kinema::editor
