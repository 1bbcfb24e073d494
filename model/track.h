#pragma once
// What animates one property of one node.
//   Translation, Scale: curves x, y, z.
//   EulerRotation: curves x, y, z (radians about the X, Y, Z axes) and an order.
//   QuatRotation: `rotation`, a quaternion curve.
//   Weights: one curve per morph target.
//   Property: one curve, bound by a three.js property path such as ".material.opacity".
#include <string>
#include <string_view>
#include <optional>
#include <vector>

#include "model/cow.h"
#include "model/curve.h"
#include "model/quat_curve.h"
#include "model/rotation.h"
#include "model/scene.h"

namespace kinema {

enum class TrackKind : unsigned char { Translation, Scale, EulerRotation, QuatRotation, Weights, Property };

std::string_view toString(TrackKind kind);
std::optional<TrackKind> trackKindFromString(std::string_view text);

using TrackId = std::uint32_t;  // unique within its clip; 0: not assigned (model/clip.h)

struct Track {
    TrackId id = 0;
    NodeId node = kNoNode;
    TrackKind kind = TrackKind::Translation;
    std::string name;      // the user's label; empty shows "node.property"
    std::string property;  // Property tracks only
    EulerOrder order = EulerOrder::XYZ;  // EulerRotation only
    std::vector<Cow<Curve>> curves;
    Cow<QuatCurve> rotation;  // QuatRotation only
    bool operator==(const Track&) const = default;

    std::size_t keyCount() const;
};

// A track of `kind` with the curves it needs (3 for vectors and Euler, `weightCount` for
// weights, 1 for a property) and no keys.
Track makeTrack(NodeId node, TrackKind kind, std::size_t weightCount = 0);

// The number of curves a track of this kind must have; weights take any number >= 1.
std::optional<std::size_t> requiredCurveCount(TrackKind kind);

}  // namespace kinema
