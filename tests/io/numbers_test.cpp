// Numbers at the edges (issue 14, docs/IMPORT.md "Numbers"): NaN and infinities, equal key
// times, huge and tiny times, values beyond float32, tracks with one key or none. Each has
// one defined behaviour, refused, warned or written, and this file checks each.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "io/gltf_export.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "tests/io/bad_inputs.h"
#include "tests/model/repair_docs.h"

namespace kinema {
namespace {

using namespace test;
using badinput::animatedGltf;
using badinput::write;

std::string temp(const std::string& name)
{
    return ::testing::TempDir() + "/numbers-" + std::to_string(::getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "-" + name;
}

void replaceOnce(std::string& s, const std::string& from, const std::string& to)
{
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
}

Track translation(std::vector<Key> x, NodeId node = 1)
{
    Track t = makeTrack(node, TrackKind::Translation);
    Curve c;
    c.keys = std::move(x);
    t.curves[0] = std::move(c);
    return t;
}

std::string importMessage(const std::string& json)
{
    const std::string path = temp("in.gltf");
    write(path, json);
    try {
        importGltf(path);
    } catch (const ImportError& e) {
        return std::string(e.what()).substr(path.size() + 2);
    }
    return "(imported)";
}

const TrackExport* reportOf(const GltfExportReport& r, int node, const std::string& property)
{
    for (const TrackExport& t : r.tracks)
        if (t.node == node && t.property == property) return &t;
    return nullptr;
}

std::string allWarnings(const GltfExportReport& r)
{
    std::string s;
    for (const auto& w : r.warnings) s += w + "\n";
    return s;
}

// --- in files: refused ---

TEST(Numbers, GltfNonFiniteAndNonIncreasingTimesAreRefusedNamingAccessorAndIndex)
{
    // A NaN float32 in the output (bytes 0x7fc00000), infinity in the times.
    const float nanValues[8] = {0, 1, 0, std::numeric_limits<float>::quiet_NaN(), 0, 1, 2, 3};
    std::string bytes(reinterpret_cast<const char*>(nanValues), sizeof nanValues);
    EXPECT_EQ(importMessage(animatedGltf("{}", 2, "data:application/octet-stream;base64," + base64Encode(bytes))),
              "animations[0].samplers[0]: output accessor 1: element 0 is not a finite number");
    const float infTime[8] = {0, std::numeric_limits<float>::infinity(), 0, 0, 0, 1, 2, 3};
    bytes.assign(reinterpret_cast<const char*>(infTime), sizeof infTime);
    EXPECT_EQ(importMessage(animatedGltf("{}", 2, "data:application/octet-stream;base64," + base64Encode(bytes))),
              "animations[0].samplers[0]: input accessor 0: element 1 is not a finite number");
    // Equal times: a zero-length segment.
    const float equal[8] = {1, 1, 0, 0, 0, 1, 2, 3};
    bytes.assign(reinterpret_cast<const char*>(equal), sizeof equal);
    EXPECT_EQ(importMessage(animatedGltf("{}", 2, "data:application/octet-stream;base64," + base64Encode(bytes))),
              "animations[0].samplers[0]: input accessor 0: times not increasing at index 1");
}

TEST(Numbers, JsonNumbersBeyondDoubleAreRefused)
{
    std::string json = animatedGltf();
    replaceOnce(json, "\"name\":\"mover\"", "\"name\":\"mover\",\"translation\":[1e999,0,0]");
    EXPECT_NE(importMessage(json).find("not valid JSON"), std::string::npos) << importMessage(json);
    EXPECT_THROW(parseKinema(R"({"format":"kinema","version":3,"scene":{"nodes":[]},"clips":[{"name":"c","duration":1e999,"tracks":[]}]})", "x.kinema"),
                 LoadError);
}

TEST(Numbers, KinemaEqualKeyTimesAreRefusedWithTheirPath)
{
    const std::string text = R"({"format":"kinema","version":3,"scene":{"nodes":[{"id":1}]},"clips":[{"name":"c","duration":1,"tracks":[)"
                             R"({"node":1,"kind":"translation","curves":[{"keys":[{"time":0.5,"value":0},{"time":0.5,"value":1}]},{"keys":[]},{"keys":[]}]}]}]})";
    try {
        parseKinema(text, "eq.kinema");
        FAIL() << "equal times loaded";
    } catch (const LoadError& e) {
        EXPECT_STREQ(e.what(), "eq.kinema: clips[0].tracks[0].curves[0].keys[1].time: not greater than the previous key");
    }
}

TEST(Numbers, GltfCubicWithOneKeyIsWarnedAndPlaysAsAConstant)
{
    // One key at 0.5 s: in-tangent (0,0,0), value (1,2,3), out-tangent (0,0,0).
    const float data[10] = {0.5f, 0, 0, 0, 1, 2, 3, 0, 0, 0};
    std::string json = animatedGltf("{}", 1, "data:application/octet-stream;base64," +
                                                 base64Encode(std::string(reinterpret_cast<const char*>(data), sizeof data)));
    replaceOnce(json, "\"byteLength\":32", "\"byteLength\":40");
    replaceOnce(json, R"({"buffer":0,"byteOffset":0,"byteLength":8},{"buffer":0,"byteOffset":8,"byteLength":24})",
                R"({"buffer":0,"byteOffset":0,"byteLength":4},{"buffer":0,"byteOffset":4,"byteLength":36})");
    replaceOnce(json, "\"min\":[0],\"max\":[1]", "\"min\":[0.5],\"max\":[0.5]");
    replaceOnce(json, "\"count\":2,\"type\":\"VEC3\"", "\"count\":3,\"type\":\"VEC3\"");
    replaceOnce(json, "{\"input\":0,\"output\":1}", "{\"input\":0,\"output\":1,\"interpolation\":\"CUBICSPLINE\"}");
    const std::string path = temp("one.gltf");
    write(path, json);
    const GltfImport imported = importGltf(path);
    bool warned = false;
    for (const auto& w : imported.warnings) warned |= w.find("CUBICSPLINE with one key (glTF needs at least 2); it plays as a constant") != std::string::npos;
    EXPECT_TRUE(warned);
    const Curve& y = *imported.doc.clips[0]->tracks[0]->curves[1];
    ASSERT_EQ(y.keys.size(), 1u);
    EXPECT_EQ(y.keys[0].time, 0.5);
    EXPECT_EQ(y.keys[0].value, 2.0);
}

TEST(Numbers, AMatrixWithAZeroColumnImportsWithTheIdentityRotationAndSavesAndLoads)
{
    // Found by fuzz_gltf (fuzz/regressions/gltf/zero-scale-matrix.gltf): scale x = 0 made
    // the decomposed rotation NaN, saved as null, and the saved document did not load.
    const std::string path = temp("zero.gltf");
    write(path, R"({"asset":{"version":"2.0"},"nodes":[{"matrix":[0,0,0,0, 0,1,0,0, 0,0,1,0, 4,5,6,1]}]})");
    const GltfImport imported = importGltf(path);
    const Node& node = imported.doc.scene->nodes.at(0);
    EXPECT_EQ(node.rotation, Quat{});
    EXPECT_EQ(node.scale, glm::dvec3(0, 1, 1));
    EXPECT_EQ(node.translation, glm::dvec3(4, 5, 6));
    const std::string expected = path + ": nodes[0].matrix: a column of zero length (scale 0) has no rotation to decompose; the rotation is taken as the identity";
    EXPECT_NE(std::find(imported.warnings.begin(), imported.warnings.end(), expected), imported.warnings.end());
    const Document again = parseKinema(toKinemaJson(imported.doc), "saved.kinema");
    EXPECT_EQ(again.scene->nodes.at(0).rotation, Quat{});
}

// --- in documents (from edits): export warns, and skips what glTF cannot carry ---

TEST(Numbers, ExportSkipsATrackWithNanAndWarnsNamingClipNodeTrackAndKeyTime)
{
    Document doc = docWith({translation({key(0, 0), key(0.5, std::nan("")), key(1, 1)}), translation({key(0, 0), key(1, 2)}, 2)});
    const GltfExportReport r = exportGltf(doc, temp("nan.glb"));
    const TrackExport* bad = reportOf(r, 0, "translation");
    const TrackExport* good = reportOf(r, 1, "translation");
    ASSERT_TRUE(bad && good);
    EXPECT_TRUE(bad->skipped);
    EXPECT_FALSE(good->skipped);
    EXPECT_EQ(good->deviation, 0.0);
    EXPECT_NE(allWarnings(r).find("clip \"clip\", node 0 \"thing1\", track 0 (translation): non-finite at key 1 (0.5 s): 1 keys hold NaN or infinite "
                                  "numbers; no repair can guess what was meant: edit the keys"),
              std::string::npos)
        << allWarnings(r);
}

TEST(Numbers, ExportRefusesValuesBeyondFloat32NamingTheTrack)
{
    Document doc = docWith({translation({key(0, 0), key(1, 1e39)})});
    const std::string path = temp("big.glb");
    try {
        exportGltf(doc, path);
        FAIL() << "1e39 exported";
    } catch (const GltfExportError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": clip \"clip\", node 0 \"thing1\", translation: a key time or value is too large for float32 (beyond 3.4e38)");
    }
}

TEST(Numbers, HugeTimesExportExactlyInCubicModeAndAreRefusedBySamplingAtOnce)
{
    Document doc = docWith({translation({key(0, 0, Interpolation::Linear), key(1e30, 1, Interpolation::Linear)})});
    const GltfExportReport cubic = exportGltf(doc, temp("huge.glb"));
    ASSERT_EQ(cubic.tracks.size(), 1u);
    EXPECT_EQ(cubic.tracks[0].interpolation, "LINEAR");
    EXPECT_EQ(cubic.tracks[0].keys, 2u);
    GltfExportOptions linear;
    linear.mode = gltf::ExportMode::Linear;
    const std::string path = temp("huge-linear.glb");
    try {
        exportGltf(doc, path, linear);
        FAIL() << "sampled 1e30 s at 30 fps";
    } catch (const GltfExportError& e) {
        EXPECT_NE(std::string(e.what()).find(path + ": clip \"clip\", node 0 \"thing1\", translation: sampling 1000000000000000019884624838656.000000 s"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("would write more than 10000000 keys"), std::string::npos) << e.what();
    }
}

TEST(Numbers, TinySegmentsKeepStrictlyIncreasingFloat32Times)
{
    // 1e-9 s apart near 1 s: float32 cannot tell them apart (its step there is 6e-8), so
    // the second key moves to the next float32 time and stays after the first.
    Document doc = docWith({translation({key(0, 0, Interpolation::Linear), key(1, 1, Interpolation::Linear), key(1 + 1e-9, 2, Interpolation::Linear)})});
    const std::string path = temp("tiny.gltf");
    exportGltf(doc, path);
    const GltfImport back = importGltf(path);
    const Curve& x = *back.doc.clips[0]->tracks[0]->curves[0];
    ASSERT_EQ(x.keys.size(), 3u);
    EXPECT_EQ(x.keys[1].time, 1.0);
    EXPECT_EQ(x.keys[2].time, static_cast<double>(std::nextafter(1.0f, 2.0f)));
}

TEST(Numbers, OneKeyIsAHeldStepAndNoKeysIsSkipped)
{
    Track empty = makeTrack(2, TrackKind::Scale);
    Document doc = docWith({translation({key(0.25, 3)}), std::move(empty)});
    doc.clips[0].edit().duration = 1;
    const GltfExportReport r = exportGltf(doc, temp("one.glb"));
    const TrackExport* one = reportOf(r, 0, "translation");
    const TrackExport* none = reportOf(r, 1, "scale");
    ASSERT_TRUE(one && none);
    EXPECT_EQ(one->interpolation, "STEP");
    EXPECT_EQ(one->keys, 2u);  // the key, and a held key at the clip's end (1 s)
    EXPECT_EQ(one->deviation, 0.0);
    EXPECT_TRUE(none->skipped);
    EXPECT_EQ(none->notes.back(), "no keys");
}

}  // namespace
}  // namespace kinema
