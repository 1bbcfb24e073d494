#pragma once
// What the dope sheet's commands do to a document: pure Document -> Document functions on
// a set of marks (dope_rows.h), made of model edits (model/edits.h) only. Each returns the
// marks' new places as well, so the view's selection follows the keys it moved.
//
// A bad clip id or a non-finite number throws EditError and changes nothing (the view
// catches it and pushes nothing).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "editor/dope_rows.h"
#include "model/edits.h"

namespace kinema::editor {

struct MarkEdit {
    Document doc;
    MarkSet marks;  // where the edited marks are in `doc`
};

// Every key of every mark moves by dt seconds. Scalar curves go through moveKeys, one call
// per curve with all its selected keys, so keys that pass a neighbour take their place in
// time order and a moved key landing on an unmoved one replaces it, as in the curve editor.
// Quaternion keys (model/edits.h has no moveQuatKeys) are deleted and inserted again at
// their new times, which gives the same result: insertQuatKey replaces a key already there.
MarkEdit retimeMarks(const Document& doc, ClipId clip, const MarkSet& marks, double dt);

// Every key of every mark goes from time t to pivot + factor * (t - pivot), keeping its
// value. Slopes (per second) are divided by the factor, so scaling every key of a curve
// stretches it exactly in time; a negative factor mirrors the keys about the pivot and
// swaps their in and out slopes (a segment's interpolation stays with its start key, so a
// mirrored curve with mixed interpolations is not an exact mirror). A factor of 0 would
// pile them all on the pivot and is refused.
MarkEdit scaleMarks(const Document& doc, ClipId clip, const MarkSet& marks, double pivot, double factor);

Document deleteMarks(const Document& doc, ClipId clip, const MarkSet& marks);

// Copied keys with times relative to the earliest copied mark, and enough about each track
// to find it again in another clip.
struct CopiedMarks {
    struct Entry {
        TrackId track = 0;
        NodeId node = kNoNode;
        TrackKind kind = TrackKind::Translation;
        std::string property;
        double time = 0;                                 // relative to the earliest mark
        std::vector<std::pair<std::size_t, Key>> keys;  // (curve index, key) of scalar curves
        std::optional<QuatKey> quat;                    // a quaternion track's key
    };
    ClipId clip = 0;
    std::vector<Entry> entries;
    bool empty() const { return entries.empty(); }
};
CopiedMarks copyMarks(const Document& doc, ClipId clip, const MarkSet& marks);

// Puts the copied keys back with the earliest at time `at`: into the same tracks (by id)
// when pasting into the clip they came from, otherwise into the track of that clip that
// animates the same node, kind and property; entries with no such track are skipped. A key
// already at a pasted time is replaced.
MarkEdit pasteMarks(const Document& doc, ClipId clip, const CopiedMarks& copied, double at);

// Copies the marks and pastes them so the earliest copy lands `gap` seconds after the
// latest mark: a duplicate never lands on the keys it copies, and duplicating the result
// again continues the sequence.
MarkEdit duplicateMarks(const Document& doc, ClipId clip, const MarkSet& marks, double gap);

}  // namespace kinema::editor
