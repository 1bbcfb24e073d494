#pragma once
// The names a .kinema file gives enums (docs/FILE_FORMAT.md), for its reader and writer.
#include <utility>

#include "model/blend_graph.h"
#include "model/curve.h"
#include "model/rotation.h"
#include "model/track.h"

namespace kinema::detail {

inline const char* name(Interpolation i)
{
    switch (i) {
    case Interpolation::Constant: return "constant";
    case Interpolation::Linear: return "linear";
    case Interpolation::Cubic: return "cubic";
    }
    return "cubic";
}

inline const char* name(TangentMode m)
{
    switch (m) {
    case TangentMode::Auto: return "auto";
    case TangentMode::AutoClamped: return "auto-clamped";
    case TangentMode::Flat: return "flat";
    case TangentMode::Linear: return "linear";
    case TangentMode::Free: return "free";
    case TangentMode::Broken: return "broken";
    }
    return "auto-clamped";
}

constexpr std::pair<Interpolation, const char*> kInterpolations[] = {
    {Interpolation::Constant, "constant"}, {Interpolation::Linear, "linear"}, {Interpolation::Cubic, "cubic"}};
constexpr std::pair<TangentMode, const char*> kTangentModes[] = {
    {TangentMode::Auto, "auto"}, {TangentMode::AutoClamped, "auto-clamped"}, {TangentMode::Flat, "flat"},
    {TangentMode::Linear, "linear"}, {TangentMode::Free, "free"}, {TangentMode::Broken, "broken"}};
constexpr std::pair<EulerOrder, const char*> kOrders[] = {
    {EulerOrder::XYZ, "XYZ"}, {EulerOrder::YZX, "YZX"}, {EulerOrder::ZXY, "ZXY"},
    {EulerOrder::XZY, "XZY"}, {EulerOrder::YXZ, "YXZ"}, {EulerOrder::ZYX, "ZYX"}};
constexpr std::pair<TrackKind, const char*> kKinds[] = {
    {TrackKind::Translation, "translation"}, {TrackKind::Scale, "scale"},
    {TrackKind::EulerRotation, "euler"},     {TrackKind::QuatRotation, "rotation"},
    {TrackKind::Weights, "weights"},         {TrackKind::Property, "property"}};

constexpr std::pair<LoopMode, const char*> kLoops[] = {
    {LoopMode::Once, "once"}, {LoopMode::Repeat, "repeat"}, {LoopMode::PingPong, "ping-pong"}};
constexpr std::pair<CrossfadeMode, const char*> kFadeModes[] = {
    {CrossfadeMode::Constant, "constant"}, {CrossfadeMode::Curve, "curve"}, {CrossfadeMode::Timed, "timed"}};
constexpr const char* kNodeKinds[] = {"clip", "crossfade", "additive", "mask", "time-scale", "output"};

inline const char* name(LoopMode m)
{
    for (const auto& [value, label] : kLoops)
        if (value == m) return label;
    return "repeat";
}

inline const char* name(CrossfadeMode m)
{
    for (const auto& [value, label] : kFadeModes)
        if (value == m) return label;
    return "constant";
}

}  // namespace kinema::detail
