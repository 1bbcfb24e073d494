// Every input the fuzzers (fuzz/, docs/FUZZING.md) found to crash, leak, hang or trip a
// sanitizer is kept in fuzz/regressions/<target>/ and run here through the same steps as
// its fuzzer, in this AddressSanitizer + UBSan executable: each must be refused with a
// message naming the file, or open, and never crash.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "io/bvh_import.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "io/three_json_import.h"
#include "model/diagnose.h"

namespace kinema {
namespace {

namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(KINEMA_SOURCE_DIR) / "fuzz" / "regressions";

std::vector<fs::path> inputs(const std::string& target)
{
    std::vector<fs::path> out;
    if (fs::exists(kRegressions / target))
        for (const auto& e : fs::directory_iterator(kRegressions / target))
            if (e.is_regular_file() && e.path().filename().string()[0] != '.') out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

std::string slurp(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

double seconds(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// fuzz/fuzz_gltf.cpp's steps, on a copy named as its fuzzer named it.
void gltfSteps(const fs::path& input, const char* extension)
{
    const std::string path = ::testing::TempDir() + "/fuzz-regression-" + std::to_string(::getpid()) + extension;
    fs::copy_file(input, path, fs::copy_options::overwrite_existing);
    const auto t0 = std::chrono::steady_clock::now();
    try {
        GltfImport imported = importGltf(path);
        (void)diagnose(imported.doc);
        (void)parseKinema(toKinemaJson(imported.doc), "round-trip.kinema");
    } catch (const ImportError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << "the message does not name the file: " << e.what();
    }
    EXPECT_LT(seconds(t0), 5.0) << input;  // the fuzzers time out at 10 s
}

TEST(FuzzRegressions, GltfInputs)
{
    for (const fs::path& p : inputs("gltf")) {
        SCOPED_TRACE(p.string());
        gltfSteps(p, ".gltf");
    }
}

TEST(FuzzRegressions, GlbInputs)
{
    for (const fs::path& p : inputs("glb")) {
        SCOPED_TRACE(p.string());
        gltfSteps(p, ".glb");
    }
}

TEST(FuzzRegressions, KinemaInputs)
{
    for (const fs::path& p : inputs("kinema")) {
        SCOPED_TRACE(p.string());
        const auto t0 = std::chrono::steady_clock::now();
        try {
            const Document doc = parseKinema(slurp(p), "fuzz.kinema");
            (void)diagnose(doc);
            const std::string saved = toKinemaJson(doc);
            EXPECT_EQ(toKinemaJson(parseKinema(saved, "saved.kinema")), saved) << "a save does not load back as itself";
        } catch (const LoadError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("fuzz.kinema: ", 0), 0u) << e.what();
        }
        EXPECT_LT(seconds(t0), 5.0);
    }
}

// fuzz/fuzz_bvh.cpp's steps, with the options its input length picks.
TEST(FuzzRegressions, BvhInputs)
{
    for (const fs::path& p : inputs("bvh")) {
        SCOPED_TRACE(p.string());
        const std::string text = slurp(p);
        BvhImportOptions options;
        if (text.size() & 1) options.rotations = BvhRotations::Quaternion;
        if (text.size() & 2) options.fps = 24;
        if (text.size() & 4) options.scale = 0.01;
        const auto t0 = std::chrono::steady_clock::now();
        try {
            const BvhImport imported = importBvhText(text, "fuzz.bvh", options);
            (void)diagnose(imported.doc);
            (void)parseKinema(toKinemaJson(imported.doc), "round-trip.kinema");
        } catch (const ImportError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("fuzz.bvh: ", 0), 0u) << e.what();
        }
        EXPECT_LT(seconds(t0), 5.0);
    }
}

// fuzz/fuzz_three_json.cpp's steps.
TEST(FuzzRegressions, ThreeJsonInputs)
{
    for (const fs::path& p : inputs("three_json")) {
        SCOPED_TRACE(p.string());
        const auto t0 = std::chrono::steady_clock::now();
        try {
            const ThreeJsonImport imported = importThreeJsonText(slurp(p), "fuzz.json");
            (void)diagnose(imported.doc);
            (void)parseKinema(toKinemaJson(imported.doc), "round-trip.kinema");
        } catch (const ImportError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("fuzz.json: ", 0), 0u) << e.what();
        }
        EXPECT_LT(seconds(t0), 5.0);
    }
}

}  // namespace
}  // namespace kinema
