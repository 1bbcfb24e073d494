// three.js JSON import: CubicInterpolant's slopes by hand, and bad input refused with the
// JSON path. (Playback against three.js itself: tests/conformance/three_json_import_test.)
#include <gtest/gtest.h>

#include <string>

#include "io/detail/json_limits.h"
#include "io/detail/three_cubic.h"
#include "io/gltf_import.h"
#include "io/three_json_import.h"
#include "model/evaluate.h"

namespace kinema {
namespace {

using detail::CubicEnding;

// Keys (0, 0), (1, 1), (3, 0). By hand from CubicInterpolant's weights:
// interior slope at t=1: mean of the secants 1 and -1/2 = 0.25;
// ZeroSlope: start 0, end half the last secant = -0.25; ZeroCurvature: the end secants,
// 1 and -0.5; WrapAround: start from (t0 - (3 - 1), v1 = 1): 0.5 + (0 - 1) / 4 = 0.25,
// end from (3 + 1, v1 = 1): -0.25 + (1 - 0) / 2 = 0.25.
TEST(ThreeSmoothKeys, SlopesByHand)
{
    const std::vector<double> t = {0, 1, 3}, v = {0, 1, 0};
    struct Case {
        CubicEnding start, end;
        double first, last;
    };
    for (const Case& c : {Case{CubicEnding::ZeroSlope, CubicEnding::ZeroSlope, 0, -0.25}, Case{CubicEnding::ZeroCurvature, CubicEnding::ZeroCurvature, 1, -0.5},
                          Case{CubicEnding::WrapAround, CubicEnding::WrapAround, 0.25, 0.25}}) {
        const auto keys = detail::threeSmoothKeys(t, v, 1, 0, {c.start, c.end});
        ASSERT_EQ(keys.size(), 3u);
        EXPECT_DOUBLE_EQ(keys[0].outSlope, c.first);
        EXPECT_DOUBLE_EQ(keys[1].inSlope, 0.25);
        EXPECT_DOUBLE_EQ(keys[1].outSlope, 0.25);
        EXPECT_DOUBLE_EQ(keys[2].inSlope, c.last);
    }
}

// CubicInterpolant.interpolate_'s own polynomials written out here, against the Hermite
// segment of the imported keys, at p = 0.3 on segment [1, 3] (ZeroSlope end).
TEST(ThreeSmoothKeys, SameCurveAsCubicInterpolantFormula)
{
    const std::vector<double> t = {0, 1, 3}, v = {0, 1, 0};
    Curve c;
    c.keys = detail::threeSmoothKeys(t, v, 1, 0, {CubicEnding::ZeroSlope, CubicEnding::ZeroSlope});
    const double t0 = 1, t1 = 3, tP = 0, tN = 2 * t1 - t0, vP = 0, v0 = 1, v1 = 0, vN = 0;
    const double wP = (t1 - t0) / 2 / (t0 - tP), wN = (t1 - t0) / 2 / (tN - t1);
    const double p = 0.3, pp = p * p, ppp = pp * p;
    const double sP = -wP * ppp + 2 * wP * pp - wP * p;
    const double s0 = (1 + wP) * ppp + (-1.5 - 2 * wP) * pp + (-0.5 + wP) * p + 1;
    const double s1 = (-1 - wN) * ppp + (1.5 + wN) * pp + 0.5 * p;
    const double sN = wN * ppp - wN * pp;
    EXPECT_NEAR(evaluate(c, t0 + p * (t1 - t0)), sP * vP + s0 * v0 + s1 * v1 + sN * vN, 1e-15);
}

std::string refusal(const std::string& text)
{
    try {
        importThreeJsonText(text, "bad.json");
    } catch (const ImportError& e) {
        return e.what();
    }
    return "(imported)";
}

TEST(ThreeJsonImportBadInput, NamesTheJsonPath)
{
    EXPECT_EQ(refusal(R"({"name":"c","tracks":[{"name":"a.position","type":"vector","times":[0,1],"values":[1,2,3,4,5]}]})"),
              "bad.json: $.tracks[0] (\"a.position\"): 5 values for 2 times: not a whole number of values per key");
    EXPECT_EQ(refusal(R"([{"name":"c","tracks":[]},{"name":"d","tracks":[{"name":"a.scale","type":"vector","times":[0,2,1],"values":[1,1,1,1,1,1,1,1,1]}]}])"),
              "bad.json: $[1].tracks[0] (\"a.scale\").times[2]: time 1.000000 is before the previous key's 2.000000");
    EXPECT_EQ(refusal(R"({"tracks":[{"name":"a.position","type":"vector","times":[],"values":[]}]})"),
              "bad.json: $.tracks[0] (\"a.position\").times: no keyframes (three.js refuses the track)");
    EXPECT_EQ(refusal(R"({"tracks":[{"name":"a.position","type":"vectr","times":[0],"values":[1,2,3]}]})"),
              "bad.json: $.tracks[0] (\"a.position\").type: \"vectr\" is not a three.js track type");
    EXPECT_EQ(refusal(R"({"tracks":[{"name":"a.position","type":"vector","times":[0,"x"],"values":[1,2,3,4,5,6]}]})"),
              "bad.json: $.tracks[0] (\"a.position\").times[1]: is string, not a number");
    EXPECT_EQ(refusal(R"({"tracks":[{"name":"a.position","type":"vector","times":[0,1e300],"values":[1,2,3,4,5,6]}]})"),
              "bad.json: $.tracks[0] (\"a.position\").times[1]: is not a finite float32");
    EXPECT_EQ(refusal(R"({"tracks":[{"name":"a.x","type":"number","times":[0,1,1],"values":[1,2,3],"interpolation":2302}]})"),
              "bad.json: $.tracks[0] (\"a.x\").times[2]: repeats the time of the key before it, which three.js's smooth interpolation divides by");
    EXPECT_EQ(refusal(R"({"foo": 1})"),
              "bad.json: neither an AnimationClip JSON object (with \"tracks\"), an array of them, nor an ObjectLoader file (metadata.type \"Object\")");
    EXPECT_EQ(refusal("[1,").rfind("bad.json: not JSON: ", 0), 0u);
}

// Nesting deeper than 256 is refused before any parser sees it; iterative, so even a
// million brackets cost no stack.
TEST(ThreeJsonImportBadInput, DeepNesting)
{
    const std::string deep = std::string(1'000'000, '[') + std::string(1'000'000, ']');
    EXPECT_EQ(refusal(deep).rfind("bad.json: ", 0), 0u);
    EXPECT_NE(refusal(deep).find("nested deeper than 256 levels"), std::string::npos) << refusal(deep);
    const std::string inString = "{\"name\":\"" + std::string(1000, '[') + "\",\"tracks\":[]}";
    EXPECT_EQ(refusal(inString), "(imported)");  // brackets inside a string do not nest
    EXPECT_FALSE(scanJsonLimits(std::string(256, '[') + std::string(256, ']')).has_value());
    EXPECT_TRUE(scanJsonLimits(std::string(257, '[') + std::string(257, ']')).has_value());
    // An ObjectLoader hierarchy 120 children deep (241 JSON levels) is read, iteratively, into 121 nodes.
    std::string object = "{\"name\":\"n\"}";
    for (int i = 0; i < 120; ++i) object = "{\"name\":\"n\",\"children\":[" + object + "]}";
    const auto imported = importThreeJsonText("{\"metadata\":{\"type\":\"Object\"},\"object\":" + object + "}", "deep.json");
    EXPECT_EQ(imported.doc.scene->nodes.size(), 121u);
}

// What binds and what does not, by name; a repeated time (a step) keeps both sides.
TEST(ThreeJsonImport, BindingAndSteps)
{
    const auto r = importThreeJsonText(R"({"name":"c","tracks":[
        {"name":"a.position","type":"vector","times":[0,1,1,2],"values":[0,0,0, 1,1,1, 5,5,5, 6,6,6]},
        {"name":"a.scale","type":"vector","times":[0,1,1,2],"values":[2,2,2, 2,2,2, 5,5,5, 6,6,6]},
        {"name":"a.rotation","type":"vector","times":[0],"values":[0,0,0]},
        {"name":"a.material.color","type":"color","times":[0],"values":[1,0,0]},
        {"name":"bad name","type":"number","times":[0],"values":[1]},
        {"name":".position","type":"vector","times":[0],"values":[1,2,3]},
        {"name":"a.visible","type":"bool","times":[0,0.5],"values":[true,false]}]})",
                                       "b.json");
    EXPECT_EQ(r.unbound, (std::vector<std::string>{"a.rotation", "a.material.color", "bad name", ".position"}));
    ASSERT_EQ(r.doc.clips.size(), 1u);
    const Clip& clip = *r.doc.clips[0];
    ASSERT_EQ(clip.tracks.size(), 3u);
    const Curve& x = *clip.tracks[0]->curves[0];
    EXPECT_NEAR(evaluate(x, 0.5), 0.5, 1e-6);  // ramps towards the earlier key (kept one float32 step before t = 1)
    EXPECT_DOUBLE_EQ(evaluate(x, 1.0), 5.0);   // the later key wins at t = 1, as in three.js
    EXPECT_DOUBLE_EQ(evaluate(x, 1.5), 5.5);
    // A flat run into a step (as Kinema's export writes a step): a constant segment, exact.
    const Curve& sx = *clip.tracks[1]->curves[0];
    ASSERT_EQ(sx.keys.size(), 3u);
    EXPECT_EQ(sx.keys[0].interpolation, Interpolation::Constant);
    EXPECT_DOUBLE_EQ(evaluate(sx, 0.999999), 2.0);
    EXPECT_DOUBLE_EQ(evaluate(sx, 1.0), 5.0);
    EXPECT_EQ(clip.tracks[2]->property, ".visible");
    EXPECT_DOUBLE_EQ(evaluate(*clip.tracks[2]->curves[0], 0.7), 0.0);
    EXPECT_DOUBLE_EQ(clip.duration, 2.0);  // no duration: the last key time
}

}  // namespace
}  // namespace kinema

namespace kinema {
namespace {

// Every prefix of a good clip file, and values of every JSON type in every field, either
// import or are refused with ImportError: never a crash or another exception.
TEST(ThreeJsonImportBadInput, EveryPrefixAndWrongTypes)
{
    const std::string good =
        R"([{"name":"c","duration":2,"fps":30,"tracks":[{"name":"a.position","type":"vector","times":[0,30],"values":[0,0,0,1,1,1],"interpolation":2302},)"
        R"({"name":"a.morphTargetInfluences[1]","type":"number","keys":[{"time":0,"value":1},{"time":3,"value":[2]}]}]}])";
    for (std::size_t n = 0; n < good.size(); ++n) {
        try {
            importThreeJsonText(good.substr(0, n), "cut.json");
        } catch (const ImportError&) {
        }
    }
    for (const std::string field : {"\"c\"", "2", "30", "\"a.position\"", "\"vector\"", "[0,30]", "[0,0,0,1,1,1]", "2302", "\"number\"", "0", "1", "3", "[2]"})
        for (const std::string other : {"null", "true", "-1", "1e300", "\"s\"", "[]", "{}", "[[1]]"}) {
            std::string bad = good;
            bad.replace(bad.find(field), field.size(), other);
            try {
                importThreeJsonText(bad, "bad.json");
            } catch (const ImportError&) {
            }
        }
    // An ObjectLoader file with wrong types in its objects.
    for (const std::string object : {R"({"children":5})", R"({"children":[5]})", R"({"matrix":[1,2]})", R"({"position":"x"})",
                                     R"({"morphTargetDictionary":{"a":-1}})", R"({"morphTargetInfluences":[1,"x"]})", R"({"animations":[1,{}]})"})
        try {
            importThreeJsonText(R"({"metadata":{"type":"Object"},"animations":[{"uuid":"u","tracks":[]}],"object":)" + object + "}", "o.json");
        } catch (const ImportError&) {
        }
}

}  // namespace
}  // namespace kinema

// A zero column in an ObjectLoader matrix: the same rule as the glTF import's
// (io/detail/matrix_decompose.h): identity rotation and a warning, never NaN, which
// would save as null and not load again.
TEST(ThreeJsonImportBadInput, AZeroScaleMatrixGivesTheIdentityRotationAndAWarning)
{
    using namespace kinema;
    const auto imported = importThreeJsonText(
        R"({"metadata":{"type":"Object"},"object":{"name":"a","matrix":[0,0,0,0, 0,1,0,0, 0,0,1,0, 1,2,3,1]}})", "zero.json");
    ASSERT_EQ(imported.doc.scene->nodes.size(), 1u);
    const Node& n = imported.doc.scene->nodes[0];
    EXPECT_EQ(n.rotation, Quat{});
    EXPECT_EQ(n.translation, glm::dvec3(1, 2, 3));
    ASSERT_EQ(imported.warnings.size(), 1u);
    EXPECT_NE(imported.warnings[0].find("zero.json: object.matrix: a column of zero length"), std::string::npos) << imported.warnings[0];
}
