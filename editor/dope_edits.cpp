#include "editor/dope_edits.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace kinema::editor {

namespace {

std::size_t clipIndex(const Document& doc, ClipId clip)
{
    const int index = clip == 0 ? -1 : doc.clipIndexOf(clip);
    if (index < 0) throw EditError("no clip with id " + std::to_string(clip));
    return static_cast<std::size_t>(index);
}

// The selected times of each track that still exists, by track index.
std::map<std::size_t, std::vector<double>> byTrack(const Clip& clip, const MarkSet& marks)
{
    std::map<std::size_t, std::vector<double>> out;
    for (const KeyMark& m : marks) {
        const int index = clip.trackIndex(m.track);
        if (index >= 0) out[static_cast<std::size_t>(index)].push_back(m.time);  // sorted: MarkSet order
    }
    return out;
}

// Indices of the keys whose time is one of `times` (both ascending).
template <class K>
std::vector<std::size_t> keysAt(const std::vector<K>& keys, const std::vector<double>& times)
{
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < keys.size(); ++i)
        if (std::binary_search(times.begin(), times.end(), keys[i].time)) out.push_back(i);
    return out;
}

// t -> pivot + factor (t - pivot) + shift. A retime is factor 1: then exactly t + shift,
// the expression moveKeys uses, so the marks it returns match the keys' new times.
struct TimeMap {
    double pivot = 0, factor = 1, shift = 0;
    double operator()(double t) const { return factor == 1 ? t + shift : pivot + factor * (t - pivot) + shift; }

    // Slopes are per second: divided by the factor, a curve scaled as a whole is the same
    // curve stretched in time (glTF Appendix C's Hermite depends only on slope x duration),
    // as Blender's handles scale with their key. A negative factor reverses time, so the
    // in and out sides trade places.
    template <class S>
    void slopes(S& in, S& out) const
    {
        if (factor == 1) return;
        const S oldIn = in, oldOut = out;
        in = (factor < 0 ? oldOut : oldIn) * (1 / factor);
        out = (factor < 0 ? oldIn : oldOut) * (1 / factor);
    }
};

// Keys `indices` go to time map(t): deleted, then inserted at their new times, where
// insertKey replaces a key that did not move (the moved key wins, as moveKeys does).
Document remapCurve(Document doc, CurveRef ref, const std::vector<std::size_t>& indices, const TimeMap& map)
{
    std::vector<Key> moved;
    for (std::size_t i : indices) {
        Key k = curveAt(doc, ref).keys[i];
        k.time = map(k.time);
        map.slopes(k.inSlope, k.outSlope);
        moved.push_back(k);
    }
    doc = deleteKeys(std::move(doc), ref, indices);
    for (const Key& k : moved) doc = insertKey(std::move(doc), ref, k);
    return doc;
}

Document remapQuat(Document doc, TrackRef ref, const std::vector<std::size_t>& indices, const TimeMap& map)
{
    std::vector<QuatKey> moved;
    for (std::size_t i : indices) {
        QuatKey k = trackAt(doc, ref).rotation->keys[i];
        k.time = map(k.time);
        map.slopes(k.inTangent, k.outTangent);
        moved.push_back(k);
    }
    doc = deleteQuatKeys(std::move(doc), ref, indices);
    for (const QuatKey& k : moved) doc = insertQuatKey(std::move(doc), ref, k);
    return doc;
}

// Moves every key of `marks` to map(t). A pure shift (factor 1) goes through moveKeys on
// scalar curves.
MarkEdit remapMarks(Document doc, ClipId clip, const MarkSet& marks, const TimeMap& map)
{
    const std::size_t ci = clipIndex(doc, clip);
    MarkEdit out;
    const auto tracks = byTrack(*doc.clips[ci], marks);
    for (const auto& [ti, times] : tracks) {
        const Track& track = trackAt(doc, {ci, ti});
        const TrackId id = track.id;
        std::vector<double> found;  // the selected times that had a key here
        if (track.kind == TrackKind::QuatRotation) {
            const auto indices = keysAt(track.rotation->keys, times);
            for (std::size_t i : indices) found.push_back(track.rotation->keys[i].time);
            if (!indices.empty()) doc = remapQuat(std::move(doc), {ci, ti}, indices, map);
        } else {
            const std::size_t curves = track.curves.size();
            for (std::size_t c = 0; c < curves; ++c) {
                const CurveRef ref{ci, ti, c};
                const auto indices = keysAt(curveAt(doc, ref).keys, times);
                if (indices.empty()) continue;
                for (std::size_t i : indices) found.push_back(curveAt(doc, ref).keys[i].time);
                doc = map.factor == 1 ? moveKeys(std::move(doc), ref, indices, map.shift, 0).doc
                                      : remapCurve(std::move(doc), ref, indices, map);
            }
        }
        // `track` may dangle from here on: the edits replaced the clip's storage.
        for (double t : found) out.marks.insert({id, map(t)});
    }
    out.doc = std::move(doc);
    return out;
}

void requireFinite(double v, const char* what)
{
    if (!std::isfinite(v)) throw EditError(std::string(what) + " is not a finite number");
}

}  // namespace

MarkEdit retimeMarks(const Document& doc, ClipId clip, const MarkSet& marks, double dt)
{
    requireFinite(dt, "time offset");
    return remapMarks(doc, clip, marks, TimeMap{0, 1, dt});
}

MarkEdit scaleMarks(const Document& doc, ClipId clip, const MarkSet& marks, double pivot, double factor)
{
    requireFinite(pivot, "pivot");
    requireFinite(factor, "scale factor");
    if (factor == 0) throw EditError("a scale factor of 0 would put every key on one time");
    return remapMarks(doc, clip, marks, TimeMap{pivot, factor, 0});
}

Document deleteMarks(const Document& doc, ClipId clip, const MarkSet& marks)
{
    Document out = doc;
    const std::size_t ci = clipIndex(out, clip);
    const auto tracks = byTrack(*out.clips[ci], marks);
    for (const auto& [ti, times] : tracks) {
        const Track& track = trackAt(out, {ci, ti});
        if (track.kind == TrackKind::QuatRotation) {
            auto indices = keysAt(track.rotation->keys, times);
            if (!indices.empty()) out = deleteQuatKeys(std::move(out), {ci, ti}, std::move(indices));
            continue;
        }
        const std::size_t curves = track.curves.size();
        for (std::size_t c = 0; c < curves; ++c) {
            auto indices = keysAt(curveAt(out, {ci, ti, c}).keys, times);
            if (!indices.empty()) out = deleteKeys(std::move(out), {ci, ti, c}, std::move(indices));
        }
    }
    return out;
}

CopiedMarks copyMarks(const Document& doc, ClipId clip, const MarkSet& marks)
{
    CopiedMarks copied;
    copied.clip = clip;
    const Clip& c = *doc.clips[clipIndex(doc, clip)];
    for (const KeyMark& m : marks) {
        const int ti = c.trackIndex(m.track);
        if (ti < 0) continue;
        const Track& track = *c.tracks[static_cast<std::size_t>(ti)];
        CopiedMarks::Entry e{track.id, track.node, track.kind, track.property, m.time, {}, std::nullopt};
        for (std::size_t ci = 0; ci < track.curves.size(); ++ci)
            for (const Key& k : track.curves[ci]->keys)
                if (k.time == m.time) e.keys.emplace_back(ci, k);
        if (track.kind == TrackKind::QuatRotation)
            for (const QuatKey& k : track.rotation->keys)
                if (k.time == m.time) e.quat = k;
        if (!e.keys.empty() || e.quat) copied.entries.push_back(std::move(e));
    }
    if (copied.empty()) return copied;
    double first = copied.entries.front().time;
    for (const auto& e : copied.entries) first = std::min(first, e.time);
    for (auto& e : copied.entries) e.time -= first;
    return copied;
}

MarkEdit pasteMarks(const Document& doc, ClipId clip, const CopiedMarks& copied, double at)
{
    requireFinite(at, "paste time");
    MarkEdit out{doc, {}};
    const std::size_t ci = clipIndex(doc, clip);
    for (const auto& e : copied.entries) {
        const Clip& c = *out.doc.clips[ci];
        int ti = -1;
        if (copied.clip == clip) {
            ti = c.trackIndex(e.track);
        } else {
            for (std::size_t i = 0; i < c.tracks.size() && ti < 0; ++i)
                if (c.tracks[i]->node == e.node && c.tracks[i]->kind == e.kind && c.tracks[i]->property == e.property)
                    ti = static_cast<int>(i);
        }
        if (ti < 0 || c.tracks[static_cast<std::size_t>(ti)]->kind != e.kind) continue;
        const std::size_t t = static_cast<std::size_t>(ti);
        const TrackId id = c.tracks[t]->id;
        const std::size_t curves = c.tracks[t]->curves.size();
        const double time = at + e.time;
        bool pasted = false;
        for (auto [curve, key] : e.keys) {
            if (curve >= curves) continue;
            key.time = time;
            out.doc = insertKey(std::move(out.doc), {ci, t, curve}, key);
            pasted = true;
        }
        if (e.quat) {
            QuatKey key = *e.quat;
            key.time = time;
            out.doc = insertQuatKey(std::move(out.doc), {ci, t}, key);
            pasted = true;
        }
        if (pasted) out.marks.insert({id, time});
    }
    return out;
}

MarkEdit duplicateMarks(const Document& doc, ClipId clip, const MarkSet& marks, double gap)
{
    if (marks.empty()) return {doc, {}};
    double last = marks.begin()->time;
    for (const KeyMark& m : marks) last = std::max(last, m.time);
    return pasteMarks(doc, clip, copyMarks(doc, clip, marks), last + gap);
}

}  // namespace kinema::editor
