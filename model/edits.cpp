#include "model/edits.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "model/ids.h"
#include "model/rotation.h"
#include "model/tangents.h"
#include "model/validate.h"

namespace kinema {

namespace {

std::string where(CurveRef r)
{
    if (r.isWeightCurve()) return "graph " + std::to_string(r.graph) + ", node " + std::to_string(r.fadeNode) + ", weight curve";
    return "clip " + std::to_string(r.clip) + ", track " + std::to_string(r.track) + ", curve " +
           std::to_string(r.curve);
}
std::string where(TrackRef r) { return "clip " + std::to_string(r.clip) + ", track " + std::to_string(r.track); }

void requireFinite(double v, const char* what)
{
    if (!std::isfinite(v)) throw EditError(std::string(what) + " is not a finite number");
}

void requireFinite(const Quat& q, const char* what)
{
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w))
        throw EditError(std::string(what) + " has a component that is not a finite number");
}

void requireFinite(const Key& k)
{
    requireFinite(k.time, "key time");
    requireFinite(k.value, "key value");
    requireFinite(k.inSlope, "key in-slope");
    requireFinite(k.outSlope, "key out-slope");
}

void requireFinite(const QuatKey& k)
{
    requireFinite(k.time, "key time");
    requireFinite(k.value, "key value");
    if (norm(k.value) == 0) throw EditError("key value is a zero quaternion");
    // validate()'s tolerance: an edit must not make a document that validate() rejects.
    if (std::abs(norm(k.value) - 1) > 1e-3) throw EditError("key value is not a unit quaternion");
    requireFinite(k.inTangent, "key in-tangent");
    requireFinite(k.outTangent, "key out-tangent");
}

Clip& editClip(Document& doc, std::size_t clip)
{
    if (clip >= doc.clips.size()) throw EditError("no clip " + std::to_string(clip));
    return doc.clips[clip].edit();
}

Track& editTrack(Document& doc, TrackRef ref)
{
    trackAt(doc, ref);  // checks the address before anything is copied
    return editClip(doc, ref.clip).tracks[ref.track].edit();
}

Curve& editCurve(Document& doc, CurveRef ref)
{
    curveAt(doc, ref);
    if (ref.isWeightCurve()) {
        BlendGraph& g = doc.graphs[ref.graph].edit();
        return std::get<CrossfadeNode>(g.nodes[static_cast<std::size_t>(g.indexOf(ref.fadeNode))].params).curve;
    }
    return editTrack(doc, ref.trackRef()).curves[ref.curve].edit();
}

QuatCurve& editQuatCurve(Document& doc, TrackRef ref)
{
    if (trackAt(doc, ref).kind != TrackKind::QuatRotation)
        throw EditError(where(ref) + ": not a quaternion rotation track");
    return editTrack(doc, ref).rotation.edit();
}

template <class K>
void checkIndex(const std::vector<K>& keys, std::size_t index, const std::string& at)
{
    if (index >= keys.size())
        throw EditError(at + ": no key " + std::to_string(index) + " (the curve has " + std::to_string(keys.size()) +
                        ")");
}

// Puts `placed[i]` in the place of keys[indices[i]] and restores time order. A placed key
// that lands exactly on the time of a key that was not placed replaces it. Returns the
// placed keys' new indices.
template <class K>
std::vector<std::size_t> placeKeys(std::vector<K>& keys, const std::vector<std::size_t>& indices,
                                   std::vector<K> placed, const std::string& at)
{
    std::vector<char> moving(keys.size(), 0);
    for (std::size_t index : indices) {
        checkIndex(keys, index, at);
        if (moving[index]) throw EditError(at + ": key " + std::to_string(index) + " given twice");
        moving[index] = 1;
    }
    struct Tagged {
        K key;
        std::size_t tag;  // position in `placed`, or npos for a key that stays
    };
    constexpr std::size_t kStays = static_cast<std::size_t>(-1);
    std::vector<double> placedTimes;
    for (const K& k : placed) placedTimes.push_back(k.time);
    const auto earlier = [](const Tagged& a, const Tagged& b) { return a.key.time < b.key.time; };
    // The keys that stay are already in time order: sort only the placed ones and merge
    // them in, O(n) in the curve instead of sorting it all (a drag of 10,000 keys calls
    // this on every mouse move). The sort is stable and the merge takes a key that stays
    // first at an equal time, so among equal times the keys that stay come first and the
    // placed keys after, in the order given; then the later key at a time wins.
    std::vector<Tagged> moved;
    moved.reserve(placed.size());
    for (std::size_t i = 0; i < placed.size(); ++i) moved.push_back({std::move(placed[i]), i});
    if (!std::is_sorted(moved.begin(), moved.end(), earlier)) std::stable_sort(moved.begin(), moved.end(), earlier);
    std::vector<std::size_t> result(placed.size(), kStays);
    std::vector<K> out;
    out.reserve(keys.size());
    std::size_t lastTag = kStays;
    auto emit = [&](K&& key, std::size_t tag) {
        if (!out.empty() && out.back().time == key.time) {
            if (lastTag != kStays) result[lastTag] = kStays;  // a placed key lost its place
            out.back() = std::move(key);
        } else {
            out.push_back(std::move(key));
        }
        lastTag = tag;
        if (tag != kStays) result[tag] = out.size() - 1;
    };
    std::size_t s = 0, j = 0;  // next key that stays, next placed key
    for (;;) {
        while (s < keys.size() && moving[s]) ++s;
        if (s < keys.size() && (j == moved.size() || !(moved[j].key.time < keys[s].time)))
            emit(std::move(keys[s++]), kStays);
        else if (j < moved.size()) {
            emit(std::move(moved[j].key), moved[j].tag);
            ++j;
        } else
            break;
    }
    keys = std::move(out);
    // Two placed keys on one time: the one given first lost its place to the other.
    for (std::size_t i = 0; i < result.size(); ++i)
        if (result[i] == kStays) {
            auto it = std::lower_bound(keys.begin(), keys.end(), placedTimes[i],
                                       [](const K& k, double time) { return k.time < time; });
            result[i] = static_cast<std::size_t>(it - keys.begin());
        }
    return result;
}

template <class K>
void deleteFrom(std::vector<K>& keys, std::vector<std::size_t> indices, const std::string& at)
{
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    for (std::size_t index : indices) checkIndex(keys, index, at);
    for (auto it = indices.rbegin(); it != indices.rend(); ++it) keys.erase(keys.begin() + static_cast<long>(*it));
}

template <class K>
void insertSorted(std::vector<K>& keys, K key)
{
    auto it = std::lower_bound(keys.begin(), keys.end(), key.time,
                               [](const K& k, double time) { return k.time < time; });
    if (it != keys.end() && it->time == key.time)
        *it = std::move(key);
    else
        keys.insert(it, std::move(key));
}

// Keeps a key's current slopes from now on, as Free (in == out) or Broken. A Free key
// whose slopes were just set apart becomes Broken, so Free always means in == out.
void freezeSlopes(Key& key)
{
    if (derivesSlopes(key.tangentMode) || key.tangentMode == TangentMode::Free)
        key.tangentMode = key.inSlope == key.outSlope ? TangentMode::Free : TangentMode::Broken;
}

// The first problem validate() finds, as an EditError.
void requireValid(const std::vector<Problem>& problems)
{
    if (!problems.empty()) throw EditError(problems.front().where + ": " + problems.front().what);
}

// After an edit of a weight curve: the node's own checks (parameterProblems), so an edit
// never makes a crossfade the file reader or the graph would refuse.
Document checked(Document doc, CurveRef ref)
{
    if (!ref.isWeightCurve()) return doc;
    const BlendGraph& g = *doc.graphs[ref.graph];
    const GraphNode& node = *g.find(ref.fadeNode);
    if (const auto problems = parameterProblems(node.params); !problems.empty())
        throw EditError("graph \"" + g.name + "\", " + describe(node) + ": " + problems.front());
    return doc;
}

}  // namespace

double restComponent(const Document& doc, CurveRef ref)
{
    if (ref.isWeightCurve()) return 0;  // a weight curve always has keys (parameterProblems)
    const Track& track = trackAt(doc, ref.trackRef());
    const int index = doc.scene->indexOf(track.node);
    if (index < 0) return 0;
    const Node& node = doc.scene->nodes[static_cast<std::size_t>(index)];
    const int c = static_cast<int>(ref.curve);
    switch (track.kind) {
    case TrackKind::Translation: return c < 3 ? node.translation[c] : 0;
    case TrackKind::Scale: return c < 3 ? node.scale[c] : 1;
    case TrackKind::EulerRotation: return c < 3 ? eulerFromQuat(node.rotation, track.order)[c] : 0;
    case TrackKind::Weights: return ref.curve < node.weights.size() ? node.weights[ref.curve] : 0;
    case TrackKind::QuatRotation:
    case TrackKind::Property: return 0;
    }
    return 0;
}

const Clip& clipAt(const Document& doc, std::size_t clip)
{
    if (clip >= doc.clips.size()) throw EditError("no clip " + std::to_string(clip));
    return *doc.clips[clip];
}

const Track& trackAt(const Document& doc, TrackRef ref)
{
    const Clip& clip = clipAt(doc, ref.clip);
    if (ref.track >= clip.tracks.size())
        throw EditError("clip " + std::to_string(ref.clip) + ": no track " + std::to_string(ref.track));
    return *clip.tracks[ref.track];
}

const Curve& curveAt(const Document& doc, CurveRef ref)
{
    if (ref.isWeightCurve()) {
        if (ref.graph >= doc.graphs.size()) throw EditError("no graph " + std::to_string(ref.graph));
        const BlendGraph& g = *doc.graphs[ref.graph];
        const GraphNode* n = g.find(ref.fadeNode);
        const auto* fade = n ? std::get_if<CrossfadeNode>(&n->params) : nullptr;
        if (!fade) throw EditError("graph \"" + g.name + "\": node " + std::to_string(ref.fadeNode) + " is not a crossfade");
        return fade->curve;
    }
    const Track& track = trackAt(doc, ref.trackRef());
    if (ref.curve >= track.curves.size()) throw EditError(where(ref.trackRef()) + ": no curve " + std::to_string(ref.curve));
    return *track.curves[ref.curve];
}

Document insertKey(Document doc, CurveRef ref, Key key)
{
    requireFinite(key);
    Curve& curve = editCurve(doc, ref);
    insertSorted(curve.keys, key);
    updateTangents(curve);
    return checked(std::move(doc), ref);
}

Document insertKeyOnCurve(Document doc, CurveRef ref, double t)
{
    requireFinite(t, "key time");
    const Curve& before = curveAt(doc, ref);
    Key key;
    key.time = t;
    // An empty curve shows the node's rest value; the first key starts from there.
    key.value = evaluate(before, t, restComponent(doc, ref));
    const auto& keys = before.keys;
    if (keys.empty() || t < keys.front().time || t > keys.back().time) {
        // Outside the keys the curve holds its end value: a flat linear segment keeps it.
        key.interpolation = Interpolation::Linear;
        key.tangentMode = TangentMode::Flat;
    } else {
        const Interpolation segment = keys[segmentAt(keys, std::min(t, keys.back().time))].interpolation;
        key.interpolation = t == keys.back().time ? keys.back().interpolation : segment;
        // A Hermite curve restricted to a sub-interval is the Hermite of its end values and
        // end slopes (slopes are per second), so the split is exact.
        key.inSlope = key.outSlope = slopeAt(before, t);
        key.tangentMode = key.interpolation == Interpolation::Cubic ? TangentMode::Free
                          : key.interpolation == Interpolation::Linear ? TangentMode::Linear
                                                                       : TangentMode::Flat;
    }
    auto found = std::lower_bound(keys.begin(), keys.end(), t,
                                  [](const Key& k, double time) { return k.time < time; });
    // A key is already there: nothing to insert, and nothing is copied (the result shares).
    if (found != keys.end() && found->time == t) return doc;
    const std::size_t at = static_cast<std::size_t>(found - keys.begin());
    // From here `before` and `keys` may dangle: editCurve replaces the storage they refer to.
    Curve& curve = editCurve(doc, ref);
    auto& ks = curve.keys;
    ks.insert(ks.begin() + static_cast<long>(at), key);
    // The neighbours keep the slopes they had, so the segments beside the new key keep
    // their shape; past the ends the old end key must not bend the new flat segment.
    if (at > 0) {
        if (at + 1 == ks.size()) ks[at - 1].outSlope = 0;
        freezeSlopes(ks[at - 1]);
    }
    if (at + 1 < ks.size()) {
        if (at == 0) ks[at + 1].inSlope = 0;
        freezeSlopes(ks[at + 1]);
    }
    updateTangents(curve);
    return checked(std::move(doc), ref);
}

Document deleteKeys(Document doc, CurveRef ref, std::vector<std::size_t> indices)
{
    Curve& curve = editCurve(doc, ref);
    deleteFrom(curve.keys, std::move(indices), where(ref));
    updateTangents(curve);
    return checked(std::move(doc), ref);
}

MoveResult moveKeys(Document doc, CurveRef ref, const std::vector<std::size_t>& indices, double dt, double dv)
{
    requireFinite(dt, "time offset");
    requireFinite(dv, "value offset");
    const Curve& original = curveAt(doc, ref);
    const std::string at = where(ref);  // once, not a string per key moved
    std::vector<Key> placed;
    placed.reserve(indices.size());
    for (std::size_t index : indices) {
        checkIndex(original.keys, index, at);
        Key k = original.keys[index];
        k.time += dt;
        k.value += dv;
        requireFinite(k);
        placed.push_back(k);
    }
    Curve& curve = editCurve(doc, ref);
    std::vector<std::size_t> newIndices = placeKeys(curve.keys, indices, std::move(placed), at);
    updateTangents(curve);
    return {checked(std::move(doc), ref), std::move(newIndices)};
}

Document setKey(Document doc, CurveRef ref, std::size_t index, Key key)
{
    requireFinite(key);
    Curve& curve = editCurve(doc, ref);
    placeKeys(curve.keys, {index}, std::vector<Key>{key}, where(ref));
    updateTangents(curve);
    return checked(std::move(doc), ref);
}

Document setKeyValue(Document doc, CurveRef ref, std::size_t index, double value)
{
    requireFinite(value, "key value");
    Curve& curve = editCurve(doc, ref);
    checkIndex(curve.keys, index, where(ref));
    curve.keys[index].value = value;
    updateTangents(curve);
    return checked(std::move(doc), ref);
}

Document setKeySlopes(Document doc, CurveRef ref, std::size_t index, double inSlope, double outSlope)
{
    requireFinite(inSlope, "in-slope");
    requireFinite(outSlope, "out-slope");
    Curve& curve = editCurve(doc, ref);
    checkIndex(curve.keys, index, where(ref));
    Key& key = curve.keys[index];
    key.inSlope = inSlope;
    key.outSlope = outSlope;
    key.tangentMode = inSlope == outSlope ? TangentMode::Free : TangentMode::Broken;
    return doc;
}

Document setTangentMode(Document doc, CurveRef ref, std::size_t index, TangentMode mode)
{
    Curve& curve = editCurve(doc, ref);
    checkIndex(curve.keys, index, where(ref));
    Key& key = curve.keys[index];
    key.tangentMode = mode;
    if (mode == TangentMode::Free) key.inSlope = key.outSlope;
    updateTangents(curve);
    return doc;
}

Document setInterpolation(Document doc, CurveRef ref, std::size_t index, Interpolation interpolation)
{
    Curve& curve = editCurve(doc, ref);
    checkIndex(curve.keys, index, where(ref));
    curve.keys[index].interpolation = interpolation;
    return doc;
}

Document insertQuatKey(Document doc, TrackRef ref, QuatKey key)
{
    requireFinite(key);
    insertSorted(editQuatCurve(doc, ref).keys, key);
    return doc;
}

Document deleteQuatKeys(Document doc, TrackRef ref, std::vector<std::size_t> indices)
{
    deleteFrom(editQuatCurve(doc, ref).keys, std::move(indices), where(ref));
    return doc;
}

Document setQuatKey(Document doc, TrackRef ref, std::size_t index, QuatKey key)
{
    requireFinite(key);
    placeKeys(editQuatCurve(doc, ref).keys, {index}, std::vector<QuatKey>{key}, where(ref));
    return doc;
}

Document setQuatInterpolation(Document doc, TrackRef ref, Interpolation interpolation)
{
    editQuatCurve(doc, ref).interpolation = interpolation;
    return doc;
}

Document addTrack(Document doc, std::size_t clip, Track track)
{
    const auto required = requiredCurveCount(track.kind);
    if (required && track.curves.size() != *required)
        throw EditError("a " + std::string(toString(track.kind)) + " track needs " + std::to_string(*required) +
                        " curves, not " + std::to_string(track.curves.size()));
    if (track.kind == TrackKind::Weights && track.curves.empty())
        throw EditError("a weights track needs a curve per morph target");
    if (doc.scene->indexOf(track.node) < 0) throw EditError("no node with id " + std::to_string(track.node));
    requireValid(validate(track, *doc.scene, "the new track (" + describe(track, *doc.scene) + ")"));
    Clip& edited = editClip(doc, clip);
    if (track.id == 0 || edited.trackIndex(track.id) >= 0) track.id = edited.nextTrackId();
    edited.tracks.emplace_back(std::move(track));
    return doc;
}

Document removeTrack(Document doc, TrackRef ref)
{
    trackAt(doc, ref);
    auto& tracks = editClip(doc, ref.clip).tracks;
    tracks.erase(tracks.begin() + static_cast<long>(ref.track));
    return doc;
}

Document renameTrack(Document doc, TrackRef ref, std::string name)
{
    editTrack(doc, ref).name = std::move(name);
    return doc;
}

Document addClip(Document doc, Clip clip)
{
    if (clip.name.empty()) throw EditError("a clip needs a name");
    if (doc.clipIndex(clip.name) >= 0) throw EditError("a clip named \"" + clip.name + "\" exists already");
    requireFinite(clip.duration, "clip duration");
    if (clip.duration < 0) throw EditError("clip duration is negative");
    requireValid(validate(clip, *doc.scene));
    if (clip.id == 0 || doc.clipIndexOf(clip.id) >= 0) clip.id = doc.nextClipId();
    assignMissingIds(clip);
    doc.clips.emplace_back(std::move(clip));
    return doc;
}

Document removeClip(Document doc, std::size_t clip)
{
    clipAt(doc, clip);
    doc.clips.erase(doc.clips.begin() + static_cast<long>(clip));
    return doc;
}

Document renameClip(Document doc, std::size_t clip, std::string name)
{
    if (name.empty()) throw EditError("a clip needs a name");
    const int existing = doc.clipIndex(name);
    if (existing >= 0 && static_cast<std::size_t>(existing) != clip)
        throw EditError("a clip named \"" + name + "\" exists already");
    editClip(doc, clip).name = std::move(name);
    return doc;
}

Document setClipDuration(Document doc, std::size_t clip, double duration)
{
    requireFinite(duration, "clip duration");
    if (duration < 0) throw EditError("clip duration is negative");
    editClip(doc, clip).duration = duration;
    return doc;
}

Document setClipFps(Document doc, std::size_t clip, double fps)
{
    requireFinite(fps, "clip fps");
    if (fps <= 0) throw EditError("clip fps is not positive");
    editClip(doc, clip).fps = fps;
    return doc;
}

namespace {
Node& editNode(Document& doc, NodeId node)
{
    const int index = doc.scene->indexOf(node);
    if (index < 0) throw EditError("no node with id " + std::to_string(node));
    return doc.scene.edit().nodes[static_cast<std::size_t>(index)];
}
}  // namespace

Document setNodeName(Document doc, NodeId node, std::string name)
{
    editNode(doc, node).name = std::move(name);
    return doc;
}

Document setNodeRest(Document doc, NodeId node, glm::dvec3 translation, Quat rotation, glm::dvec3 scale)
{
    for (int i = 0; i < 3; ++i) {
        requireFinite(translation[i], "rest translation");
        requireFinite(scale[i], "rest scale");
    }
    requireFinite(rotation, "rest rotation");
    if (std::abs(norm(rotation) - 1) > 1e-3) throw EditError("rest rotation is not a unit quaternion");
    Node& n = editNode(doc, node);
    n.translation = translation;
    n.rotation = rotation;
    n.scale = scale;
    return doc;
}

}  // namespace kinema
