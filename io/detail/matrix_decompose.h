#pragma once
// three.js Matrix4.decompose, shared by every importer that reads a node matrix (glTF,
// three.js ObjectLoader JSON).
#include <vector>

#include "model/scene.h"

namespace kinema::detail {

// Sets node's translation, rotation and scale from the column-major 4x4 `te` (16
// values): column lengths are the scale, a negative determinant flips x, the rotation
// comes from the normalised columns. A zero column (scale 0) leaves no rotation: three.js
// divides by it and gets NaN; Kinema keeps the scale, takes the identity rotation so that
// the document stays finite and can be saved and loaded (found by fuzz_gltf), and returns
// false so that the caller warns.
bool decomposeMatrix(const std::vector<double>& te, Node& node);

}  // namespace kinema::detail
