#pragma once
// Where keys and tangent handles are on screen, and what is under a point.
//
// Handle convention: the out-handle of key k at (t_k, v_k) with out-slope m sits at
// (t_k + dt/3, v_k + m dt/3), dt = t_k+1 - t_k; the in-handle uses the previous segment
// symmetrically. A cubic Hermite segment is the Bezier with control points at 1/3 of its
// span, so a handle there is exactly the glTF tangent (docs/MODEL.md). An end key's outer
// handle borrows its one segment's span. Positions are world units (seconds, display value).
#include <QPointF>
#include <QRectF>

#include <optional>
#include <vector>

#include "editor/channels.h"
#include "editor/selection.h"
#include "editor/view_transform.h"

namespace kinema::editor {

// World position of a handle of a scalar key; nullopt for a quaternion channel or a lone key.
std::optional<QPointF> handlePosition(const ChannelKeys& keys, const Channel& channel, std::size_t key, KeyPart side);

// The slope (display units per second) a handle dragged to world point `to` gives key
// (kt, kv): the direction from the key to the point. A point on the wrong side of the key
// in time is clamped to `minDt` on the handle's side, so the slope stays finite.
double slopeFromHandle(double kt, double kv, QPointF to, KeyPart side, double minDt);

struct Hit {
    enum class Kind { None, Key, Handle, Curve };
    Kind kind = Kind::None;
    KeyId id;          // Key and Handle: what was hit; Curve: its channel
    double time = 0;   // Curve: the time under the point
};

// Handles (of keys that show them) come first, then keys, then curves; within a kind the
// nearest within `radius` pixels wins.
Hit hitTest(const Document& doc, const std::vector<Channel>& channels, const std::vector<char>& shown,
            const Selection& selection, const ViewTransform& view, QPointF p, double radius);

// Keys of shown channels inside `rect` (pixels).
std::vector<KeyId> keysInRect(const Document& doc, const std::vector<Channel>& channels, const std::vector<char>& shown,
                              const ViewTransform& view, QRectF rect);

// The world bounds of the given keys (all keys of shown channels when `ids` is null), plus
// their values; false when there are none.
bool keyBounds(const Document& doc, const std::vector<Channel>& channels, const std::vector<char>& shown,
               const std::vector<KeyId>* ids, QRectF& bounds);

}  // namespace kinema::editor
