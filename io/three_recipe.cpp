#include "io/three_recipe.h"

#include <nlohmann/json.hpp>

namespace kinema {

std::string threeRecipeJson(const ThreeRecipe& recipe)
{
    using nlohmann::json;
    json actions = json::array();
    for (const RecipeAction& a : recipe.actions) {
        const char* loop = a.loop == LoopMode::Once ? "LoopOnce" : a.loop == LoopMode::PingPong ? "LoopPingPong" : "LoopRepeat";
        json ja = {{"clip", a.clip}, {"graphNode", a.clipNode}, {"blendMode", a.additive ? "additive" : "normal"},
                   {"referenceTime", a.referenceTime}, {"loop", loop}, {"clampWhenFinished", true},
                   {"timeScale", a.timeScale}, {"startAt", a.startAt}, {"weight", a.weight}};
        ja["fade"] = a.fade ? json{{"type", a.fade->in ? "in" : "out"}, {"start", a.fade->start}, {"duration", a.fade->duration}}
                            : json(nullptr);
        actions.push_back(std::move(ja));
    }
    json warps = json::array();
    for (const RecipeWarp& w : recipe.warps)
        warps.push_back({{"from", w.from}, {"to", w.to}, {"start", w.start}, {"duration", w.duration}, {"warp", true}});
    const json out = {{"format", "kinema-three-recipe"}, {"version", 1}, {"graph", recipe.graph},
                      {"actions", actions}, {"crossFades", warps}};
    return out.dump(1) + "\n";
}

}  // namespace kinema
