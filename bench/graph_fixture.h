#pragma once
// The blend-graph benchmark's document: a 1,000-node scene with three TRS clips
// (bench/fixtures.h makeTrsClip: 100 keys per curve, quaternion rotations) and the graph
// "bench": Additive(Crossfade timed over the whole clip (walk -> run), layer "wave",
// weight 0.5). Shared by kinema-bench (graph_bench.cpp) and kinema-graph-fixture, which
// writes it as glTF for three.js's side (bench/graph_side_by_side.sh).
#include <cstddef>

#include "model/document.h"

namespace kinema::bench {

Document makeGraphDocument(std::size_t nodes);
// The same document whose graph is just Clip("walk") -> Output.
Document makeSingleClipGraphDocument(std::size_t nodes);

}  // namespace kinema::bench
