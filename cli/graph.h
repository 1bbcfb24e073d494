#pragma once
// Blend-graph parts of kinema-cli (cli/graph.cpp).
#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

#include "model/document.h"
#include "model/pose.h"

namespace kinema::cli {

// One entry of `kinema-cli sample --json` (cli/sample.cpp): `poseAt(t, pose)` fills the
// pose at each time; every node in `nodes` (scene indices) is reported.
nlohmann::json sampleEntry(const Scene& scene, const std::string& name, double duration, const std::vector<double>& times,
                           const std::vector<int>& nodes, const std::function<void(double, Pose&)>& poseAt);

int runBake(const std::vector<std::string>& args);

// `sample --graph`: one entry in the shape of a sampled clip; `count` > 0 spreads that
// many times over the graph's natural duration instead of `times`.
nlohmann::json sampleGraphJson(const Document& doc, const std::string& graph, const std::string& path,
                               std::vector<double> times, long count);

// `export --format three-recipe`: exit status 2, with the reasons, when it needs baking.
int exportThreeRecipe(const Document& doc, const std::string& graph, const std::string& path, const std::string& out);

}  // namespace kinema::cli
