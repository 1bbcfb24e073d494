#pragma once
// The glTF throughput fixture (issue 3): 100 nodes, each with translation, rotation and
// scale tracks of 36,001 keys (10 minutes at 60 fps), every segment LINEAR, rotations as
// quaternion curves. That is the shape of an imported LINEAR file (mocap or a baked
// export), which is what users round-trip; exportGltf's default (cubic) mode writes such
// tracks as LINEAR samplers with the same keys, so the file has 300 samplers of 36,001
// keys each. bench/gltf_io.cpp and bench/make_gltf_fixture.cpp (for three.js) share it.
#include <cstddef>
#include <string>

#include "model/document.h"

namespace kinema::bench {

constexpr std::size_t kGltfNodes = 100;
constexpr double kGltfFps = 60;
constexpr double kGltfSeconds = 600;
constexpr std::size_t kGltfKeysPerTrack = 36'001;  // 0 to 600 s inclusive at 60 fps
static_assert(kGltfKeysPerTrack == static_cast<std::size_t>(kGltfSeconds * kGltfFps) + 1);

// Deterministic (seeded random walks); about 1.2 GB in memory.
Document makeGltfBenchDocument();

// glTF keys: one per key time of each track (a sampler's input count), which is how
// three.js counts them too (KeyframeTrack.times.length), not one per curve.
std::size_t gltfKeyCount(const Document& doc);

// Writes makeGltfBenchDocument() to `path` (.glb) with exportGltf's default options.
void writeGltfBenchFile(const Document& doc, const std::string& path);

}  // namespace kinema::bench
