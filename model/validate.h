#pragma once
// validate() lists everything wrong with editable data, each with where it is and why.
// The rules:
// - Curve: key times, values and slopes are finite; times strictly increase.
// - QuatCurve: times finite and strictly increasing; values finite and of unit length
//   (within 1e-3; a zero quaternion is an error); tangents finite.
// - Track: its node exists in the scene; it has the curves its kind needs (3 for
//   translation, scale and Euler; at least 1 for weights; 1 for a property, whose path
//   starts with '.'); a quaternion track has no scalar curves and others no quaternion
//   keys.
// - Clip: a non-empty name; a finite duration >= 0; a finite fps > 0; every track valid.
// - Document: every node id unique and non-zero, every parent an existing node and no
//   parent cycle; clip names unique; every clip valid.
#include <string>
#include <vector>

#include "model/clip.h"
#include "model/curve.h"
#include "model/document.h"
#include "model/quat_curve.h"
#include "model/scene.h"
#include "model/track.h"

namespace kinema {

struct Problem {
    std::string where;  // "clip \"walk\", track 2 (translation of \"arm\"), curve y, key 3"
    std::string what;   // "time not greater than the previous key"
    bool operator==(const Problem&) const = default;
};

std::vector<Problem> validate(const Curve& curve, const std::string& where);
std::vector<Problem> validate(const QuatCurve& curve, const std::string& where);
std::vector<Problem> validate(const Track& track, const Scene& scene, const std::string& where);
std::vector<Problem> validate(const Clip& clip, const Scene& scene);
std::vector<Problem> validate(const Scene& scene);
std::vector<Problem> validate(const Document& doc);

// "translation of \"arm\"" for messages.
std::string describe(const Track& track, const Scene& scene);

}  // namespace kinema
