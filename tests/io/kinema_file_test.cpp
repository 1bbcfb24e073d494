// .kinema documents: round trips and every kind of bad document, each with the message
// that names the JSON path and the reason.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstring>
#include <limits>
#include <stdexcept>
#include <iterator>

#include "io/kinema_file.h"
#include "model/edits.h"
#include "model/evaluate.h"

namespace kinema {
namespace {

const std::string kDemo = std::string(KINEMA_SOURCE_DIR) + "/resources/demo.kinema";

std::string errorOf(const std::string& text)
{
    try {
        parseKinema(text, "bad.kinema");
    } catch (const LoadError& e) {
        return e.what();
    }
    return "(loaded without error)";
}

// A small valid document as JSON, to break one field at a time.
nlohmann::json validJson()
{
    return nlohmann::json::parse(R"({
      "format": "kinema", "version": 2,
      "scene": {"nodes": [{"id": 1, "name": "root"}, {"id": 2, "name": "arm", "parent": 1}]},
      "clips": [
        {"name": "a", "duration": 1, "tracks": []},
        {"name": "b", "duration": 2, "tracks": [
          {"node": 2, "kind": "translation", "curves": [
            {"keys": [{"time": 0, "value": 0}, {"time": 1, "value": 1}]},
            {"keys": []},
            {"keys": [{"time": 0, "value": 0}, {"time": 0.5, "value": 2}, {"time": 1, "value": 1},
                      {"time": 2, "value": 3}]}]},
          {"node": 1, "kind": "rotation", "interpolation": "linear",
           "keys": [{"time": 0, "value": [0, 0, 0, 1]}, {"time": 1, "value": [0, 0, 1, 0]}]}]}]
    })");
}

TEST(KinemaFile, DemoLoadsAndRoundTripsExactly)
{
    const Document demo = loadKinema(kDemo);
    ASSERT_EQ(demo.clips.size(), 3u);
    const Document again = parseKinema(toKinemaJson(demo), "again");
    EXPECT_EQ(again, demo);
}

// The writer formats numbers itself (it streams the document instead of building a JSON
// tree): every double comes back bit for bit, whatever its size, and names with quotes,
// backslashes and control characters stay what they were.
TEST(KinemaFile, EveryDoubleAndEveryNameComesBackExactly)
{
    Document doc = parseKinema(validJson().dump(), "valid");
    const double values[] = {0.1, -0.0, 5e-324, 2.2250738585072014e-308, 1e300, -1.7976931348623157e308, 123456789.0,
                             1.0 / 3.0, 4.35, 1e21, 1e-7, 100.0};
    double t = 0;
    for (double v : values) {
        doc = insertKey(doc, {1, 0, 2}, Key{t += 0.125, v, v, -v, Interpolation::Cubic, TangentMode::Broken});
    }
    doc = renameClip(doc, 0, "quote \" back \\ tab \t bell \a é");
    const std::string text = toKinemaJson(doc);
    EXPECT_TRUE(nlohmann::json::accept(text));
    const Document again = parseKinema(text, "again");
    EXPECT_EQ(again, doc);
    const auto& keys = again.clips[1]->tracks[0]->curves[2]->keys;
    std::size_t found = 0;
    for (double v : values)
        for (const Key& k : keys)
            if (std::memcmp(&k.value, &v, sizeof v) == 0 && k.outSlope == -v) ++found;  // -0.0 keeps its sign
    EXPECT_EQ(found, std::size(values));
    EXPECT_EQ(again.clips[0]->name, "quote \" back \\ tab \t bell \a é");
}

TEST(KinemaFile, SaveThenLoadGivesTheSameDocument)
{
    Document doc = parseKinema(validJson().dump(), "valid");
    // Values that need all 17 digits, and slopes of a free key.
    doc = setKey(doc, {1, 0, 0}, 1, Key{1.0000000000000002, 0.1 + 0.2, -1.0 / 3.0, -1.0 / 3.0, Interpolation::Cubic, TangentMode::Free});
    const std::string path = ::testing::TempDir() + "/roundtrip.kinema";
    saveKinema(doc, path);
    EXPECT_EQ(loadKinema(path), doc);
}

TEST(KinemaFile, DerivedSlopesAreRecomputedOnLoad)
{
    nlohmann::json j = validJson();
    // An auto-clamped key written with a wrong slope: the mode wins.
    j["clips"][1]["tracks"][0]["curves"][2]["keys"][1]["in"] = 99;
    j["clips"][1]["tracks"][0]["curves"][2]["keys"][1]["out"] = 99;
    const Document doc = parseKinema(j.dump(), "x");
    const Key& k = doc.clips[1]->tracks[0]->curves[2]->keys[1];
    EXPECT_EQ(k.inSlope, 0.0);  // 0 -> 2 -> 1 makes key 1 a local maximum: flat
    EXPECT_EQ(k.outSlope, 0.0);
}

TEST(KinemaFile, MissingField)
{
    nlohmann::json j = validJson();
    j["clips"][1]["tracks"][0]["curves"][0]["keys"][1].erase("value");
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: clips[1].tracks[0].curves[0].keys[1].value: missing");
    j = validJson();
    j["clips"][0].erase("duration");
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: clips[0].duration: missing");
}

TEST(KinemaFile, WrongType)
{
    nlohmann::json j = validJson();
    j["clips"][1]["tracks"][0]["curves"][2]["keys"][0]["time"] = "zero";
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: clips[1].tracks[0].curves[2].keys[0].time: expected a number, got a string");
    j = validJson();
    j["clips"][1]["tracks"] = nlohmann::json::object();
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: clips[1].tracks: expected an array, got an object");
    j = validJson();
    j["clips"][1]["tracks"][0]["kind"] = "position";
    EXPECT_EQ(errorOf(j.dump()),
              "bad.kinema: clips[1].tracks[0].kind: \"position\" is not one of translation, scale, euler, rotation, weights, property");
}

TEST(KinemaFile, NewerVersionIsRefused)
{
    nlohmann::json j = validJson();
    j["version"] = 5;
    EXPECT_EQ(errorOf(j.dump()),
              "bad.kinema: version: format version 5 is newer than this Kinema reads (4): open it with a newer Kinema");
}

TEST(KinemaFile, NonIncreasingKeyTimes)
{
    nlohmann::json j = validJson();
    j["clips"][1]["tracks"][0]["curves"][2]["keys"][2]["time"] = 0.5;  // equal to the previous key
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: clips[1].tracks[0].curves[2].keys[2].time: not greater than the previous key");
    j = validJson();
    j["clips"][1]["tracks"][1]["keys"][1]["time"] = -1;
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: clips[1].tracks[1].keys[1].time: not greater than the previous key");
}

TEST(KinemaFile, NotANumber)
{
    // JSON has no NaN: a writer that had one wrote null, and 1e999 overflows to infinity.
    nlohmann::json j = validJson();
    j["clips"][1]["tracks"][0]["curves"][0]["keys"][0]["value"] = nullptr;
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: clips[1].tracks[0].curves[0].keys[0].value: expected a number, got null");
    std::string text = validJson().dump();
    const std::string from = "\"duration\":2";
    text.replace(text.find(from), from.size(), "\"duration\":1e999");
    EXPECT_EQ(errorOf(text), "bad.kinema: not valid JSON: number overflow parsing '1e999'");
}

// The other side of NotANumber: a document holding an infinity or a NaN is not written at
// all (the writer used to write null, which the reader refuses: a save that could not be
// opened again, as fuzz_bvh's "Frame Time: 1e130" did). The refusal names the key, and a
// save leaves the file that was there.
TEST(KinemaFile, ANumberJsonCannotHoldIsNotWrittenAndTheOldFileStays)
{
    const Document good = parseKinema(validJson().dump(), "valid");
    const std::string path = ::testing::TempDir() + "/not-finite.kinema";
    saveKinema(good, path);
    const auto refusal = [&](const Document& doc) -> std::string {
        try {
            saveKinema(doc, path);
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return "(written)";
    };
    // The edits refuse such values (setKey: "key value is not a finite number"); a repair or
    // an importer that missed one is what this guards against.
    Document inf = good;
    inf.clips[1].edit().tracks[0].edit().curves[0].edit().keys[1].value = std::numeric_limits<double>::infinity();
    EXPECT_EQ(refusal(inf), "clip \"b\", track 0 (translation of \"arm\"), curve x, key 1: value is not a finite number; "
                            "a .kinema file cannot hold it, so the document is not written");
    Document nanRest = good;
    nanRest.scene.edit().nodes[1].translation.y = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(refusal(nanRest), "node 1 (\"arm\"): rest pose is not finite; a .kinema file cannot hold it, so the document is not written");
    EXPECT_EQ(loadKinema(path), good);  // untouched by either refusal
}

TEST(KinemaFile, OtherBadDocuments)
{
    EXPECT_EQ(errorOf("{\"format\": \"kinema\",\n \"version\": 2,,}"), "bad.kinema: not valid JSON at line 2, column 15");
    EXPECT_EQ(errorOf("{\"format\": \"gltf\"}"), "bad.kinema: format: missing or not \"kinema\": this is not a Kinema document");
    nlohmann::json j = validJson();
    j["clips"][1]["tracks"][0]["node"] = 7;
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: clips[1].tracks[0].node: no node with id 7");
    j = validJson();
    j["clips"][1]["name"] = "a";
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: clips[1].name: \"a\" is used by an earlier clip");
    j = validJson();
    j["clips"][1]["tracks"][0]["curves"].erase(1);
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: clips[1].tracks[0].curves: a translation track needs 3 curves, not 2");
    j = validJson();
    j["scene"]["nodes"][1]["id"] = 1;
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: scene.nodes[1].id: id 1 is used twice");
    j = validJson();
    j["scene"]["nodes"][0]["parent"] = 2;  // root <-> arm
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: node 0 (\"root\"): is its own ancestor");
    j = validJson();
    j["clips"][1]["tracks"][1]["keys"][0]["value"] = {0, 0, 0, 0};
    EXPECT_EQ(errorOf(j.dump()), "bad.kinema: clips[1].tracks[1].keys[0].value: a zero quaternion is not a rotation");
}

TEST(KinemaFile, MissingFileNamesIt)
{
    try {
        loadKinema("/nonexistent/lamp.kinema");
        FAIL() << "loaded a file that does not exist";
    } catch (const LoadError& e) {
        EXPECT_EQ(std::string(e.what()), "/nonexistent/lamp.kinema: cannot open: No such file or directory");
    }
}

TEST(KinemaFile, Version1IsMigrated)
{
    // The pre-release layout: nodes by index, parents as indices, tracks with nodeIndex.
    const char* v1 = R"({"format": "kinema", "version": 1,
      "scene": {"nodes": [{"name": "root", "parent": -1}, {"name": "arm", "parent": 0}]},
      "clips": [{"name": "lift", "duration": 1, "tracks": [
        {"nodeIndex": 1, "kind": "translation", "curves": [
          {"keys": [{"time": 0, "value": 0, "interpolation": "linear"}, {"time": 1, "value": 2}]},
          {"keys": []}, {"keys": []}]}]}]})";
    const Document doc = parseKinema(v1, "old.kinema");
    ASSERT_EQ(doc.scene->nodes.size(), 2u);
    EXPECT_EQ(doc.scene->nodes[0].id, 1u);
    EXPECT_EQ(doc.scene->nodes[0].parent, kNoNode);
    EXPECT_EQ(doc.scene->nodes[1].parent, 1u);
    EXPECT_EQ(doc.clips[0]->tracks[0]->node, 2u);
    // The migrated clip still moves the arm: halfway along a linear 0 -> 2 is 1.
    const Pose pose = sampleClip(*doc.scene, *doc.clips[0], 0.5);
    EXPECT_DOUBLE_EQ(pose.nodes[1].translation.x, 1.0);
    // Saved again, it is a current-version document that loads to the same thing.
    const nlohmann::json saved = nlohmann::json::parse(toKinemaJson(doc));
    EXPECT_EQ(saved["version"], kKinemaFormatVersion);
    EXPECT_EQ(parseKinema(saved.dump(), "new.kinema"), doc);

    const std::string bad = std::string(v1).replace(std::string(v1).find("\"nodeIndex\": 1"), 14, "\"nodeIndex\": 5");
    EXPECT_EQ(errorOf(bad), "bad.kinema: clips[0].tracks[0].nodeIndex: not the index of a node");
}

}  // namespace
}  // namespace kinema
