// io/render_asset.h: what the viewport draws of a glTF, read from the document's kept
// source. Compared with tinygltf's reading of the same file (rigged_figure), with a small
// file written here byte by byte whose expected values are worked out by hand from the
// glTF spec, and with the validator's bad files (no throw, no crash).
#include <gtest/gtest.h>

#include <tiny_gltf.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "io/detail/base64.h"
#include "io/document_file.h"
#include "io/gltf_import.h"
#include "io/render_asset.h"

namespace kinema {
namespace {

namespace fs = std::filesystem;

const std::string kRig = KINEMA_SHARED_DIR "/assets/khronos-samples/rigged_figure.glb";

std::vector<float> tinyFloats(const tinygltf::Model& m, int index)
{
    const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
    const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const int comps = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
    const std::size_t stride = v.byteStride ? v.byteStride : static_cast<std::size_t>(comps * size);
    std::vector<float> out;
    for (std::size_t e = 0; e < a.count; ++e)
        for (int c = 0; c < comps; ++c) {
            const unsigned char* p = m.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset + a.byteOffset + e * stride +
                                     static_cast<std::size_t>(c * size);
            if (size == 4) {
                float f;
                std::memcpy(&f, p, 4);
                out.push_back(f);
            } else if (size == 2) {
                std::uint16_t u;
                std::memcpy(&u, p, 2);
                out.push_back(static_cast<float>(u));
            } else {
                out.push_back(static_cast<float>(*p));
            }
        }
    return out;
}

TEST(RenderAsset, RiggedFigureAsTinygltfReadsIt)
{
    const Document doc = openDocumentFile(kRig).doc;
    const RenderAsset asset = renderAsset(*doc.source, *doc.scene);
    EXPECT_TRUE(asset.warnings.empty());
    tinygltf::Model m;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, kRig));
    ASSERT_EQ(asset.meshes.size(), m.meshes.size());
    ASSERT_EQ(asset.skins.size(), m.skins.size());
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
        EXPECT_EQ(asset.nodeMesh[n], m.nodes[n].mesh);
        EXPECT_EQ(asset.nodeSkin[n], m.nodes[n].skin);
    }
    for (std::size_t k = 0; k < m.meshes.size(); ++k)
        for (std::size_t p = 0; p < m.meshes[k].primitives.size(); ++p) {
            const auto& tp = m.meshes[k].primitives[p];
            const RenderPrimitive& rp = asset.meshes[k].primitives[p];
            EXPECT_EQ(rp.positions, tinyFloats(m, tp.attributes.at("POSITION")));
            EXPECT_EQ(rp.normals, tinyFloats(m, tp.attributes.at("NORMAL")));
            EXPECT_EQ(rp.joints, tinyFloats(m, tp.attributes.at("JOINTS_0")));
            EXPECT_EQ(rp.weights, tinyFloats(m, tp.attributes.at("WEIGHTS_0")));
            std::vector<std::uint32_t> idx;
            for (float f : tinyFloats(m, tp.indices)) idx.push_back(static_cast<std::uint32_t>(f));
            EXPECT_EQ(rp.indices, idx);
        }
    for (std::size_t s = 0; s < m.skins.size(); ++s) {
        const std::vector<float> ibm = tinyFloats(m, m.skins[s].inverseBindMatrices);
        ASSERT_EQ(asset.skins[s].joints.size(), m.skins[s].joints.size());
        for (std::size_t j = 0; j < m.skins[s].joints.size(); ++j) {
            EXPECT_EQ(asset.skins[s].joints[j], m.skins[s].joints[j]);  // glTF node i is scene node i
            for (int c = 0; c < 16; ++c) EXPECT_EQ(asset.skins[s].inverseBind[j][c / 4][c % 4], ibm[j * 16 + static_cast<std::size_t>(c)]);
        }
    }
}

// A quad as a triangle strip of four vertices, with TEXCOORD_0 as normalised unsigned
// bytes, no normals, one morph target given by a sparse accessor, a material with a
// base colour factor and a texture whose image is a data: URI.
struct Bytes {
    std::string data;
    template <class T>
    void put(T v)
    {
        data.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
};

std::string quadGltf(int indexOfSparse = 0)
{
    Bytes b;
    const float pos[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};  // 0..47
    for (float f : pos) b.put(f);
    const unsigned char uv[] = {0, 0, 255, 0, 0, 255, 255, 255};  // 48..55
    for (unsigned char c : uv) b.put(c);
    b.put(static_cast<std::uint16_t>(indexOfSparse));  // 56..57: sparse index
    b.put(static_cast<std::uint16_t>(0));               // padding to 60
    for (float f : {0.0f, 0.0f, 0.5f}) b.put(f);         // 60..71: sparse value
    const std::string uri = "data:application/octet-stream;base64," + base64Encode(b.data);
    const std::string png = "data:image/png;base64," + base64Encode("not really a png");
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"mode":5,"attributes":{"POSITION":0,"TEXCOORD_0":1},"targets":[{"POSITION":2}],"material":0}],"weights":[0.25]}],
"materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1,1],"baseColorTexture":{"index":0}}}],
"textures":[{"source":0}],"images":[{"uri":")" + png + R"("}],
"buffers":[{"byteLength":72,"uri":")" + uri + R"("}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":8},
{"buffer":0,"byteOffset":56,"byteLength":2},{"buffer":0,"byteOffset":60,"byteLength":12}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
{"bufferView":1,"componentType":5121,"normalized":true,"count":4,"type":"VEC2"},
{"componentType":5126,"count":4,"type":"VEC3","sparse":{"count":1,"indices":{"bufferView":2,"componentType":5123},"values":{"bufferView":3}}}]})";
}

RenderAsset readQuad(int sparseIndex)
{
    const fs::path dir = fs::temp_directory_path() / ("kinema_render_asset_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / "quad.gltf";
    {
        std::ofstream out(file);
        out << quadGltf(sparseIndex);
    }
    const GltfImport imported = importGltf(file.string());
    fs::remove_all(dir);
    return renderAsset(*imported.doc.source, *imported.doc.scene);
}

TEST(RenderAsset, QuadByTheSpec)
{
    const RenderAsset a = readQuad(2);
    ASSERT_EQ(a.meshes.size(), 1u);
    ASSERT_EQ(a.meshes[0].primitives.size(), 1u);
    const RenderPrimitive& p = a.meshes[0].primitives[0];
    // glTF 2.0 section 3.7.2.1: strip triangle i is (i, i+1, i+2) with every other one's
    // first two swapped to keep the winding: (0,1,2), (2,1,3).
    EXPECT_EQ(p.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
    // No NORMAL: the quad lies in z = 0 and winds counter-clockwise seen from +z.
    for (std::size_t v = 0; v < 4; ++v) {
        EXPECT_FLOAT_EQ(p.normals[v * 3 + 2], 1.0f);
        EXPECT_FLOAT_EQ(p.normals[v * 3], 0.0f);
    }
    // Normalised unsigned bytes: c / 255.
    EXPECT_EQ(p.uvs, (std::vector<float>{0, 0, 1, 0, 0, 1, 1, 1}));
    // The sparse target moves vertex 2 by (0, 0, 0.5) and no other.
    ASSERT_EQ(p.morphPositions.size(), 1u);
    EXPECT_EQ(p.morphPositions[0], (std::vector<float>{0, 0, 0, 0, 0, 0, 0, 0, 0.5f, 0, 0, 0}));
    EXPECT_EQ(a.meshes[0].weights, std::vector<double>{0.25});
    EXPECT_EQ(p.baseColor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    EXPECT_EQ(p.image, 0);
    ASSERT_EQ(a.images.size(), 1u);
    EXPECT_EQ(a.images[0].bytes, "not really a png");
    EXPECT_EQ(a.nodeMesh, std::vector<int>{0});
}

TEST(RenderAsset, BadSparseIndexIsAWarningNamingThePrimitive)
{
    const RenderAsset a = readQuad(9);  // past the 4 vertices
    ASSERT_EQ(a.meshes.size(), 1u);
    EXPECT_TRUE(a.meshes[0].primitives.empty());
    ASSERT_EQ(a.warnings.size(), 1u);
    EXPECT_NE(a.warnings[0].find("meshes[0].primitives[0]: accessor 2: sparse index out of range"), std::string::npos) << a.warnings[0];
}

// Every file of the validator's tests that import reads: renderAsset never throws.
TEST(RenderAsset, ValidatorFilesNeverThrow)
{
    std::size_t read = 0;
    for (const auto& entry : fs::recursive_directory_iterator(KINEMA_SHARED_DIR "/assets/gltf-validator-tests")) {
        const std::string path = entry.path().string();
        if (!entry.is_regular_file() || !isGltfPath(path)) continue;
        Document doc;
        try {
            doc = importGltf(path).doc;
        } catch (const ImportError&) {
            continue;
        }
        EXPECT_NO_THROW(renderAsset(*doc.source, *doc.scene)) << path;
        ++read;
    }
    EXPECT_GT(read, 20u);
}

}  // namespace
}  // namespace kinema
