#pragma once
// The three.js AnimationMixer recipe for a graph of Clip, Crossfade (constant or timed,
// with or without warp) and Additive nodes: which clips become AnimationActions, with
// which weights, loop, time scale, start, blend mode and fade schedule
// (docs/threejs-recipe.md has the three.js code that plays it). One action per path of
// the evaluator (graph/evaluate_graph.h), in the same order, so that the mixer
// accumulates exactly as the graph's evaluation does. Graphs three.js cannot express
// (masks, time-scale nodes, curve-driven weights, trims, two timed fades on one path, a
// fade before time 0) get the reasons, each naming the node, and must be baked.
#include <optional>
#include <string>
#include <vector>

#include "graph/evaluate_graph.h"

namespace kinema {

struct RecipeFade {
    bool in = true;  // fadeIn (weight 0 before start), else fadeOut
    double start = 0;
    double duration = 1;
};

struct RecipeAction {
    std::string clip;
    GraphNodeId clipNode = 0;
    bool additive = false;
    double referenceTime = 0;  // makeClipAdditive(clip, referenceTime, clip, 1)
    LoopMode loop = LoopMode::Repeat;
    double timeScale = 1;
    double startAt = 0;
    double weight = 1;         // setEffectiveWeight; with a fade-in, from its start on
    std::optional<RecipeFade> fade;
};

// actions[from].crossFadeTo(actions[to], duration, true) at mixer time `start`, in place
// of the two actions' own fade entries.
struct RecipeWarp {
    std::size_t from = 0, to = 0;
    double start = 0, duration = 1;
};

struct ThreeRecipe {
    std::string graph;
    std::vector<RecipeAction> actions;
    std::vector<RecipeWarp> warps;
    std::vector<std::string> bakeReasons;  // empty: three.js plays the recipe as the graph
    std::vector<GraphNodeId> bakeReasonNodes;  // the node each reason names, in step with it
    bool expressible() const { return bakeReasons.empty(); }
};

ThreeRecipe threeRecipe(const GraphEvaluator& graph);

}  // namespace kinema
