#pragma once
// World <-> pixels for the curve view. World x is time in seconds, world y the displayed
// value (degrees for Euler rotations, -1..1 in normalised mode); y grows upwards on screen.
//   x = (t - t0) * sx        y = (v0 - v) * sy
// Plain value type: the widget owns one, the tests and the benchmark build their own.
#include <QPointF>
#include <QRectF>

namespace kinema::editor {

struct ViewTransform {
    double t0 = -0.25;  // time at pixel x = 0
    double v0 = 1.5;    // value at pixel y = 0
    double sx = 200;    // pixels per second
    double sy = 100;    // pixels per value unit

    double x(double t) const { return (t - t0) * sx; }
    double y(double v) const { return (v0 - v) * sy; }
    QPointF toPixel(double t, double v) const { return {x(t), y(v)}; }
    double timeAt(double px) const { return t0 + px / sx; }
    double valueAt(double py) const { return v0 - py / sy; }

    // Scales by (fx, fy) about pixel p: the world point under p stays under p.
    void zoomAt(QPointF p, double fx, double fy);
    // Moves the content by `pixels` (it follows the mouse).
    void panBy(QPointF pixels);
    // Fits [tmin, tmax] x [vmin, vmax] into `area` (pixels). A zero span gets a default
    // extent so a single key or a flat curve still frames sensibly.
    void frame(double tmin, double tmax, double vmin, double vmax, QRectF area);
};

}  // namespace kinema::editor
