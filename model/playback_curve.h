#pragma once
// One curve in the playback runtime's form (model/playback.h), for code that samples a
// single curve at increasing times rather than a clip into a pose: the curve editor draws
// one polyline per curve, one sample per pixel column, left to right.
//
// The form is the runtime's, for one channel: every segment kept as its cubic in
// s = (t - t_k) / (t_k+1 - t_k), power by power (linear and constant segments with zero
// square and cube terms); a LINEAR quaternion segment as the runtime's slerp centred on
// its middle (m cos y + n sin y, y = (s - 1/2) theta; three.js slerpFlat's lerp branch at a
// dot of 0.9995 or more kept as such), a CUBICSPLINE one as 4 Hermite lanes normalised.
// Evaluation equals model/evaluate.h's within 1e-9 (tests/model/playback_curve_test.cpp;
// rounding, in practice): the slerp's sin and cos come from the runtime's series with
// three more terms, exact to double precision, because the curve editor draws a
// quaternion component large (1e-10, the runtime's series error, is 3e-8 px at 300 px
// per unit) and its drawing must be model/evaluate's (tests/editor/curve_forms_test.cpp).
//
// Why not a one-track PlaybackClip: the curve editor rebuilds the form of every curve a
// drag changes, on every mouse move, and PlaybackClip's builder (groups, a stream sorted
// by time, fresh buffers) costs about 5 ms per 10,000-key curve on the project machine
// (docs/PERFORMANCE.md "Curve drawing through the runtime"). This builder is one pass over
// the keys into buffers that a rebuild reuses.
//
// The caller owns the cursor (PlaybackCurveCursor), as a PlaybackContext: the form is
// immutable once built and one form can be sampled with any number of cursors. The
// cursor gallops from its segment (steps of 1, 2, 4, ... then a binary search), so the
// next pixel column a few keys on costs a comparison or two and any jump O(log n). The
// runtime's table of one entry per key interval is left out: building it was a third of
// the build, which a drag move pays for every moved curve.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "model/curve.h"
#include "model/quat.h"
#include "model/quat_curve.h"

namespace kinema {

// Where a cursor is: the segment it was last in, for the form built as `built`.
struct PlaybackCurveCursor {
    std::uint64_t built = 0;
    std::size_t segment = 0;
};

class PlaybackCurve {
public:
    // No keys: evaluates to 0.
    PlaybackCurve() = default;
    PlaybackCurve(const Curve& curve, double fallback) { assign(curve, fallback); }
    PlaybackCurve(const QuatCurve& curve, int component, const Quat& fallback) { assign(curve, component, fallback); }

    // Rebuild from a scalar curve; a curve without keys evaluates to `fallback`, as
    // evaluate(curve, t, fallback) does. Keeps the buffers' capacity.
    void assign(const Curve& curve, double fallback);
    // Rebuild from component `component` (0..3: x, y, z, w) of a quaternion curve as
    // evaluate(curve, t, fallback) plays it.
    void assign(const QuatCurve& curve, int component, const Quat& fallback);

    std::size_t keyCount() const { return times_.size(); }

    // The value at t. NaN and times before the first key hold the first key, as
    // model/evaluate.h does.
    double sample(double t, PlaybackCurveCursor& cursor) const;

private:
    enum class Mode : unsigned char { Scalar, QuatSlerp, QuatCubic };  // STEP quaternions are Scalar
    std::size_t seek(double t, PlaybackCurveCursor& cursor) const;

    std::uint64_t built_ = 0;  // unique per build, so a cursor never trusts a stale segment
    Mode mode_ = Mode::Scalar;
    int component_ = 0;
    double fallback_ = 0;
    double first_ = 0, last_ = 0;      // the holds before the first key and from the last
    std::vector<double> times_;
    std::vector<double> records_;      // per segment: 1 / (t_k+1 - t_k), then the mode's payload
};

}  // namespace kinema
