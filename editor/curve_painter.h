#pragma once
// Paints the curve view: clip range, grid, curves (from their runtime form), keys,
// the handles of selected keys, the box being dragged, rulers and the playhead. The widget
// and kinema-editor-bench both call paintCurves, so the benchmark measures the widget's
// own drawing.
#include <QRect>
#include <QRectF>
#include <QString>

#include <optional>
#include <vector>

#include "editor/channels.h"
#include "editor/selection.h"
#include "editor/view_transform.h"
#include "model/playback_curve.h"

class QPainter;

namespace kinema::editor {

class CurveForms;

// The rulers' sizes in pixels: time along the top, values along the left.
inline constexpr int kTimeRulerHeight = 30;
inline constexpr int kValueRulerWidth = 56;

struct CurveScene {
    const Document* doc = nullptr;
    const std::vector<Channel>* channels = nullptr;
    const std::vector<char>* shown = nullptr;
    const Selection* selection = nullptr;
    ViewTransform view;
    double playhead = 0;
    double duration = 0;  // the clip's range [0, duration] is shaded
    double fps = 30;
    std::optional<QRectF> box;  // rubber band, pixels
    QString banner;             // a line in the view's top left corner ("" for none)
    // The curves' runtime forms kept between paints (the view's; editor/curve_forms.h).
    // Null: built for this paint alone.
    CurveForms* forms = nullptr;
};

void paintCurves(QPainter& painter, QRect area, const CurveScene& scene);

// The polyline paintCurves draws for one channel in a view `width` pixels wide: one point
// per pixel column from the curve's runtime form (model/playback_curve.h), plus the keys
// that fall in a column (their min and max when several), so a curve with many keys per
// pixel still shows every spike and a step shows its jump. Without a form (a graph's
// samples; tests) the points come from ChannelKeys::evaluate.
void curvePoints(const CurveScene& scene, const Channel& channel, const PlaybackCurve* form, int width,
                 std::vector<QPointF>& points);

// A "nice" step (1, 2 or 5 times a power of ten) of at least `minimum`.
double niceStep(double minimum);

// A ruler label in frames, with the seconds at whole seconds ("12f", "1s 24f"); seconds
// without a frame rate. Shared with the dope sheet's ruler.
QString timeLabel(double t, double fps);
// The playhead's frame number as the timeline shows it (editor/transport.h frameAt: the
// frame whose span holds t, 33 at 1.4 s and 24 fps), for the curve editor's and the dope
// sheet's playhead tags.
QString playheadLabel(double t, double fps);
// A grid step in whole frames of at least `minimumFrames`; below a second, one that
// divides the second when the frame rate is whole.
double frameStep(double minimumFrames, double fps);

}  // namespace kinema::editor
