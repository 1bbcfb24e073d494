#pragma once
// Baking a blend graph into a clip (model terms), for export with io/gltf_export.h:
// - Linear: keys at every 1/fps over [0, duration] (and at the end), LINEAR segments;
// - Cubic: cubic Hermite keys with one-sided slopes taken from the graph, placed where
//   needed until every value is within `tolerance` (units; quaternion components for
//   rotations), down to keys 1 ms apart.
// Either way the bake measures how far the clip plays from the graph at the keys and at
// seven points inside every segment, and reports the largest deviation (units; degrees
// for rotations).
#include <cstddef>
#include <optional>
#include <string>

#include "graph/evaluate_graph.h"
#include "model/clip.h"

namespace kinema {

// One million keys a track: 9.3 hours at 30 fps, 4.6 at 60; each key of each channel of a
// scene costs some 100 bytes while baking, so a bake stays within a few hundred megabytes.
inline constexpr std::size_t kDefaultBakeMaxKeys = 1'000'000;

struct BakeOptions {
    enum class Mode : unsigned char { Linear, Cubic } mode = Mode::Linear;
    double fps = 30;                  // Linear: key rate; the clip's fps either way
    double tolerance = 1e-4;          // Cubic
    std::optional<double> duration;   // default: the graph's naturalDuration()
    std::string clipName;             // default: the graph's name
    // The most key times a bake makes per track. A bake that would need more (a huge
    // duration at a high fps, or a cubic tolerance the graph cannot meet with keys 1 ms
    // apart over a long duration) is refused before it allocates (docs/BLEND-GRAPHS.md).
    std::size_t maxKeys = kDefaultBakeMaxKeys;
};

struct BakeResult {
    Clip clip;
    double maxDeviation = 0;         // translation, scale and weights
    double maxDeviationDegrees = 0;  // rotations
    std::size_t keys = 0;            // key times per track
};

// Throws GraphError for bad options (fps or tolerance not positive, negative duration) and
// for a bake that needs more than options.maxKeys keys, with the count and what to change.
BakeResult bakeGraph(const GraphEvaluator& graph, const BakeOptions& options = {});

}  // namespace kinema
