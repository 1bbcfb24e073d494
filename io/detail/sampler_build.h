#pragma once
// Turns a document track into glTF sampler data (key times, output values, interpolation)
// for each export mode, and measures how far the written data plays from the document.
// Pure functions of the track: no file format here beyond glTF's sampler layout.
#include <stdexcept>
#include <string>
#include <vector>

#include "model/clip.h"
#include "model/scene.h"
#include "model/track.h"

namespace kinema::gltf {

enum class ExportMode { Cubic, Linear, Step };

struct SamplerData {
    Interpolation interpolation = Interpolation::Linear;
    int components = 3;          // 3 (translation, scale), 4 (rotation), n (weights)
    std::vector<float> times;
    // glTF's layout: per key `components` values, or for CUBICSPLINE per key
    // [in-tangents, values, out-tangents], each `components` long.
    std::vector<float> values;
    std::vector<std::string> notes;  // what could not be written exactly, and what was done
};

struct SamplerOptions {
    ExportMode mode = ExportMode::Cubic;
    double fps = 30;                 // Linear mode sampling rate
    double toleranceDegrees = 0.01;  // Euler -> quaternion conversion bound
};

// What cannot be written at all (the exporters add the clip and track to the message).
struct SamplerError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Most keys one track's sampling may write (linear mode: duration times fps).
inline constexpr double kMaxSampledKeys = 1e7;

// Empty when the track has nothing glTF can carry (no keys at all). Throws SamplerError
// when linear sampling would write more than kMaxSampledKeys keys (key times of 1e30 s).
SamplerData buildSampler(const Track& track, const Node& node, const SamplerOptions& options);

// The track exactly as an importer (and three.js) reads `data` back.
Track trackFromSampler(const SamplerData& data, NodeId node, TrackKind kind);

// Largest difference between the document's track and the written one over [t0, t1]:
// in units for vectors and weights, in degrees for rotations.
double deviation(const Track& original, const Track& written, const Node& node, double t0, double t1);

}  // namespace kinema::gltf
