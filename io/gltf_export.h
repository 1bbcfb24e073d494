#pragma once
// glTF 2.0 export (.glb, or .gltf with a .bin beside it) that three.js plays as Kinema
// shows it, with a report of what was written and how far it plays from the document.
//
// Modes (docs/EXPORT.md):
// - Cubic (default, exact): per track the key times of its curves are merged; a track
//   whose segments are all constant is written as STEP and all linear as LINEAR (both
//   exact); otherwise CUBICSPLINE with the curves' values and one-sided slopes at every
//   merged time, which reproduces Hermite, linear and constant pieces exactly. A step
//   among cubic segments cannot be: it ramps over the millisecond before its key, and the
//   report says so. Euler tracks become quaternion keys with exact derivatives, with keys
//   added until the played rotation is within the tolerance of the Euler motion and no
//   two consecutive keys are 90 degrees or more apart.
// - Linear: every track sampled at `fps` plus at every key time, written as LINEAR.
// - Step: the merged key times, written as STEP.
// LINEAR and STEP quaternion keys are written on one hemisphere (three.js plays them the
// same); CUBICSPLINE keys exactly as the document has them, never negated.
// Node i of the file is scene node i; node names are made unique as three.js needs.
#include <string>
#include <vector>

#include "io/detail/sampler_build.h"
#include "model/document.h"

namespace kinema {

struct GltfExportOptions {
    gltf::ExportMode mode = gltf::ExportMode::Cubic;
    double fps = 30;
    double toleranceDegrees = 0.01;
    std::string clip;  // only this clip; empty: all
    int subdivideLevel = 0;     // 1..3: the cages (or with subdivideAll every mesh) refined (io/subdivision_mark.h)
    bool subdivideAll = false;
};

struct TrackExport {
    std::string clip;
    int node = -1;  // scene (and glTF) node index
    std::string nodeName;
    std::string property;       // translation, rotation, scale, weights, or the property path
    std::string interpolation;  // STEP, LINEAR, CUBICSPLINE; empty when skipped
    std::size_t keys = 0;
    double deviation = 0;       // largest, over the clip: units, or degrees for rotations
    std::string unit;           // "", "deg"
    bool skipped = false;
    std::vector<std::string> notes;
};

// A track's report entry before its keys are written (clip, node, property, unit, and a
// note for Euler tracks); `node` is the track's scene index, -1 when it has none. Both
// exports (glTF, three.js JSON) start from it.
TrackExport trackReport(const Clip& clip, const Track& track, const Scene& scene, int node);

struct GltfExportReport {
    std::vector<TrackExport> tracks;
    std::vector<std::string> warnings;
    double maxDeviation(bool rotations) const;
};

struct GltfExportError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Writes `path` (.glb or .gltf) atomically. Throws GltfExportError or IoError.
GltfExportReport exportGltf(const Document& doc, const std::string& path, const GltfExportOptions& options = {});

}  // namespace kinema
