#pragma once
// glTF 2.0 import (.gltf with external or data: buffers, and .glb), built on tinygltf for
// the container and buffers, with every accessor checked here before it is read (tinygltf
// 2.7 checks no ranges).
//
// What it gives: node i of the file is scene node i (id i + 1), with its name, parent and
// rest TRS (a matrix node decomposed as three.js's Matrix4.decompose does). Every
// animation becomes a clip named as three.js's GLTFLoader names it ("animation_<i>"
// when unnamed), whose duration is its last key time. Sampler data is kept exactly:
// translation and scale become three curves on shared times, rotation a quaternion curve
// with the same keys and tangents, weights a curve per morph target. STEP, LINEAR and
// CUBICSPLINE; float and normalised-integer outputs decoded as three.js decodes them;
// sparse accessors; byteStride.
//
// Bad input is refused with ImportError, whose message names the file, the object and
// the reason: "walk.glb: animations[0].samplers[1]: input accessor 4: times not
// increasing at index 7". Problems that three.js plays through are warnings instead.
#include <stdexcept>
#include <string>
#include <vector>

#include "io/input_limits.h"
#include "model/document.h"

namespace kinema {

struct ImportError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct GltfImportOptions {
    // Buffer and image URIs that leave the file's folder ("../x.bin", "/abs/x.bin") are
    // refused unless this is set.
    bool allowOutsideUris = false;
    // File size (the .gltf/.glb and each external buffer), JSON depth and value count,
    // elements of accessors without a bufferView (docs/IMPORT.md, "Limits").
    InputLimits limits = defaultInputLimits();
    // Files with more keys than this (every sampler's key count, added up) have their
    // tracks' keys built on up to 4 threads (docs/PERFORMANCE.md "Import, third pass");
    // the document is the same either way.
    std::size_t parallelKeys = 1'000'000;
    // A .glb whose BIN chunk has at least this many bytes (by default any) is read where
    // the file's bytes are, and tinygltf is given the file without them
    // (io/detail/gltf_bin_aside.h); the document and the messages are the same either way.
    // Every GLB takes that path, the fuzzers' too; a larger value is for tests of the other.
    std::size_t binInPlaceBytes = 0;
};

struct GltfImport {
    Document doc;
    std::vector<std::string> warnings;  // each names the file and the object
};

GltfImport importGltf(const std::string& path, const GltfImportOptions& options = {});

bool isGltfPath(const std::string& path);  // .gltf or .glb, any case

}  // namespace kinema
