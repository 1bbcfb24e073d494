#pragma once
// The dope sheet's rows for one clip, as a pure function of the document: per animated
// node a summary row, then (unless the node is collapsed) one row per track of that node.
// A row has a mark per distinct key time: for a vector, Euler or weights track the union
// of its curves' key times, for a quaternion track its keys' times; a node row has the
// union over the node's tracks. Everything is named by id (ClipId, TrackId, NodeId), so a
// mark still means the same keys after an edit re-sorts or removes others.
//
// Keys "at the same time" means the same double exactly: a retime moves every key of a
// mark by the same offset, so they stay together.
#include <QString>

#include <compare>
#include <set>
#include <vector>

#include "model/document.h"

namespace kinema::editor {

// The keys of one track at one time (every curve's key there): what the user selects.
struct KeyMark {
    TrackId track = 0;
    double time = 0;
    auto operator<=>(const KeyMark&) const = default;
};
using MarkSet = std::set<KeyMark>;

struct DopeRow {
    enum class Kind : unsigned char { Node, Track };
    Kind kind = Kind::Track;
    NodeId node = kNoNode;
    TrackId track = 0;  // Track rows only
    QString label;      // "lower_arm" or "lower_arm · translation"
    bool collapsed = false;       // Node rows: its track rows are hidden
    std::vector<double> times;    // distinct key times, ascending
    std::vector<KeyMark> marks;   // the (track, time) pairs the row's marks stand for, sorted
    bool operator==(const DopeRow&) const = default;
};

// The distinct key times of a track, ascending.
std::vector<double> keyTimes(const Track& track);

// The rows of clip `clip` (none when the document has no such clip). Nodes come in scene
// order; tracks whose node is not in the scene come last, under a "(missing node)" row of
// their node id. Tracks keep their order in the clip.
std::vector<DopeRow> buildRows(const Document& doc, ClipId clip, const std::set<NodeId>& collapsed);

// What a click on row `row`'s mark at `time` selects: the row's marks at that time (one for
// a track row, one per track with a key there for a node row).
std::vector<KeyMark> marksAt(const DopeRow& row, double time);

// The marks of `selection` that clip `clip` still has (after an undo or another panel's
// edit some may be gone).
MarkSet existingMarks(const Document& doc, ClipId clip, const MarkSet& selection);

}  // namespace kinema::editor
