#pragma once
// three.js AnimationClip JSON: the document's clips in the format of
// THREE.AnimationClip.toJSON (three r187), as a JSON array with one clip object per clip,
// so that `json.map((c) => THREE.AnimationClip.parse(c))` gives three.js clips that play as Kinema
// shows them (docs/EXPORT-THREE-JSON.md has the format decisions).
//
// - Tracks are named "<node>.position|quaternion|scale|morphTargetInfluences", and a
//   property track "<node><path>" ("bulb.material.emissiveIntensity", a
//   NumberKeyframeTrack), with the unique, sanitised node names the glTF export writes,
//   so the clips bind to the scene of Kinema's glTF export of the same document.
// - Modes: Linear (default), every track sampled at `fps` plus at every key time; a step
//   (a constant segment's end) is two keys at one time, which three.js plays exactly;
//   tracks whose segments are all constant are written InterpolateDiscrete. Step: the
//   key times, InterpolateDiscrete. Cubic is refused: three.js JSON has no interpolation
//   that plays glTF's Hermite tangents with quaternion normalisation.
// - Euler tracks become quaternion tracks; the clip's duration is the document's.
// The report is the glTF export's, per track: keys written and the largest deviation.
#include <stdexcept>
#include <string>
#include <vector>

#include "io/gltf_export.h"
#include "model/document.h"

namespace kinema {

struct ThreeJsonExportOptions {
    gltf::ExportMode mode = gltf::ExportMode::Linear;  // Linear or Step
    double fps = 30;                                   // Linear sampling rate, (0, 1000]
    std::string clip;                                  // only this clip; empty: all
};

// TrackExport::interpolation holds "InterpolateLinear" or "InterpolateDiscrete".
struct ThreeJsonExportReport : GltfExportReport {
    std::vector<std::string> trackNames;  // the three.js track name of each entry of `tracks`; "" if skipped
};

struct ThreeJsonExportError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct ThreeJsonClips {
    std::string json;  // the array of clip objects, one clip per line
    ThreeJsonExportReport report;
};

// Throws ThreeJsonExportError for options three-json cannot honour (Cubic, a bad fps).
void checkOptions(const ThreeJsonExportOptions& options);

// The JSON text and its report, without writing anything. Throws ThreeJsonExportError.
ThreeJsonClips toThreeJson(const Document& doc, const ThreeJsonExportOptions& options = {});

// Writes `path` (.json) atomically. Throws ThreeJsonExportError or IoError.
ThreeJsonExportReport exportThreeJson(const Document& doc, const std::string& path, const ThreeJsonExportOptions& options = {});

}  // namespace kinema
