// graph/mix.h (accumulate, accumulateAdditive, result) against three.js r187's
// PropertyMixer driven by a real AnimationMixer: 1-3 normal actions of different weights
// (sums below, at and above 1, so both the normalised blend and the rest-pose fill run)
// and additive actions on top, on hand-made LINEAR/STEP position and quaternion clips.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "graph/mix.h"
#include "tests/conformance/diff_tracker.h"
#include "tests/conformance/gltf_channels.h"
#include "tests/conformance/json_io.h"
#include "tests/conformance/node_runner.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;
constexpr double kTolerance = 1e-12;

struct Clip {
    GltfChannel position, rotation;
    double duration() const { return std::max(position.times.back(), rotation.times.back()); }  // resetDuration
};

struct ActionSpec {
    double weight;
    bool additive;
};

struct Scenario {
    glm::dvec3 restPosition;
    Quat restRotation;
    std::vector<Clip> clips;  // clip i is played by action i
    std::vector<ActionSpec> actions;
    std::vector<double> times;
};

Clip randomClip(Rng& rng)
{
    const Interpolation interpolation = uniform01(rng) < 0.75 ? Interpolation::Linear : Interpolation::Constant;
    const int keys = 2 + static_cast<int>(rng() % 5);
    return {randomChannel(rng, {.path = ChannelPath::Translation, .interpolation = interpolation, .keys = keys}),
            randomChannel(rng, {.path = ChannelPath::Rotation, .interpolation = interpolation, .keys = keys})};
}

Scenario randomScenario(Rng& rng, std::vector<ActionSpec> actions)
{
    Scenario s{{uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3)}, randomUnitQuat(rng), {},
            std::move(actions), {}};
    double end = 0;
    for (std::size_t i = 0; i < s.actions.size(); ++i) {
        s.clips.push_back(randomClip(rng));
        end = std::max(end, s.clips.back().duration());
    }
    // Each clip plays LoopOnce, clamped, so it is evaluated at clamp(t, 0, its duration).
    // Times exactly on a first key are left to GltfInterpolantConformance.AtFirstKeyTime.
    for (int i = 0; i < 60; ++i) s.times.push_back(uniform(rng, 1e-3, end + 0.5));
    std::erase_if(s.times, [&](double t) {
        return std::any_of(s.clips.begin(), s.clips.end(), [&](const Clip& c) {
            const double clipTime = std::clamp(t, 0.0, c.duration());
            return clipTime == c.position.times.front() || clipTime == c.rotation.times.front();
        });
    });
    return s;
}

struct Expected {
    glm::dvec3 position;
    Quat rotation;
};

Expected blendWithKinema(const Scenario& s, double t)
{
    MixedVec3 position;
    MixedQuat rotation;
    for (std::size_t i = 0; i < s.actions.size(); ++i) {  // the mixer's action order
        const Clip& clip = s.clips[i];
        const double clipTime = std::clamp(t, 0.0, clip.duration());
        const std::vector<double> p = clip.position.evaluateKinema(clipTime);
        const std::vector<double> q = clip.rotation.evaluateKinema(clipTime);
        const glm::dvec3 v{p[0], p[1], p[2]};
        const Quat r{q[0], q[1], q[2], q[3]};
        if (s.actions[i].additive) {
            accumulateAdditive(position, v, s.actions[i].weight);
            accumulateAdditive(rotation, r, s.actions[i].weight);
        } else {
            accumulate(position, v, s.actions[i].weight);
            accumulate(rotation, r, s.actions[i].weight);
        }
    }
    return {result(position, s.restPosition), result(rotation, s.restRotation)};
}

json toJson(const Scenario& s)
{
    json clips = json::array(), actions = json::array();
    for (const Clip& c : s.clips)
        clips.push_back({{"position", c.position.toJson()}, {"quaternion", c.rotation.toJson()}});
    for (std::size_t i = 0; i < s.actions.size(); ++i)
        actions.push_back({{"clip", i}, {"weight", s.actions[i].weight}, {"additive", s.actions[i].additive}});
    return {{"rest",
                    {{"position", conformance::toJson(s.restPosition)},
                            {"quaternion", conformance::toJson(s.restRotation)}}},
            {"clips", clips}, {"actions", actions}, {"times", s.times}};
}

std::string describe(const Scenario& s, std::size_t index, double t)
{
    std::string text = "scenario " + std::to_string(index) + " at t=" + conformance::text(t) + ", rest " +
            conformance::text(s.restPosition) + " " + conformance::text(s.restRotation) + ", actions";
    for (const ActionSpec& a : s.actions)
        text += std::string(" ") + (a.additive ? "additive" : "normal") + " w=" + conformance::text(a.weight);
    return text;
}

// Runs the scenarios through three.js and compares. `quatUpToSign`: compare quaternions
// as rotations (q ~ -q); see AdditiveOnly for why.
void compareScenarios(const std::string& name, const std::vector<Scenario>& scenarios, bool quatUpToSign = false)
{
    json request = {{"scenarios", json::array()}};
    for (const Scenario& s : scenarios) request["scenarios"].push_back(toJson(s));
    const json response = runThree("mixer_blend.mjs", request).at("scenarios");
    ASSERT_EQ(response.size(), scenarios.size());

    DiffTracker position(name + ": position", kTolerance), rotation(name + ": quaternion", kTolerance);
    for (std::size_t n = 0; n < scenarios.size(); ++n) {
        const Scenario& s = scenarios[n];
        for (std::size_t c = 0; c < s.clips.size(); ++c)
            EXPECT_EQ(response[n]["durations"][c].get<double>(), s.clips[c].duration())
                    << "scenario " << n << " clip " << c;
        for (std::size_t i = 0; i < s.times.size(); ++i) {
            const Expected mine = blendWithKinema(s, s.times[i]);
            const json& three = response[n]["samples"][i];
            for (int k = 0; k < 3; ++k)
                position.add(mine.position[k], three["position"][k].get<double>(),
                        [&] { return describe(s, n, s.times[i]) + " position " + std::to_string(k); });
            const double q[4] = {mine.rotation.x, mine.rotation.y, mine.rotation.z, mine.rotation.w};
            double sign = 1;
            if (quatUpToSign) {
                double d = 0;
                for (int k = 0; k < 4; ++k) d += q[k] * three["quaternion"][k].get<double>();
                sign = d < 0 ? -1 : 1;
            }
            for (int k = 0; k < 4; ++k)
                rotation.add(sign * q[k], three["quaternion"][k].get<double>(),
                        [&] { return describe(s, n, s.times[i]) + " quaternion " + std::to_string(k); });
        }
    }
    EXPECT_TRUE(position.verdict());
    EXPECT_TRUE(rotation.verdict());
}

std::vector<Scenario> scenarios(std::uint64_t seed, int count, const std::vector<std::vector<ActionSpec>>& shapes)
{
    Rng rng(seed);
    std::vector<Scenario> out;
    for (int i = 0; i < count; ++i)
        for (const auto& shape : shapes) out.push_back(randomScenario(rng, shape));
    return out;
}

TEST(MixerBlendConformance, NormalBlendWeightsAtOrAboveOne)
{
    compareScenarios("normal, W >= 1",
            scenarios(0x6b696e656d61'30, 6,
                    {{{1, false}}, {{1, false}, {1, false}}, {{2, false}, {0.5, false}},
                            {{0.7, false}, {1.3, false}, {0.45, false}}}));
}

TEST(MixerBlendConformance, NormalBlendBelowOneFillsWithRestPose)
{
    compareScenarios("normal, W < 1",
            scenarios(0x6b696e656d61'31, 6,
                    {{{0.5, false}}, {{0.3, false}, {0.3, false}}, {{0.25, false}, {0.1, false}, {0.4, false}}}));
}

TEST(MixerBlendConformance, AdditiveOnTopOfNormal)
{
    compareScenarios("normal + additive",
            scenarios(0x6b696e656d61'32, 6,
                    {{{1, false}, {0.5, false}, {0.7, true}}, {{0.4, false}, {1, true}, {0.35, true}},
                            {{0.6, true}, {1.5, false}}}));
}

// With no normal action the mixer still mixes its accumulation buffer towards the rest
// pose with t = 1 (PropertyMixer.apply, weight 0 < 1), and that buffer holds an earlier
// frame's result: slerpFlat's shortest path may then return -rest instead of rest. The
// rotation is the same, the sign depends on the sampling history, so quaternions are
// compared up to sign here.
TEST(MixerBlendConformance, AdditiveOnly)
{
    compareScenarios("additive only", scenarios(0x6b696e656d61'33, 6, {{{0.8, true}}, {{1, true}, {0.5, true}}}), true);
}

}  // namespace
}  // namespace kinema::conformance
