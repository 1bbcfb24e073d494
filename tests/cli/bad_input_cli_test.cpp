// kinema-cli on inputs made to be bad (issue 14): exit status 2 and one message naming the
// file, the object and the JSON path, at once (the wall time is a loose hang guard).
#include <gtest/gtest.h>

#include <chrono>

#include "tests/cli/cli_run.h"
#include "tests/io/bad_inputs.h"

namespace kinema {
namespace {

using namespace badinput;
using clitest::cli;
using clitest::temp;
using conformance::shellQuote;

struct Timed {
    clitest::Result result;
    double seconds = 0;
};

Timed timed(const std::string& args)
{
    const auto t0 = std::chrono::steady_clock::now();
    Timed t{cli(args), 0};
    t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return t;
}

TEST(BadInputCli, InfoOnGltfExtrasTwentyThousandDeepExitsTwoNamingThePath)
{
    const std::string path = temp("bad", "deep.gltf");
    write(path, animatedGltf(nestedArrays(20000)));
    const Timed t = timed("info " + shellQuote(path));
    EXPECT_EQ(t.result.status, 2);
    EXPECT_EQ(t.result.err, "kinema-cli info: " + path +
                                ": nodes[0].extras[0][0][0][0][0]... (256 levels): JSON nested deeper than 256 levels (arrays and objects)\n");
    EXPECT_LT(t.seconds, 1.0);
    // Ten different files of the kind (the issue's crash): objects, arrays, mixed, in
    // other places, in a GLB.
    for (int i = 0; i < 10; ++i) {
        const std::size_t depth = 20000 + static_cast<std::size_t>(i) * 1000;
        std::string nested = i % 2 ? nestedObjects(depth) : nestedArrays(depth);
        const std::string p = temp("bad", "deep" + std::to_string(i) + (i >= 8 ? ".glb" : ".gltf"));
        std::string json = animatedGltf(i % 3 == 2 ? "[" + nested + "]" : nested);
        if (i >= 8) {
            const auto at = json.find(",\"uri\":\"");
            json.erase(at, json.find('"', at + 8) + 1 - at);
            write(p, glb(json, twoKeyBytes()));
        } else {
            write(p, json);
        }
        const Timed d = timed("info " + shellQuote(p));
        EXPECT_EQ(d.result.status, 2) << p;
        EXPECT_NE(d.result.err.find(p + ": nodes[0].extras"), std::string::npos) << d.result.err;
        EXPECT_LT(d.seconds, 1.0);
    }
}

TEST(BadInputCli, InfoOnACountOf750MillionExitsTwoAtOnce)
{
    const std::string path = temp("bad", "count.gltf");
    write(path, animatedGltf("{}", 750'000'000));
    // A memory cap makes an allocation of what the count claims a failure, not a slow test:
    // 1 GB of address space (ulimit -v, in KB) is a sixth of what 750 M doubles take.
    const auto t0 = std::chrono::steady_clock::now();
    Timed capped{conformance::runCommand("ulimit -v 1048576; " + std::string(KINEMA_CLI) + " info " + shellQuote(path)), 0};
    capped.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(capped.result.status, 2);
    EXPECT_EQ(capped.result.err, "kinema-cli info: " + path +
                                     ": animations[0].samplers[0]: input accessor 0: 750000000 elements from byte 0 need 3000000000 bytes; "
                                     "bufferView 0 has 8\n");
    EXPECT_LT(capped.seconds, 1.0);
}

TEST(BadInputCli, FilesOverKinemaMaxFileMbAreRefused)
{
    const std::string path = temp("bad", "big.gltf");
    write(path, animatedGltf("\"" + std::string(2 * 1024 * 1024, 'x') + "\""));
    const auto r = clitest::Result(conformance::runCommand("KINEMA_MAX_FILE_MB=1 " + std::string(KINEMA_CLI) + " info " + shellQuote(path)));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "kinema-cli info: " + path + ": the file is 2.00 MB, more than the 1.00 MB Kinema reads; set KINEMA_MAX_FILE_MB to read larger files\n");
    EXPECT_EQ(cli("info " + shellQuote(path)).status, 0);  // the default limit is 1 GB
}

TEST(BadInputCli, BadDataUriAndGlbChunkExitTwo)
{
    const std::string uri = temp("bad", "uri.gltf"), chunk = temp("bad", "chunk.glb");
    write(uri, animatedGltf("{}", 2, "data:application/octet-stream;base64,@@@@"));
    write(chunk, animatedGlb(2, 4000));
    const auto a = cli("info " + shellQuote(uri));
    EXPECT_EQ(a.status, 2);
    EXPECT_EQ(a.err, "kinema-cli info: " + uri +
                         ": buffers[0].uri: \"data:application/octet-stream;base64,@@@@\" is not a valid URI (its base64 data has '@' at character "
                         "0, which is not base64)\n");
    const auto b = cli("info " + shellQuote(chunk));
    EXPECT_EQ(b.status, 2);
    EXPECT_EQ(b.err, "kinema-cli info: " + chunk + ": GLB chunk 1: length 4000 runs past the end of the file\n");
}

TEST(BadInputCli, KinemaDocumentNestedTooDeepExitsTwo)
{
    const std::string path = temp("bad", "deep.kinema");
    write(path, R"({"format":"kinema","version":3,"scene":{"nodes":[]},"clips":[],"extras":)" + nestedObjects(50000) + "}");
    const Timed t = timed("info " + shellQuote(path));
    EXPECT_EQ(t.result.status, 2);
    EXPECT_EQ(t.result.err, "kinema-cli info: " + path + ": extras.a.a.a.a.a.a.a... (256 levels): JSON nested deeper than 256 levels (arrays and objects)\n");
    EXPECT_LT(t.seconds, 1.0);
}

}  // namespace
}  // namespace kinema
