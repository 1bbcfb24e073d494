#include "graph/recipe.h"

#include <set>

namespace kinema {

namespace {

// Indices of the nodes the output reaches.
std::set<std::size_t> reachable(const BlendGraph& g)
{
    std::set<std::size_t> seen;
    std::vector<std::size_t> stack;
    for (std::size_t i = 0; i < g.nodes.size(); ++i)
        if (std::holds_alternative<OutputNode>(g.nodes[i].params)) stack.push_back(i);
    while (!stack.empty()) {
        const std::size_t n = stack.back();
        stack.pop_back();
        if (!seen.insert(n).second) continue;
        for (const Edge& e : g.edges)
            if (e.toNode == g.nodes[n].id)
                if (const int from = g.indexOf(e.fromNode); from >= 0) stack.push_back(static_cast<std::size_t>(from));
    }
    return seen;
}

}  // namespace

ThreeRecipe threeRecipe(const GraphEvaluator& evaluator)
{
    const BlendGraph& g = evaluator.graph();
    const Document& doc = evaluator.document();
    ThreeRecipe recipe;
    recipe.graph = g.name;
    const auto because = [&](const GraphNode& n, const std::string& why) {
        recipe.bakeReasons.push_back(describe(n) + ": " + why);
        recipe.bakeReasonNodes.push_back(n.id);
    };
    for (const std::size_t i : reachable(g)) {
        const GraphNode& n = g.nodes[i];
        if (std::holds_alternative<MaskNode>(n.params))
            because(n, "three.js's mixer has no masks (each action drives every track of its clip)");
        if (const auto* ts = std::get_if<TimeScaleNode>(&n.params); ts && ts->scale != 1)
            because(n, "a time scale over a sub-graph also rescales its fades and warps, which the recipe does not map");
        if (const auto* fade = std::get_if<CrossfadeNode>(&n.params)) {
            if (fade->mode == CrossfadeMode::Curve)
                because(n, "a weight curve would need setEffectiveWeight every frame");
            if (fade->mode == CrossfadeMode::Timed && fade->start < 0)
                because(n, "the fade starts before time 0, when no mixer time exists to call crossFadeTo at");
        }
        if (const auto* clip = std::get_if<ClipNode>(&n.params); clip && clip->trim)
            because(n, "three.js actions play whole clips (AnimationUtils.subclip drops the values at the cut)");
    }

    const auto& paths = evaluator.paths();
    for (std::size_t pi = 0; pi < paths.size(); ++pi) {
        const GraphPath& p = paths[pi];
        const auto& clipNode = std::get<ClipNode>(g.nodes[p.clipNode].params);
        RecipeAction a;
        a.clip = doc.clips[p.clip]->name;
        a.clipNode = g.nodes[p.clipNode].id;
        a.additive = p.additive;
        a.referenceTime = p.referenceTime;
        a.loop = clipNode.loop;
        a.timeScale = clipNode.speed;
        a.startAt = clipNode.start;
        int timed = 0;
        for (const PathFactor& f : p.factors) {
            const GraphNodeParams& params = g.nodes[f.node].params;
            if (f.kind == PathFactor::Additive) {
                a.weight *= std::get<AdditiveNode>(params).weight;
                continue;
            }
            const auto& fade = std::get<CrossfadeNode>(params);
            const bool b = f.kind == PathFactor::CrossfadeB;
            if (fade.mode == CrossfadeMode::Constant) a.weight *= b ? fade.weight : 1 - fade.weight;
            if (fade.mode == CrossfadeMode::Timed) {
                ++timed;
                a.fade = RecipeFade{b, fade.start, fade.duration};
            }
        }
        if (timed > 1)
            because(g.nodes[p.clipNode], "its path passes " + std::to_string(timed) +
                                         " timed crossfades, and a three.js action has one fade at a time");
        recipe.actions.push_back(std::move(a));
        // A warped crossfade's two paths are consecutive: a, then b.
        if (p.warpNode >= 0 && p.incoming && pi > 0 && paths[pi - 1].warpNode == p.warpNode && !paths[pi - 1].incoming) {
            const auto& fade = std::get<CrossfadeNode>(g.nodes[static_cast<std::size_t>(p.warpNode)].params);
            recipe.warps.push_back({pi - 1, pi, fade.start, fade.duration});
        }
    }
    if (!recipe.expressible()) {
        recipe.actions.clear();
        recipe.warps.clear();
    }
    return recipe;
}

}  // namespace kinema
