// `kinema-cli export --subdivide / --subdivide-all` (docs/EXPORT.md, "Subdivided export"):
// the Khronos validator reports no error; three.js's GLTFLoader loads meshes whose
// triangle and distinct-point counts follow Loop's split rule from the cage three.js loads
// from the unrefined export (F' = 4F, V' = V + E, counted in mesh_counts.mjs, not by
// OpenSubdiv); skins, weights summing to 1 and morph targets survive; and three.js samples
// the animation of the refined export equal to the unrefined one's within 1e-6.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "run_command.h"
#include "sample_compare.h"

namespace kinema::conformance {
namespace {

using nlohmann::json;

const std::string kAssets = KINEMA_SHARED_DIR "/assets/";

std::string temp(const std::string& name) { return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "-subdiv-" + name; }

json runJson(const std::string& command)
{
    const CommandResult r = runCommand(command);
    EXPECT_EQ(r.status, 0) << command << "\n" << r.err;
    return r.status == 0 ? json::parse(r.out) : json::object();
}

CommandResult exportWith(const std::string& in, const std::string& out, const std::string& options)
{
    const CommandResult r = runCommand(kinemaCli("export " + shellQuote(in) + " -o " + shellQuote(out) + " " + options));
    EXPECT_EQ(r.status, 0) << r.err;
    return r;
}

void expectValid(const std::string& file)
{
    const json v = runJson(nodeScript("validate.mjs", shellQuote(file)));
    EXPECT_EQ(v.value("numErrors", -1), 0) << file << ": " << v.dump(1);
}

json samples(const std::string& file) { return runJson(nodeScript("sample_gltf.mjs", shellQuote(file) + " --n 25")); }

void expectSamePlayback(const json& a, const std::string& refined)
{
    const json b = runJson(nodeScript("sample_gltf.mjs", shellQuote(refined) + " --n 25"));
    const SampleDiff d = compareSamples(a, b, {1e-6, 1e-6});
    EXPECT_GT(d.compared, 0u);
    for (const auto& f : d.failures) ADD_FAILURE() << f;
}

TEST(SubdivideExport, RiggedFigureLoopLevelsFollowTheSplitRule)
{
    const std::string cage = temp("rig0.glb");
    exportWith(kAssets + "khronos-samples/rigged_figure.glb", cage, "");
    const json c = runJson(nodeScript("mesh_counts.mjs", shellQuote(cage)))["meshes"][0];
    const json cageSamples = samples(cage);
    long v = c["points"], e = c["edges"], f = c["triangles"];
    for (int level = 1; level <= 2; ++level) {
        const long v2 = v + e, e2 = 2 * e + 3 * f, f2 = 4 * f;
        v = v2, e = e2, f = f2;
        const std::string out = temp("rig" + std::to_string(level) + ".glb");
        exportWith(kAssets + "khronos-samples/rigged_figure.glb", out, "--subdivide-all " + std::to_string(level));
        expectValid(out);
        const json r = runJson(nodeScript("mesh_counts.mjs", shellQuote(out)))["meshes"][0];
        EXPECT_EQ(r["triangles"].get<long>(), f) << level;
        EXPECT_EQ(r["points"].get<long>(), v) << level;
        EXPECT_EQ(r["edges"].get<long>(), e) << level;
        EXPECT_TRUE(r["skinned"].get<bool>());
        EXPECT_NEAR(r["weightSums"][0].get<double>(), 1.0, 1e-6);
        EXPECT_NEAR(r["weightSums"][1].get<double>(), 1.0, 1e-6);
        if (level == 2) expectSamePlayback(cageSamples, out);  // one level is enough: each node run costs ~1 s
    }
}

TEST(SubdivideExport, MorphTargetsSurviveAndPlay)
{
    const std::string cage = temp("morph0.glb"), out = temp("morph1.glb");
    exportWith(kAssets + "khronos-samples/AnimatedMorphCube.glb", cage, "");
    exportWith(kAssets + "khronos-samples/AnimatedMorphCube.glb", out, "--subdivide-all 1");
    expectValid(out);
    const json c = runJson(nodeScript("mesh_counts.mjs", shellQuote(cage)))["meshes"][0];
    const json r = runJson(nodeScript("mesh_counts.mjs", shellQuote(out)))["meshes"][0];
    EXPECT_EQ(r["triangles"].get<long>(), 4 * c["triangles"].get<long>());
    EXPECT_EQ(r["points"].get<long>(), c["points"].get<long>() + c["edges"].get<long>());
    EXPECT_EQ(r["morphTargets"], c["morphTargets"]);
    EXPECT_EQ(r["morphTargets"].get<int>(), 2);
    expectSamePlayback(samples(cage), out);
}

TEST(SubdivideExport, OnlyMarkedCagesAndCatmullClarkFromTheMark)
{
    // Blender's skinned cylinder, marked as a Catmull-Clark cage in a copy beside its .bin.
    const std::string dir = temp("cyl");
    std::system(("mkdir -p " + shellQuote(dir)).c_str());
    const std::string src = kAssets + "blender-io-roundtrip/03_skinned_cylinder/03_skinned_cylinder";
    std::ifstream in(src + ".gltf");
    json j = json::parse(in);
    std::system(("cp " + shellQuote(src + ".bin") + " " + shellQuote(dir) + "/").c_str());
    const std::string unmarked = dir + "/unmarked.gltf";
    std::ofstream(unmarked) << j.dump();
    j["meshes"][0]["extras"] = {{"kinema", {{"subdivision", {{"level", 2}, {"scheme", "catmark"}}}}}};
    const std::string marked = dir + "/marked.gltf";
    std::ofstream(marked) << j.dump();

    const std::string cage = temp("cyl0.glb"), plain = temp("cylplain.glb"), out = temp("cyl1.glb");
    exportWith(marked, cage, "");
    const CommandResult none = exportWith(unmarked, plain, "--subdivide 1");
    EXPECT_NE(none.out.find("no mesh is marked as a subdivision cage"), std::string::npos) << none.out;
    exportWith(marked, out, "--subdivide 1");
    expectValid(out);
    const json c = runJson(nodeScript("mesh_counts.mjs", shellQuote(cage)))["meshes"][0];
    const json p = runJson(nodeScript("mesh_counts.mjs", shellQuote(plain)))["meshes"][0];
    const json r = runJson(nodeScript("mesh_counts.mjs", shellQuote(out)))["meshes"][0];
    EXPECT_EQ(p["triangles"], c["triangles"]);  // unmarked: written as it was
    // Catmull-Clark, level 1: each paired quad (2 triangles) becomes 4 quads = 8 triangles,
    // each lone triangle 3 quads = 6: from 4 (all paired) to 6 times the cage's triangles.
    // With Q quads and T triangles, 2Q + T = ct and 8Q + 6T = rt; then V' = V + E + F.
    const long ct = c["triangles"], rt = r["triangles"];
    EXPECT_GE(rt, 4 * ct);
    EXPECT_LE(rt, 6 * ct);
    EXPECT_EQ((6 * ct - rt) % 4, 0);
    const long quads = (6 * ct - rt) / 4, faces = ct - quads;
    EXPECT_GT(quads, ct / 4) << "Blender's quads were paired";
    EXPECT_EQ(r["points"].get<long>(), c["points"].get<long>() + c["edges"].get<long>() - quads + faces)
        << "a quad's diagonal is no edge of the cage";
    EXPECT_TRUE(r["skinned"].get<bool>());
    EXPECT_NEAR(r["weightSums"][0].get<double>(), 1.0, 1e-6);
    EXPECT_NEAR(r["weightSums"][1].get<double>(), 1.0, 1e-6);
    expectSamePlayback(samples(cage), out);
    // The refined mesh is no longer a cage: the mark is not written.
    const CommandResult info = runCommand("grep -c kinema " + shellQuote(out));
    EXPECT_EQ(info.out, "0\n");
}

TEST(SubdivideExport, RefusesBadLevels)
{
    for (const char* bad : {"--subdivide 4", "--subdivide-all x", "--subdivide 1 --subdivide-all 1"}) {
        const CommandResult r = runCommand(kinemaCli("export " + shellQuote(kAssets + "khronos-samples/rigged_figure.glb") + " -o " +
                                                     shellQuote(temp("bad.glb")) + " " + bad));
        EXPECT_NE(r.status, 0) << bad;
        EXPECT_NE(r.err.find("subdivide"), std::string::npos) << bad << ": " << r.err;
    }
}

}  // namespace
}  // namespace kinema::conformance
