#pragma once
// The three.js mixer recipe of a blend graph (graph/recipe.h) as JSON, the format that
// docs/threejs-recipe.md's code reads:
//   {"format": "kinema-three-recipe", "version": 1, "graph": NAME,
//    "actions": [{"clip", "graphNode", "blendMode": "normal"|"additive", "referenceTime",
//                 "loop": "LoopOnce"|"LoopRepeat"|"LoopPingPong", "clampWhenFinished": true,
//                 "timeScale", "startAt", "weight",
//                 "fade": null | {"type": "in"|"out", "start", "duration"}}],
//    "crossFades": [{"from", "to", "start", "duration", "warp": true}]}
#include <string>

#include "graph/recipe.h"

namespace kinema {

std::string threeRecipeJson(const ThreeRecipe& recipe);

}  // namespace kinema
