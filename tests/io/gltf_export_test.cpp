// glTF export details found by the import-export fixed-point test
// (tests/conformance/fixed_point_test.cpp), each checked on a file made for it.
#include "io/gltf_export.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>

#include "io/gltf_import.h"
#include "model/edits.h"

namespace kinema {
namespace {

std::string temp(const std::string& name) { return ::testing::TempDir() + "/gltf-export-" + std::to_string(::getpid()) + "-" + name; }

// A file with no nodes at all (a mesh library; the glTF validator's asset tests) opened
// and exported: the export used to refuse it ("the document's nodes no longer match the
// imported file's") because the kept JSON has no "nodes" array for the empty scene.
TEST(GltfExport, AnImportedFileWithoutNodesExports)
{
    const std::string in = temp("no-nodes.gltf");
    std::ofstream(in) << R"({"asset": {"version": "2.0", "generator": "hand"}, "extras": {"kept": 1}})";
    const GltfImport imported = importGltf(in);
    ASSERT_TRUE(imported.doc.scene->nodes.empty());
    const std::string out = temp("no-nodes.glb");
    EXPECT_NO_THROW(exportGltf(imported.doc, out));
    const GltfImport again = importGltf(out);
    EXPECT_TRUE(again.doc.scene->nodes.empty());
    EXPECT_NE(again.doc.source->gltfJson.find("\"kept\""), std::string::npos) << "the file's extras were not kept";
}

// A key value of -0 is written as +0: the same number wherever three.js uses it, and a
// re-export then writes the bytes it read. The export evaluates the curve at each key, and
// the Hermite sum of -0 with -0 terms (negative neighbour and slopes) is -0, while a -0 read
// back was evaluated to +0 by the next export: two exports of one Blender file differed.
TEST(GltfExport, NegativeZeroIsWrittenAsZero)
{
    Document doc;
    Scene scene;
    Node n;
    n.id = 1;
    n.name = "box";
    scene.nodes.push_back(n);
    doc.scene = scene;
    Clip clip;
    clip.name = "c";
    clip.duration = 1;
    Track t = makeTrack(1, TrackKind::Translation);
    for (std::size_t c = 0; c < 3; ++c) {
        Curve curve;
        curve.keys = {{0, -0.0, -1, -1, Interpolation::Cubic, TangentMode::Free}, {1, -2, -1, -1, Interpolation::Cubic, TangentMode::Free}};
        t.curves[c] = curve;
    }
    clip.tracks.emplace_back(std::move(t));
    doc = addClip(doc, clip);
    const std::string out = temp("negative-zero.glb");
    exportGltf(doc, out);
    const GltfImport again = importGltf(out);
    ASSERT_EQ(again.doc.clips.size(), 1u);
    const Track& back = *again.doc.clips[0]->tracks.at(0);
    for (std::size_t c = 0; c < 3; ++c) {
        const double v = back.curves[c]->keys.at(0).value;
        EXPECT_EQ(v, 0.0);
        EXPECT_FALSE(std::signbit(v)) << "curve " << c << " kept -0";
    }
}

}  // namespace
}  // namespace kinema
