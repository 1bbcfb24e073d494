#include "editor/view_transform.h"

#include <algorithm>

namespace kinema::editor {

namespace {
// Beyond these the transform loses precision or the view becomes useless.
constexpr double kMinScale = 1e-6, kMaxScale = 1e9;
}

void ViewTransform::zoomAt(QPointF p, double fx, double fy)
{
    const double t = timeAt(p.x()), v = valueAt(p.y());
    sx = std::clamp(sx * fx, kMinScale, kMaxScale);
    sy = std::clamp(sy * fy, kMinScale, kMaxScale);
    t0 = t - p.x() / sx;
    v0 = v + p.y() / sy;
}

void ViewTransform::panBy(QPointF pixels)
{
    t0 -= pixels.x() / sx;
    v0 += pixels.y() / sy;
}

void ViewTransform::frame(double tmin, double tmax, double vmin, double vmax, QRectF area)
{
    if (tmax - tmin <= 0) {
        tmin -= 0.5;
        tmax += 0.5;
    }
    if (vmax - vmin <= 0) {
        vmin -= 1;
        vmax += 1;
    }
    sx = std::clamp(area.width() / (tmax - tmin), kMinScale, kMaxScale);
    sy = std::clamp(area.height() / (vmax - vmin), kMinScale, kMaxScale);
    t0 = tmin - area.left() / sx;
    v0 = vmax + area.top() / sy;
}

}  // namespace kinema::editor
