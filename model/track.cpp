#include "model/track.h"

#include <array>

namespace kinema {

namespace {
constexpr std::array<std::pair<TrackKind, std::string_view>, 6> kKindNames = {{
    {TrackKind::Translation, "translation"},
    {TrackKind::Scale, "scale"},
    {TrackKind::EulerRotation, "euler"},
    {TrackKind::QuatRotation, "rotation"},
    {TrackKind::Weights, "weights"},
    {TrackKind::Property, "property"},
}};
}  // namespace

std::string_view toString(TrackKind kind)
{
    for (const auto& [k, name] : kKindNames)
        if (k == kind) return name;
    return "translation";
}

std::optional<TrackKind> trackKindFromString(std::string_view text)
{
    for (const auto& [k, name] : kKindNames)
        if (name == text) return k;
    return std::nullopt;
}

std::optional<std::size_t> requiredCurveCount(TrackKind kind)
{
    switch (kind) {
    case TrackKind::Translation:
    case TrackKind::Scale:
    case TrackKind::EulerRotation: return 3;
    case TrackKind::QuatRotation: return 0;
    case TrackKind::Property: return 1;
    case TrackKind::Weights: return std::nullopt;
    }
    return std::nullopt;
}

std::size_t Track::keyCount() const
{
    std::size_t n = rotation->keys.size();
    for (const auto& curve : curves) n += curve->keys.size();
    return n;
}

Track makeTrack(NodeId node, TrackKind kind, std::size_t weightCount)
{
    Track track;
    track.node = node;
    track.kind = kind;
    const std::size_t count = requiredCurveCount(kind).value_or(weightCount);
    track.curves.assign(count, Cow<Curve>());
    return track;
}

}  // namespace kinema
