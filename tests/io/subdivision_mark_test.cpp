// io/subdivision_mark.h: the cage mark in a mesh's extras, read, written, kept by import,
// by a .kinema save and load, and refused or ignored with a warning when malformed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <unistd.h>

#include "io/document_file.h"
#include "io/kinema_file.h"
#include "io/subdivision_mark.h"

namespace kinema {
namespace {

using nlohmann::json;

SourceAsset withMeshes(const json& meshes)
{
    SourceAsset s;
    s.gltfJson = json{{"asset", {{"version", "2.0"}}}, {"meshes", meshes}, {"nodes", json::array({{{"mesh", 1}}, json::object()})}}.dump();
    return s;
}

TEST(SubdivisionMark, ReadsTheExtrasAndWarnsAboutBadOnes)
{
    const SourceAsset s = withMeshes(json::array({
        {{"extras", {{"kinema", {{"subdivision", {{"level", 2}, {"scheme", "catmark"}}}}}}}},
        {{"extras", {{"kinema", {{"subdivision", json::object()}}}}}},  // a cage at level 0 with Loop
        {{"extras", {{"kinema", {{"subdivision", {{"level", 7}}}}}}}},
        {{"extras", {{"kinema", {{"subdivision", {{"scheme", "doo-sabin"}}}}}}}},
        {{"extras", {{"kinema", {{"subdivision", 3}}}}}},
        {{"extras", "not an object"}},
        json::object(),
    }));
    const SubdivisionMarks m = subdivisionMarks(s);
    ASSERT_EQ(m.meshes.size(), 7u);
    EXPECT_EQ(m.meshes[0], (SubdivisionMark{2, SubdivScheme::Catmark}));
    EXPECT_EQ(m.meshes[1], (SubdivisionMark{0, SubdivScheme::Loop}));
    for (std::size_t i = 2; i < 7; ++i) EXPECT_FALSE(m.meshes[i]) << i;
    ASSERT_EQ(m.warnings.size(), 3u);
    EXPECT_EQ(m.warnings[0], "meshes[2].extras.kinema.subdivision.level must be an integer from 0 to 3; the mesh is not a cage");
    EXPECT_NE(m.warnings[1].find("meshes[3].extras.kinema.subdivision.scheme"), std::string::npos);
    EXPECT_NE(m.warnings[2].find("meshes[4].extras.kinema.subdivision is not an object"), std::string::npos);
    EXPECT_EQ(meshesOfNodes(s), (std::vector<int>{1, -1}));
}

TEST(SubdivisionMark, ChoosesTheLevelPerMesh)
{
    SubdivisionMarks m;
    m.meshes = {SubdivisionMark{2, SubdivScheme::Catmark}, std::nullopt};
    EXPECT_EQ(refinementOf(m, 0, {}), (SubdivisionMark{2, SubdivScheme::Catmark}));  // the preview level
    EXPECT_EQ(refinementOf(m, 1, {}).level, 0);
    EXPECT_EQ(refinementOf(m, 0, {3, false}), (SubdivisionMark{3, SubdivScheme::Catmark}));
    EXPECT_EQ(refinementOf(m, 1, {3, false}).level, 0);  // --subdivide: cages only
    EXPECT_EQ(refinementOf(m, 1, {1, true}), (SubdivisionMark{1, SubdivScheme::Loop}));  // --subdivide-all
}

TEST(SubdivisionMark, SetAndRemoveKeepTheOtherExtras)
{
    const SourceAsset s = withMeshes(json::array({{{"name", "a"}, {"extras", {{"note", 1}, {"kinema", {{"other", true}}}}}}, json::object()}));
    const SourceAsset set = withSubdivisionMark(s, 0, SubdivisionMark{3, SubdivScheme::Loop});
    const json j = json::parse(set.gltfJson);
    EXPECT_EQ(j["meshes"][0]["extras"], (json{{"note", 1}, {"kinema", {{"other", true}, {"subdivision", {{"level", 3}, {"scheme", "loop"}}}}}}));
    EXPECT_EQ(json::parse(withSubdivisionMark(set, 0, std::nullopt).gltfJson), json::parse(s.gltfJson));
    // A mesh without extras gets them and loses them again entirely.
    const SourceAsset one = withSubdivisionMark(s, 1, SubdivisionMark{1, SubdivScheme::Catmark});
    EXPECT_EQ(subdivisionMarks(one).meshes[1], (SubdivisionMark{1, SubdivScheme::Catmark}));
    EXPECT_EQ(json::parse(withSubdivisionMark(one, 1, std::nullopt).gltfJson), json::parse(s.gltfJson));
    EXPECT_THROW(withSubdivisionMark(s, 2, SubdivisionMark{}), std::invalid_argument);
    EXPECT_THROW(withSubdivisionMark(s, 0, SubdivisionMark{4, SubdivScheme::Loop}), std::invalid_argument);
}

TEST(SubdivisionMark, ImportAndKinemaSaveKeepIt)
{
    // rigged_figure with its mesh marked, as a .gltf beside its buffer.
    const std::string dir = ::testing::TempDir() + "/mark-" + std::to_string(::getpid());
    std::system(("mkdir -p " + dir).c_str());
    Document doc = openDocumentFile(KINEMA_SHARED_DIR "/assets/khronos-samples/rigged_figure.glb").doc;
    ASSERT_FALSE(subdivisionMarks(*doc.source).meshes.empty());
    doc.source = withSubdivisionMark(*doc.source, 0, SubdivisionMark{2, SubdivScheme::Catmark});
    const std::string path = dir + "/marked.kinema";
    saveKinema(doc, path);
    const Document back = loadKinema(path);
    EXPECT_EQ(subdivisionMarks(*back.source).meshes[0], (SubdivisionMark{2, SubdivScheme::Catmark}));
    EXPECT_EQ(*back.source, *doc.source);
}

}  // namespace
}  // namespace kinema
