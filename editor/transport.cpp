#include "editor/transport.h"

#include <algorithm>
#include <cmath>

namespace kinema::editor {

long frameAt(double t, double fps) { return std::lround(std::floor(t * fps + kFrameTolerance)); }

double frameTime(long frame, double fps) { return static_cast<double>(frame) / fps; }

double snapToFrame(double t, double fps) { return std::round(t * fps) / fps; }

double stepFrames(double t, long frames, double fps)
{
    const double f = t * fps;
    if (frames >= 0) return frameTime(std::lround(std::floor(f + kFrameTolerance)) + frames, fps);
    return frameTime(std::lround(std::ceil(f - kFrameTolerance)) + frames, fps);
}

double clampTo(double t, PlayRange range) { return std::clamp(t, range.start, std::max(range.start, range.end)); }

PlayPosition playPosition(double from, double elapsed, PlayRange range, bool loop)
{
    if (range.length() <= 0) return {range.start, true};
    const double t = from + elapsed;
    if (t < range.end) return {t, false};
    if (!loop) return {range.end, true};
    return {range.start + std::fmod(t - range.start, range.length()), false};
}

double playStart(double t, PlayRange range) { return t >= range.start && t < range.end ? t : range.start; }

long tickStep(double pixelsPerFrame, double minPixels)
{
    if (!(pixelsPerFrame > 0)) return 1;
    for (long decade = 1;; decade *= 10) {
        for (long m : {1L, 2L, 5L})
            if (static_cast<double>(m * decade) * pixelsPerFrame >= minPixels) return m * decade;
        if (decade > 100000000L) return decade * 10;
    }
}

}  // namespace kinema::editor
