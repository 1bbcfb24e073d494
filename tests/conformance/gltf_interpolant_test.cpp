// Kinema's curve evaluation against three.js r187 playing the same glTF samplers: the
// whole GLTFLoader interpolant family (GLTFCubicSplineInterpolant for vectors,
// GLTFCubicSplineQuaternionInterpolant, LinearInterpolant, QuaternionLinearInterpolant
// (slerpFlat) and DiscreteInterpolant for STEP). The samplers are random, rounded to
// float32 in C++, packed into a glTF in Node and loaded with GLTFLoader.parse. three.js is
// sampled two ways: each track's createInterpolant(Float64Array) at the sample times, and
// the nodes after AnimationMixer.setTime (the clip clamps time to [0, duration]).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/conformance/diff_tracker.h"
#include "tests/conformance/gltf_channels.h"
#include "tests/conformance/json_io.h"
#include "tests/conformance/node_runner.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;
constexpr double kTolerance = 1e-12;

struct SweepOptions {
    std::vector<ChannelOptions> kinds;  // channels cycle through these
    int channels = 40;
    int maxKeys = 8;
    bool atFirstKeyTime = false;  // sample exactly at t_0 (interpolant and mixer)
};

// Builds the channels, asks three.js, and compares both of its samplings with Kinema.
void runSweep(const std::string& name, std::uint64_t seed, const SweepOptions& options)
{
    Rng rng(seed);
    std::vector<GltfChannel> channels;
    double duration = 0;
    for (int i = 0; i < options.channels; ++i) {
        ChannelOptions kind = options.kinds[static_cast<std::size_t>(i) % options.kinds.size()];
        // One single-key channel per kind (constant for every interpolation), the rest
        // with 2..maxKeys keys.
        const auto extraKeys = static_cast<int>(rng() % static_cast<std::uint64_t>(options.maxKeys - 1));
        kind.keys = i < static_cast<int>(options.kinds.size()) ? 1 : 2 + extraKeys;
        GltfChannel ch = randomChannel(rng, kind);
        if (options.atFirstKeyTime)
            ch.samples = {ch.times.front()};
        else
            ch.samples = sampleTimesFor(rng, ch.times);
        duration = std::max(duration, ch.times.back());
        channels.push_back(std::move(ch));
    }

    // The mixer evaluates every channel at clamp(t, 0, duration). Times that land exactly
    // on some channel's first key are left out of the normal sweep (see AtFirstKeyTime).
    std::vector<double> mixerTimes;
    if (options.atFirstKeyTime) {
        mixerTimes = {0.0};
    } else {
        for (int i = 0; i < 400; ++i) mixerTimes.push_back(uniform(rng, 0, duration));
        for (const GltfChannel& ch : channels)
            for (std::size_t k = 1; k < ch.times.size(); ++k) mixerTimes.push_back(ch.times[k]);
        mixerTimes.push_back(duration + 1.0);
        auto onFirstKey = [&](double t) {
            return std::any_of(
                    channels.begin(), channels.end(), [t](const GltfChannel& ch) { return ch.times.front() == t; });
        };
        std::erase_if(mixerTimes, onFirstKey);
    }

    json request = {{"channels", json::array()}, {"mixerTimes", mixerTimes}};
    for (const GltfChannel& ch : channels) request["channels"].push_back(ch.toJson());
    const json response = runThree("gltf_interpolants.mjs", request);
    ASSERT_EQ(response.at("channels").size(), channels.size());
    EXPECT_EQ(response.at("duration").get<double>(), duration) << "clip duration = last key time (float32)";

    DiffTracker interpolant(name + ": evaluate vs track.createInterpolant()", kTolerance);
    DiffTracker mixer(name + ": evaluate vs AnimationMixer", kTolerance);
    for (std::size_t c = 0; c < channels.size(); ++c) {
        const GltfChannel& ch = channels[c];
        const json& answer = response["channels"][c];
        for (std::size_t i = 0; i < ch.samples.size(); ++i) {
            const double t = ch.samples[i];
            const std::vector<double> mine = ch.evaluateKinema(t);
            for (std::size_t k = 0; k < mine.size(); ++k)
                interpolant.add(mine[k], answer["interpolant"][i][k].get<double>(), [&] {
                    return "channel " + std::to_string(c) + " component " + std::to_string(k) + ": " +
                            ch.describeAround(t);
                });
        }
        for (std::size_t i = 0; i < mixerTimes.size(); ++i) {
            const double t = std::clamp(mixerTimes[i], 0.0, duration);
            const std::vector<double> mine = ch.evaluateKinema(t);
            for (std::size_t k = 0; k < mine.size(); ++k)
                mixer.add(mine[k], answer["mixer"][i][k].get<double>(), [&] {
                    return "channel " + std::to_string(c) + " component " + std::to_string(k) + " mixer time " +
                            text(mixerTimes[i]) + ": " + ch.describeAround(t);
                });
        }
    }
    EXPECT_TRUE(interpolant.verdict());
    EXPECT_TRUE(mixer.verdict());
}

ChannelOptions kind(ChannelPath path, Interpolation interpolation)
{
    return {.path = path, .interpolation = interpolation};
}

TEST(GltfInterpolantConformance, CubicSplineRotation)
{
    runSweep("CUBICSPLINE rotation", 0x6b696e656d61'20, {.kinds = {kind(ChannelPath::Rotation, Interpolation::Cubic)}});
}

TEST(GltfInterpolantConformance, CubicSplineTranslationAndScale)
{
    runSweep("CUBICSPLINE translation/scale", 0x6b696e656d61'21,
            {.kinds = {kind(ChannelPath::Translation, Interpolation::Cubic),
                     kind(ChannelPath::Scale, Interpolation::Cubic)}});
}

TEST(GltfInterpolantConformance, LinearTranslationAndScale)
{
    runSweep("LINEAR translation/scale", 0x6b696e656d61'22,
            {.kinds = {kind(ChannelPath::Translation, Interpolation::Linear),
                     kind(ChannelPath::Scale, Interpolation::Linear)}});
}

TEST(GltfInterpolantConformance, LinearRotationSlerp)
{
    runSweep("LINEAR rotation", 0x6b696e656d61'23, {.kinds = {kind(ChannelPath::Rotation, Interpolation::Linear)}});
}

TEST(GltfInterpolantConformance, Step)
{
    runSweep("STEP", 0x6b696e656d61'24,
            {.kinds = {kind(ChannelPath::Translation, Interpolation::Constant),
                     kind(ChannelPath::Rotation, Interpolation::Constant)}});
}

// Exactly at the first key time three.js's Interpolant is inside [t_0, t_1) with s = 0
// and interpolates (Interpolant.evaluate only copies the first key for t < t_0), so for
// quaternions the CUBICSPLINE result is normalize(v_0) and the LINEAR result is
// slerpFlat(v_0, v_1, 0), which normalises on its lerp branch.
TEST(GltfInterpolantConformance, AtFirstKeyTime)
{
    std::vector<ChannelOptions> kinds;
    for (ChannelPath path : {ChannelPath::Translation, ChannelPath::Rotation})
        for (Interpolation i : {Interpolation::Constant, Interpolation::Linear, Interpolation::Cubic})
            kinds.push_back(kind(path, i));
    kinds[4].nearChance = 0.8;  // LINEAR rotation: mostly on the lerp branch
    runSweep("at t_0", 0x6b696e656d61'25, {.kinds = kinds, .channels = 60, .atFirstKeyTime = true});
}

}  // namespace
}  // namespace kinema::conformance
