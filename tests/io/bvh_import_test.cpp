// BVH import: the scene and keys by hand, Euler and quaternion tracks at a wrap, and bad
// input refused with the line. (Playback against three.js: tests/conformance/bvh_import_test.)
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "io/bvh_import.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "model/evaluate.h"

namespace kinema {
namespace {

const char* kSmall = R"(HIERARCHY
ROOT Hips
{
  OFFSET 1 2 3
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Arm
  {
    OFFSET 0 10 0
    CHANNELS 3 Yrotation Xrotation Zrotation
    End Site
    {
      OFFSET 0 5 0
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.5
10 20 30 170 0 0 0 0 0
11 21 31 -170 0 0 90 0 0
12 22 32 -160 0 0 0 0 45
)";

TEST(BvhImport, SceneAndKeysByHand)
{
    BvhImportOptions o;
    o.scale = 0.01;
    const auto r = importBvhText(kSmall, "take.bvh", o);
    const Scene& s = *r.doc.scene;
    ASSERT_EQ(s.nodes.size(), 3u);
    EXPECT_EQ(s.nodes[0].name, "Hips");
    EXPECT_EQ(s.nodes[2].name, "Arm_end");
    EXPECT_EQ(s.nodes[2].parent, s.nodes[1].id);
    EXPECT_NEAR(s.nodes[1].translation.y, 0.1, 1e-15);  // OFFSET 10 * 0.01
    ASSERT_EQ(r.doc.clips.size(), 1u);
    const Clip& clip = *r.doc.clips[0];
    EXPECT_EQ(clip.name, "take");
    EXPECT_DOUBLE_EQ(clip.duration, 1.0);
    ASSERT_EQ(clip.tracks.size(), 3u);
    EXPECT_EQ(clip.tracks[0]->kind, TrackKind::Translation);
    EXPECT_NEAR(evaluate(*clip.tracks[0]->curves[0], 0.5), (1 + 11) * 0.01, 1e-15);  // (OFFSET + channel) * scale
    EXPECT_EQ(clip.tracks[1]->kind, TrackKind::EulerRotation);
    EXPECT_EQ(clip.tracks[1]->order, EulerOrder::ZXY);
    EXPECT_EQ(clip.tracks[2]->order, EulerOrder::YXZ);
    EXPECT_NEAR(evaluate(*clip.tracks[2]->curves[1], 0.5), std::numbers::pi / 2, 1e-15);  // X: 90 degrees
}

// At the wrap 170 -> -170 about Z, half-way between the frames: the Euler track passes 0
// (the long way, 170 degrees back); the quaternion track 180 (the short way, 10 on).
TEST(BvhImport, EulerAndQuaternionAtAWrap)
{
    const auto euler = importBvhText(kSmall, "take.bvh");
    BvhImportOptions q;
    q.rotations = BvhRotations::Quaternion;
    const auto quat = importBvhText(kSmall, "take.bvh", q);
    const Quat e = rotationAt(*euler.doc.clips[0]->tracks[1], 0.25, {});
    const Quat s = rotationAt(*quat.doc.clips[0]->tracks[1], 0.25, {});
    EXPECT_NEAR(std::abs(e.w), 1.0, 1e-12);             // angle 0: identity
    EXPECT_NEAR(std::abs(s.z), 1.0, 1e-12);             // 180 degrees about Z
    EXPECT_EQ(quat.doc.clips[0]->tracks[1]->kind, TrackKind::QuatRotation);
}

std::string refusal(const std::string& text)
{
    try {
        importBvhText(text, "bad.bvh");
    } catch (const ImportError& e) {
        return e.what();
    }
    return "(imported)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    text.replace(text.find(from), from.size(), to);
    return text;
}

TEST(BvhImportBadInput, NamesTheLine)
{
    const std::string s = kSmall;
    EXPECT_EQ(refusal(replaced(s, "12 22 32 -160 0 0 0 0 45\n", "")), "bad.bvh: line 20: MOTION ends after 2 frames; Frames: says 3");
    EXPECT_EQ(refusal(replaced(s, "11 21 31 -170 0 0 90 0 0", "11 21 31 -170 0 0 90 0")),
              "bad.bvh: line 20: frame 1 has 8 numbers; the hierarchy has 9 channels");
    EXPECT_EQ(refusal(replaced(s, "Yrotation Xrotation", "Yrotation Wrotation")),
              "bad.bvh: line 9: unknown channel \"Wrotation\" (BVH has Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation)");
    EXPECT_EQ(refusal(replaced(s, "11 21 31", "11 2x1 31")), "bad.bvh: line 20: frame 1: \"2x1\" is not a number");
    EXPECT_EQ(refusal(replaced(s, "CHANNELS 3", "CHANNELS 4")), "bad.bvh: line 9: CHANNELS says 4 channels and names 3");
    EXPECT_EQ(refusal(s.substr(0, s.find("MOTION"))), "bad.bvh: line 16: the file ends before MOTION");
    EXPECT_EQ(refusal(replaced(s, "Frame Time: 0.5", "Frame Time: 0")), "bad.bvh: line 18: Frame Time must be more than 0");
    EXPECT_EQ(refusal(s.substr(0, s.find("  JOINT Arm"))), "bad.bvh: line 6: the file ends where \"}\" should be");
}

// "Frames: 1000000000" with three frames present: refused at once, nothing allocated for
// the claim.
TEST(BvhImportBadInput, ClaimedFramesAreNotAllocated)
{
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(refusal(replaced(kSmall, "Frames: 3", "Frames: 1000000000")), "bad.bvh: line 21: MOTION ends after 3 frames; Frames: says 1000000000");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
    // A claim past long long's range is quoted as written (fuzz_bvh: its cast to long long for
    // this message was undefined; fuzz/regressions/bvh/huge-frames-claim.bvh).
    const std::string huge(126, '2');
    EXPECT_EQ(refusal(replaced(kSmall, "Frames: 3", "Frames: " + huge)), "bad.bvh: line 21: MOTION ends after 3 frames; Frames: says " + huge);
}

// --fps resampling a huge Frame Time: refused with the count before anything is allocated
// (1e30 s at 24 fps is 2.4e31 keys; the cast of that to size_t was undefined and the
// allocation impossible). Resampling up to a million keys a channel still works.
TEST(BvhImportBadInput, ResamplingAHugeDurationIsRefused)
{
    const std::string text = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\n"
                             "MOTION\nFrames: 2\nFrame Time: 1e30\n0 0 0\n1 2 3\n";
    BvhImportOptions options;
    options.fps = 24;
    const auto start = std::chrono::steady_clock::now();
    try {
        importBvhText(text, "huge.bvh", options);
        FAIL() << "resampled 1e30 s";
    } catch (const ImportError& e) {
        EXPECT_STREQ(e.what(), "huge.bvh: --fps 24 over the file's 1e+30 s would make 2.4e+31 keys a channel, more than the "
                               "1000000 Kinema makes; lower --fps or check the Frame Time");
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
    // 2 frames 10 s apart at 24 fps: keys at k / 24 for k = 0..240, 241 by hand.
    const std::string fine = replaced(text, "Frame Time: 1e30", "Frame Time: 10");
    const auto r = importBvhText(fine, "fine.bvh", options);
    EXPECT_EQ(r.doc.clips.at(0)->tracks.at(0)->curves.at(0)->keys.size(), 241u);
}

// Key times are float32 (BVHLoader's Float32Array): a Frame Time whose frames no float32
// time can hold is refused with the frame it fails at. fuzz_bvh found "Frame Time: 1e130":
// frame 1 at float32(1e130) = infinity, which the .kinema writer could only write as null
// (fuzz/regressions/bvh/frame-time-past-float32.bvh). 1e-50 rounds every frame to 0.
TEST(BvhImportBadInput, AFrameTimeFloat32CannotHoldIsRefused)
{
    const std::string text = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\n"
                             "MOTION\nFrames: 2\nFrame Time: 1e130\n0 0 0\n1 2 3\n";
    EXPECT_EQ(refusal(text), "bad.bvh: Frame Time 1e+130 puts frame 1 at 1e+130 s, past the longest key time (float32, 3.40282e+38 s)");
    EXPECT_EQ(refusal(replaced(text, "Frame Time: 1e130", "Frame Time: 1e-50")),
              "bad.bvh: Frame Time 1e-50 is too small: frames 0 and 1 fall on the same key time (float32)");
    // The largest float32 is 3.40282347e38: a last frame at 3e38 s is still a time.
    const auto r = importBvhText(replaced(text, "Frame Time: 1e130", "Frame Time: 3e38"), "far.bvh");
    EXPECT_EQ(r.doc.clips.at(0)->duration, static_cast<double>(3e38f));
}

// A joint name with a byte that is not UTF-8 (fuzz_bvh found it: the document could not be
// saved, nlohmann::json threw "incomplete UTF-8 string" out of the fuzzer): read as three.js
// reads it, the byte as U+FFFD, with a warning; the document saves and loads.
TEST(BvhImportBadInput, ANameThatIsNotUtf8IsReadAsThreeJsReadsIt)
{
    const std::string text = replaced(kSmall, "JOINT Arm", "JOINT Arm\xE5");
    const auto r = importBvhText(text, "latin1.bvh");
    bool found = false;
    for (const Node& n : r.doc.scene->nodes) found |= n.name == "Arm\xEF\xBF\xBD";
    EXPECT_TRUE(found);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("latin1.bvh: line "), std::string::npos) << r.warnings[0];
    EXPECT_NE(r.warnings[0].find("is not UTF-8 text"), std::string::npos) << r.warnings[0];
    EXPECT_EQ(parseKinema(toKinemaJson(r.doc), "saved.kinema"), parseKinema(toKinemaJson(r.doc), "again.kinema"));
    // A refusal quoting such a word is UTF-8 too (it goes into JSON reports).
    try {
        importBvhText(replaced(kSmall, "Yrotation Xrotation", "Yrotation W\xE5rotation"), "bad.bvh");
        FAIL() << "read an unknown channel";
    } catch (const ImportError& e) {
        EXPECT_NE(std::string(e.what()).find("\"W\xEF\xBF\xBDrotation\""), std::string::npos) << e.what();
    }
}

// 20,000 nested joints: read with an explicit stack (no recursion), one node each.
TEST(BvhImportBadInput, DeepHierarchyIsIterative)
{
    const int depth = 20000;
    std::string text = "HIERARCHY\nROOT j\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n";
    for (int i = 0; i < depth; ++i) text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 0\n";
    for (int i = 0; i <= depth; ++i) text += "}\n";
    text += "MOTION\nFrames: 1\nFrame Time: 0.1\n5\n";
    const auto r = importBvhText(text, "deep.bvh");
    EXPECT_EQ(r.doc.scene->nodes.size(), static_cast<std::size_t>(depth + 1));
}

}  // namespace
}  // namespace kinema

namespace kinema {
namespace {

// Every prefix of a good file, and every one-byte corruption of it, either imports or is
// refused with ImportError: never a crash, a hang or another exception.
TEST(BvhImportBadInput, EveryPrefixAndCorruption)
{
    const std::string good = kSmall;
    std::size_t refused = 0;
    for (std::size_t n = 0; n < good.size(); ++n) {
        try {
            importBvhText(good.substr(0, n), "cut.bvh");
        } catch (const ImportError&) {
            ++refused;
        }
        for (char c : {'x', '{', '}', '\n', '-', '9'}) {
            std::string bad = good;
            bad[n] = c;
            try {
                importBvhText(bad, "bad.bvh");
            } catch (const ImportError&) {
            }
        }
    }
    EXPECT_GT(refused, good.size() / 2);
}

}  // namespace
}  // namespace kinema
