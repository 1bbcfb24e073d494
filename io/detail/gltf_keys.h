#pragma once
// The keys of one glTF animation sampler, built from its accessors once gltf_import.cpp
// has checked them (types, counts, increasing times, no zero quaternion): nothing here
// can fail but an allocation, so the tracks of a file can be built on several threads.
#include <cstddef>

#include "io/detail/gltf_accessor.h"
#include "model/curve.h"
#include "model/quat_curve.h"

namespace kinema::gltf {

struct SamplerData {
    const AccessorView* input = nullptr;   // key times, FLOAT SCALAR
    const AccessorView* output = nullptr;  // values; CUBICSPLINE: in-tangent, value, out-tangent per key
    Interpolation interpolation = Interpolation::Linear;
    std::size_t perKey = 1;                // values per key and part: the morph targets of a weights track

    std::size_t keys() const { return input->count; }
    std::size_t parts() const { return interpolation == Interpolation::Cubic ? 3 : 1; }
    std::size_t valuePart() const { return interpolation == Interpolation::Cubic ? 1 : 0; }
    // Component `comp` of element (k, part, target): glTF stores CUBICSPLINE as
    // in-tangents, values, out-tangents per key, each with one entry per morph target.
    double at(std::size_t k, std::size_t part, std::size_t target, std::size_t comp) const
    {
        return output->at((k * parts() + part) * perKey + target, comp);
    }
};

// The curve of morph target `target`, component `comp` (x, y, z of a vector track).
Curve scalarCurve(const SamplerData& sampler, std::size_t target, std::size_t comp);

QuatCurve quatCurve(const SamplerData& sampler);

}  // namespace kinema::gltf
