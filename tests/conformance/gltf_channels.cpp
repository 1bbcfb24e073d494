#include "tests/conformance/gltf_channels.h"

#include <algorithm>
#include <cstddef>

#include "tests/conformance/json_io.h"

namespace kinema::conformance {

namespace {

const char* pathName(ChannelPath path)
{
    switch (path) {
    case ChannelPath::Translation: return "translation";
    case ChannelPath::Rotation: return "rotation";
    case ChannelPath::Scale: return "scale";
    }
    return "translation";
}

const char* interpolationName(Interpolation interpolation)
{
    switch (interpolation) {
    case Interpolation::Constant: return "STEP";
    case Interpolation::Linear: return "LINEAR";
    case Interpolation::Cubic: return "CUBICSPLINE";
    }
    return "LINEAR";
}

// Key times rounded to float32, strictly increasing, with uneven gaps (0.02 .. 1.2 s), so
// the Hermite tangents really are scaled by different intervals. Starts at 0 or later.
std::vector<double> randomTimes(Rng& rng, int n)
{
    std::vector<double> times;
    double t = coin(rng) ? 0.0 : f32(uniform(rng, 0.0, 1.0));
    for (int i = 0; i < n; ++i) {
        times.push_back(t);
        t = f32(t + uniform(rng, 0.02, 1.2));
    }
    return times;
}

std::array<double, 4> randomQuatKey(Rng& rng, const std::array<double, 4>* previous, const ChannelOptions& o)
{
    Quat q = randomUnitQuat(rng);
    if (previous) {
        const Quat p{(*previous)[0], (*previous)[1], (*previous)[2], (*previous)[3]};
        const double roll = uniform01(rng);
        if (roll < o.repeatChance) return *previous;
        if (roll < o.repeatChance + o.nearChance) {
            // Up to 0.1 rad apart: both sides of slerpFlat's lerp threshold (dot 0.9995,
            // an angle of 0.0632 rad), many orders of magnitude below it.
            const double angle = coin(rng) ? uniform(rng, 0, 0.1) : logUniform(rng, -7, -1);
            q = normalize(multiply(p, randomRotationBy(rng, angle)));
        }
        if (dot(p, q) < 0) q = -q;
        if (uniform01(rng) < o.flipChance) q = -q;  // stored with a negative dot across the segment
    }
    const Quat r = f32(q);
    return {r.x, r.y, r.z, r.w};
}

}  // namespace

GltfChannel randomChannel(Rng& rng, const ChannelOptions& o)
{
    GltfChannel ch;
    ch.path = o.path;
    ch.interpolation = o.interpolation;
    ch.times = randomTimes(rng, o.keys);
    const int size = ch.components();
    const bool cubic = o.interpolation == Interpolation::Cubic;
    ch.rotation.interpolation = o.interpolation;

    std::array<double, 4> value{}, previous{};
    for (int k = 0; k < o.keys; ++k) {
        if (ch.path == ChannelPath::Rotation) {
            value = randomQuatKey(rng, k > 0 ? &previous : nullptr, o);
        } else {
            for (int c = 0; c < 3; ++c) value[c] = f32(uniform(rng, -5, 5));
            if (k > 0 && uniform01(rng) < o.repeatChance) value = previous;  // flat segments
        }
        previous = value;
        // glTF CUBICSPLINE tangents are per second like Kinema's slopes; some are zero.
        std::array<double, 4> in{}, out{};
        if (cubic && uniform01(rng) > 0.1) {
            const double scale = ch.path == ChannelPath::Rotation ? 2.0 : 8.0;
            for (int c = 0; c < size; ++c) {
                in[c] = f32(uniform(rng, -scale, scale));
                out[c] = coin(rng) ? in[c] : f32(uniform(rng, -scale, scale));  // smooth or broken
            }
        }
        if (cubic) ch.output.insert(ch.output.end(), in.begin(), in.begin() + size);
        ch.output.insert(ch.output.end(), value.begin(), value.begin() + size);
        if (cubic) ch.output.insert(ch.output.end(), out.begin(), out.begin() + size);

        const double t = ch.times[k];
        if (ch.path == ChannelPath::Rotation) {
            ch.rotation.keys.push_back({t, {value[0], value[1], value[2], value[3]}, {in[0], in[1], in[2], in[3]},
                    {out[0], out[1], out[2], out[3]}});
        } else {
            for (int c = 0; c < 3; ++c)
                ch.curves[c].keys.push_back({t, value[c], in[c], out[c], o.interpolation, TangentMode::Broken});
        }
    }
    return ch;
}

std::vector<double> sampleTimesFor(Rng& rng, const std::vector<double>& keys)
{
    const double first = keys.front(), last = keys.back();
    std::vector<double> t = {first - 1.0, first - 1e-6, last, last + 1e-9, last + 0.5, last + 10.0};
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
        const double td = keys[k + 1] - keys[k];
        if (k > 0) t.push_back(keys[k]);
        t.push_back(keys[k] + 1e-9 * td);
        t.push_back(keys[k] + 0.5 * td);
        t.push_back(keys[k + 1] - 1e-9 * td);
        for (int i = 0; i < 3; ++i) t.push_back(keys[k] + uniform01(rng) * td);
    }
    return t;
}

std::vector<double> GltfChannel::evaluateKinema(double t) const
{
    if (path == ChannelPath::Rotation) {
        const Quat q = evaluate(rotation, t);
        return {q.x, q.y, q.z, q.w};
    }
    return {evaluate(curves[0], t), evaluate(curves[1], t), evaluate(curves[2], t)};
}

std::string GltfChannel::describeAround(double t) const
{
    const int size = components();
    const int perKey = interpolation == Interpolation::Cubic ? 3 : 1;
    const auto n = times.size();
    std::size_t k = 0;
    while (k + 1 < n && times[k + 1] <= t) ++k;
    std::string s = std::string(pathName(path)) + " " + interpolationName(interpolation) + " (" + std::to_string(n) +
            " keys) at t=" + text(t) + ";";
    for (std::size_t j = k; j < std::min(n, k + 2); ++j) {
        s += " key " + std::to_string(j) + " t=" + text(times[j]) + " out[" + std::to_string(perKey) + "x" +
                std::to_string(size) + "]=";
        for (int i = 0; i < perKey * size; ++i)
            s += (i ? "," : "") +
                    text(output[j * static_cast<std::size_t>(perKey * size) + static_cast<std::size_t>(i)]);
        s += ";";
    }
    return s;
}

nlohmann::json GltfChannel::toJson() const
{
    return {{"path", pathName(path)}, {"interpolation", interpolationName(interpolation)}, {"times", times},
            {"values", output}, {"samples", samples}};
}

}  // namespace kinema::conformance
