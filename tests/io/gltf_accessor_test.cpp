// Accessors read in place (io/detail/gltf_accessor.h viewAccessor): every value against
// the bytes written by hand, decoded as glTF 2.0 "Animations" and three.js's GLTFLoader
// decode them (float32 as stored; normalised shorts times 1/32767, rounded to float32),
// with byteStride, sparse substitution and the refusal of non-finite floats.
#include <gtest/gtest.h>

#include <tiny_gltf.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "io/detail/gltf_accessor.h"

namespace kinema::gltf {
namespace {

// A model with one buffer holding `bytes`, one view of all of it with `stride`, and one
// accessor over that view.
tinygltf::Model modelOf(const std::vector<unsigned char>& bytes, std::size_t stride, int componentType, int type, std::size_t count)
{
    tinygltf::Model m;
    tinygltf::Buffer buffer;
    buffer.data = bytes;
    m.buffers.push_back(buffer);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = 0;
    view.byteLength = bytes.size();
    view.byteStride = stride;
    m.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = 0;
    a.byteOffset = 0;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    m.accessors.push_back(a);
    return m;
}

template <class T>
void put(std::vector<unsigned char>& bytes, std::size_t at, T value)
{
    if (bytes.size() < at + sizeof value) bytes.resize(at + sizeof value);
    std::memcpy(bytes.data() + at, &value, sizeof value);
}

std::string refusal(const tinygltf::Model& m)
{
    try {
        (void)viewAccessor(m, 0);
    } catch (const AccessorError& e) {
        return e.what();
    }
    return "accepted";
}

TEST(GltfAccessor, StridedFloatsAreReadInPlace)
{
    // VEC3 floats 16 bytes apart (4 bytes of padding each): element e, component c holds
    // e * 10 + c + 0.25, and the padding holds a NaN that must be neither read nor refused.
    std::vector<unsigned char> bytes;
    for (std::size_t e = 0; e < 5; ++e) {
        for (std::size_t c = 0; c < 3; ++c) put(bytes, e * 16 + c * 4, static_cast<float>(e * 10 + c) + 0.25f);
        put(bytes, e * 16 + 12, std::numeric_limits<float>::quiet_NaN());
    }
    const auto m = modelOf(bytes, 16, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 5);
    const AccessorView v = viewAccessor(m, 0);
    ASSERT_TRUE(v.floatsInPlace());
    EXPECT_TRUE(v.values.empty());
    EXPECT_EQ(v.count, 5u);
    EXPECT_EQ(v.components, 3);
    EXPECT_EQ(v.at(0, 0), 0.25);
    EXPECT_EQ(v.at(2, 1), 21.25);
    EXPECT_EQ(v.at(4, 2), 42.25);
}

TEST(GltfAccessor, NormalizedShortsAreScaledAsThreeJsDoes)
{
    // glTF 2.0 "Animations": SHORT normalised is max(c / 32767, -1); three.js multiplies by
    // 1/32767 and stores the result in a Float32Array.
    std::vector<unsigned char> bytes;
    const std::int16_t raw[4] = {32767, -32767, 16384, 0};
    for (std::size_t c = 0; c < 4; ++c) put(bytes, c * 2, raw[c]);
    auto m = modelOf(bytes, 0, TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_TYPE_VEC4, 1);
    m.accessors[0].normalized = true;
    const AccessorView v = viewAccessor(m, 0);
    EXPECT_FALSE(v.floatsInPlace());
    EXPECT_EQ(v.at(0, 0), 1.0);
    EXPECT_EQ(v.at(0, 1), -1.0);
    EXPECT_EQ(v.at(0, 2), static_cast<double>(static_cast<float>(16384 * (1.0 / 32767))));
    EXPECT_EQ(v.at(0, 3), 0.0);
}

TEST(GltfAccessor, NonFiniteFloatsAreRefusedByElement)
{
    // Packed SCALARs: an infinity at element 1500, past the first block of the scan.
    std::vector<unsigned char> bytes;
    for (std::size_t e = 0; e < 2000; ++e) put(bytes, e * 4, static_cast<float>(e));
    put(bytes, 1500 * 4, std::numeric_limits<float>::infinity());
    EXPECT_EQ(refusal(modelOf(bytes, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 2000)),
              "accessor 0: element 1500 is not a finite number");
    // The same with a NaN in component 1 of element 5 of a strided VEC3.
    std::vector<unsigned char> strided(16 * 8, 0);
    put(strided, 5 * 16 + 4, std::numeric_limits<float>::quiet_NaN());
    EXPECT_EQ(refusal(modelOf(strided, 16, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 8)),
              "accessor 0: element 5 is not a finite number");
    // The first of two is named.
    put(bytes, 700 * 4, -std::numeric_limits<float>::infinity());
    EXPECT_EQ(refusal(modelOf(bytes, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 2000)),
              "accessor 0: element 700 is not a finite number");
}

TEST(GltfAccessor, SparseValuesReplaceTheBase)
{
    // Base: 4 SCALAR floats 1, NaN, 3, 4; sparse: index 1 -> 20 (the NaN it replaces is
    // never a value of the accessor, so it is not refused), index 3 -> 40.
    std::vector<unsigned char> bytes;
    const float base[4] = {1, std::numeric_limits<float>::quiet_NaN(), 3, 4};
    for (std::size_t e = 0; e < 4; ++e) put(bytes, e * 4, base[e]);
    put(bytes, 16, std::uint16_t{1});
    put(bytes, 18, std::uint16_t{3});
    put(bytes, 20, 20.0f);
    put(bytes, 24, 40.0f);
    auto m = modelOf(bytes, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 4);
    m.bufferViews[0].byteLength = 16;
    tinygltf::BufferView indices;
    indices.buffer = 0;
    indices.byteOffset = 16;
    indices.byteLength = 4;
    tinygltf::BufferView values;
    values.buffer = 0;
    values.byteOffset = 20;
    values.byteLength = 8;
    m.bufferViews.push_back(indices);
    m.bufferViews.push_back(values);
    auto& sparse = m.accessors[0].sparse;
    sparse.isSparse = true;
    sparse.count = 2;
    sparse.indices.bufferView = 1;
    sparse.indices.byteOffset = 0;
    sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    sparse.values.bufferView = 2;
    sparse.values.byteOffset = 0;
    const AccessorView v = viewAccessor(m, 0);
    EXPECT_FALSE(v.floatsInPlace());
    ASSERT_EQ(v.values.size(), 4u);
    EXPECT_EQ(v.at(0, 0), 1.0);
    EXPECT_EQ(v.at(1, 0), 20.0);
    EXPECT_EQ(v.at(2, 0), 3.0);
    EXPECT_EQ(v.at(3, 0), 40.0);
}

TEST(GltfAccessor, ClaimsPastTheViewAreRefusedBeforeReading)
{
    // 1,000,000 VEC3 floats claimed over a view of 96 bytes (8 elements).
    const std::vector<unsigned char> bytes(96, 0);
    EXPECT_EQ(refusal(modelOf(bytes, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 1000000)),
              "accessor 0: 1000000 elements from byte 0 need 12000000 bytes; bufferView 0 has 96");
}

}  // namespace
}  // namespace kinema::gltf
