#pragma once
// Random glTF animation samplers in two forms: the glTF sampler data three.js's
// GLTFLoader reads (float32 times and output, CUBICSPLINE as [in, value, out] per key) and
// the Kinema curves that should evaluate identically (model/curve.h, model/quat_curve.h).
// Every number is rounded to float32 before either side sees it.
#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

#include "model/curve.h"
#include "model/quat_curve.h"
#include "tests/conformance/random_inputs.h"

namespace kinema::conformance {

enum class ChannelPath { Translation, Rotation, Scale };

struct GltfChannel {
    ChannelPath path = ChannelPath::Translation;
    Interpolation interpolation = Interpolation::Linear;
    std::vector<double> times;
    std::vector<double> output;  // the glTF sampler output, flat
    std::array<Curve, 3> curves;  // Kinema's form of translation/scale
    QuatCurve rotation;  // Kinema's form of rotation
    std::vector<double> samples;  // times to evaluate at

    int components() const { return path == ChannelPath::Rotation ? 4 : 3; }
    // Kinema's value at t (3 or 4 numbers).
    std::vector<double> evaluateKinema(double t) const;
    // The keys around t, for failure messages.
    std::string describeAround(double t) const;
    nlohmann::json toJson() const;  // the request entry gltf_interpolants.mjs reads
};

struct ChannelOptions {
    ChannelPath path = ChannelPath::Translation;
    Interpolation interpolation = Interpolation::Linear;
    int keys = 4;
    // Rotation keys: chance that a key is stored with the opposite sign of the previous
    // one (a negative dot across the segment), and that a key repeats the previous one.
    double flipChance = 0.3;
    double repeatChance = 0.1;
    // Rotation keys: chance that a key is a small rotation (< 0.1 rad) away from the
    // previous one, which puts LINEAR segments on or near slerpFlat's lerp branch.
    double nearChance = 0.2;
};

GltfChannel randomChannel(Rng& rng, const ChannelOptions& options);

// Times before the first key, at every later key, just after and just before each key,
// between keys (midpoints and random), at and after the last key. Not t_0 itself: there
// three.js interpolates with s = 0 (GltfInterpolantConformance.AtFirstKeyTime tests it).
std::vector<double> sampleTimesFor(Rng& rng, const std::vector<double>& keyTimes);

}  // namespace kinema::conformance
