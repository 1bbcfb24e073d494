#pragma once
// Rotation repairs (docs/ROTATION-REPAIR.md): each is an edit Document -> Document (one
// undo step) that returns the new document and a report of what it changed. `tracks`
// limits an operation to some tracks; empty means every track it applies to. A track an
// operation does not apply to (a quaternion repair on an Euler track) is left alone when
// chosen by "every track" and refused with EditError when named.
//
// Which repairs keep the motion: normalize (at the keys; between LINEAR keys the path
// non-unit keys bent becomes true slerp), hemisphere on
// LINEAR/STEP curves, densify, zero-end-tangents (those tangents are never played),
// to-quaternion / to-euler / change-order (within the reported bound). Which change it on
// purpose: hemisphere on CUBICSPLINE curves that swung through the other hemisphere,
// euler-filter, reinterpret-order, degrees-to-radians, flatten-constant.
#include <cstddef>
#include <string>
#include <vector>

#include "model/document.h"
#include "model/edits.h"
#include "model/rotation.h"

namespace kinema {

struct RepairChange {
    TrackRef track;
    std::string operation;           // "hemisphere", "densify", ...
    std::vector<std::size_t> keys;   // indices (in the result) of the keys changed or added
    std::size_t keysAdded = 0;
    double maxDeviation = 0;         // how far the motion moved: degrees for rotations, else units
    std::string message;
};

struct RepairResult {
    Document doc;
    std::vector<RepairChange> changes;
};

struct RepairOptions {
    std::vector<TrackRef> tracks;     // empty: every track the operation applies to
    double maxStepDegrees = 90;       // densify: consecutive rotations further apart get keys between
    double toleranceDegrees = 0.01;   // conversions: the bound on the played rotation's error
};

// Quaternion tracks: each key whose dot with the previous is negative is negated. Its
// tangents go with it, unless they agree with the neighbouring keys only un-negated (a
// file whose keys were sign-canonicalised without their tangents): then they are kept.
RepairResult hemisphereContinuity(Document doc, const RepairOptions& options = {});
// Quaternion tracks: keys of norm further than 1e-3 from 1 are normalised, their
// tangents scaled with them; a zero quaternion becomes the identity.
RepairResult normalizeQuaternions(Document doc, const RepairOptions& options = {});
// Euler tracks whose three curves share key times: per key, the equivalent triple
// (2 pi unwraps and the (a + pi, pi - b, c + pi) family in the track's own order) closest
// to the previous key; slopes are kept. Other Euler tracks: per curve, 2 pi unwraps.
RepairResult eulerFilter(Document doc, const RepairOptions& options = {});
// Keys inserted wherever consecutive rotations are more than maxStepDegrees apart,
// following the source motion: Euler tracks split their curves exactly (an Euler step
// is the largest change of one angle); LINEAR quaternions add slerp points (exact);
// CUBICSPLINE quaternions add keys on the cubic until within toleranceDegrees.
RepairResult densifyRotations(Document doc, const RepairOptions& options = {});
// Euler tracks become CUBICSPLINE quaternion tracks (STEP when all segments are
// constant), within toleranceDegrees, the bound reported.
RepairResult eulerToQuaternion(Document doc, const RepairOptions& options = {});
// Quaternion (or Euler, for changeEulerOrder) tracks become Euler tracks in `order`,
// continuous and unwrapped, cubic with keys added until within toleranceDegrees.
RepairResult quaternionToEuler(Document doc, EulerOrder order, const RepairOptions& options = {});
RepairResult changeEulerOrder(Document doc, EulerOrder order, const RepairOptions& options = {});
// Keeps the numbers and changes the order (a file exported with the wrong one).
RepairResult reinterpretEulerOrder(Document doc, EulerOrder order, const RepairOptions& options = {});
// Euler tracks: values and slopes times pi / 180.
RepairResult degreesToRadians(Document doc, const RepairOptions& options = {});
// First in-tangent and last out-tangent set to zero (scalar curves and quaternions).
RepairResult zeroEndTangents(Document doc, const RepairOptions& options = {});
// Curves (and quaternion curves) whose keys all hold one value get zero tangents.
RepairResult flattenConstantChannels(Document doc, const RepairOptions& options = {});

}  // namespace kinema
