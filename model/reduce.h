#pragma once
// Keyframe reduction: the fewest keys that stay within a tolerance of a track's motion.
//
// The input is measured densely: at every key of the track (the union of its curves'
// key times) and at 7 points inside every interval between them. A track is reduced as
// one: the curves of a translation, scale or Euler track keep shared key times (glTF
// writes one time accessor per track), and the deviation is the distance between the
// vectors (translation, scale, weights and properties per value) or the angle between
// the rotations (quaternion and Euler tracks: as quaternions, 4 atan2(|a - b|, |a + b|)
// of the unit quaternions on one hemisphere, which stays exact near 0 where 2 acos |dot|
// does not).
//
// Keys go at measured points, greedily as far as the fit holds (probing 1, 2, 4, ...
// then bisecting), aiming at 98% of the tolerance on the measured points so that the
// points between them hold too. Cubic mode fits Hermite segments (normalised Hermite for
// quaternions, as three.js plays CUBICSPLINE) whose end slopes are fitted to the measured
// values of that segment alone: least squares, then Lawson's reweighting towards the
// minimax slopes, then central differences of the measured values. Each segment keeps
// its own slopes, so tangents are broken at the keys (glTF CUBICSPLINE stores an in and
// an out tangent per key). Linear mode fits lerp or slerpFlat. Where even one
// interval cannot be fitted (a step, a kink sharper than the tolerance), a scalar track
// keeps that interval exactly: same interpolation, its values and one-sided slopes at
// the ends. A track whose motion stays within the tolerance of its first value becomes
// one key. Tracks with fewer than 3 keys are left as they are.
#include <cstddef>
#include <string>
#include <vector>

#include "model/clip.h"
#include "model/document.h"
#include "model/track.h"

namespace kinema {

struct ReduceOptions {
    enum class Mode { Cubic, Linear };
    Mode mode = Mode::Cubic;
    double positionTolerance = 1e-4;     // scene units
    double rotationToleranceDeg = 0.01;  // degrees
    double scaleTolerance = 1e-4;
    double scalarTolerance = 1e-4;       // morph weights and properties
};

struct TrackReduction {
    TrackId track = 0;
    std::size_t keysBefore = 0;  // key times of the track (its curves' union)
    std::size_t keysAfter = 0;
    double largestError = 0;     // measured; radians for rotations
    double tolerance = 0;        // the one used, radians for rotations
    bool changed = false;
};

// The reduced track (the same id, node and kind) and what happened to it.
Track reduceTrack(const Track& track, const ReduceOptions& options, TrackReduction& report);

struct ReduceReport {
    std::vector<TrackReduction> tracks;
    std::size_t keysBefore = 0, keysAfter = 0;
};

// An edit: reduces the given tracks of a clip (all of them when `tracks` is empty) and
// returns the document with them replaced. Unknown ids are ignored.
Document reduceClipTracks(const Document& doc, ClipId clip, const std::vector<TrackId>& tracks,
                          const ReduceOptions& options, ReduceReport& report);

}  // namespace kinema
