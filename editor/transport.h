#pragma once
// The timeline's time arithmetic: pure functions of seconds and a frame rate, so they can
// be checked against hand calculations. Frame k starts at k / fps seconds and covers
// [k / fps, (k + 1) / fps). Frame rates are positive (the fps field's minimum is 1).
namespace kinema::editor {

// A span of time in seconds, start <= end.
struct PlayRange {
    double start = 0;
    double end = 0;
    double length() const { return end - start; }
    bool operator==(const PlayRange&) const = default;
};

// Frame numbers allow this much of a frame, so that k / fps * fps, which floating point
// may give as k - 1e-15, is frame k and not k - 1.
inline constexpr double kFrameTolerance = 1e-6;

// The frame whose span holds t: floor(t * fps).
long frameAt(double t, double fps);
double frameTime(long frame, double fps);
// The nearest frame's time: round(t * fps) / fps (what scrubbing snaps to).
double snapToFrame(double t, double fps);
// The time `frames` frames on from t (back when negative): the first frame strictly after
// t, then on; the first frame strictly before t, then back. From t between two frames, one
// step forward lands on the next frame and one step back on the frame t is in.
double stepFrames(double t, long frames, double fps);
double clampTo(double t, PlayRange range);

struct PlayPosition {
    double time = 0;
    bool finished = false;  // not looping, and the end of the range was reached
    bool operator==(const PlayPosition&) const = default;
};

// Where playback that began at time `from` is after `elapsed` seconds of real time (speed
// 1): from + elapsed, wrapped into [start, end) when looping, held at the end otherwise.
// An empty range finishes at once.
PlayPosition playPosition(double from, double elapsed, PlayRange range, bool loop);
// Where pressing play starts: t itself inside [start, end), else the range's start (so
// play at the end plays again).
double playStart(double t, PlayRange range);

// The smallest of 1, 2, 5, 10, 20, 50, ... frames that is at least `minPixels` wide at
// `pixelsPerFrame` (the scrub bar's tick spacing).
long tickStep(double pixelsPerFrame, double minPixels);

}  // namespace kinema::editor
