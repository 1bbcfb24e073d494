// `kinema-cli import take.bvh` against three.js r187's BVHLoader + AnimationMixer on the
// same file. The files come from a generator here: a hierarchy whose joints use each of
// the six rotation orders (and position channels interleaved with rotations), End Sites,
// random angles with a wrap from 170 to -170 degrees. With Euler tracks Kinema shows
// three.js's pose at every frame time (between frames the two differ on purpose:
// docs/IMPORT.md); with --rotations quaternion at any time. Positions within 1e-5,
// rotations within 1e-3 degrees. diagnose finds the wrap.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <functional>
#include <fstream>
#include <random>
#include <sstream>

#include "run_json.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;

const char* const kOrders[] = {"XYZ", "YZX", "ZXY", "XZY", "YXZ", "ZYX"};

struct Joint {
    std::string name;
    int parent;
    std::vector<std::string> channels;
};

std::vector<std::string> rotations(const std::string& order)
{
    std::vector<std::string> out;
    for (char c : order) out.push_back(std::string(1, c) + "rotation");
    return out;
}

// Root with 6 channels in `rootOrder`, then a chain and a branch using every order, one
// joint with position channels between its rotations, one with two rotation channels, one
// that repeats an axis (Z X Z), End Sites on the leaves. Joint
// "wrap" turns about its first axis from 170 to -170 degrees between frames 10 and 11.
std::string generateBvh(unsigned seed, const std::string& rootOrder, std::size_t frames, double frameTime)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> angle(-179, 179), pos(-50, 50);
    std::vector<Joint> joints;
    std::vector<std::string> root = {"Xposition", "Yposition", "Zposition"};
    for (const auto& r : rotations(rootOrder)) root.push_back(r);
    joints.push_back({"Hips", -1, root});
    int parent = 0;
    for (int i = 0; i < 6; ++i) {
        joints.push_back({std::string("Joint") + kOrders[i], i == 3 ? 0 : parent, rotations(kOrders[i])});
        parent = static_cast<int>(joints.size() - 1);
    }
    auto mixed = rotations("ZXY");
    mixed.insert(mixed.begin() + 1, {"Xposition", "Yposition", "Zposition"});
    joints.push_back({"Mixed", 2, mixed});
    joints.push_back({"wrap", 7, rotations("YXZ")});
    joints.push_back({"TwoAxes", 4, {"Zrotation", "Xrotation"}});                 // Euler ZXY, Y held at 0
    joints.push_back({"Repeated", 5, {"Zrotation", "Xrotation", "Zrotation"}});    // no Euler order: a quaternion track
    std::ostringstream out;
    out.precision(9);
    out << "HIERARCHY\n";
    // Children of each joint, and write in pre-order with an explicit stack.
    std::vector<std::vector<int>> children(joints.size());
    for (std::size_t i = 1; i < joints.size(); ++i) children[static_cast<std::size_t>(joints[i].parent)].push_back(static_cast<int>(i));
    std::uniform_real_distribution<double> offset(-10, 10);
    std::function<void(int, int)> write = [&](int j, int depth) {
        const std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
        out << indent << (j == 0 ? "ROOT " : "JOINT ") << joints[static_cast<std::size_t>(j)].name << "\n" << indent << "{\n";
        out << indent << "  OFFSET " << offset(rng) << " " << offset(rng) << " " << offset(rng) << "\n";
        out << indent << "  CHANNELS " << joints[static_cast<std::size_t>(j)].channels.size();
        for (const auto& c : joints[static_cast<std::size_t>(j)].channels) out << " " << c;
        out << "\n";
        for (int c : children[static_cast<std::size_t>(j)]) write(c, depth + 1);
        if (children[static_cast<std::size_t>(j)].empty())
            out << indent << "  End Site\n" << indent << "  {\n" << indent << "    OFFSET 0 " << offset(rng) << " 0\n" << indent << "  }\n";
        out << indent << "}\n";
    };
    write(0, 0);
    out << "MOTION\nFrames: " << frames << "\nFrame Time: " << frameTime << "\n";
    std::vector<int> order(joints.size());
    // Channel values in the file's joint order (pre-order, as written).
    std::vector<int> pre;
    std::vector<int> stack{0};
    while (!stack.empty()) {
        const int j = stack.back();
        stack.pop_back();
        pre.push_back(j);
        for (auto it = children[static_cast<std::size_t>(j)].rbegin(); it != children[static_cast<std::size_t>(j)].rend(); ++it) stack.push_back(*it);
    }
    for (std::size_t f = 0; f < frames; ++f) {
        for (int j : pre)
            for (std::size_t c = 0; c < joints[static_cast<std::size_t>(j)].channels.size(); ++c) {
                const bool rot = joints[static_cast<std::size_t>(j)].channels[c].find("rotation") != std::string::npos;
                double v = rot ? angle(rng) : pos(rng);
                if (joints[static_cast<std::size_t>(j)].name == "wrap") v = c == 0 ? (f <= 10 ? 170 : -170) : 10.0 * static_cast<double>(c);
                out << v << (c + 1 < joints[static_cast<std::size_t>(j)].channels.size() || j != pre.back() ? " " : "");
            }
        out << "\n";
    }
    return out.str();
}

std::string temp(const std::string& name) { return ::testing::TempDir() + "/bvh-" + std::to_string(::getpid()) + "-" + name; }

std::string exact(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

constexpr std::size_t kFrames = 24;
constexpr double kFrameTime = 0.0333333;

class BvhPlaysAsThreeJs : public ::testing::TestWithParam<int> {};

TEST_P(BvhPlaysAsThreeJs, EulerAtFramesQuaternionAnywhere)
{
    const std::string order = kOrders[GetParam()];
    const std::string bvh = temp(order + ".bvh");
    std::ofstream(bvh) << generateBvh(static_cast<unsigned>(GetParam() + 1), order, kFrames, kFrameTime);
    std::string frameTimes, anyTimes;
    for (std::size_t f = 0; f < kFrames; ++f) {
        // The frame times as float32, where BVHLoader's Float32Array and Kinema put the keys.
        frameTimes += (f ? "," : "") + exact(static_cast<double>(static_cast<float>(static_cast<double>(f) * kFrameTime)));
        for (double s : {0.0, 0.25, 0.5, 0.9})
            if (f + 1 < kFrames || s == 0) anyTimes += (anyTimes.empty() ? "" : ",") + exact((static_cast<double>(f) + s) * kFrameTime);
    }
    anyTimes += "," + exact(kFrames * kFrameTime + 0.5);
    for (const std::string rotations : {"euler", "quaternion"}) {
        const std::string doc = temp(order + "-" + rotations + ".kinema");
        runJson(kinemaCli("import " + shellQuote(bvh) + " -o " + shellQuote(doc) + " --rotations " + rotations + " --json"));
        const std::string& times = rotations == "euler" ? frameTimes : anyTimes;
        const json kinema = runJson(kinemaCli("sample " + shellQuote(doc) + " --times " + times + " --json"));
        json three = runJson(nodeScript("sample_bvh.mjs", shellQuote(bvh) + " --times " + times));
        three["clips"][0]["name"] = kinema["clips"][0]["name"];  // BVHLoader calls every clip "animation"
        // Kinema lists the nodes its tracks animate; BVHLoader gives every joint a position
        // track (OFFSET when it has no position channels), which is Kinema's rest pose.
        const SampleDiff diff = compareSamples(kinema, three, {1e-5, 1e-3});
        for (const auto& f : diff.failures) ADD_FAILURE() << order << " " << rotations << ": " << f;
        EXPECT_GT(diff.compared, 100u);
        std::printf("root %s, %s: %zu samples, largest difference %.3g units, %.3g degrees\n", order.c_str(), rotations.c_str(), diff.compared,
                    diff.units, diff.degrees);
    }
}

// Files from Debian's Blender 3.4 BVH exporter (tests/data/bvh/README.md), the same two ways.
TEST(BvhRealFiles, BlenderExportsPlayAsThreeJs)
{
    for (const std::string name : {"native", "zxy", "xyz", "yzx"}) {
        const std::string bvh = std::string(KINEMA_SOURCE_DIR) + "/tests/data/bvh/blender_" + name + ".bvh";
        std::string frameTimes, anyTimes;
        for (int f = 0; f < 30; ++f) {
            frameTimes += (f ? "," : "") + exact(static_cast<double>(static_cast<float>(f / 30.0)));
            for (double s : {0.0, 0.3, 0.5})
                if (f < 29 || s == 0) anyTimes += (anyTimes.empty() ? "" : ",") + exact((f + s) / 30.0);
        }
        for (const std::string rotations : {"euler", "quaternion"}) {
            const std::string doc = temp("blender-" + name + "-" + rotations + ".kinema");
            runJson(kinemaCli("import " + shellQuote(bvh) + " -o " + shellQuote(doc) + " --rotations " + rotations + " --json"));
            const std::string& times = rotations == "euler" ? frameTimes : anyTimes;
            const json kinema = runJson(kinemaCli("sample " + shellQuote(doc) + " --times " + times + " --json"));
            json three = runJson(nodeScript("sample_bvh.mjs", shellQuote(bvh) + " --times " + times));
            three["clips"][0]["name"] = kinema["clips"][0]["name"];
            const SampleDiff diff = compareSamples(kinema, three, {1e-5, 1e-3});
            for (const auto& f : diff.failures) ADD_FAILURE() << name << " " << rotations << ": " << f;
            EXPECT_GT(diff.compared, 100u);
            std::printf("blender_%s, %s: %zu samples, largest difference %.3g units, %.3g degrees\n", name.c_str(), rotations.c_str(), diff.compared,
                        diff.units, diff.degrees);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(RootOrders, BvhPlaysAsThreeJs, ::testing::Range(0, 6), [](const auto& p) { return std::string(kOrders[p.param]); });

// The wrap from 170 to -170 degrees between frames 10 and 11 is what diagnose reports.
TEST(BvhDiagnose, FindsTheWrap)
{
    const std::string bvh = temp("wrap.bvh");
    std::ofstream(bvh) << generateBvh(7, "ZXY", kFrames, kFrameTime);
    const std::string doc = temp("wrap.kinema");
    runJson(kinemaCli("import " + shellQuote(bvh) + " -o " + shellQuote(doc) + " --json"));
    const json info = runJson(kinemaCli("info " + shellQuote(doc) + " --json"));
    int wrap = -1;
    for (const auto& n : info["nodes"])
        if (n["name"] == "wrap") wrap = n["index"].get<int>();
    ASSERT_GE(wrap, 0);
    const json found = runJson(kinemaCli("diagnose " + shellQuote(doc) + " --json"));
    bool seen = false;
    for (const auto& f : found["findings"])
        if (f["kind"] == "rotation-gap" && f["node"] == wrap) {
            seen = true;
            EXPECT_EQ(f["keys"], json::array({11})) << f.dump();  // the key after the jump
        }
    EXPECT_TRUE(seen) << found.dump(1);
}

}  // namespace
}  // namespace kinema::conformance
