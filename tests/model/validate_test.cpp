// validate() (model/validate.h): every rule in the header gives a Problem that says where
// (clip, track, curve, key index) and what.
#include "model/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <ostream>

namespace kinema {

void PrintTo(const Problem& p, std::ostream* os) { *os << "{" << p.where << ": " << p.what << "}"; }

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Key key(double t, double v)
{
    Key k;
    k.time = t;
    k.value = v;
    return k;
}

QuatKey qkey(double t, Quat q = {})
{
    QuatKey k;
    k.time = t;
    k.value = q;
    return k;
}

Scene scene()
{
    Scene s;
    Node root;
    root.id = 1;
    root.name = "root";
    Node arm;
    arm.id = 2;
    arm.name = "arm";
    arm.parent = 1;
    s.nodes = {root, arm};
    return s;
}

Curve curveOf(std::vector<Key> keys)
{
    Curve c;
    c.keys = std::move(keys);
    return c;
}

// A valid document: clip "walk" with translation, quaternion, Euler, weights and property
// tracks; clip "idle" empty.
Document validDoc()
{
    Document doc;
    doc.scene = scene();
    Clip walk;
    walk.name = "walk";
    walk.duration = 2;
    Track t = makeTrack(2, TrackKind::Translation);
    t.curves[0] = curveOf({key(0, 0), key(1, 1), key(2, 0)});
    walk.tracks.emplace_back(t);
    Track q = makeTrack(1, TrackKind::QuatRotation);
    q.rotation.edit().keys = {qkey(0), qkey(1, Quat{0, 0, std::sin(0.5), std::cos(0.5)})};
    walk.tracks.emplace_back(q);
    Track e = makeTrack(1, TrackKind::EulerRotation);
    e.order = EulerOrder::ZXY;
    e.curves[2] = curveOf({key(0, 0), key(2, 3)});
    walk.tracks.emplace_back(e);
    Track w = makeTrack(2, TrackKind::Weights, 2);
    walk.tracks.emplace_back(w);
    Track p = makeTrack(2, TrackKind::Property);
    p.property = ".material.opacity";
    walk.tracks.emplace_back(p);
    Clip idle;
    idle.name = "idle";
    doc.clips = {walk, idle};
    return doc;
}

const std::string kTrack0 = "clip \"walk\", track 0 (translation of \"arm\")";

TEST(Validate, ValidDocumentHasNoProblems)
{
    EXPECT_EQ(validate(validDoc()), std::vector<Problem>{});
    EXPECT_EQ(validate(Document{}), std::vector<Problem>{});
    EXPECT_EQ(validate(Curve{}, "c"), std::vector<Problem>{});
    EXPECT_EQ(validate(QuatCurve{}, "q"), std::vector<Problem>{});
}

TEST(Validate, CurveTimesMustStrictlyIncrease)
{
    const auto equal = validate(curveOf({key(0, 0), key(1, 0), key(1, 0)}), "c");
    EXPECT_EQ(equal, (std::vector<Problem>{{"c, key 2", "time not greater than the previous key"}}));
    const auto decreasing = validate(curveOf({key(0, 0), key(2, 0), key(1, 0), key(3, 0)}), "c");
    EXPECT_EQ(decreasing, (std::vector<Problem>{{"c, key 2", "time not greater than the previous key"}}));
}

TEST(Validate, CurveNumbersMustBeFinite)
{
    Key badSlope = key(2, 0);
    badSlope.outSlope = kInf;
    Key badIn = key(3, 0);
    badIn.inSlope = kNaN;
    const auto problems = validate(curveOf({key(kNaN, 0), key(1, kNaN), badSlope, badIn}), "c");
    EXPECT_EQ(problems, (std::vector<Problem>{{"c, key 0", "time is not a finite number"},
                                              {"c, key 1", "value is not a finite number"},
                                              {"c, key 2", "slope is not a finite number"},
                                              {"c, key 3", "slope is not a finite number"}}));
    // An infinite time is not finite either, and does not also count as out of order.
    EXPECT_EQ(validate(curveOf({key(0, 0), key(kInf, 0)}), "c"),
              (std::vector<Problem>{{"c, key 1", "time is not a finite number"}}));
}

TEST(Validate, QuatCurveRules)
{
    QuatCurve c;
    QuatKey badTangent = qkey(4);
    badTangent.inTangent.y = kNaN;
    c.keys = {qkey(0), qkey(0), qkey(kNaN), qkey(2, Quat{0, 0, 0, 0}), qkey(3, Quat{0, kInf, 0, 1}),
              qkey(3.5, Quat{0, 0, 0, 1.01}), badTangent};
    const auto problems = validate(c, "q");
    ASSERT_EQ(problems.size(), 6u);
    EXPECT_EQ(problems[0], (Problem{"q, key 1", "time not greater than the previous key"}));
    EXPECT_EQ(problems[1], (Problem{"q, key 2", "time is not a finite number"}));
    EXPECT_EQ(problems[2], (Problem{"q, key 3", "value is a zero quaternion"}));
    EXPECT_EQ(problems[3], (Problem{"q, key 4", "value is not finite"}));
    EXPECT_EQ(problems[4].where, "q, key 5");
    EXPECT_EQ(problems[4].what.rfind("value is not a unit quaternion (length 1.01", 0), 0u) << problems[4].what;
    EXPECT_EQ(problems[5], (Problem{"q, key 6", "tangent is not finite"}));
}

TEST(Validate, QuatLengthWithinToleranceIsAccepted)
{
    QuatCurve c;
    c.keys = {qkey(0, Quat{0, 0, 0, 1.0009}), qkey(1, Quat{0, 0, 0, 0.9991})};
    EXPECT_TRUE(validate(c, "q").empty());
    c.keys[1].value.w = 0.998;
    EXPECT_EQ(validate(c, "q").size(), 1u);
}

TEST(Validate, TrackOnAMissingNode)
{
    Document doc = validDoc();
    doc.clips[0].edit().tracks[0].edit().node = 7;
    EXPECT_EQ(validate(doc), (std::vector<Problem>{{"clip \"walk\", track 0 (translation of node id 7)",
                                                    "targets node id 7, which is not in the scene"}}));
}

TEST(Validate, TrackWithTheWrongCurveCount)
{
    Document doc = validDoc();
    doc.clips[0].edit().tracks[0].edit().curves.pop_back();
    EXPECT_EQ(validate(doc), (std::vector<Problem>{{kTrack0, "has 2 curves; a translation track needs 3"}}));

    doc = validDoc();
    doc.clips[0].edit().tracks[1].edit().curves.emplace_back(Curve{});
    EXPECT_EQ(validate(doc), (std::vector<Problem>{{"clip \"walk\", track 1 (rotation of \"root\")",
                                                    "has 1 curves; a rotation track needs 0"}}));

    doc = validDoc();
    doc.clips[0].edit().tracks[3].edit().curves.clear();
    EXPECT_EQ(validate(doc), (std::vector<Problem>{{"clip \"walk\", track 3 (weights of \"arm\")",
                                                    "a weights track needs a curve per morph target"}}));

    doc = validDoc();
    doc.clips[0].edit().tracks[4].edit().curves.emplace_back(Curve{});
    EXPECT_EQ(validate(doc), (std::vector<Problem>{{"clip \"walk\", track 4 (.material.opacity of \"arm\")",
                                                    "has 2 curves; a property track needs 1"}}));
}

TEST(Validate, PropertyPathMustBeAThreeJsPath)
{
    for (const char* path : {"", ".", "material.opacity"}) {
        Document doc = validDoc();
        doc.clips[0].edit().tracks[4].edit().property = path;
        const auto problems = validate(doc);
        ASSERT_EQ(problems.size(), 1u) << path;
        EXPECT_EQ(problems[0].where, "clip \"walk\", track 4 (" + std::string(path) + " of \"arm\")");
        EXPECT_EQ(problems[0].what,
                  "property path \"" + std::string(path) + "\" is not a three.js path like \".material.opacity\"");
    }
}

TEST(Validate, QuaternionKeysOnlyOnQuaternionTracks)
{
    Document doc = validDoc();
    doc.clips[0].edit().tracks[0].edit().rotation.edit().keys = {qkey(0)};
    EXPECT_EQ(validate(doc),
              (std::vector<Problem>{{kTrack0, "has quaternion keys but is not a quaternion rotation track"}}));
}

TEST(Validate, CurveProblemsNameTheTrackCurveAndKey)
{
    Document doc = validDoc();
    doc.clips[0].edit().tracks[0].edit().curves[1] = curveOf({key(0, 0), key(1, 1), key(0.5, 2)});
    EXPECT_EQ(validate(doc),
              (std::vector<Problem>{{kTrack0 + ", curve y, key 2", "time not greater than the previous key"}}));

    doc = validDoc();
    doc.clips[0].edit().tracks[2].edit().curves[0] = curveOf({key(0, kNaN)});
    EXPECT_EQ(validate(doc), (std::vector<Problem>{{"clip \"walk\", track 2 (euler of \"root\"), curve x, key 0",
                                                    "value is not a finite number"}}));

    // Weights curves are named by number.
    doc = validDoc();
    doc.clips[0].edit().tracks[3].edit().curves[1] = curveOf({key(1, 0), key(1, 0)});
    EXPECT_EQ(validate(doc), (std::vector<Problem>{{"clip \"walk\", track 3 (weights of \"arm\"), curve 1, key 1",
                                                    "time not greater than the previous key"}}));

    // Quaternion keys are named by the track.
    doc = validDoc();
    doc.clips[0].edit().tracks[1].edit().rotation.edit().keys[1].value = Quat{0, 0, 0, 0};
    EXPECT_EQ(validate(doc), (std::vector<Problem>{{"clip \"walk\", track 1 (rotation of \"root\"), key 1",
                                                    "value is a zero quaternion"}}));
}

TEST(Validate, ClipRules)
{
    Document doc = validDoc();
    doc.clips[1].edit().name = "";
    EXPECT_EQ(validate(doc), (std::vector<Problem>{{"clip \"\"", "has no name"}}));

    for (double duration : {-1.0, kNaN, kInf}) {
        doc = validDoc();
        doc.clips[1].edit().duration = duration;
        EXPECT_EQ(validate(doc), (std::vector<Problem>{{"clip \"idle\"", "duration is not a finite number >= 0"}}))
            << duration;
    }
    doc = validDoc();
    doc.clips[1].edit().duration = 0;  // a zero duration is allowed
    EXPECT_TRUE(validate(doc).empty());

    for (double fps : {0.0, -24.0, kNaN}) {
        doc = validDoc();
        doc.clips[1].edit().fps = fps;
        EXPECT_EQ(validate(doc), (std::vector<Problem>{{"clip \"idle\"", "fps is not a positive number"}})) << fps;
    }
}

TEST(Validate, ClipNamesAreUnique)
{
    Document doc = validDoc();
    doc.clips[1].edit().name = "walk";
    const auto problems = validate(doc);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0], (Problem{"clip \"walk\"", "name is used twice"}));
}

TEST(Validate, SceneRules)
{
    Scene s = scene();
    s.nodes[1].id = 0;
    s.nodes[1].parent = kNoNode;
    EXPECT_EQ(validate(s), (std::vector<Problem>{{"node 1 (\"arm\")", "has id 0"}}));

    s = scene();
    s.nodes[1].id = 1;
    s.nodes[1].parent = kNoNode;
    EXPECT_EQ(validate(s), (std::vector<Problem>{{"node 1 (\"arm\")", "id 1 is used twice"}}));

    s = scene();
    s.nodes[1].parent = 5;
    EXPECT_EQ(validate(s), (std::vector<Problem>{{"node 1 (\"arm\")", "parent id 5 is not in the scene"}}));
}

TEST(Validate, ParentCycles)
{
    Scene s = scene();
    s.nodes[0].parent = 2;  // root -> arm -> root
    const auto problems = validate(s);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].what, "is its own ancestor");
    EXPECT_EQ(problems[0].where.rfind("node ", 0), 0u);

    s = scene();
    s.nodes[1].parent = 2;  // its own parent
    const auto self = validate(s);
    ASSERT_EQ(self.size(), 1u);
    EXPECT_EQ(self[0], (Problem{"node 1 (\"arm\")", "is its own ancestor"}));
}

// A 20,000-deep hierarchy (a long rope rig): no problems; closing it into a loop at the far
// end is found and named. (The check once walked every chain with linear look-ups.)
TEST(Validate, DeepHierarchiesAndALoopAtTheirEnd)
{
    Scene s;
    for (NodeId id = 1; id <= 20000; ++id) {
        Node n;
        n.id = id;
        n.name = "j" + std::to_string(id);
        n.parent = id == 1 ? kNoNode : id - 1;
        s.nodes.push_back(n);
    }
    EXPECT_TRUE(validate(s).empty());
    s.nodes[0].parent = 20000;  // j1's parent is the last joint: every node is in the loop
    const auto problems = validate(s);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0], (Problem{"node 0 (\"j1\")", "is its own ancestor"}));
}

TEST(Validate, DocumentCollectsSceneAndClipProblems)
{
    Document doc = validDoc();
    Scene s = *doc.scene;
    s.nodes[0].id = 0;  // also makes "arm"'s parent missing and the root tracks' node missing
    doc.scene = s;
    const auto problems = validate(doc);
    ASSERT_GE(problems.size(), 3u);
    EXPECT_EQ(problems[0], (Problem{"node 0 (\"root\")", "has id 0"}));
    EXPECT_EQ(problems[1], (Problem{"node 1 (\"arm\")", "parent id 1 is not in the scene"}));
    EXPECT_EQ(problems[2], (Problem{"clip \"walk\", track 1 (rotation of node id 1)",
                                    "targets node id 1, which is not in the scene"}));
}

// A rest pose with an infinity or a NaN in any of its parts: JSON cannot hold it, and the
// .kinema writer refuses the document by this problem (io/kinema_write.cpp).
TEST(Validate, ARestPoseThatIsNotFinite)
{
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    for (int part = 0; part < 4; ++part) {
        Scene s = scene();
        Node& arm = s.nodes[1];
        if (part == 0) arm.translation.z = inf;
        if (part == 1) arm.rotation.w = nan;
        if (part == 2) arm.scale.x = -inf;
        if (part == 3) arm.weights = {0.5, nan};
        EXPECT_EQ(validate(s), (std::vector<Problem>{{"node 1 (\"arm\")", "rest pose is not finite"}})) << part;
    }
    Scene huge = scene();
    huge.nodes[1].translation = {1e308, 1e308, 1e308};  // finite, though their sum is not
    EXPECT_TRUE(validate(huge).empty());
}

TEST(Validate, Describe)
{
    const Scene s = scene();
    EXPECT_EQ(describe(makeTrack(2, TrackKind::Scale), s), "scale of \"arm\"");
    EXPECT_EQ(describe(makeTrack(9, TrackKind::EulerRotation), s), "euler of node id 9");
    Track p = makeTrack(1, TrackKind::Property);
    p.property = ".visible";
    EXPECT_EQ(describe(p, s), ".visible of \"root\"");
}

}  // namespace
}  // namespace kinema
