#include "editor/channels.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kinema::editor {

namespace {

double component(const Quat& q, int c) { return c == 0 ? q.x : c == 1 ? q.y : c == 2 ? q.z : q.w; }

QString trackName(const Track& track)
{
    if (!track.name.empty()) return QString::fromStdString(track.name);
    if (track.kind == TrackKind::Property) return QString::fromStdString(track.property);
    const auto kind = toString(track.kind);
    QString name = QString::fromUtf8(kind.data(), static_cast<qsizetype>(kind.size()));
    if (track.kind == TrackKind::EulerRotation) {
        const auto order = toString(track.order);
        name += QStringLiteral(" (%1)").arg(QString::fromUtf8(order.data(), static_cast<qsizetype>(order.size())));
    }
    return name;
}

}  // namespace

// X red, Y green, Z blue, W grey (Blender's and Maya's axis colours).
QColor axisColour(std::size_t c)
{
    static const QColor colours[] = {QColor(232, 80, 80), QColor(110, 200, 90), QColor(80, 140, 240),
                                     QColor(170, 170, 170)};
    return colours[std::min<std::size_t>(c, 3)];
}

QColor paletteColour(std::size_t i)
{
    static const QColor colours[] = {QColor(240, 170, 60), QColor(200, 110, 220), QColor(80, 210, 210),
                                     QColor(230, 130, 150)};
    return colours[i % 4];
}

std::vector<Channel> buildChannels(const Document& doc, std::size_t clipIndex)
{
    const Clip& clip = clipAt(doc, clipIndex);
    std::vector<Channel> channels;
    static const char* const xyzw[] = {"X", "Y", "Z", "W"};
    for (std::size_t t = 0; t < clip.tracks.size(); ++t) {
        const Track& track = *clip.tracks[t];
        const int nodeIndex = doc.scene->indexOf(track.node);
        Channel base;
        base.clip = clip.id;
        base.track = track.id;
        base.node = track.node;
        base.nodeName = nodeIndex >= 0 ? QString::fromStdString(doc.scene->nodes[static_cast<std::size_t>(nodeIndex)].name)
                                       : QStringLiteral("(missing node)");
        base.trackName = trackName(track);
        if (track.kind == TrackKind::QuatRotation) {
            for (std::size_t c = 0; c < 4; ++c) {
                Channel ch = base;
                ch.ref = {clipIndex, t, c};
                ch.quat = true;
                ch.componentName = QString::fromLatin1(xyzw[c]);
                ch.colour = axisColour(c);
                channels.push_back(ch);
            }
            continue;
        }
        for (std::size_t c = 0; c < track.curves.size(); ++c) {
            Channel ch = base;
            ch.ref = {clipIndex, t, c};
            const bool vector = track.kind == TrackKind::Translation || track.kind == TrackKind::Scale ||
                                track.kind == TrackKind::EulerRotation;
            if (vector) {
                ch.componentName = QString::fromLatin1(xyzw[std::min<std::size_t>(c, 3)]);
                ch.colour = axisColour(c);
            } else if (track.kind == TrackKind::Weights) {
                ch.componentName = QStringLiteral("[%1]").arg(c);
                ch.colour = paletteColour(c);
            } else {
                ch.colour = paletteColour(t);
            }
            if (track.kind == TrackKind::EulerRotation) ch.unit = 180 / std::numbers::pi;
            ch.rest = restComponent(doc, ch.ref);
            channels.push_back(ch);
        }
    }
    return channels;
}

std::vector<Channel> buildWeightChannel(const Document& doc, std::size_t graph, GraphNodeId node)
{
    const CurveRef ref = CurveRef::weightCurve(graph, node);
    curveAt(doc, ref);  // throws EditError unless it is a crossfade
    const BlendGraph& g = *doc.graphs[graph];
    const GraphNode& n = *g.find(node);
    Channel ch;
    ch.ref = ref;
    ch.nodeName = QStringLiteral("%1 · %2").arg(QString::fromStdString(g.name),
                                                n.name.empty() ? QStringLiteral("crossfade %1").arg(node) : QString::fromStdString(n.name));
    ch.trackName = QStringLiteral("weight of b");
    ch.colour = QColor(240, 170, 60);
    return {ch};
}

void keepToggles(std::vector<Channel>& fresh, const std::vector<Channel>& old)
{
    for (Channel& ch : fresh)
        for (const Channel& o : old)
            if (o.clip == ch.clip && o.track == ch.track && o.ref.curve == ch.ref.curve && o.quat == ch.quat) {
                ch.visible = o.visible;
                ch.locked = o.locked;
                ch.solo = o.solo;
                ch.filtered = o.filtered;
                break;
            }
}

std::vector<char> shownChannels(const std::vector<Channel>& channels)
{
    const bool anySolo = std::any_of(channels.begin(), channels.end(), [](const Channel& c) { return c.solo && !c.filtered; });
    std::vector<char> shown(channels.size());
    for (std::size_t i = 0; i < channels.size(); ++i) {
        const Channel& c = channels[i];
        shown[i] = c.visible && !c.filtered && (!anySolo || c.solo);
    }
    return shown;
}

void normalise(std::vector<Channel>& channels, const Document& doc, bool on)
{
    for (Channel& ch : channels) {
        ch.gain = 1;
        ch.offset = 0;
        if (!on) continue;
        const ChannelKeys keys(doc, ch);
        // A graph's sampled output spans its samples (it has no keys).
        const std::vector<double>* samples = ch.sampled ? &ch.sampled->values : nullptr;
        const std::size_t n = samples ? samples->size() : keys.size();
        if (n == 0) continue;
        auto at = [&](std::size_t i) { return samples ? (*samples)[i] : keys.value(i); };
        double lo = at(0), hi = lo;
        for (std::size_t i = 1; i < n; ++i) {
            lo = std::min(lo, at(i));
            hi = std::max(hi, at(i));
        }
        lo *= ch.unit;
        hi *= ch.unit;
        // A flat curve is centred on 0 at its own scale.
        ch.gain = hi > lo ? 2 / (hi - lo) : 1;
        ch.offset = hi > lo ? -(hi + lo) / (hi - lo) : -lo;
    }
}

ChannelKeys::ChannelKeys(const Document& doc, const Channel& channel)
{
    if (channel.sampled) {  // a graph's output: no keys, its samples
        static const std::vector<Key> none;
        scalar_ = &none;
        sampled_ = channel.sampled.get();
        return;
    }
    if (!channel.quat) {
        curve_ = &curveAt(doc, channel.ref);  // a track's curve or a crossfade's weight curve
        scalar_ = &curve_->keys;
        rest_ = channel.rest;
        return;
    }
    const Track& track = trackAt(doc, channel.ref.trackRef());
    {
        quat_ = &*track.rotation;
        component_ = static_cast<int>(channel.ref.curve);
        const int n = doc.scene->indexOf(track.node);
        if (n >= 0) restQuat_ = doc.scene->nodes[static_cast<std::size_t>(n)].rotation;
    }
}

double ChannelKeys::evaluate(double t) const
{
    if (sampled_) return sampled_->at(t);
    if (curve_) return kinema::evaluate(*curve_, t, rest_);
    return component(kinema::evaluate(*quat_, t, restQuat_), component_);
}

std::size_t ChannelKeys::lowerBound(double t) const
{
    std::size_t lo = 0, hi = size();
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (time(mid) < t)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

}  // namespace kinema::editor
