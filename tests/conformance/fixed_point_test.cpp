// Never lose work (docs/RELIABILITY.md): import, export, import is a fixed point for every
// glTF and GLB in ../shared/assets. For each file A that Kinema opens:
//   import A -> export E1 (cubic, exact) -> import B -> export E2 -> import C
// B and C must be equal documents (operator==: every key, slope, tangent, name and the
// kept source, with a tolerance of 0), and three.js r187 (GLTFLoader + AnimationMixer,
// fixed_point.mjs) must play E1 and E2 the same (0 difference: they hold the same floats).
// Files Kinema refuses (the glTF validator's invalid test files, mostly) are counted and
// must be refused with a message naming the file. The test also measures how far three.js
// plays E1 from A itself, the exactness of the first export, and lists the files where
// that is not 0 with the reason (docs/RELIABILITY.md has the table).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "io/gltf_export.h"
#include "io/gltf_import.h"
#include "node_runner.h"

namespace kinema::conformance {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kAssets = fs::path(KINEMA_SHARED_DIR) / "assets";

std::vector<fs::path> assets()
{
    std::vector<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(kAssets)) {
        const std::string ext = e.path().extension().string();
        if (e.is_regular_file() && (ext == ".gltf" || ext == ".glb")) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Where two documents first differ, for the failure message ("" when equal).
std::string firstDifference(const Document& b, const Document& c)
{
    std::ostringstream out;
    if (!(b.scene == c.scene)) {
        if (b.scene->nodes.size() != c.scene->nodes.size()) return "scene: node counts differ";
        for (std::size_t i = 0; i < b.scene->nodes.size(); ++i)
            if (!(b.scene->nodes[i] == c.scene->nodes[i])) return "scene.nodes[" + std::to_string(i) + "] (\"" + b.scene->nodes[i].name + "\")";
    }
    if (b.clips.size() != c.clips.size()) return "clip counts differ: " + std::to_string(b.clips.size()) + " and " + std::to_string(c.clips.size());
    for (std::size_t i = 0; i < b.clips.size(); ++i) {
        const Clip& x = *b.clips[i];
        const Clip& y = *c.clips[i];
        if (x == y) continue;
        out << "clips[" << i << "] \"" << x.name << "\"";
        if (x.name != y.name || x.duration != y.duration || x.fps != y.fps || x.id != y.id) {
            out << ": name, duration, fps or id (" << y.name << ", " << x.duration << " / " << y.duration << ")";
            return out.str();
        }
        if (x.tracks.size() != y.tracks.size()) {
            out << ": " << x.tracks.size() << " tracks against " << y.tracks.size();
            return out.str();
        }
        for (std::size_t t = 0; t < x.tracks.size(); ++t) {
            if (*x.tracks[t] == *y.tracks[t]) continue;
            const Track& p = *x.tracks[t];
            const Track& q = *y.tracks[t];
            out << ".tracks[" << t << "] (node " << p.node << ", " << toString(p.kind) << ")";
            if (!(p.rotation == q.rotation)) {
                out << " rotation: " << p.rotation->keys.size() << " / " << q.rotation->keys.size() << " keys";
                for (std::size_t k = 0; k < std::min(p.rotation->keys.size(), q.rotation->keys.size()); ++k)
                    if (!(p.rotation->keys[k] == q.rotation->keys[k])) {
                        out << ", key " << k << " at " << p.rotation->keys[k].time;
                        break;
                    }
            }
            for (std::size_t k = 0; k < std::min(p.curves.size(), q.curves.size()); ++k)
                if (!(p.curves[k] == q.curves[k])) {
                    out << " curve " << k << ": " << p.curves[k]->keys.size() << " / " << q.curves[k]->keys.size() << " keys";
                    for (std::size_t j = 0; j < std::min(p.curves[k]->keys.size(), q.curves[k]->keys.size()); ++j)
                        if (!(p.curves[k]->keys[j] == q.curves[k]->keys[j])) {
                            const Key& u = p.curves[k]->keys[j];
                            const Key& v = q.curves[k]->keys[j];
                            out << ", key " << j << ": t " << u.time << " / " << v.time << ", value " << u.value << " / " << v.value
                                << ", slopes " << u.inSlope << " " << u.outSlope << " / " << v.inSlope << " " << v.outSlope
                                << ", interpolation " << int(u.interpolation) << " / " << int(v.interpolation) << ", mode "
                                << int(u.tangentMode) << " / " << int(v.tangentMode);
                            break;
                        }
                    break;
                }
            return out.str();
        }
        return out.str() + ": other fields";
    }
    if (!(b.graphs == c.graphs)) return "graphs";
    if (!(b.source == c.source)) return "the kept source (meshes, materials, extras)";
    return "";
}

// Files Kinema opens but will not export, each refused with a message naming the file
// (docs/RELIABILITY.md): the glTF validator's invalid test files with an extension Kinema
// does not know (it may point into buffers the export rewrites) or a buffer view outside
// its buffer (the export cannot copy what is not there).
const std::set<std::string> kExportRefused = {
    "gltf-validator-tests/mesh_data/joints_no_weights.gltf",
    "gltf-validator-tests/node/node_empty.gltf",
    "gltf-validator-tests/root/extensions_non_objects.gltf",
    "gltf-validator-tests/root/invalid_extension_name.gltf",
    "gltf-validator-tests/root/undefined_used_extensions.gltf",
};

TEST(FixedPoint, ImportExportImportOfEveryAssetIsAFixedPoint)
{
    const std::string dir = ::testing::TempDir() + "/fixed-point-" + std::to_string(::getpid());
    fs::remove_all(dir);
    fs::create_directories(dir);
    int refused = 0, fixed = 0;
    std::set<std::string> exportRefused;
    int exported = 0;
    json pairs = json::array();
    std::vector<std::string> names;  // per pair: the asset, relative to assets/
    for (const fs::path& a : assets()) {
        const std::string name = fs::relative(a, kAssets).string();
        SCOPED_TRACE(name);
        GltfImport first;
        try {
            first = importGltf(a.string());
        } catch (const ImportError& e) {
            ++refused;
            EXPECT_EQ(std::string(e.what()).rfind(a.string(), 0), 0u) << "the refusal does not name the file: " << e.what();
            continue;
        }
        // Numbered: many assets share a name (custom_property.gltf, valid.gltf).
        const std::string stem = dir + "/" + std::to_string(++exported) + "-" + fs::path(name).stem().string();
        try {
            exportGltf(first.doc, stem + "-e1.glb");
        } catch (const GltfExportError& e) {
            EXPECT_EQ(kExportRefused.count(name), 1u) << "the export refused it: " << e.what();
            EXPECT_EQ(std::string(e.what()).rfind(stem + "-e1.glb: ", 0), 0u) << "the refusal does not name the file: " << e.what();
            exportRefused.insert(name);
            continue;
        }
        try {
            const Document b = importGltf(stem + "-e1.glb").doc;
            exportGltf(b, stem + "-e2.glb");
            const Document c = importGltf(stem + "-e2.glb").doc;
            const std::string difference = firstDifference(b, c);
            EXPECT_EQ(difference, "") << "B and C differ";
            EXPECT_TRUE(b == c);
            if (b == c) ++fixed;
        } catch (const std::exception& e) {
            ADD_FAILURE() << "imported, but the round trip threw: " << e.what();
            continue;
        }
        pairs.push_back({{"a", stem + "-e1.glb"}, {"b", stem + "-e2.glb"}});
        pairs.push_back({{"a", a.string()}, {"b", stem + "-e1.glb"}});
        names.push_back(name);
    }
    const json results = runThree("fixed_point.mjs", {{"pairs", pairs}, {"n", 25}});
    ASSERT_EQ(results.size(), pairs.size());
    std::map<std::string, std::string> inexact;  // asset -> how far three.js plays E1 from A
    std::size_t compared = 0;
    for (std::size_t i = 0; i < names.size(); ++i) {
        SCOPED_TRACE(names[i]);
        const json& twice = results[2 * i];
        const json& once = results[2 * i + 1];
        if (twice.contains("error")) {
            // Only where three.js refuses the original file too (asset.version "1.0": the
            // export keeps the file's asset block as it was).
            EXPECT_TRUE(once.contains("error")) << "three.js loads the original but not the export: " << twice["error"];
            inexact[names[i]] = "three.js loads neither the original nor the export: " + twice["error"].get<std::string>();
            continue;
        }
        EXPECT_EQ(twice["units"].get<double>(), 0.0) << "three.js plays the two exports apart";
        EXPECT_EQ(twice["degrees"].get<double>(), 0.0) << "three.js plays the two exports apart";
        EXPECT_TRUE(twice["missing"].empty()) << twice["missing"];
        compared += twice["compared"].get<std::size_t>();
        std::ostringstream how;
        if (once.contains("error"))
            how << "three.js cannot load the original: " << once["error"].get<std::string>();
        else if (!once["missing"].empty())
            how << once["missing"].dump();
        else if (once["units"].get<double>() > 1e-5 || once["degrees"].get<double>() > 1e-3)
            how << once["units"].get<double>() << " units, " << once["degrees"].get<double>() << " deg";
        if (!how.str().empty()) inexact[names[i]] = how.str();
    }
    std::printf("[ figures  ] %zu files: %d refused by the import, %zu by the export, %zu exported twice, %d of them a fixed "
                "point; three.js compared %zu node samples of the two exports\n",
                names.size() + exportRefused.size() + static_cast<std::size_t>(refused), refused, exportRefused.size(), names.size(),
                fixed, compared);
    std::printf("[ figures  ] three.js plays the first export away from the original (> 1e-5 units or 1e-3 deg) in %zu files:\n",
                inexact.size());
    for (const auto& [name, how] : inexact) std::printf("[ figures  ]   %s: %s\n", name.c_str(), how.c_str());
    EXPECT_EQ(exportRefused, kExportRefused);
    EXPECT_GT(names.size(), 20u) << "the assets are missing";
    if (!std::getenv("KINEMA_KEEP_TEMP")) fs::remove_all(dir);
}

}  // namespace
}  // namespace kinema::conformance
