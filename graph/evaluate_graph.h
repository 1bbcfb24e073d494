#pragma once
// Evaluation of a blend graph at time t, as three.js r187's AnimationMixer plays the
// equivalent actions (docs/BLEND-GRAPHS.md). A graph is validated and then built into a
// runtime form: the list of paths from the output to each Clip node it reaches, in
// depth-first order (input a before b, base before layer, masked before rest). Each path
// is one three.js AnimationAction: its weight is the product of the crossfade and additive
// factors on the way, its clip time comes from the Clip node's start, speed, loop and trim
// (and a warped crossfade's time scale ramp), it is additive below an Additive node's
// layer input, and a Mask limits it to some scene nodes. Evaluation accumulates the paths'
// values per property as PropertyMixer does (graph/mix.h), filling with the rest pose
// where the weights sum below 1 and adding the additive ones last.
//
// evaluate() is const and pure; its working buffers, and each path's playback cursors,
// are the caller's GraphScratch. Tracks are sampled by the playback runtime
// (model/playback.h), whose value for a curve without keys is the rest value.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "graph/mix.h"
#include "graph/mix_batch.h"
#include "model/blend_graph.h"
#include "model/document.h"
#include "model/evaluate.h"
#include "model/playback.h"
#include "model/pose.h"

namespace kinema {

struct GraphPath;

// One path's part in a frame of the fused evaluation (graph/evaluate_fused.cpp).
struct FusedStep {
    const double* values = nullptr;  // the path's sampled clip
    const GraphPath* path = nullptr;
    double w = 0;        // the path's weight
    double t = 0;        // a normal path's w / W once it is added (its mix factor)
    bool first = false;  // it starts its sum (accumulate's weight == 0 case)
};

// How the fused pass reads the paths' sampled values. Clips of one rig built alike put
// each property at the same place in every path's values; then
// - vectors: every path's translations and scales fill values[vectorBegin, + vectorLanes)
//   at the same offsets, and the pass mixes that run as one array of numbers
//   (mixLanesBatch) before it places them (otherwise each path's are gathered into a
//   run in op order first);
// - rotations: every path's rotation op r is the quaternion at rotationBegin + 4 r, and
//   the slerps read them where they were sampled.
// Otherwise the pass gathers them by op. Either way the results are the same, to the bit.
// vectorSlots, restLanes and the additive paths' refLanes are placed in the run either way.
struct FusedLayout {
    bool vectors = false;
    std::uint32_t vectorBegin = 0, vectorLanes = 0;
    std::vector<std::uint32_t> vectorSlots;  // per vector op: its numbers' place in the run
    std::vector<double> restLanes;           // per number of the run: its target's rest value
    bool rotations = false;
    std::uint32_t rotationBegin = 0;
    std::vector<double> restRotations;  // per rotation op: its node's rest rotation (x, y, z, w)
};

struct GraphScratch {
    std::vector<PlaybackContext> playback;  // one per path: its clip's cursors
    std::vector<MixedVec3> translation, scale;
    std::vector<MixedQuat> rotation;
    std::vector<std::vector<MixedScalar>> weights;
    std::vector<std::vector<std::pair<std::string, MixedScalar>>> properties;
    // The fused evaluation's paths of the frame, and its sums by rotation op.
    std::vector<FusedStep> normal, additive;
    std::vector<LanePart> normalLanes, additiveLanes;
    std::vector<double> vectorLanes;   // the mixed run of translations and scales
    std::vector<double> vectorGather;  // the frame's paths' runs, where they are gathered
    std::vector<double> quatValues;   // one path's rotations, gathered (x, y, z, w each)
    std::vector<Quat> quatAccu, quatAdd, quatIn;
    SlerpBatch slerps;
};

// One value a path mixes each frame, resolved when the graph is built: the track's kind,
// its scene node, where its values are in the sampled clip, and its track index (for an
// additive reference). Tracks outside the scene, empty ones and masked-out nodes have none.
struct MixOp {
    enum Kind : unsigned char { Translation, Scale, Rotation, Weights, Property } kind = Translation;
    std::uint32_t node = 0;
    std::uint32_t offset = 0;
    std::uint32_t size = 0;
    std::uint32_t track = 0;
};

// One factor of a path's weight.
struct PathFactor {
    enum Kind : unsigned char { CrossfadeA, CrossfadeB, Additive } kind = Additive;
    std::size_t node = 0;    // index in the graph's nodes
    double timeScale = 1;    // the node sees graph time * timeScale
};

struct GraphPath {
    std::size_t clipNode = 0;  // index in the graph's nodes
    std::size_t clip = 0;      // index in the document's clips
    double timeScale = 1;      // product of the TimeScale nodes above
    std::vector<PathFactor> factors;
    std::vector<std::size_t> edges;  // indices in the graph's edges, from the Output down
    bool additive = false;
    double referenceTime = 0;  // additive: the innermost Additive node's
    std::vector<char> mask;    // by scene node index; empty: every node
    // A warped timed crossfade directly above: its node index and which side this is.
    long warpNode = -1;
    bool incoming = false;
    double otherDuration = 0;  // the other side's clip duration
    // Runtime data.
    double duration = 0;       // the played span: trimmed length or the clip's three.js duration
    double trimStart = 0;
    ClipBinding binding;
    PlaybackClip playback;                    // the clip's runtime form (model/playback.h)
    std::vector<glm::dvec3> refVec;           // per track, additive translation/scale reference
    std::vector<Quat> refQuatInverse;         // per track, conj(normalize(reference rotation))
    std::vector<Quat> refRotationOps;         // additive: the same per rotation op, in op order
    std::vector<double> refLanes;             // additive: refVec per number of the fused pass's run
    // Per translation and scale op (kinds Translation, Scale): its offset in the sampled
    // values and its target, 2 * node + (1 for a scale); per rotation op, its offset and
    // node.
    std::vector<std::uint32_t> vectorOffsets, vectorTargets, rotationOffsets, rotationNodes;
    std::vector<std::vector<double>> refScalars;  // per track, weights/property reference
    std::vector<MixOp> ops;             // by kind (in MixOp::Kind's order), then track
    std::uint32_t kindEnd[5] = {};      // ops of kind k are [kindEnd[k - 1], kindEnd[k])
};

// A clip's length as three.js plays it from exported glTF: the later of its duration and
// its last key (io/gltf_export.h adds a held key at the duration).
double playDuration(const Clip& clip);

struct GraphEvaluatorOptions {
    // Evaluate graphs whose paths all mix the same TRS properties in one pass over them
    // (graph/evaluate_fused.cpp), with the same results to the bit; false: always the
    // general pass over each path (tests compare the two).
    bool fuse = true;
};

class GraphEvaluator {
public:
    // Throws GraphError (graph/validate_graph.h) if the graph is not valid for `doc`.
    GraphEvaluator(const Document& doc, const BlendGraph& graph, GraphEvaluatorOptions options = {});

    Pose evaluate(double t) const;
    void evaluate(double t, GraphScratch& scratch, Pose& out) const;

    // The weight of path `p` at graph time t, and the clip time it plays.
    double pathWeight(const GraphPath& p, double t) const;
    // One factor of a path's weight at graph time t (pathWeight is their product).
    double factorWeight(const PathFactor& f, double t) const;
    double pathClipTime(const GraphPath& p, double t) const;

    const std::vector<GraphPath>& paths() const { return paths_; }
    const BlendGraph& graph() const { return graph_; }
    const Document& document() const { return doc_; }
    // Scene indices of the nodes some path animates, ascending.
    std::vector<int> animatedNodes() const;
    // Whether evaluate uses the fused pass (see GraphEvaluatorOptions).
    bool fused() const { return fused_; }
    const FusedLayout& fusedLayout() const { return layout_; }
    // Where the graph's content ends: the latest end of a Clip node's first play (start +
    // duration / speed) or of a timed crossfade, in graph time. Loops play on after it.
    double naturalDuration() const;

private:
    void buildPaths(std::size_t node, GraphPath context);
    // One path's contribution to the frame, by its ops (normal or additive).
    void mix(const GraphPath& p, const double* values, double w, GraphScratch& s) const;
    void mixAdditive(const GraphPath& p, const double* values, double w, GraphScratch& s) const;
    // Whether every path has the same ops (kind and node, each property once, TRS only).
    bool pathsAligned() const;
    // The fused pass's layout, and each additive path's references in it.
    void layOutFused();
    // evaluate's pass over the properties when they are aligned, every path's
    // contribution to a property at once, the per-frame factors computed once.
    void evaluateFused(double t, GraphScratch& s, Pose& out) const;
    void copyRest(Pose& out) const;
    static MixedScalar& propertySlot(GraphScratch& s, const MixOp& op, const GraphPath& p);
    // Each clip's runtime form, built once however many paths play it.
    const PlaybackClip& playbackOf(std::size_t clip);
    // The node feeding input `port` of `node`; records the edge on the path.
    std::size_t follow(GraphPath& path, std::size_t node, int port) const;

    Document doc_;
    BlendGraph graph_;
    Pose rest_;
    std::vector<GraphPath> paths_;
    std::vector<std::uint32_t> touched_;  // scene nodes some path mixes, ascending
    bool fused_ = false;
    FusedLayout layout_;
    std::map<std::size_t, PlaybackClip> playback_;
};

}  // namespace kinema
