#pragma once
// Edits are functions Document -> Document. Each takes the document by value (a cheap
// copy: its parts are shared) and returns the edited one; only the clip, track and curve
// on the path are copied. A bad address or argument throws EditError and leaves nothing
// changed. After any key edit the curve's derived tangents are recomputed, so auto
// tangents follow a neighbour that moved.
//
// Moving keys in time (moveKeys, setKey) keeps keys sorted: the moved keys take their new
// places in time order, and a moved key that lands exactly on the time of a key that did
// not move replaces it (the moved key wins, as in Blender's transform). Indices given to
// an edit are those of the document it receives; moveKeys returns where the moved keys
// went.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/clip.h"
#include "model/document.h"

namespace kinema {

struct EditError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct TrackRef {
    std::size_t clip = 0;
    std::size_t track = 0;
    bool operator==(const TrackRef&) const = default;
};

// A scalar curve: component `curve` of track `track` of clip `clip`, or, when `fadeNode` is
// not 0, the weight curve of Crossfade node `fadeNode` in graph `graph` (clip, track and
// curve unused). The key edits below serve both; on a weight curve they also refuse what
// the graph would refuse (a key value outside [0, 1], no key left).
struct CurveRef {
    std::size_t clip = 0;
    std::size_t track = 0;
    std::size_t curve = 0;
    std::size_t graph = 0;
    GraphNodeId fadeNode = 0;
    bool operator==(const CurveRef&) const = default;
    TrackRef trackRef() const { return {clip, track}; }
    bool isWeightCurve() const { return fadeNode != 0; }
    static CurveRef weightCurve(std::size_t graph, GraphNodeId node) { return {0, 0, 0, graph, node}; }
};

// Read access with the same checks the edits make.
const Clip& clipAt(const Document& doc, std::size_t clip);
const Track& trackAt(const Document& doc, TrackRef ref);
const Curve& curveAt(const Document& doc, CurveRef ref);

// The value a curve with no keys shows: its node's rest translation, scale, Euler angle
// (in the track's order) or morph weight; 0 for a property.
double restComponent(const Document& doc, CurveRef ref);

// --- keys of scalar curves ---
// Inserts `key` in time order; an existing key at exactly that time is replaced.
Document insertKey(Document doc, CurveRef ref, Key key);
// Inserts a key at time t on the curve's current value there, with `mode` tangents. For a
// cubic segment it keeps the shape: the new key takes the curve's slope at t and the
// neighbours' slopes are rescaled (de Casteljau split of the Hermite segment), so values
// elsewhere do not change when all three keys keep Free/Broken tangents.
Document insertKeyOnCurve(Document doc, CurveRef ref, double t);
Document deleteKeys(Document doc, CurveRef ref, std::vector<std::size_t> indices);

struct MoveResult;
// Shifts the keys by (dt, dv). Returns the new document and the moved keys' new indices
// in the order given.
MoveResult moveKeys(Document doc, CurveRef ref, const std::vector<std::size_t>& indices, double dt, double dv);
// Replaces key `index` (time, value, slopes, modes) and re-sorts.
Document setKey(Document doc, CurveRef ref, std::size_t index, Key key);
Document setKeyValue(Document doc, CurveRef ref, std::size_t index, double value);
// Sets both slopes; the mode becomes Free if they are equal and Broken if not.
Document setKeySlopes(Document doc, CurveRef ref, std::size_t index, double inSlope, double outSlope);
// Switching to Free makes in = out (keeping the out slope); derived modes recompute.
Document setTangentMode(Document doc, CurveRef ref, std::size_t index, TangentMode mode);
Document setInterpolation(Document doc, CurveRef ref, std::size_t index, Interpolation interpolation);

struct MoveResult {
    Document doc;
    std::vector<std::size_t> indices;
};

// --- keys of quaternion curves (the track must be QuatRotation) ---
Document insertQuatKey(Document doc, TrackRef ref, QuatKey key);
Document deleteQuatKeys(Document doc, TrackRef ref, std::vector<std::size_t> indices);
Document setQuatKey(Document doc, TrackRef ref, std::size_t index, QuatKey key);
Document setQuatInterpolation(Document doc, TrackRef ref, Interpolation interpolation);

// --- tracks and clips ---
// addTrack and addClip refuse a track or clip that validate() would report against the
// document's scene (model/validate.h), so valid edits keep a document valid.
Document addTrack(Document doc, std::size_t clip, Track track);
Document removeTrack(Document doc, TrackRef ref);
Document renameTrack(Document doc, TrackRef ref, std::string name);
Document addClip(Document doc, Clip clip);
Document removeClip(Document doc, std::size_t clip);
// Clip names are unique within a document.
Document renameClip(Document doc, std::size_t clip, std::string name);
Document setClipDuration(Document doc, std::size_t clip, double duration);
// fps is finite and > 0 (validate()'s rule for clips).
Document setClipFps(Document doc, std::size_t clip, double fps);

// --- scene nodes (by id; node names need not be unique, as in glTF) ---
Document setNodeName(Document doc, NodeId node, std::string name);
// The rest TRS: every number finite, the rotation of unit length (within validate()'s
// 1e-3 for quaternion keys; stored as given, so an unchanged rotation keeps its bits).
Document setNodeRest(Document doc, NodeId node, glm::dvec3 translation, Quat rotation, glm::dvec3 scale);

}  // namespace kinema
