// Blend graphs against three.js r187 itself: generated documents (LINEAR translation,
// rotation and scale clips on three nodes) and generated graphs of Clip, Crossfade
// (constant, timed, timed with warp) and Additive nodes with loops, speeds and starts.
// Each document is exported with Kinema's glTF exporter, the graph's three.js recipe
// (graph/recipe.h) is played on it by three.js's AnimationMixer in Node
// (graph_recipe.mjs, lib/three_recipe.mjs: the docs/threejs-recipe.md code), and the
// poses are compared with GraphEvaluator's at 120 times each, from both its fused and its
// general pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "graph/evaluate_graph.h"
#include "graph/recipe.h"
#include "io/gltf_export.h"
#include "io/three_recipe.h"
#include "tests/conformance/diff_tracker.h"
#include "tests/conformance/json_io.h"
#include "tests/conformance/node_runner.h"
#include "tests/conformance/random_inputs.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;
constexpr double kTolerance = 1e-5;

// Times on a 1/64 s grid are exact in float32, so three.js's key times equal Kinema's.
double gridTime(Rng& rng, double lo, double hi) { return std::round(uniform(rng, lo, hi) * 64) / 64; }

Curve linearCurve(const std::vector<double>& times, const std::vector<double>& values)
{
    Curve c;
    for (std::size_t i = 0; i < times.size(); ++i) {
        Key k;
        k.time = times[i];
        k.value = values[i];
        k.interpolation = Interpolation::Linear;
        k.tangentMode = TangentMode::Linear;
        c.keys.push_back(k);
    }
    return c;
}

Clip randomClip(Rng& rng, const Scene& scene, const std::string& name)
{
    Clip clip;
    clip.name = name;
    const int keys = 3 + static_cast<int>(rng() % 4);
    std::vector<double> times{0};
    for (int k = 1; k < keys; ++k) times.push_back(times.back() + gridTime(rng, 0.125, 0.6));
    clip.duration = times.back();
    for (const Node& node : scene.nodes) {
        if (uniform01(rng) < 0.8) {
            Track t = makeTrack(node.id, TrackKind::Translation);
            for (auto& curve : t.curves) {
                std::vector<double> v;
                for (int k = 0; k < keys; ++k) v.push_back(uniform(rng, -2, 2));
                curve = linearCurve(times, v);
            }
            clip.tracks.emplace_back(std::move(t));
        }
        if (uniform01(rng) < 0.8) {
            Track t = makeTrack(node.id, TrackKind::QuatRotation);
            QuatCurve q;
            q.interpolation = Interpolation::Linear;
            Quat previous = randomUnitQuat(rng);
            for (int k = 0; k < keys; ++k) {
                Quat r = normalize(multiply(previous, randomRotationBy(rng, uniform(rng, 0.1, 1.2))));
                if (dot(r, previous) < 0) r = -r;
                q.keys.push_back({times[static_cast<std::size_t>(k)], r, {0, 0, 0, 0}, {0, 0, 0, 0}});
                previous = r;
            }
            t.rotation = q;
            clip.tracks.emplace_back(std::move(t));
        }
        if (uniform01(rng) < 0.5) {
            Track t = makeTrack(node.id, TrackKind::Scale);
            for (auto& curve : t.curves) {
                std::vector<double> v;
                for (int k = 0; k < keys; ++k) v.push_back(uniform(rng, 0.5, 1.5));
                curve = linearCurve(times, v);
            }
            clip.tracks.emplace_back(std::move(t));
        }
    }
    return clip;
}

Document randomDocument(Rng& rng)
{
    Document doc;
    Scene scene;
    for (NodeId id = 1; id <= 3; ++id) {
        Node n;
        n.id = id;
        n.name = "n" + std::to_string(id);
        n.parent = id == 1 ? kNoNode : 1;
        n.translation = {uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
        n.rotation = randomUnitQuat(rng);
        n.scale = {uniform(rng, 0.5, 2), uniform(rng, 0.5, 2), uniform(rng, 0.5, 2)};
        scene.nodes.push_back(n);
    }
    doc.scene = scene;
    for (int c = 0; c < 4; ++c) doc.clips.emplace_back(randomClip(rng, scene, "clip" + std::to_string(c)));
    return doc;
}

class GraphBuilder {
public:
    explicit GraphBuilder(Rng& rng) : rng_(rng) { graph_.name = "g"; }
    GraphNodeId add(GraphNodeParams params)
    {
        const GraphNodeId id = graph_.nextFreeId();
        graph_.nodes.push_back({id, "", std::move(params)});
        return id;
    }
    GraphNodeId clip(bool forWarp = false)
    {
        ClipNode c;
        c.clip = "clip" + std::to_string(rng_() % 4);
        c.start = forWarp ? gridTime(rng_, -0.5, 0.5) : gridTime(rng_, -0.5, 1.0);
        c.speed = gridTime(rng_, 0.5, 2.0);
        c.loop = static_cast<LoopMode>(rng_() % 3);
        return add(c);
    }
    GraphNodeId constantFade(GraphNodeId a, GraphNodeId b)
    {
        CrossfadeNode f;
        f.weight = uniform(rng_, 0, 1);
        return link(add(f), a, b);
    }
    GraphNodeId timedFade(GraphNodeId a, GraphNodeId b, bool warp)
    {
        CrossfadeNode f;
        f.mode = CrossfadeMode::Timed;
        f.start = gridTime(rng_, 0.2, 1.5);
        f.duration = gridTime(rng_, 0.3, 1.2);
        f.warp = warp;
        return link(add(f), a, b);
    }
    GraphNodeId additive(GraphNodeId base, GraphNodeId layer)
    {
        AdditiveNode n;
        n.weight = uniform(rng_, 0.2, 1);
        n.referenceTime = gridTime(rng_, 0, 1);
        return link(add(n), base, layer);
    }
    BlendGraph finish(GraphNodeId top)
    {
        const GraphNodeId out = add(OutputNode{});
        graph_.edges.push_back({top, 0, out, 0});
        return graph_;
    }

private:
    GraphNodeId link(GraphNodeId node, GraphNodeId a, GraphNodeId b)
    {
        graph_.edges.push_back({a, 0, node, 0});
        graph_.edges.push_back({b, 0, node, 1});
        return node;
    }
    Rng& rng_;
    BlendGraph graph_;
};

BlendGraph randomGraph(Rng& rng, int shape)
{
    GraphBuilder b(rng);
    switch (shape % 8) {
    case 0: return b.finish(b.clip());
    case 1: return b.finish(b.constantFade(b.clip(), b.clip()));
    case 2: return b.finish(b.timedFade(b.clip(), b.clip(), false));
    case 3: return b.finish(b.timedFade(b.clip(true), b.clip(true), true));
    case 4: return b.finish(b.additive(b.clip(), b.clip()));
    case 5: return b.finish(b.additive(b.timedFade(b.clip(true), b.clip(true), true), b.clip()));
    case 6: return b.finish(b.constantFade(b.timedFade(b.clip(), b.clip(), false), b.clip()));
    default: return b.finish(b.additive(b.constantFade(b.clip(), b.clip()), b.timedFade(b.clip(), b.clip(), rng() % 2 == 0)));
    }
}

struct Scenario {
    Document doc;
    std::string file;
    std::vector<double> times;
};

TEST(GraphRecipeConformance, GeneratedGraphsPlayAsInThreeJs)
{
    Rng rng(0x6b696e656d61'47);
    const std::string dir = ::testing::TempDir() + "/graph_recipe_" + std::to_string(::getpid());
    std::filesystem::create_directories(dir);
    std::vector<Scenario> scenarios;
    json request = {{"scenarios", json::array()}};
    const int count = 24;
    for (int i = 0; i < count; ++i) {
        Scenario s;
        s.doc = randomDocument(rng);
        s.doc.graphs.emplace_back(randomGraph(rng, i));
        const GraphEvaluator g(s.doc, *s.doc.graphs[0]);
        const ThreeRecipe recipe = threeRecipe(g);
        ASSERT_TRUE(recipe.expressible()) << "scenario " << i << ": " << recipe.bakeReasons.front();
        s.file = dir + "/s" + std::to_string(i) + ".glb";
        exportGltf(s.doc, s.file);
        const double end = g.naturalDuration() + 1;
        for (int k = 0; k < 120; ++k) s.times.push_back(uniform(rng, 0, end));
        std::sort(s.times.begin(), s.times.end());
        request["scenarios"].push_back(
                {{"file", s.file}, {"recipe", json::parse(threeRecipeJson(recipe))}, {"times", s.times}, {"fineStep", 1e-6}});
        scenarios.push_back(std::move(s));
    }
    const json response = runThree("graph_recipe.mjs", request).at("scenarios");
    ASSERT_EQ(response.size(), scenarios.size());
    DiffTracker translation("graph recipe: translation", kTolerance), rotation("graph recipe: rotation", kTolerance),
            scale("graph recipe: scale", kTolerance);
    // Both of GraphEvaluator's passes: the fused one (graph/evaluate_fused.cpp, for
    // graphs whose paths mix the same properties) and the general one.
    int fused = 0;
    for (std::size_t run = 0; run < 2 * scenarios.size(); ++run) {
        const std::size_t n = run / 2;
        const Scenario& s = scenarios[n];
        const GraphEvaluator g(s.doc, *s.doc.graphs[0], GraphEvaluatorOptions{run % 2 == 0});
        fused += g.fused();
        for (std::size_t i = 0; i < s.times.size(); ++i) {
            const Pose mine = g.evaluate(s.times[i]);
            const json& three = response[n]["samples"][i]["nodes"];
            for (std::size_t node = 0; node < mine.nodes.size(); ++node) {
                const json& tn = three.at(std::to_string(node));
                const NodePose& p = mine.nodes[node];
                const auto where = [&](const char* what, int k) {
                    return "scenario " + std::to_string(n) + (run % 2 == 0 ? " fused" : " general") + " (shape " +
                           std::to_string(n % 8) + ") t=" + text(s.times[i]) + " node " + std::to_string(node) + " " + what + "[" + std::to_string(k) + "]";
                };
                for (int k = 0; k < 3; ++k) {
                    translation.add(p.translation[k], tn["translation"][k].get<double>(), [&] { return where("translation", k); });
                    scale.add(p.scale[k], tn["scale"][k].get<double>(), [&] { return where("scale", k); });
                }
                // As rotations: q and -q are the same (the exporter may flip key signs).
                const double q[4] = {p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w};
                double d = 0;
                for (int k = 0; k < 4; ++k) d += q[k] * tn["rotation"][k].get<double>();
                for (int k = 0; k < 4; ++k)
                    rotation.add((d < 0 ? -1 : 1) * q[k], tn["rotation"][k].get<double>(), [&] { return where("rotation", k); });
            }
        }
    }
    // 8 of the 24 graphs take the fused pass (in the others the clips animate different
    // properties); the test must keep covering it.
    EXPECT_GE(fused, 4);
    EXPECT_TRUE(translation.verdict());
    EXPECT_TRUE(rotation.verdict());
    EXPECT_TRUE(scale.verdict());
}

}  // namespace
}  // namespace kinema::conformance
