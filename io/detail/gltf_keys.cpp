#include "io/detail/gltf_keys.h"

#include "io/detail/prefault.h"
#include "model/tangents.h"

namespace kinema::gltf {

Curve scalarCurve(const SamplerData& sampler, std::size_t target, std::size_t comp)
{
    const std::size_t n = sampler.keys(), valuePart = sampler.valuePart();
    const bool cubic = sampler.interpolation == Interpolation::Cubic;
    // Slopes do not shape LINEAR or STEP segments; these modes give the matching straight
    // or flat handles if the user later makes them cubic.
    const TangentMode straight = sampler.interpolation == Interpolation::Linear ? TangentMode::Linear : TangentMode::Flat;
    Curve curve;
    curve.keys.reserve(n);
    detail::prefaultForWriting(curve.keys.data(), n * sizeof(Key));
    for (std::size_t k = 0; k < n; ++k) {
        Key key;
        key.time = sampler.input->at(k, 0);
        key.value = sampler.at(k, valuePart, target, comp);
        key.interpolation = sampler.interpolation;
        if (cubic) {
            key.inSlope = sampler.at(k, 0, target, comp);
            key.outSlope = sampler.at(k, 2, target, comp);
            key.tangentMode = key.inSlope == key.outSlope ? TangentMode::Free : TangentMode::Broken;
        } else {
            key.tangentMode = straight;
        }
        curve.keys.push_back(key);
    }
    updateTangents(curve);
    return curve;
}

QuatCurve quatCurve(const SamplerData& sampler)
{
    const std::size_t n = sampler.keys(), valuePart = sampler.valuePart();
    auto quat = [&](std::size_t k, std::size_t part) {
        return Quat{sampler.at(k, part, 0, 0), sampler.at(k, part, 0, 1), sampler.at(k, part, 0, 2), sampler.at(k, part, 0, 3)};
    };
    QuatCurve curve;
    curve.interpolation = sampler.interpolation;
    curve.keys.reserve(n);
    detail::prefaultForWriting(curve.keys.data(), n * sizeof(QuatKey));
    for (std::size_t k = 0; k < n; ++k) {
        QuatKey key;
        key.time = sampler.input->at(k, 0);
        key.value = quat(k, valuePart);
        if (sampler.interpolation == Interpolation::Cubic) {
            key.inTangent = quat(k, 0);
            key.outTangent = quat(k, 2);
        }
        curve.keys.push_back(key);
    }
    return curve;
}

}  // namespace kinema::gltf
