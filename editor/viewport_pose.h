#pragma once
// What the viewport poses the scene with: the current graph when there is one, else the
// current clip, else the rest pose — what the timeline plays (editor/timeline.h). The
// evaluation is the one export uses: model/evaluate.h for a clip, graph/evaluate_graph.h
// for a graph. No Qt: the binding and the graph's runtime form are built once per
// document value and reused every frame.
#include <memory>
#include <string>

#include "graph/evaluate_graph.h"
#include "model/document.h"
#include "model/evaluate.h"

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
    ClipBinding binding_;
    std::unique_ptr<GraphEvaluator> graphEval_;
    mutable GraphScratch scratch_;
    std::string problem_;
};

}  // namespace kinema::editor
