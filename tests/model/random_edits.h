#pragma once
// Random small documents and random valid edits drawn from all of model/edits.h and
// model/blend_graph_edits.h, for the property tests of History (history_test.cpp) and of
// edits at scale (edit_property_test.cpp). Every edit is given arguments the edit accepts,
// so each returns a new valid document.
#include <array>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "model/document.h"
#include "model/edits.h"

namespace kinema::testing {

class Rng {
public:
    explicit Rng(unsigned seed) : gen_(seed) {}
    int between(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }
    std::size_t index(std::size_t size) { return static_cast<std::size_t>(between(0, static_cast<int>(size) - 1)); }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
    bool chance(double p) { return std::bernoulli_distribution(p)(gen_); }
    // Times on a 1/4 s grid, so moves and inserts often land exactly on other keys.
    double gridTime() { return 0.25 * between(-4, 24); }
    unsigned next() { return static_cast<unsigned>(gen_()); }

private:
    std::mt19937 gen_;
};

inline constexpr std::array<TangentMode, 6> kModes = {TangentMode::Auto, TangentMode::AutoClamped, TangentMode::Flat,
                                               TangentMode::Linear, TangentMode::Free, TangentMode::Broken};
inline constexpr std::array<Interpolation, 3> kInterpolations = {Interpolation::Constant, Interpolation::Linear,
                                                          Interpolation::Cubic};

// Deep copies: every Cow gets fresh storage, so operator== against a clone compares values
// all the way down instead of stopping at a shared pointer.
Track deepClone(const Track& track);
Document deepClone(const Document& doc);

Key randomKey(Rng& r, double time);
Curve randomCurve(Rng& r);
Quat randomUnitQuat(Rng& r);
QuatKey randomQuatKey(Rng& r, double time);
Track randomTrack(Rng& r, const Scene& scene);
Clip randomClip(Rng& r, const Scene& scene, std::string name);
std::string freshClipName(Rng& r, const Document& doc);
std::string freshGraphName(Rng& r, const Document& doc);
GraphNodeParams randomGraphParams(Rng& r, const Document& doc);
// Nodes 1..n with edges only from a lower to a higher id, so never a cycle.
BlendGraph randomGraph(Rng& r, const Document& doc, std::string name);
// 2-4 nodes, 2-3 clips (the first with a track), half the time a graph; valid.
Document randomDoc(Rng& r);

constexpr int kEditKinds = 33;
inline const char* const kEditNames[kEditKinds] = {
    "insertKey",     "insertKeyOnCurve", "deleteKeys",     "moveKeys",       "setKey",
    "setKeyValue",   "setKeySlopes",     "setTangentMode", "setInterpolation", "insertQuatKey",
    "deleteQuatKeys", "setQuatKey",      "setQuatInterpolation", "addTrack", "removeTrack",
    "renameTrack",   "addClip",          "removeClip",     "renameClip",     "setClipDuration",
    "addGraph",      "removeGraph",      "renameGraph",    "addGraphNode",   "removeGraphNode",
    "renameGraphNode", "setGraphNodeParams", "connect",   "disconnect",     "setClipFps",
    "setNodeName",   "setNodeRest",      "moveGraphNodes",
};

// Edit `kind` with valid arguments, or nothing when the document has nothing it applies to.
std::optional<Document> tryEdit(const Document& doc, Rng& r, int kind);
// A random edit that applies; counts it in `used` and names it in `label`.
Document randomEdit(const Document& doc, Rng& r, std::array<int, kEditKinds>& used, std::string& label);

}  // namespace kinema::testing
