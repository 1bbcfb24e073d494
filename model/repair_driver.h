#pragma once
// The one loop every repair of model/repair.h runs (docs/ROTATION-REPAIR.md, "The
// driver"): choose the tracks, hand each to the repair's transform, measure how far the
// motion moved, replace the track, report. A repair is then only its transform: what it
// does to one track.
//
// The driver works on its own copy of the document and returns it only when every chosen
// track is done, so a transform that refuses, or throws, part-way (on the third of five
// tracks) leaves no half-repaired document anywhere: the caller keeps what it had.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/document.h"
#include "model/edits.h"
#include "model/repair.h"
#include "model/track.h"

namespace kinema {

// What a transform made of one track.
struct TrackRepair {
    Track track;                     // the new track (the driver gives it the old one's id)
    std::vector<std::size_t> keys;   // indices, in `track`, of the keys changed or added
    std::size_t keysAdded = 0;
    // The report's message, given the deviation the driver measured (degrees for rotations,
    // else units), for the messages that quote it.
    std::function<std::string(double maxDeviation)> message;
};

// A message that does not quote the deviation.
std::function<std::string(double)> plainMessage(std::string message);

// A transform's answer for one track: nothing to repair (the default), a repaired track,
// or a refusal that stops the whole repair with an EditError naming the track and reason.
struct TrackOutcome {
    TrackOutcome() = default;
    TrackOutcome(TrackRepair r) : repair(std::move(r)) {}  // NOLINT: implicit by design
    static TrackOutcome refuse(std::string reason);

    std::optional<TrackRepair> repair;
    std::string refusal;  // not empty: refused
};

// `before` is the track as the driver holds it; `doc` the document it is in (for the
// node's rest pose).
using TrackTransform = std::function<TrackOutcome(const Document& doc, TrackRef ref, const Track& before)>;

struct RepairScope {
    const char* operation;                     // "hemisphere": the report's and the errors' name
    const std::vector<TrackRef>& named;        // RepairOptions::tracks; empty: every track that applies
    std::function<bool(const Track&)> applies;  // a named track it does not apply to is an EditError
};

// Runs `transform` on every track of `scope`, in order. Each repaired track is measured
// against the one it replaces (rotation tracks: degrees between the played rotations; other
// tracks: the largest difference of their curves) and reported as a RepairChange.
// Throws EditError for a named track the repair does not apply to (before any transform
// runs) and for a refusal; an exception from a transform passes through. Either way no
// result is returned, and `doc` was a copy.
RepairResult runTrackRepair(Document doc, const RepairScope& scope, const TrackTransform& transform);

}  // namespace kinema
