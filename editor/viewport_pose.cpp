#include "editor/viewport_pose.h"

#include <exception>
#include <map>
#include <tuple>

#include "graph/branch.h"

namespace kinema::editor {

namespace {

// What a track animates, as applyClip overwrites it: the node's translation, scale,
// rotation (Euler and quaternion tracks alike), weights, or one property.
std::tuple<int, int, std::string> targetOf(const Track& track, int node)
{
    switch (track.kind) {
    case TrackKind::Translation: return {node, 0, {}};
    case TrackKind::Scale: return {node, 1, {}};
    case TrackKind::EulerRotation:
    case TrackKind::QuatRotation: return {node, 2, {}};
    case TrackKind::Weights: return {node, 3, {}};
    case TrackKind::Property: return {node, 4, track.property};
    }
    return {node, 5, {}};
}

std::vector<char> sharedTargets(const Clip& clip, const PlaybackClip& playback)
{
    std::vector<char> shared(clip.tracks.size(), 0);
    std::map<std::tuple<int, int, std::string>, std::size_t> first;
    for (std::size_t i = 0; i < clip.tracks.size(); ++i) {
        const int node = playback.tracks()[i].node;
        if (node < 0) continue;
        const auto [at, fresh] = first.emplace(targetOf(*clip.tracks[i], node), i);
        if (!fresh) shared[i] = shared[at->second] = 1;
    }
    return shared;
}

// What the runtime form was built from: an edit that changes one of these rebuilds it.
bool sameShape(const Track& a, const Track& b)
{
    return a.id == b.id && a.node == b.node && a.kind == b.kind && a.property == b.property && a.order == b.order &&
           a.curves.size() == b.curves.size();
}

// Track `track` over the runtime's values in `node`: the property it animates goes back to
// the rest value (what applyClip starts from; no other track animates it: sharedTargets),
// then model/evaluate.h's applyTrack writes it. (A keyless curve's component already holds
// the rest value, the runtime's rule, so the reset changes something only through an Euler
// track's rest angles, eulerFromQuat of the runtime's rotation; it makes the value
// applyClip's by construction rather than by that round trip.) So an overlaid track's value is
// model/evaluate's exactly, and the runtime's, which a full rebuild would give, within
// 1e-9 (model/playback.h; tests/editor/viewport_pose_test.cpp checks both).
void overlayTrack(const Track& track, const Node& rest, double t, NodePose& node)
{
    switch (track.kind) {
    case TrackKind::Translation: node.translation = rest.translation; break;
    case TrackKind::Scale: node.scale = rest.scale; break;
    case TrackKind::EulerRotation:
    case TrackKind::QuatRotation: node.rotation = rest.rotation; break;
    case TrackKind::Weights:
        for (std::size_t i = 0; i < track.curves.size() && i < node.weights.size(); ++i)
            node.weights[i] = i < rest.weights.size() ? rest.weights[i] : 0.0;
        break;
    case TrackKind::Property: break;  // keyed (follow()), so applyTrack overwrites the runtime's entry in place
    }
    applyTrack(track, t, node);
}

}  // namespace

void PoseSource::setContent(const Document& doc, int clip, int graph, GraphNodeId watch)
{
    if (valid_ && clip == clip_ && graph == graph_ && watch == watch_) {
        if (doc == doc_) return;  // Cow parts compare by pointer first
        if (follow(doc)) return;
    }
    doc_ = doc;
    clip_ = clip;
    graph_ = graph;
    watch_ = watch;
    valid_ = true;
    rebuild();
}

void PoseSource::rebuild()
{
    graphEval_.reset();
    problem_.clear();
    playback_ = {};
    context_ = {};
    builtScene_ = doc_.scene;
    builtClip_ = {};
    sharedTarget_.clear();
    overlay_.clear();
    if (graph_ >= 0 && static_cast<std::size_t>(graph_) < doc_.graphs.size()) {
        try {
            const BlendGraph& g = *doc_.graphs[static_cast<std::size_t>(graph_)];
            graphEval_ = std::make_unique<GraphEvaluator>(doc_, watch_ != 0 ? branchGraph(g, watch_) : g);
        } catch (const std::exception& e) {
            problem_ = e.what();
        }
    } else if (shownClip()) {
        builtClip_ = doc_.clips[static_cast<std::size_t>(clip_)];
        playback_ = PlaybackClip(*doc_.scene, *builtClip_);
        sharedTarget_ = sharedTargets(*builtClip_, playback_);
    }
}

// Whether `doc` (same clip, graph and watch as shown) can be shown by overlaying some of
// the clip's tracks on the runtime form built before; if so, takes it.
bool PoseSource::follow(const Document& doc)
{
    if (!shownClip() || static_cast<std::size_t>(clip_) >= doc.clips.size() || !doc.scene.sharesWith(builtScene_))
        return false;
    const Cow<Clip>& shown = doc.clips[static_cast<std::size_t>(clip_)];
    std::vector<std::size_t> changed;
    if (!shown.sharesWith(builtClip_)) {
        const Clip& built = *builtClip_;
        const Clip& now = *shown;
        if (now.id != built.id || now.tracks.size() != built.tracks.size() || now.duration != built.duration) return false;
        for (std::size_t i = 0; i < now.tracks.size(); ++i) {
            // An edit copies only the path to what it changed (model/cow_vector.h), so an
            // untouched track is the same Cow, mostly in the same storage.
            if (now.tracks.sharesStorageAt(built.tracks, i) || now.tracks[i].sharesWith(built.tracks[i])) continue;
            const Track& was = *built.tracks[i];
            const Track& is = *now.tracks[i];
            if (!sameShape(was, is) || sharedTarget_[i]) return false;
            if (playback_.tracks()[i].node < 0) continue;  // bound to no node: nothing plays it
            // Whether it has keys decides whether the runtime writes it (PlaybackTrack::keyed).
            const bool keyed = is.keyCount() > 0;
            if (keyed != (was.keyCount() > 0)) return false;
            if (!keyed) continue;  // both without keys, same shape: they give the same values
            changed.push_back(i);
            if (changed.size() > kMaxOverlayTracks) return false;
        }
    }
    doc_ = doc;
    overlay_ = std::move(changed);
    return true;
}

bool PoseSource::settle()
{
    const std::optional<Rebuild> wanted = rebuildWanted();
    return wanted && adopt(*wanted, buildPlayback(*wanted));
}

std::optional<PoseSource::Rebuild> PoseSource::rebuildWanted() const
{
    if (overlay_.empty()) return std::nullopt;
    return Rebuild{doc_.scene, doc_.clips[static_cast<std::size_t>(clip_)]};
}

bool PoseSource::adopt(const Rebuild& from, PlaybackClip built)
{
    if (!shownClip() || !doc_.scene.sharesWith(from.scene) || !doc_.clips[static_cast<std::size_t>(clip_)].sharesWith(from.clip))
        return false;
    playback_ = std::move(built);
    context_ = {};
    builtScene_ = from.scene;
    builtClip_ = from.clip;
    sharedTarget_ = sharedTargets(*builtClip_, playback_);
    overlay_.clear();
    return true;
}

Pose PoseSource::at(double t) const
{
    if (graphEval_) {
        Pose out;
        graphEval_->evaluate(t, scratch_, out);
        return out;
    }
    Pose pose = restPose(*doc_.scene);
    if (shownClip()) {
        samplePlayback(playback_, t, context_);
        applyPlayback(playback_, context_, pose);
        if (!overlay_.empty()) {
            const Clip& clip = *doc_.clips[static_cast<std::size_t>(clip_)];
            for (std::size_t i : overlay_) {
                const auto node = static_cast<std::size_t>(playback_.tracks()[i].node);
                overlayTrack(*clip.tracks[i], doc_.scene->nodes[node], t, pose.nodes[node]);
            }
        }
    }
    return pose;
}

double PoseSource::end() const
{
    if (graphEval_) return graphEval_->naturalDuration();
    if (shownClip()) return doc_.clips[static_cast<std::size_t>(clip_)]->duration;
    return 0;
}

}  // namespace kinema::editor
