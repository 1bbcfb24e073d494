#pragma once
// Tangent modes, as slopes in units per second (docs/MODEL.md has the rules and why):
// - Auto: the mean of the two neighbouring secant slopes; at an end key, the secant of its
//   one segment. in == out.
// - AutoClamped (Blender's HD_AUTO_ANIM, local form): flat at local extrema (a neighbour
//   on each side at or beyond the key's value on the same side) and at the first and
//   last key; otherwise the Auto slope, reduced so that neither 1/3 handle passes the
//   neighbour's value (|m| <= 3|dv|/dt on each side), so a cubic segment never
//   overshoots its keys.
// - Flat: 0.
// - Linear: in = secant of the left segment, out = secant of the right segment (an end
//   key uses its one secant for both).
// - Free: in == out, set by the user. Broken: in and out set independently.
// One key alone has zero slopes in every derived mode.
#include <cstddef>

#include "model/curve.h"

namespace kinema {

bool derivesSlopes(TangentMode mode);

// Recomputes the slopes of every key whose mode derives them.
void updateTangents(Curve& curve);

// Recomputes keys [first, last] only (clamped to the curve); what a single-key edit needs
// is first = k - 1, last = k + 1.
void updateTangents(Curve& curve, std::size_t first, std::size_t last);

}  // namespace kinema
