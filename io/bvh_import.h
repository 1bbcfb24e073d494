#pragma once
// BVH motion capture import (docs/IMPORT.md "BVH"). The HIERARCHY becomes scene nodes in
// the file's order (depth-first pre-order, as three.js's BVHLoader lists its bones): each
// joint's OFFSET is its rest translation, each End Site a leaf node named
// "<joint>_end". The MOTION becomes one clip with a key per frame at frame * Frame Time:
// - per joint with rotation channels, an Euler track (radians) in the order its CHANNELS
//   line gives them (Zrotation Xrotation Yrotation: ZXY, q = qZ qX qY, which is three.js's
//   intrinsic order and the product BVHLoader takes), LINEAR in the angles;
//   with `rotations = Quaternion` a LINEAR quaternion track instead, as BVHLoader makes;
// - per joint with position channels, a translation track: OFFSET + the channels, as
//   BVHLoader adds them.
// Bad input is refused with ImportError naming the file and the line.
#include <optional>
#include <string>
#include <vector>

#include "model/document.h"

namespace kinema {

enum class BvhRotations : unsigned char { Euler, Quaternion };

struct BvhImportOptions {
    double scale = 1;                  // offsets and positions times this (e.g. 0.01: cm to m)
    std::optional<double> fps;         // resample to this rate (keys at k / fps)
    BvhRotations rotations = BvhRotations::Euler;
};

struct BvhImport {
    Document doc;
    std::vector<std::string> warnings;
};

BvhImport importBvh(const std::string& path, const BvhImportOptions& options = {});
BvhImport importBvhText(const std::string& text, const std::string& name, const BvhImportOptions& options = {});

bool isBvhPath(const std::string& path);  // .bvh, any case

}  // namespace kinema
