#include "model/clip.h"

#include <algorithm>

namespace kinema {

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
