// The core promise on real files: Kinema's evaluation of a glTF file equals three.js's
// playback of it, and every export, in every mode, plays in three.js as Kinema shows the
// source (exactly, or within the deviation the export reports), passes the Khronos
// validator, and imports back to the same curves.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "run_json.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

const std::string kAssets = std::string(KINEMA_SHARED_DIR) + "/assets/";

// Every animated file in shared/assets (see its README).
const char* const kAnimatedFiles[] = {
    "khronos-samples/BoxAnimated.glb",
    "khronos-samples/AnimatedMorphCube.glb",
    "khronos-samples/AnimatedTriangle.gltf",
    "khronos-samples/rigged_figure.glb",
    "gltf-tutorials/AnimatedTriangle_tutorial006.gltf",
    "gltf-tutorials/SimpleMorph_tutorial017.gltf",
    "gltf-tutorials/SimpleSkin_tutorial019.gltf",
    "assimp/animation_interpolation_cubic.gltf",
    "assimp/animation_interpolation_linear.gltf",
    "assimp/animation_interpolation_step.gltf",
    "blender-io-roundtrip/01_cs_morph/01_cs_morph.gltf",
    "blender-io-roundtrip/01_cs_rotate/01_cs_rotate.gltf",
    "blender-io-roundtrip/01_cs_scale/01_cs_scale.gltf",
    "blender-io-roundtrip/01_cs_translate/01_cs_translate.gltf",
    "blender-io-roundtrip/03_all_animations/03_all_animations.gltf",
    "blender-io-roundtrip/03_animated_cube/03_animated_cube.gltf",
    "blender-io-roundtrip/03_skinned_cylinder/03_skinned_cylinder.gltf",
    "blender-io-roundtrip/06_parent-inverse-anim/06_parent-inverse-anim.gltf",
    "blender-io-roundtrip/07_nla-anim/07_nla-anim.gltf",
    "blender-io-scenes/00_looping_animation__default.glb",
    "blender-io-scenes/00_looping_animation__nosampling.glb",
    "blender-io-scenes/01_cs_rotate__default.glb",
    "blender-io-scenes/01_cs_rotate__nosampling.glb",
    "blender-io-scenes/12_anim_range_not_sampled__default.glb",
    "blender-io-scenes/12_anim_range_not_sampled__nosampling.glb",
    "blender-io-scenes/30_baking_animation__default.glb",
    "blender-io-scenes/30_baking_animation__nosampling.glb",
    "blender-io-scenes/31_interpolation_sampled__default.glb",
    "blender-io-scenes/31_interpolation_sampled__nosampling.glb",
};

// Times to compare at: evenly spread over each clip, and every one exactly at a key is
// covered too because 0 and the duration are keys of most files.
std::string timesOf(const std::string& file)
{
    const nlohmann::json info = runJson(kinemaCli("info " + shellQuote(file) + " --json"));
    double longest = 0;
    for (const auto& c : info["clips"]) longest = std::max(longest, c["duration"].get<double>());
    std::string times;
    const int n = 241;
    for (int i = 0; i < n; ++i) times += (i ? "," : "") + std::to_string(longest * i / (n - 1));
    return times + "," + std::to_string(longest + 0.5) + ",-0.25";
}

std::string report(const SampleDiff& d)
{
    std::string s = "max " + std::to_string(d.units) + " units, " + std::to_string(d.degrees) + " deg over " + std::to_string(d.compared) + " values";
    for (const auto& f : d.failures) s += "\n  " + f;
    return s;
}

class GltfPlayback : public ::testing::TestWithParam<const char*> {};

TEST_P(GltfPlayback, KinemaSamplesTheFileAsThreeJsPlaysIt)
{
    const std::string file = kAssets + GetParam();
    const std::string times = timesOf(file);
    const auto kinema = runJson(kinemaCli("sample " + shellQuote(file) + " --times " + times + " --json"));
    const auto three = runJson(nodeScript("sample_gltf.mjs", shellQuote(file) + " --times " + times));
    const SampleDiff d = compareSamples(kinema, three, {});
    EXPECT_GT(d.compared, 0u);
    EXPECT_TRUE(d.failures.empty()) << report(d);
}

TEST_P(GltfPlayback, EveryExportPlaysAsTheSourceAndValidates)
{
    const std::string file = kAssets + GetParam();
    const std::string times = timesOf(file);
    const auto source = runJson(kinemaCli("sample " + shellQuote(file) + " --times " + times + " --json"));
    for (const char* mode : {"cubic", "linear", "step"}) {
        SCOPED_TRACE(mode);
        const std::string out = ::testing::TempDir() + "/export-" + std::to_string(::getpid()) + "-" + mode + ".glb";
        const auto exportReport = runJson(kinemaCli("export " + shellQuote(file) + " -o " + shellQuote(out) + " --mode " + mode + " --json"));
        const auto three = runJson(nodeScript("sample_gltf.mjs", shellQuote(out) + " --times " + times));
        // The report's deviation comes from its own dense sampling; these times differ, so
        // allow 1% over it.
        SampleTolerance tol;
        tol.units += 1.01 * exportReport["maxDeviation"].get<double>();
        tol.degrees += 1.01 * exportReport["maxDeviationDegrees"].get<double>();
        const SampleDiff d = compareSamples(source, three, tol);
        EXPECT_GT(d.compared, 0u);
        EXPECT_TRUE(d.failures.empty()) << "three.js playing the " << mode << " export vs Kinema's source, within the reported deviation ("
                                        << tol.units << " units, " << tol.degrees << " deg): " << report(d);

        const auto validation = runJson(nodeScript("validate.mjs", shellQuote(out)));
        EXPECT_EQ(validation["numErrors"], 0) << validation.dump(1);
        for (const auto& m : validation["messages"])
            if (m["severity"].get<int>() <= 1) {
                EXPECT_NE(m["pointer"].get<std::string>().rfind("/animations", 0), 0u) << "an animation warning: " << m.dump();
            }

        if (std::string(mode) == "cubic") {
            // Cubic is exact: only a step among cubic segments may deviate (CUBICSPLINE keys
            // are never negated), and the report must say so.
            for (const auto& t : exportReport["tracks"]) {
                bool explained = false;
                for (const auto& n : t["notes"]) {
                    const std::string note = n.get<std::string>();
                    explained |= note.find("ramps") != std::string::npos;
                }
                if (!t["skipped"].get<bool>() && !explained) {
                    EXPECT_LE(t["deviation"].get<double>(), t["unit"] == "deg" ? 1e-4 : 1e-6) << t.dump();
                }
            }
            // Import, export, import again: the same curves within 1e-6, wherever the export
            // reported no change of motion.
            const auto again = runJson(kinemaCli("sample " + shellQuote(out) + " --times " + times + " --json"));
            SampleTolerance exact{1e-6 + exportReport["maxDeviation"].get<double>(), 1e-4 + exportReport["maxDeviationDegrees"].get<double>()};
            const SampleDiff r = compareSamples(source, again, exact);
            EXPECT_TRUE(r.failures.empty()) << "Kinema's evaluation of its own cubic export: " << report(r);
        }
    }
}

// Node indices an export's report says it renamed ("node 3: ... written as ...").
std::set<std::string> renamedNodes(const nlohmann::json& exportReport)
{
    std::set<std::string> out;
    for (const auto& w : exportReport["warnings"]) {
        const std::string text = w.get<std::string>();
        if (text.rfind("node ", 0) == 0 && text.find(" written as ") != std::string::npos)
            out.insert(text.substr(5, text.find(':') - 5));
    }
    return out;
}

// Everything but animation, as three.js loads it, with the names of renamed nodes left out.
nlohmann::json contentOf(const std::string& file, const std::set<std::string>& renamed)
{
    nlohmann::json digest = runJson(nodeScript("content_digest.mjs", shellQuote(file)));
    for (const auto& index : renamed) {
        digest["nodes"][index].erase("name");
        digest["nodes"][index]["userData"].erase("name");
    }
    return digest;
}

std::string firstDifferences(const nlohmann::json& a, const nlohmann::json& b)
{
    std::string out;
    const auto patch = nlohmann::json::diff(a, b);
    for (std::size_t i = 0; i < patch.size() && i < 8; ++i) out += "\n  " + patch[i].dump();
    return out;
}

// Meshes, materials, textures, images, skins, cameras, lights, extras and the node tree
// survive an export unchanged, whether exported from the file or from the .kinema
// document it was imported into; only the animations are new (and names three.js would
// mix up, which the report lists).
TEST_P(GltfPlayback, EverythingButAnimationSurvivesExport)
{
    const std::string file = kAssets + GetParam();
    const std::string base = ::testing::TempDir() + "/content-" + std::to_string(::getpid());
    const std::string doc = base + ".kinema";
    runJson(kinemaCli("import " + shellQuote(file) + " -o " + shellQuote(doc) + " --json"));
    for (const auto& [from, out] : {std::pair{file, base + ".glb"}, std::pair{doc, base + ".gltf"}}) {
        SCOPED_TRACE(from + " -> " + out);
        const auto exportReport = runJson(kinemaCli("export " + shellQuote(from) + " -o " + shellQuote(out) + " --json"));
        const auto renamed = renamedNodes(exportReport);
        const nlohmann::json source = contentOf(file, renamed), exported = contentOf(out, renamed);
        ASSERT_GT(source["nodes"].size(), 0u);
        EXPECT_TRUE(source == exported) << "differences (JSON patch from the source to the export):" << firstDifferences(source, exported);
    }
}

INSTANTIATE_TEST_SUITE_P(SharedAssets, GltfPlayback, ::testing::ValuesIn(kAnimatedFiles), [](const auto& param) {
    std::string name = param.param;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
});

}  // namespace
}  // namespace kinema::conformance
