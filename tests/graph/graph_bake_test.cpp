// bakeGraph (graph/bake.h): key placement, what the baked clip plays, the deviation report.
#include "graph/bake.h"

#include <gtest/gtest.h>

#include "graph/validate_graph.h"
#include "model/evaluate.h"
#include "tests/graph/graph_fixtures.h"

namespace kinema {
namespace {

using namespace kinema::testing;

TEST(GraphBake, LinearKeysAtTheFrameRateReproduceALinearBlend)
{
    const Document doc = handDoc();
    Build b;
    const BlendGraph g = b.out(b.constant(0.25, b.clip("ramp", 0, 1, LoopMode::Once), b.clip("high")));
    const GraphEvaluator e(doc, g);
    BakeOptions options;
    options.fps = 10;
    const BakeResult r = bakeGraph(e, options);
    EXPECT_EQ(r.clip.name, "g");
    EXPECT_DOUBLE_EQ(r.clip.duration, 2.0);  // where "ramp" and "high" end
    EXPECT_EQ(r.keys, 21u);
    ASSERT_EQ(r.clip.tracks.size(), 2u);  // a's and b's translation
    // The blend is linear in t, so LINEAR keys are exact.
    EXPECT_LT(r.maxDeviation, 1e-12);
    const Pose p = sampleClip(*doc.scene, r.clip, 1.05);
    EXPECT_NEAR(p.nodes[0].translation.x, 0.75 * 1.05 + 2.5, 1e-12);
}

TEST(GraphBake, CubicKeysMeetTheToleranceAndTheReportSaysHowClose)
{
    const Document doc = handDoc();
    Build b;
    // A warped crossfade makes clip time quadratic in t: not linear, smooth.
    const BlendGraph g = b.out(b.timed(0, 1, true, b.clip("ramp"), b.clip("slow")));
    const GraphEvaluator e(doc, g);
    BakeOptions options;
    options.mode = BakeOptions::Mode::Cubic;
    options.tolerance = 1e-5;
    options.duration = 1.5;
    const BakeResult r = bakeGraph(e, options);
    EXPECT_LE(r.maxDeviation, 1e-5);
    EXPECT_GT(r.keys, 1u);
    for (double t : {0.13, 0.5, 0.77, 1.2}) {
        const double baked = sampleClip(*doc.scene, r.clip, t).nodes[0].translation.x;
        EXPECT_NEAR(baked, e.evaluate(t).nodes[0].translation.x, 2e-5) << t;
    }
}

TEST(GraphBake, RotationsAreBakedAndMeasuredInDegrees)
{
    const Document doc = handDoc();
    Build b;
    const BlendGraph g = b.out(b.additive(0.5, 0, b.clip("ramp"), b.clip("turn", 0, 1, LoopMode::Once)));
    BakeOptions options;
    options.fps = 4;
    const BakeResult r = bakeGraph(GraphEvaluator(doc, g), options);
    // slerp(identity, q, 0.5) of a slerp is again a slerp at constant speed: exact.
    EXPECT_LT(r.maxDeviationDegrees, 1e-6);
    bool rotation = false;
    for (const auto& t : r.clip.tracks) rotation |= t->kind == TrackKind::QuatRotation;
    EXPECT_TRUE(rotation);
}

TEST(GraphBake, BadOptionsAreRefused)
{
    const Document doc = handDoc();
    Build b;
    const GraphEvaluator e(doc, b.out(b.clip("ramp")));
    BakeOptions options;
    options.fps = 0;
    EXPECT_THROW(bakeGraph(e, options), GraphError);
    options.fps = 30;
    options.duration = -1;
    EXPECT_THROW(bakeGraph(e, options), GraphError);
}

// A bake makes at most options.maxKeys keys per track: one that would need more is refused
// with the count, before it allocates (hand counts: 1e6 s at 1000 fps is 1e9 frames + 1).
TEST(GraphBake, AHugeBakeIsRefusedBeforeItAllocates)
{
    const Document doc = handDoc();
    Build b;
    const GraphEvaluator e(doc, b.out(b.clip("ramp")));
    BakeOptions options;
    options.fps = 1000;
    options.duration = 1e6;
    try {
        bakeGraph(e, options);
        FAIL() << "baked a billion frames";
    } catch (const GraphError& err) {
        EXPECT_STREQ(err.what(), "bake: 1,000,000,001 keys (1e+06 s at 1000 fps) are more than the 1,000,000 a bake "
                                 "makes; shorten the duration or lower the fps");
    }
    options.duration = 1e300;  // no size_t holds its frame count
    EXPECT_THROW(bakeGraph(e, options), GraphError);
    options.fps = 1e300;
    options.duration = 10;
    EXPECT_THROW(bakeGraph(e, options), GraphError);

    // The limit is exact: 2 s at 10 fps is 21 keys (0, 0.1, ..., 2).
    options.fps = 10;
    options.duration = 2;
    options.maxKeys = 21;
    EXPECT_EQ(bakeGraph(e, options).keys, 21u);
    options.maxKeys = 20;
    EXPECT_THROW(bakeGraph(e, options), GraphError);

    // Cubic: the 10 fps grid of a long duration, and a refinement that would pass the cap.
    options.mode = BakeOptions::Mode::Cubic;
    options.maxKeys = kDefaultBakeMaxKeys;
    options.duration = 1e6;  // 10,000,001 grid keys
    EXPECT_THROW(bakeGraph(e, options), GraphError);
    // A warped crossfade is quadratic in t; no cubic meets 1e-300 (floats round), so every
    // segment halves down to 1 ms: about 2,000 keys over 2 s.
    Build w;
    const GraphEvaluator warped(doc, w.out(w.timed(0, 1, true, w.clip("ramp"), w.clip("slow"))));
    options.duration = 2;
    options.tolerance = 1e-300;
    options.maxKeys = 100;
    try {
        bakeGraph(warped, options);
        FAIL() << "refined past the cap";
    } catch (const GraphError& err) {
        EXPECT_NE(std::string(err.what()).find("needs more than 100 keys over 2 s; raise the tolerance"), std::string::npos) << err.what();
    }
}

}  // namespace
}  // namespace kinema
