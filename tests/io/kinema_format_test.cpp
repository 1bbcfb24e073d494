// .kinema format versions (docs/FILE_FORMAT.md): hand-written files of versions 1, 2 and 3
// in tests/data/kinema load to the values written in them (hand-calculated where a curve is
// sampled), and format 4's key columns round-trip and report bad columns by JSON path,
// whether the reader takes tracks as they are parsed (files the writer wrote) or from the
// whole tree (any other key order).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "io/kinema_file.h"
#include "model/edits.h"
#include "model/evaluate.h"
#include "model/tangents.h"

namespace kinema {
namespace {

const std::string kData = std::string(KINEMA_SOURCE_DIR) + "/tests/data/kinema/";

std::string errorOf(const std::string& text)
{
    try {
        parseKinema(text, "bad.kinema");
    } catch (const LoadError& e) {
        return e.what();
    }
    return "(loaded without error)";
}

TEST(KinemaFormat, Version1FileIsMigrated)
{
    const Document doc = loadKinema(kData + "v1.kinema");
    ASSERT_EQ(doc.scene->nodes.size(), 2u);
    EXPECT_EQ(doc.scene->nodes[0].id, 1u);  // node i gets id i + 1
    EXPECT_EQ(doc.scene->nodes[1].parent, 1u);
    EXPECT_EQ(doc.scene->nodes[0].translation.y, 1.0);
    const Track& t = *doc.clips.at(0)->tracks.at(0);
    EXPECT_EQ(t.node, 2u);
    EXPECT_EQ(doc.clips[0]->fps, 24.0);
    EXPECT_DOUBLE_EQ(evaluate(*t.curves[0], 0.5), 1.0);  // linear 0 -> 4 over 2 s
    EXPECT_EQ(evaluate(*t.curves[2], 0.5), 1.0);         // constant until the next key
    EXPECT_EQ(evaluate(*t.curves[2], 1.5), 3.0);         // held after the last key
}

TEST(KinemaFormat, Version2FileKeepsIdsAndSlopes)
{
    const Document doc = loadKinema(kData + "v2.kinema");
    EXPECT_EQ(doc.clips.at(0)->id, 3u);
    EXPECT_EQ(doc.scene->nodes.at(1).scale.x, 2.0);
    const Track& rotation = *doc.clips[0]->tracks.at(0);
    // slerp from identity to 180 degrees about z, half way: 90 degrees about z.
    const Quat q = evaluate(*rotation.rotation, 0.5);
    EXPECT_NEAR(q.z, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(q.w, std::sqrt(0.5), 1e-12);
    const Curve& opacity = *doc.clips[0]->tracks.at(1)->curves.at(0);
    EXPECT_EQ(opacity.keys[0].inSlope, 2.0);  // a free key given one slope uses it for both
    EXPECT_EQ(opacity.keys[1].inSlope, -3.0);
    EXPECT_EQ(opacity.keys[1].outSlope, 5.0);
    // Hermite at s = 0.5, td = 1: 0.5 * 1 + 0.125 * 2 + 0.5 * 0 - 0.125 * (-3) = 1.125.
    EXPECT_DOUBLE_EQ(evaluate(opacity, 0.5), 1.125);
}

TEST(KinemaFormat, Version3FileHasGraphs)
{
    const Document doc = loadKinema(kData + "v3.kinema");
    ASSERT_EQ(doc.graphs.size(), 1u);
    EXPECT_EQ(doc.graphs[0]->nodes.size(), 4u);
    EXPECT_EQ(doc.clips.at(0)->tracks.at(0)->order, EulerOrder::ZYX);
    EXPECT_DOUBLE_EQ(evaluate(*doc.clips[0]->tracks[0]->curves[0], 0.5), 0.75);
}

TEST(KinemaFormat, EveryOldVersionSavesAsVersion4AndLoadsTheSame)
{
    for (const char* file : {"v1.kinema", "v2.kinema", "v3.kinema"}) {
        const Document doc = loadKinema(kData + file);
        const std::string text = toKinemaJson(doc);
        EXPECT_EQ(nlohmann::json::parse(text)["version"], 4) << file;
        EXPECT_EQ(parseKinema(text, file), doc) << file;
    }
}

// A document with every kind of column: mixed interpolations and tangents, shared and
// separate times, quaternion tangents, empty curves.
Document mixed()
{
    Document doc = loadKinema(kData + "v2.kinema");
    doc = insertKey(doc, {0, 1, 0}, Key{0.5, 0.25, 0, 0, Interpolation::Linear, TangentMode::Auto});
    Track move = makeTrack(9, TrackKind::Translation);
    for (std::size_t c = 0; c < 3; ++c) {
        Curve curve;
        for (int k = 0; k < 40; ++k)
            curve.keys.push_back({k / 30.0, std::sin(k * 0.1 + static_cast<double>(c)), 0, 0, Interpolation::Linear, TangentMode::Linear});
        updateTangents(curve);  // as every edit leaves a curve: derived slopes match their modes
        move.curves[c] = curve;
    }
    doc = addTrack(doc, 0, move);
    Track scale = makeTrack(7, TrackKind::Scale);
    scale.curves[1] = Curve{{Key{0, 1, 0.5, 0.5, Interpolation::Cubic, TangentMode::Free}}};
    doc = addTrack(doc, 0, scale);
    Track spin = makeTrack(7, TrackKind::QuatRotation);
    QuatCurve q;
    q.interpolation = Interpolation::Cubic;
    q.keys = {QuatKey{0, Quat{0, 0, 0, 1}, Quat{0, 0, 0, 0}, Quat{0, 0.5, 0, 0}},
              QuatKey{1, Quat{0, std::sqrt(0.5), 0, std::sqrt(0.5)}, Quat{0, 0.25, 0, -0.25}, Quat{0, 0, 0, 0}}};
    spin.rotation = q;
    doc = addTrack(doc, 0, spin);
    return doc;
}

TEST(KinemaFormat, Version4ColumnsRoundTripExactly)
{
    const Document doc = mixed();
    const std::string text = toKinemaJson(doc);
    const nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_EQ(j["version"], 4);
    const auto& tracks = j["clips"][0]["tracks"];
    // The translation's three curves share their times: written once, on the track.
    EXPECT_EQ(tracks[2]["time"].size(), 40u);
    EXPECT_FALSE(tracks[2]["curves"][0].contains("time"));
    EXPECT_EQ(tracks[2]["curves"][0]["interpolation"], "linear");
    EXPECT_FALSE(tracks[2]["curves"][0].contains("in"));  // linear tangents are recomputed on load
    // The opacity curve now mixes modes: a name per key, and slopes.
    EXPECT_EQ(tracks[1]["curves"][0]["tangent"], nlohmann::json({"free", "auto", "broken"}));
    EXPECT_EQ(tracks[1]["curves"][0]["in"].size(), 3u);
    EXPECT_EQ(tracks[4]["value"].size(), 8u);  // quaternion x, y, z, w per key
    const Document again = parseKinema(text, "again");
    for (std::size_t t = 0; t < doc.clips[0]->tracks.size(); ++t)
        EXPECT_EQ(*again.clips[0]->tracks[t], *doc.clips[0]->tracks[t]) << "track " << t << "\n" << tracks[t].dump();
    EXPECT_EQ(again, doc);
    // The same document with its keys in another order goes through the whole-tree path.
    EXPECT_EQ(parseKinema(j.dump(), "sorted"), doc);
}

// Each bad column, both as the writer orders the file (tracks read while parsing) and with
// the keys sorted (nlohmann's dump: "clips" before "format"), gives the same message.
void expectError(const std::function<void(nlohmann::json&)>& breakIt, const std::string& message)
{
    nlohmann::json j = nlohmann::json::parse(toKinemaJson(mixed()));
    breakIt(j);
    EXPECT_EQ(errorOf(j.dump()), message) << "sorted keys";
    // The writer's order: format, version, scene first.
    std::string ordered = "{\"format\": \"kinema\", \"version\": 4, \"scene\": " + j["scene"].dump();
    for (const auto& [key, value] : j.items())
        if (key != "format" && key != "version" && key != "scene") ordered += ", \"" + key + "\": " + value.dump();
    EXPECT_EQ(errorOf(ordered + "}"), message) << "writer's order";
}

TEST(KinemaFormat, BadColumnsNameTheirPath)
{
    expectError([](nlohmann::json& j) { j["clips"][0]["tracks"][2]["time"][3] = 0.0; },
                "bad.kinema: clips[0].tracks[2].time[3]: not greater than the previous key");
    expectError([](nlohmann::json& j) { j["clips"][0]["tracks"][2]["curves"][1]["value"][7] = nullptr; },
                "bad.kinema: clips[0].tracks[2].curves[1].value[7]: expected a number, got null");
    expectError([](nlohmann::json& j) { j["clips"][0]["tracks"][2]["curves"][1]["value"].erase(0); },
                "bad.kinema: clips[0].tracks[2].curves[1].value: has 39 numbers; clips[0].tracks[2].time has 40 keys");
    expectError([](nlohmann::json& j) { j["clips"][0]["tracks"][2]["curves"][0]["value"] = "many"; },
                "bad.kinema: clips[0].tracks[2].curves[0].value: expected an array of numbers, got a string");
    expectError([](nlohmann::json& j) { j["clips"][0]["tracks"][2].erase("time"); },
                "bad.kinema: clips[0].tracks[2].curves[0].time: missing");
    expectError([](nlohmann::json& j) { j["clips"][0]["tracks"][1]["curves"][0]["tangent"][1] = "smooth"; },
                "bad.kinema: clips[0].tracks[1].curves[0].tangent[1]: \"smooth\" is not one of auto, auto-clamped, flat, linear, free, broken");
    expectError([](nlohmann::json& j) { j["clips"][0]["tracks"][1]["curves"][0]["interpolation"] = {"linear"}; },
                "bad.kinema: clips[0].tracks[1].curves[0].interpolation: expected a name or an array of 3 names");
    expectError([](nlohmann::json& j) { j["clips"][0]["tracks"][4]["value"].erase(7); },
                "bad.kinema: clips[0].tracks[4].value: has 7 numbers; clips[0].tracks[4].time has 2 keys, so 8 are needed");
    expectError([](nlohmann::json& j) { j["clips"][0]["tracks"][4]["value"] = {0, 0, 0, 1, 0, 0, 0, 0}; },
                "bad.kinema: clips[0].tracks[4].value: key 1: a zero quaternion is not a rotation");
    expectError([](nlohmann::json& j) { j["clips"][0]["tracks"][4]["in"][2] = true; },
                "bad.kinema: clips[0].tracks[4].in[2]: expected a number, got a boolean");
}

TEST(KinemaFormat, Float32TracksComeBackBitForBitInTheirShortForm)
{
    // Every finite float pattern class: random bit patterns (denormals, huge, tiny), and the
    // extremes. Values are float32 values held in doubles, as an import gives them.
    std::mt19937 rng(4);
    std::vector<double> values = {1.4e-45f, 1.17549435e-38f, 3.4028235e38f, -0.0f, 0.1f, 1.0f / 3.0f};
    while (values.size() < 2000) {
        const std::uint32_t bits = static_cast<std::uint32_t>(rng());
        float f;
        std::memcpy(&f, &bits, sizeof f);
        if (std::isfinite(f)) values.push_back(f);
    }
    Document doc = loadKinema(kData + "v2.kinema");
    Track weights = makeTrack(9, TrackKind::Property);
    weights.property = ".material.opacity";
    Curve curve;
    for (std::size_t k = 0; k < values.size(); ++k)
        curve.keys.push_back({static_cast<double>(static_cast<float>(k) * 0.25f), values[k], values[k], values[values.size() - 1 - k],
                              Interpolation::Cubic, TangentMode::Broken});
    weights.curves[0] = curve;
    doc = addTrack(doc, 0, weights);
    const std::string text = toKinemaJson(doc);
    const nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_EQ(j["clips"][0]["tracks"][2]["float32"], true);
    EXPECT_NE(text.find("0.1,"), std::string::npos) << "0.1f is written as 0.1, not 0.10000000149011612";
    const Document again = parseKinema(text, "f32");
    const auto& keys = again.clips[0]->tracks[2]->curves[0]->keys;
    ASSERT_EQ(keys.size(), values.size());
    std::size_t exact = 0;
    for (std::size_t k = 0; k < values.size(); ++k)
        exact += std::memcmp(&keys[k].value, &values[k], sizeof(double)) == 0 && keys[k].outSlope == values[values.size() - 1 - k];
    EXPECT_EQ(exact, values.size());
    EXPECT_EQ(again, doc);
}

TEST(KinemaFormat, NumbersOfEveryJsonKindReadInColumns)
{
    // Integers, negative integers and exponents in a packed column read as the same doubles.
    const Document doc = mixed();
    nlohmann::json j = nlohmann::json::parse(toKinemaJson(doc));
    j["clips"][0]["tracks"][1].erase("float32");  // else its numbers are rounded to float32
    auto& value = j["clips"][0]["tracks"][1]["curves"][0]["value"];
    value = nlohmann::json::array({1, -2, 3e-1});
    const Document back = parseKinema(j.dump(), "kinds");
    const auto& keys = back.clips[0]->tracks[1]->curves[0]->keys;
    EXPECT_EQ(keys[0].value, 1.0);
    EXPECT_EQ(keys[1].value, -2.0);
    EXPECT_EQ(keys[2].value, 0.3);
}

}  // namespace
}  // namespace kinema
