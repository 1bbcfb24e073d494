#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "model/cow.h"
#include "model/cow_vector.h"
#include "model/track.h"

namespace kinema {

// Stable ids (docs/MODEL.md "Ids"): a clip's id is unique in its document, a track's id
// unique in its clip; both start at 1, 0 means "not assigned yet" (model/ids.h assigns).
// Views refer to clips and tracks by id, never by index, so deleting or reordering keeps
// what they point at.
using ClipId = std::uint32_t;

struct Clip {
    ClipId id = 0;
    std::string name;
    double duration = 0;  // seconds; playback covers [0, duration] as in three.js
    double fps = 30;      // a view and snapping setting, never the storage unit
    // Shared in chunks between copies (model/cow_vector.h), so an edit of one track copies
    // one chunk of handles, not the whole list: a history entry costs what it changed.
    CowVector<Cow<Track>> tracks;
    bool operator==(const Clip&) const = default;

    // -1 when no track has this id.
    int trackIndex(TrackId track) const;
    TrackId nextTrackId() const;
};

// three.js AnimationClip.resetDuration: the last key time over all tracks (0 if none).
double lastKeyTime(const Clip& clip);

}  // namespace kinema
