#pragma once
// Baking a blend graph into a clip (model terms), for export with io/gltf_export.h:
// - Linear: keys at every 1/fps over [0, duration] (and at the end), LINEAR segments;
// - Cubic: cubic Hermite keys with one-sided slopes taken from the graph, placed where
//   needed until every value is within `tolerance` (units; quaternion components for
//   rotations), down to keys 1 ms apart.
// Either way the bake measures how far the clip plays from the graph at the keys and at
// seven points inside every segment, and reports the largest deviation (units; degrees
// for rotations).
#include <optional>
#include <string>

#include "graph/evaluate_graph.h"
#include "model/clip.h"

namespace kinema {

struct BakeOptions {
    enum class Mode : unsigned char { Linear, Cubic } mode = Mode::Linear;
    double fps = 30;                  // Linear: key rate; the clip's fps either way
    double tolerance = 1e-4;          // Cubic
    std::optional<double> duration;   // default: the graph's naturalDuration()
    std::string clipName;             // default: the graph's name
};

struct BakeResult {
    Clip clip;
    double maxDeviation = 0;         // translation, scale and weights
    double maxDeviationDegrees = 0;  // rotations
    std::size_t keys = 0;            // key times per track
};

// Throws GraphError for bad options (fps or tolerance not positive, negative duration).
BakeResult bakeGraph(const GraphEvaluator& graph, const BakeOptions& options = {});

}  // namespace kinema
