#pragma once
#include <string>
#include <vector>

#include "model/cow.h"
#include "model/track.h"

namespace kinema {

struct Clip {
    std::string name;
    double duration = 0;  // seconds; playback covers [0, duration] as in three.js
    double fps = 30;      // a view and snapping setting, never the storage unit
    std::vector<Cow<Track>> tracks;
    bool operator==(const Clip&) const = default;
};

// three.js AnimationClip.resetDuration: the last key time over all tracks (0 if none).
double lastKeyTime(const Clip& clip);

}  // namespace kinema
