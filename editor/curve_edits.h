#pragma once
// What the curve editor's gestures and commands do to a document, in terms of model
// edits (model/edits.h) only. No widgets: the view turns events into these calls and
// pushes the result to History; the tests and the benchmark call them directly.
//
// Values and slopes given here are in display units (channels.h); locked channels and
// quaternion components are never changed.
#include <QPointF>

#include <optional>
#include <vector>

#include "editor/channels.h"
#include "editor/selection.h"
#include "editor/view_transform.h"
#include "model/document.h"

namespace kinema::editor {

struct SnapOptions {
    bool time = false;   // the grabbed key lands on a frame of the clip
    double fps = 30;
    bool value = false;  // the grabbed key's value lands on a multiple of valueStep
    double valueStep = 1;
};

struct DragOffset {
    double dt = 0, dv = 0;
};

// The world offset of a key drag whose mouse moved by `pixels`: shift (`constrain`) keeps
// only the axis the mouse moved further along; snapping moves the grabbed key (grabTime,
// grabValue in display units) onto the nearest frame / value step.
DragOffset dragOffset(QPointF pixels, const ViewTransform& view, bool constrain, const SnapOptions& snap, double grabTime,
                      double grabValue);

// A key drag: every mouse move gives the start document plus the total offset, so a drag
// is exact and dragging past a neighbour and back restores it. Keys that pass a neighbour
// take their place in time order; one landing exactly on an unmoved key replaces it
// (model/edits.h, as Blender's transform does).
class KeyDrag {
public:
    KeyDrag(Document start, const std::vector<Channel>& channels, const Selection& selection);
    bool empty() const { return groups_.empty(); }
    const Document& start() const { return start_; }
    // `moved` (optional) receives the selection at the keys' new indices.
    Document apply(DragOffset offset, Selection* moved) const;

private:
    struct Group {
        std::size_t channel;
        CurveRef ref;
        double scale;
        std::vector<std::size_t> keys;
        std::vector<KeyId> handles;  // selected handles of moved keys, to follow them
    };
    Document start_;
    std::vector<Group> groups_;
    Selection others_;  // selected items of channels not moved
};

// A handle drag to world point `to`: the key's slope on that side becomes the direction
// from the key to the point. Mirrored (both slopes, mode Free) unless `broken` or the key
// is already Broken, then only that side (mode Broken when they differ).
Document dragHandle(const Document& start, const Channel& channel, std::size_t key, KeyPart side, QPointF to,
                    bool broken, double minDt);

// Ctrl-click: a key at time t that keeps the curve's shape (insertKeyOnCurve).
Document insertKeyAt(const Document& doc, const Channel& channel, double t);

Document deleteSelected(const Document& doc, const std::vector<Channel>& channels, const Selection& selection);
Document setSelectedInterpolation(const Document& doc, const std::vector<Channel>& channels, const Selection& selection,
                                  Interpolation interpolation);
Document setSelectedTangentMode(const Document& doc, const std::vector<Channel>& channels, const Selection& selection,
                                TangentMode mode);

// Numeric entry. Time applies only when one key is selected (keys cannot share a time);
// value and slopes apply to every selected key. Slopes set this way make the key Free
// (in == out) or Broken.
struct KeyFields {
    std::optional<double> time, value, inSlope, outSlope;
};
Document setSelectedFields(const Document& doc, const std::vector<Channel>& channels, const Selection& selection,
                           const KeyFields& fields);

// Copy/paste: keys with times relative to the earliest copied key, pasted at `at` into the
// channels they came from (same track and curve of the clip shown).
struct CopiedKeys {
    struct Entry {
        CurveRef ref;
        Key key;
    };
    std::vector<Entry> keys;
};
CopiedKeys copySelected(const Document& doc, const std::vector<Channel>& channels, const Selection& selection);
Document pasteKeys(const Document& doc, const std::vector<Channel>& channels, const CopiedKeys& copied, double at);

// The distinct keys of the selection (a key counts when it or one of its handles is
// selected), as (channel, key) with part Key.
std::vector<KeyId> selectedKeys(const Selection& selection);

}  // namespace kinema::editor
