#include "model/clip.h"

#include <algorithm>

namespace kinema {

int Clip::trackIndex(TrackId track) const
{
    for (std::size_t i = 0; i < tracks.size(); ++i)
        if (tracks[i]->id == track) return static_cast<int>(i);
    return -1;
}

TrackId Clip::nextTrackId() const
{
    TrackId next = 1;
    for (const auto& track : tracks) next = std::max(next, static_cast<TrackId>(track->id + 1));
    return next;
}

double lastKeyTime(const Clip& clip)
{
    double last = 0;
    for (const auto& track : clip.tracks) {
        for (const auto& curve : track->curves)
            if (!curve->keys.empty()) last = std::max(last, curve->keys.back().time);
        if (!track->rotation->keys.empty()) last = std::max(last, track->rotation->keys.back().time);
    }
    return last;
}

}  // namespace kinema
