// Inputs made to be bad (issue 14): each is refused at once with a message naming the file,
// the object and the JSON path, without recursing on what the input nests or allocating
// what it claims. Times are asserted loosely (well under a second) as a hang guard; the
// memory budget through the process's peak resident size.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <functional>

#include "io/detail/json_limits.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "tests/io/bad_inputs.h"

namespace kinema {
namespace {

using namespace badinput;

std::string temp(const std::string& name)
{
    return ::testing::TempDir() + "/limits-" + std::to_string(::getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "-" + name;
}

long peakKilobytes()
{
    struct rusage u;
    ::getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

struct Refusal {
    std::string message;
    double seconds = 0;
    long growthKb = 0;  // of the peak resident size
};

template <class E>
Refusal refusal(const std::function<void()>& run)
{
    Refusal r;
    const long before = peakKilobytes();
    const auto t0 = std::chrono::steady_clock::now();
    try {
        run();
        r.message = "(not refused)";
    } catch (const E& e) {
        r.message = e.what();
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.growthKb = peakKilobytes() - before;
    return r;
}

Refusal importRefusal(const std::string& path, const GltfImportOptions& options = {})
{
    return refusal<ImportError>([&] { importGltf(path, options); });
}

// --- the scanner itself ---

TEST(JsonLimits, DepthAtTheLimitPassesOneMoreIsRefusedWithItsPath)
{
    JsonLimits limits;
    limits.maxDepth = 4;
    EXPECT_FALSE(scanJsonLimits(nestedArrays(4), limits));
    const auto p = scanJsonLimits(nestedArrays(5), limits);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->where, "[0][0][0][0]");
    EXPECT_EQ(p->what, "JSON nested deeper than 4 levels (arrays and objects)");
    EXPECT_EQ(p->byte, 4u);
    const auto q = scanJsonLimits(R"({"nodes":[{"x":1},{"extras":{"a":[[1]]}}]})", limits);
    ASSERT_TRUE(q);
    EXPECT_EQ(q->where, "nodes[1].extras.a");  // the array of "a" would be the fifth level
}

TEST(JsonLimits, BracketsInStringsAndEscapedQuotesAreNotNesting)
{
    JsonLimits limits;
    limits.maxDepth = 2;
    EXPECT_FALSE(scanJsonLimits(R"({"a":"[[[[{{{{","b\"[[":["\"[[[[\\"]})", limits));
    const auto p = scanJsonLimits(R"({"a\"b":{"c":[1]}})", limits);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->where, R"(a\"b.c)");
}

TEST(JsonLimits, LongPathsAreCutAfterTheirBeginning)
{
    const auto p = scanJsonLimits("{\"extras\":" + nestedObjects(20000) + "}");
    ASSERT_TRUE(p);
    EXPECT_EQ(p->where, "extras.a.a.a.a.a.a.a... (256 levels)");
}

TEST(JsonLimits, CountsEveryValueAndRefusesPastTheLimit)
{
    JsonLimits limits;
    limits.maxValues = 5;  // {"a":[1,2,"x"]} is 5 values: the object, the array, three elements
    EXPECT_FALSE(scanJsonLimits(R"({"a":[1,2,"x"]})", limits));
    const auto p = scanJsonLimits(R"({"a":[1,2,"x",true]})", limits);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->where, "a[3]");
    EXPECT_EQ(p->what, "more than 5 JSON values (numbers, strings, arrays, objects) in one file");
    limits.maxBytes = 10;
    EXPECT_EQ(scanJsonLimits(R"({"a":[1,2,"x"]})", limits)->what, "the JSON is 15 bytes, more than the 10 Kinema reads");
}

// --- glTF ---

TEST(InputLimits, GltfExtrasTwentyThousandDeepIsRefusedNamingTheNode)
{
    const std::string path = temp("deep.gltf");
    write(path, animatedGltf(nestedArrays(20000)));
    const Refusal r = importRefusal(path);
    EXPECT_EQ(r.message, path + ": nodes[0].extras[0][0][0][0][0]... (256 levels): JSON nested deeper than 256 levels (arrays and objects)");
    EXPECT_LT(r.seconds, 1.0);
    // Within the limit the same file imports.
    write(path, animatedGltf(nestedArrays(200)));
    EXPECT_EQ(importGltf(path).doc.clips.size(), 1u);
}

TEST(InputLimits, GlbJsonChunkIsScannedToo)
{
    std::string json = animatedGltf(nestedObjects(20000));
    const auto at = json.find(",\"uri\":\"");
    json.erase(at, json.find('"', at + 8) + 1 - at);
    const std::string path = temp("deep.glb");
    write(path, glb(json, twoKeyBytes()));
    const Refusal r = importRefusal(path);
    EXPECT_NE(r.message.find(path + ": nodes[0].extras.a.a.a.a.a... (256 levels)"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("nested deeper than 256 levels"), std::string::npos) << r.message;
}

TEST(InputLimits, AccessorCountOf750MillionIsRefusedAtOnceWithoutAllocating)
{
    const std::string path = temp("count.gltf");
    write(path, animatedGltf("{}", 750'000'000));
    const Refusal r = importRefusal(path);
    EXPECT_EQ(r.message, path + ": animations[0].samplers[0]: input accessor 0: 750000000 elements from byte 0 need 3000000000 bytes; "
                                "bufferView 0 has 8")
        << r.message;
    EXPECT_LT(r.seconds, 1.0);
    EXPECT_LT(r.growthKb, 32 * 1024);  // 750 M doubles would be 6 GB
}

TEST(InputLimits, AccessorWithoutBufferViewMayNotClaimMoreThanTheLimit)
{
    std::string json = animatedGltf();
    // The output accessor (positions) loses its view: zeros, 100 million of them.
    const std::string from = R"({"bufferView":1,"componentType":5126,"count":2,"type":"VEC3"})";
    json.replace(json.find(from), from.size(), R"({"componentType":5126,"count":100000000,"type":"VEC3"})");
    const std::string path = temp("zeros.gltf");
    write(path, json);
    const Refusal r = importRefusal(path);
    EXPECT_NE(r.message.find("output accessor 1: count 100000000 with no bufferView (zeros) is more than the 16777216 elements"),
              std::string::npos)
        << r.message;
    EXPECT_LT(r.seconds, 1.0);
    EXPECT_LT(r.growthKb, 32 * 1024);
}

TEST(InputLimits, DataUrisThatDoNotDecodeAreRefusedNamingTheBuffer)
{
    const std::string path = temp("uri.gltf");
    const std::string good = base64Encode(twoKeyBytes());
    write(path, animatedGltf("{}", 2, "data:application/octet-stream;base64," + good.substr(0, 10) + "*" + good.substr(11)));
    EXPECT_EQ(importRefusal(path).message, path + ": buffers[0].uri: \"data:application/octet-stream;base64,AAAAAAAAgD*AAAAAAAAAAAA...\" is not a valid URI "
                                                 "(its base64 data has '*' at character 10, which is not base64)");
    write(path, animatedGltf("{}", 2, "data:application/octet-stream;base64," + good.substr(1)));
    EXPECT_NE(importRefusal(path).message.find("buffers[0].uri: \"data:application/octet-stream;base64,AAAAAAAgD8"), std::string::npos);
    write(path, animatedGltf("{}", 2, "data:application/octet-stream," + good));
    EXPECT_NE(importRefusal(path).message.find("a data: URI that is not base64"), std::string::npos);
}

TEST(InputLimits, GlbChunkLengthBeyondTheFileIsRefused)
{
    const std::string path = temp("chunk.glb");
    write(path, animatedGlb(2, 4000));
    EXPECT_EQ(importRefusal(path).message, path + ": GLB chunk 1: length 4000 runs past the end of the file");
    write(path, animatedGlb(2, 0xFFFFFFF0u));
    EXPECT_EQ(importRefusal(path).message, path + ": GLB chunk 1: length 4294967280 runs past the end of the file");
    write(path, animatedGlb());
    EXPECT_EQ(importGltf(path).doc.clips.size(), 1u);
}

TEST(InputLimits, AnEmptyEmbeddedGlbBufferIsRefusedNamingTheBuffer)
{
    // fuzz_glb's find (fuzz/regressions/glb/empty-embedded-buffer.glb): tinygltf threw
    // std::out_of_range out of its loader for a BIN-chunk buffer of byteLength 0.
    const std::string path = temp("empty-buffer.glb");
    const std::string good = animatedGlb();
    std::string json = animatedGltf("{}", 2);
    json.erase(json.find(",\"uri\":\""), json.find('"', json.find(",\"uri\":\"") + 8) + 1 - json.find(",\"uri\":\""));
    const auto at = json.find("\"byteLength\":");
    ASSERT_NE(at, std::string::npos);
    const auto end = json.find_first_of(",}", at);
    json.replace(at, end - at, "\"byteLength\":0");
    write(path, glb(json, twoKeyBytes()));
    EXPECT_EQ(importRefusal(path).message,
              path + ": buffers[0]: byteLength 0: a buffer holds at least 1 byte (glTF 2.0: byteLength >= 1)");
    write(path, good);
    EXPECT_EQ(importGltf(path).doc.clips.size(), 1u);
}

TEST(InputLimits, FilesOverTheSizeLimitAreRefusedBeforeTheyAreRead)
{
    const std::string path = temp("big.gltf");
    write(path, animatedGltf("\"" + std::string(3 * 1024 * 1024, 'x') + "\""));
    GltfImportOptions options;
    options.limits.maxFileBytes = 2 * 1024 * 1024;
    const Refusal r = importRefusal(path, options);
    EXPECT_EQ(r.message, path + ": the file is 3.00 MB, more than the 2.00 MB Kinema reads; set KINEMA_MAX_FILE_MB to read larger files");
    EXPECT_LT(r.growthKb, 2 * 1024);  // not read at all
    options.limits.maxFileBytes = 4 * 1024 * 1024;
    EXPECT_EQ(importGltf(path, options).doc.clips.size(), 1u);
}

TEST(InputLimits, AnExternalBufferOverTheSizeLimitIsRefused)
{
    const std::string bin = temp("anim.bin");
    write(bin, twoKeyBytes() + std::string(4096, '\0'));
    std::string json = animatedGltf();
    json.replace(json.find("\"byteLength\":32"), 15, "\"byteLength\":4128");
    const auto at = json.find("data:");
    json.replace(at, json.find('"', at) - at, bin.substr(bin.find_last_of('/') + 1));
    const std::string path = temp("external.gltf");
    write(path, json);
    GltfImportOptions options;
    options.limits.maxFileBytes = 2048;
    const Refusal r = importRefusal(path, options);
    const std::string name = bin.substr(bin.find_last_of('/'));
    EXPECT_NE(r.message.find(name + ": the file is 4128 bytes, more than the 2048 bytes Kinema reads"), std::string::npos) << r.message;
    options.limits.maxFileBytes = 8192;
    EXPECT_EQ(importGltf(path, options).doc.clips.size(), 1u);
}

TEST(InputLimits, AbsurdValueCountsAreRefused)
{
    // 200,000 one-digit numbers in extras against a limit of 100,000 values. Before the
    // extras array's elements come 12 values (the root, asset, "2.0", scene 0, scenes, its
    // object, its nodes, 0, nodes, node 0, "mover", the extras array): element 99,988 is the
    // 100,001st.
    std::string many = "[0";
    for (int i = 1; i < 200000; ++i) many += ",0";
    many += "]";
    const std::string path = temp("values.gltf");
    write(path, animatedGltf(many));
    GltfImportOptions options;
    options.limits.json.maxValues = 100000;
    EXPECT_EQ(importRefusal(path, options).message,
              path + ": nodes[0].extras[99988]: more than 100000 JSON values (numbers, strings, arrays, objects) in one file");
}

// --- .kinema ---

TEST(InputLimits, KinemaNestedTwentyThousandDeepIsRefusedWithItsPath)
{
    const std::string text = R"({"format":"kinema","version":3,"scene":{"nodes":[]},"clips":[{"name":"c","duration":1,"tracks":)" +
                             nestedArrays(20000) + "}]}";
    const Refusal r = refusal<LoadError>([&] { parseKinema(text, "deep.kinema"); });
    EXPECT_EQ(r.message, "deep.kinema: clips[0].tracks[0][0][0][0][0]... (256 levels): JSON nested deeper than 256 levels (arrays and objects)");
    EXPECT_LT(r.seconds, 1.0);
}

TEST(InputLimits, KinemaValuesPastTheLimitAreRefusedWithTheirPath)
{
    // 18 values by hand (keys are not values): the root object, "kinema", 3, the scene and
    // its node list, the clips array, the clip, its name and duration, its tracks array, and
    // 8 numbers.
    const std::string text = R"({"format":"kinema","version":3,"scene":{"nodes":[]},"clips":[{"name":"c","duration":1,)"
                             R"("tracks":[1,2,3,4,5,6,7,8]}]})";
    JsonLimits limits;
    limits.maxValues = 18;
    // At the limit the read goes past the JSON (to the model's complaint about the tracks).
    const Refusal atLimit = refusal<LoadError>([&] { parseKinema(text, "many.kinema", limits); });
    EXPECT_EQ(atLimit.message.find("JSON values"), std::string::npos) << atLimit.message;
    limits.maxValues = 17;
    const Refusal r = refusal<LoadError>([&] { parseKinema(text, "many.kinema", limits); });
    EXPECT_EQ(r.message, "many.kinema: clips[0].tracks[7]: more than 17 JSON values (numbers, strings, arrays, objects) in one file");
}

TEST(InputLimits, KinemaFilesOverTheSizeLimitAreRefused)
{
    const std::string path = temp("big.kinema");
    write(path, std::string(5000, ' ') + "{}");
    InputLimits limits;
    limits.maxFileBytes = 4096;
    const Refusal r = refusal<LoadError>([&] { loadKinema(path, limits); });
    EXPECT_EQ(r.message, path + ": the file is 5002 bytes, more than the 4096 bytes Kinema reads; set KINEMA_MAX_FILE_MB to read larger files");
}

}  // namespace
}  // namespace kinema
