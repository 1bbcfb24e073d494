// Buffer and image URIs that leave the file's folder are refused unless allowed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/detail/base64.h"
#include "io/detail/gltf_uri.h"
#include "io/gltf_import.h"

namespace kinema {
namespace {

namespace fs = std::filesystem;
using gltf::checkUri;
using gltf::UriKind;

TEST(GltfUri, Classifies)
{
    EXPECT_EQ(checkUri("data:application/octet-stream;base64,AAAA").kind, UriKind::Data);
    EXPECT_EQ(checkUri("anim.bin").kind, UriKind::Inside);
    EXPECT_EQ(checkUri("sub/anim.bin").kind, UriKind::Inside);
    EXPECT_EQ(checkUri("sub/../anim.bin").kind, UriKind::Inside);
    EXPECT_EQ(checkUri("my%20anim.bin").path, "my anim.bin");
    EXPECT_EQ(checkUri("../anim.bin").kind, UriKind::Outside);
    EXPECT_EQ(checkUri("sub/../../anim.bin").kind, UriKind::Outside);
    EXPECT_EQ(checkUri("%2E%2E/anim.bin").kind, UriKind::Outside);  // percent-encoded ".."
    EXPECT_EQ(checkUri("/etc/passwd").kind, UriKind::Outside);
    EXPECT_EQ(checkUri("file:///etc/passwd").kind, UriKind::Outside);
    EXPECT_EQ(checkUri("https://example.invalid/a.bin").kind, UriKind::Remote);
    EXPECT_EQ(checkUri("a%zz.bin").kind, UriKind::Invalid);
}

TEST(Base64, RoundTripsEveryLength)
{
    std::string bytes;
    for (int i = 0; i < 300; ++i) {
        EXPECT_EQ(base64Decode(base64Encode(bytes)).value(), bytes);
        bytes.push_back(static_cast<char>(i * 37));
    }
    EXPECT_EQ(base64Encode("Man"), "TWFu");  // RFC 4648's example
    EXPECT_EQ(base64Encode("Ma"), "TWE=");
    EXPECT_FALSE(base64Decode("TW!u").has_value());
    // RFC 4648 section 10's vectors, decoded.
    const std::pair<const char*, const char*> vectors[] = {{"", ""}, {"Zg==", "f"}, {"Zm8=", "fo"}, {"Zm9v", "foo"},
                                                           {"Zm9vYg==", "foob"}, {"Zm9vYmE=", "fooba"}, {"Zm9vYmFy", "foobar"}};
    for (const auto& [text, decoded] : vectors) EXPECT_EQ(base64Decode(text).value(), decoded) << text;
    EXPECT_FALSE(base64Decode("Zm9vY!==").has_value());  // a bad character in the last group
    EXPECT_FALSE(base64Decode("Zm9vY").has_value());     // one character past a group is no byte
}

// A one-key translation animation whose buffer is `uri`.
void writeGltf(const fs::path& file, const std::string& uri)
{
    std::ofstream(file) << R"({"asset": {"version": "2.0"}, "nodes": [{"name": "n"}],
      "buffers": [{"byteLength": 16, "uri": ")" << uri << R"("}],
      "bufferViews": [{"buffer": 0, "byteLength": 4}, {"buffer": 0, "byteOffset": 4, "byteLength": 12}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 1, "type": "SCALAR", "min": [0], "max": [0]},
                    {"bufferView": 1, "componentType": 5126, "count": 1, "type": "VEC3"}],
      "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
                      "samplers": [{"input": 0, "output": 1}]}]})";
}

void writeBin(const fs::path& file)
{
    const float data[4] = {0, 1, 2, 3};
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), sizeof data);
}

TEST(GltfUri, ImportRefusesABufferOutsideTheFolderUnlessAllowed)
{
    const fs::path root = fs::path(::testing::TempDir()) / "uri_test";
    fs::remove_all(root);
    fs::create_directories(root / "model");
    writeBin(root / "outside.bin");
    writeGltf(root / "model" / "up.gltf", "../outside.bin");
    try {
        importGltf((root / "model" / "up.gltf").string());
        FAIL() << "read a buffer outside the file's folder";
    } catch (const ImportError& e) {
        EXPECT_NE(std::string(e.what()).find("buffers[0].uri: \"../outside.bin\" leaves the file's folder; pass --allow-outside-uris"),
                  std::string::npos)
            << e.what();
    }
    GltfImportOptions allow;
    allow.allowOutsideUris = true;
    const GltfImport imported = importGltf((root / "model" / "up.gltf").string(), allow);
    ASSERT_EQ(imported.doc.clips.size(), 1u);
    EXPECT_EQ(imported.doc.clips[0]->tracks[0]->curves[1]->keys[0].value, 2.0);  // data[1..3] = (1, 2, 3)

    writeGltf(root / "model" / "abs.gltf", (root / "outside.bin").string());
    EXPECT_THROW(importGltf((root / "model" / "abs.gltf").string()), ImportError);
    EXPECT_NO_THROW(importGltf((root / "model" / "abs.gltf").string(), allow));

    writeBin(root / "model" / "inside.bin");
    writeGltf(root / "model" / "in.gltf", "inside.bin");
    EXPECT_NO_THROW(importGltf((root / "model" / "in.gltf").string()));
}

// The same file however its path is spelled: "dir//a.gltf" and "dir/./a.gltf" once made
// the allowed-file check miss tinygltf's own joining of folder and URI.
TEST(GltfUri, ExternalBuffersLoadWhateverTheSpellingOfThePath)
{
    const fs::path root = fs::path(::testing::TempDir()) / "uri_spelling";
    fs::remove_all(root);
    fs::create_directories(root / "model");
    writeBin(root / "model" / "inside.bin");
    writeGltf(root / "model" / "in.gltf", "inside.bin");
    for (const std::string& spelling : {root.string() + "/model//in.gltf", root.string() + "//model/./in.gltf"}) {
        SCOPED_TRACE(spelling);
        const GltfImport imported = importGltf(spelling);
        ASSERT_EQ(imported.doc.clips.size(), 1u);
        EXPECT_EQ(imported.doc.clips[0]->tracks[0]->curves[1]->keys[0].value, 2.0);
    }
}

}  // namespace
}  // namespace kinema
