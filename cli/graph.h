#pragma once
// Blend-graph parts of kinema-cli (cli/graph.cpp).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "model/document.h"

namespace kinema::cli {

int runBake(const std::vector<std::string>& args);

// `sample --graph`: one entry in the shape of a sampled clip; `count` > 0 spreads that
// many times over the graph's natural duration instead of `times`.
nlohmann::json sampleGraphJson(const Document& doc, const std::string& graph, const std::string& path,
                               std::vector<double> times, long count);

// `export --format three-recipe`: exit status 2, with the reasons, when it needs baking.
int exportThreeRecipe(const Document& doc, const std::string& graph, const std::string& path, const std::string& out);

}  // namespace kinema::cli
