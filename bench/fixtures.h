#pragma once
// Synthetic, deterministic data for the benchmarks: curves, a TRS clip over many nodes and
// a document with an exact number of keys. Values are seeded random walks, so tangents,
// segment shapes and quaternion steps vary as in real animation.
#include <cstddef>
#include <cstdint>
#include <random>

#include "model/clip.h"
#include "model/curve.h"
#include "model/document.h"
#include "model/quat_curve.h"
#include "model/scene.h"

namespace kinema::bench {

using Rng = std::mt19937_64;

// `keys` keys at times 0, spacing, 2 spacing, ...; every segment `interpolation`, with
// auto-clamped tangents.
Curve makeCurve(std::size_t keys, Interpolation interpolation, double spacing, Rng& rng);

// `keys` unit quaternions at times 0, spacing, ...; each a small random rotation from the
// previous one (Euler XYZ angles with standard deviation `stepRadians`).
QuatCurve makeQuatCurve(std::size_t keys, Interpolation interpolation, double spacing, Rng& rng, double stepRadians = 0.15);

// `nodes` nodes with ids 1..nodes in a binary-tree hierarchy.
Scene makeScene(std::size_t nodes);

enum class RotationTracks { Quaternion, Euler };

// Translation, rotation and scale tracks for every node of `scene`, each curve with
// `keysPerCurve` keys (quaternion curves LINEAR; translation, scale and Euler curves
// `curves`, Euler in XYZ order). duration = the last key time.
Clip makeTrsClip(const Scene& scene, std::size_t keysPerCurve, double spacing, RotationTracks rotation,
                 std::uint64_t seed, Interpolation curves = Interpolation::Cubic);

// `clips` clips, each animating every node of an `nodes`-node scene with ten curves per
// node (translation, Euler rotation, scale, and a ".material.opacity" property) of
// `keysPerCurve` cubic keys: clips * nodes * 10 * keysPerCurve keys in all.
Document makeDocument(std::size_t clips, std::size_t nodes, std::size_t keysPerCurve, std::uint64_t seed);

std::size_t keyCount(const Document& doc);

}  // namespace kinema::bench
