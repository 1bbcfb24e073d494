#pragma once
// What the viewport poses the scene with: the current graph when there is one, else the
// current clip, else the rest pose — what the timeline plays (editor/timeline.h). A clip
// plays through the playback runtime (model/playback.h, equal to model/evaluate.h within
// 1e-9), a graph through graph/evaluate_graph.h, which samples its clips the same way. No
// Qt: the clip's and the graph's runtime forms are built once per document value and
// reused every frame, with their cursors (the context) kept between frames.
//
// Following an edit (docs/VIEWPORT.md "Following edits"): building a large clip's runtime
// form costs hundreds of ms to seconds (docs/PERFORMANCE.md "Following a drag on a large
// clip"), and a curve drag changes one or a few tracks per mouse move. So when the new
// document differs from the one the form was built from only in some tracks of the shown
// clip (told by the Cow pointers the edit left shared: model/cow.h, model/cow_vector.h),
// the form is kept and at() evaluates those tracks through model/evaluate.h's applyTrack
// over the runtime's values: the overlay. Past kMaxOverlayTracks changed tracks, or when
// the scene, the clip's track list or duration, or a changed track's node, kind, property,
// Euler order, number of curves or whether it has keys changes, the form is rebuilt in
// full. settle() rebuilds when an overlay is in use; the viewport does it off the GUI
// thread once edits stop (rebuildWanted / buildPlayback / adopt). A graph is rebuilt in
// full on every change.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "graph/evaluate_graph.h"
#include "model/document.h"
#include "model/evaluate.h"
#include "model/playback.h"

namespace kinema::editor {

class PoseSource {
public:
    // More changed tracks than this rebuild the runtime form: each overlaid track costs a
    // binary search per curve per frame (docs/PERFORMANCE.md has the per-frame figures).
    static constexpr std::size_t kMaxOverlayTracks = 64;

    // `clip` / `graph`: indices in doc, -1 for none; `watch`: a node of the graph whose
    // output is shown instead of the graph's (graph/branch.h; 0: the graph's output).
    // Rebuilds only when something changed, and not for an edit the overlay can follow.
    void setContent(const Document& doc, int clip, int graph, GraphNodeId watch = 0);
    Pose at(double t) const;
    // Where what is shown ends: the clip's duration, the graph's natural duration, 0.
    double end() const;
    // Why the graph cannot be played ("" when it can); the rest pose is shown then.
    const std::string& problem() const { return problem_; }

    // Rebuilds the clip's runtime form from the current document when tracks are overlaid
    // (does nothing otherwise). Returns whether it rebuilt.
    bool settle();
    // settle() in three steps, so the viewport can build off the GUI thread: what to build
    // (immutable shared values, safe to read on any thread; nullopt when nothing is
    // overlaid), building it (a pure function of them), and taking the result. adopt()
    // takes it only while the shown scene and clip are still the ones it was built from
    // (the same Cow); after a later edit it returns false and the overlay stays.
    struct Rebuild {
        Cow<Scene> scene;
        Cow<Clip> clip;
    };
    std::optional<Rebuild> rebuildWanted() const;
    static PlaybackClip buildPlayback(const Rebuild& what) { return PlaybackClip(*what.scene, *what.clip); }
    bool adopt(const Rebuild& from, PlaybackClip built);
    // How many tracks of the shown clip at() evaluates through model/evaluate.h over the
    // runtime's values (0 right after a full build). For tests and benchmarks.
    std::size_t overlaidTracks() const { return overlay_.size(); }

private:
    void rebuild();
    bool follow(const Document& doc);
    bool shownClip() const { return graph_ < 0 && clip_ >= 0 && static_cast<std::size_t>(clip_) < doc_.clips.size(); }

    Document doc_;
    int clip_ = -1, graph_ = -1;
    GraphNodeId watch_ = 0;
    bool valid_ = false;
    PlaybackClip playback_;
    mutable PlaybackContext context_;
    std::unique_ptr<GraphEvaluator> graphEval_;
    mutable GraphScratch scratch_;
    std::string problem_;
    // The overlay: what playback_ was built from, and the clip's tracks (indices) that differ
    // from it in doc_. sharedTarget_[i]: another track of the built clip animates what track
    // i animates (the same node's translation, scale, rotation, weights or property), so an
    // overlay of i alone could not say which of the two wins: such an edit rebuilds.
    Cow<Scene> builtScene_;
    Cow<Clip> builtClip_;
    std::vector<char> sharedTarget_;
    std::vector<std::size_t> overlay_;
};

}  // namespace kinema::editor
