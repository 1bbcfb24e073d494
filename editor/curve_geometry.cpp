#include "editor/curve_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinema::editor {

std::optional<QPointF> handlePosition(const ChannelKeys& keys, const Channel& channel, std::size_t k, KeyPart side)
{
    const Key* key = keys.key(k);
    const std::size_t n = keys.size();
    if (!key || n < 2 || side == KeyPart::Key) return std::nullopt;
    const bool out = side == KeyPart::OutHandle;
    double dt;
    if (out)
        dt = k + 1 < n ? keys.time(k + 1) - key->time : key->time - keys.time(k - 1);
    else
        dt = k > 0 ? key->time - keys.time(k - 1) : keys.time(k + 1) - key->time;
    const double third = dt / 3;
    const double m = (out ? key->outSlope : key->inSlope) * channel.scale();
    const double v = channel.toDisplay(key->value);
    return out ? QPointF(key->time + third, v + m * third) : QPointF(key->time - third, v - m * third);
}

double slopeFromHandle(double kt, double kv, QPointF to, KeyPart side, double minDt)
{
    double dt = to.x() - kt;
    if (side == KeyPart::OutHandle)
        dt = std::max(dt, minDt);
    else
        dt = std::min(dt, -minDt);
    return (to.y() - kv) / dt;
}

namespace {
double distance2(QPointF a, QPointF b)
{
    const QPointF d = a - b;
    return d.x() * d.x() + d.y() * d.y();
}
}  // namespace

Hit hitTest(const Document& doc, const std::vector<Channel>& channels, const std::vector<char>& shown,
            const Selection& selection, const ViewTransform& view, QPointF p, double radius)
{
    const double r2 = radius * radius;
    Hit best;
    double bestD = std::numeric_limits<double>::infinity();
    // Handles of keys that show them.
    for (const KeyId& id : selection.items()) {
        if (id.channel >= channels.size() || !shown[id.channel]) continue;
        const Channel& ch = channels[id.channel];
        const ChannelKeys keys(doc, ch);
        if (id.key >= keys.size()) continue;
        for (KeyPart side : {KeyPart::InHandle, KeyPart::OutHandle}) {
            const auto h = handlePosition(keys, ch, id.key, side);
            if (!h) continue;
            const double d = distance2(view.toPixel(h->x(), h->y()), p);
            if (d <= r2 && d < bestD) {
                bestD = d;
                best = {Hit::Kind::Handle, {id.channel, id.key, side}, 0};
            }
        }
    }
    if (best.kind != Hit::Kind::None) return best;
    // Keys: only those within the radius in time, found by binary search.
    const double tLo = view.timeAt(p.x() - radius), tHi = view.timeAt(p.x() + radius);
    for (std::size_t c = 0; c < channels.size(); ++c) {
        if (!shown[c]) continue;
        const ChannelKeys keys(doc, channels[c]);
        for (std::size_t k = keys.lowerBound(tLo); k < keys.size() && keys.time(k) <= tHi; ++k) {
            const double d = distance2(view.toPixel(keys.time(k), channels[c].toDisplay(keys.value(k))), p);
            if (d <= r2 && d < bestD) {
                bestD = d;
                best = {Hit::Kind::Key, {c, k, KeyPart::Key}, 0};
            }
        }
    }
    if (best.kind != Hit::Kind::None) return best;
    const double t = view.timeAt(p.x());
    for (std::size_t c = 0; c < channels.size(); ++c) {
        if (!shown[c]) continue;
        const ChannelKeys keys(doc, channels[c]);
        const double d = std::abs(view.y(channels[c].toDisplay(keys.evaluate(t))) - p.y());
        if (d <= radius && d * d < bestD) {
            bestD = d * d;
            best = {Hit::Kind::Curve, {c, 0, KeyPart::Key}, t};
        }
    }
    return best;
}

std::vector<KeyId> keysInRect(const Document& doc, const std::vector<Channel>& channels, const std::vector<char>& shown,
                              const ViewTransform& view, QRectF rect)
{
    rect = rect.normalized();
    std::vector<KeyId> ids;
    const double tLo = view.timeAt(rect.left()), tHi = view.timeAt(rect.right());
    for (std::size_t c = 0; c < channels.size(); ++c) {
        if (!shown[c]) continue;
        const ChannelKeys keys(doc, channels[c]);
        for (std::size_t k = keys.lowerBound(tLo); k < keys.size() && keys.time(k) <= tHi; ++k) {
            const double y = view.y(channels[c].toDisplay(keys.value(k)));
            if (y >= rect.top() && y <= rect.bottom()) ids.push_back({c, k, KeyPart::Key});
        }
    }
    return ids;
}

bool keyBounds(const Document& doc, const std::vector<Channel>& channels, const std::vector<char>& shown,
               const std::vector<KeyId>* ids, QRectF& bounds)
{
    double t0 = std::numeric_limits<double>::infinity(), t1 = -t0, v0 = t0, v1 = -t0;
    auto include = [&](const ChannelKeys& keys, const Channel& ch, std::size_t k) {
        const double t = keys.time(k), v = ch.toDisplay(keys.value(k));
        t0 = std::min(t0, t);
        t1 = std::max(t1, t);
        v0 = std::min(v0, v);
        v1 = std::max(v1, v);
    };
    if (ids) {
        for (const KeyId& id : *ids) {
            if (id.channel >= channels.size()) continue;
            const ChannelKeys keys(doc, channels[id.channel]);
            if (id.key < keys.size()) include(keys, channels[id.channel], id.key);
        }
    } else {
        for (std::size_t c = 0; c < channels.size(); ++c) {
            if (!shown[c]) continue;
            const ChannelKeys keys(doc, channels[c]);
            for (std::size_t k = 0; k < keys.size(); ++k) include(keys, channels[c], k);
        }
    }
    if (!(t1 >= t0)) return false;
    bounds = QRectF(QPointF(t0, v0), QPointF(t1, v1));
    return true;
}

}  // namespace kinema::editor
