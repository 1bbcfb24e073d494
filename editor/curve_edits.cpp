#include "editor/curve_edits.h"

#include <algorithm>
#include <cmath>

#include "editor/curve_geometry.h"
#include "model/edits.h"

namespace kinema::editor {

DragOffset dragOffset(QPointF pixels, const ViewTransform& view, bool constrain, const SnapOptions& snap, double grabTime,
                      double grabValue)
{
    DragOffset o{pixels.x() / view.sx, -pixels.y() / view.sy};
    if (constrain) {
        if (std::abs(pixels.x()) >= std::abs(pixels.y()))
            o.dv = 0;
        else
            o.dt = 0;
    }
    if (snap.time && snap.fps > 0 && o.dt != 0) o.dt = std::round((grabTime + o.dt) * snap.fps) / snap.fps - grabTime;
    if (snap.value && snap.valueStep > 0 && o.dv != 0)
        o.dv = std::round((grabValue + o.dv) / snap.valueStep) * snap.valueStep - grabValue;
    return o;
}

KeyDrag::KeyDrag(Document start, const std::vector<Channel>& channels, const Selection& selection)
    : start_(std::move(start))
{
    std::vector<KeyId> others;
    for (const KeyId& id : selection.items()) {
        const bool movable = id.channel < channels.size() && channels[id.channel].editable();
        if (!movable) {
            others.push_back(id);
            continue;
        }
        if (groups_.empty() || groups_.back().channel != id.channel) {
            const Channel& ch = channels[id.channel];
            groups_.push_back({id.channel, ch.ref, ch.scale(), {}, {}});
        }
        if (id.part == KeyPart::Key)
            groups_.back().keys.push_back(id.key);
        else
            groups_.back().handles.push_back(id);
    }
    // Handles of keys that do not move stay selected where they are.
    for (Group& g : groups_) {
        std::vector<KeyId> kept;
        for (const KeyId& h : g.handles)
            if (std::binary_search(g.keys.begin(), g.keys.end(), h.key))
                kept.push_back(h);
            else
                others.push_back(h);
        g.handles = std::move(kept);
    }
    groups_.erase(std::remove_if(groups_.begin(), groups_.end(), [](const Group& g) { return g.keys.empty(); }),
                  groups_.end());
    others_.set(std::move(others));
}

Document KeyDrag::apply(DragOffset offset, Selection* moved) const
{
    Document doc = start_;
    std::vector<KeyId> ids = moved ? others_.items() : std::vector<KeyId>{};
    for (const Group& g : groups_) {
        MoveResult r = moveKeys(std::move(doc), g.ref, g.keys, offset.dt, offset.dv / g.scale);
        doc = std::move(r.doc);
        if (!moved) continue;
        for (std::size_t i = 0; i < g.keys.size(); ++i) ids.push_back({g.channel, r.indices[i], KeyPart::Key});
        for (const KeyId& h : g.handles) {
            const auto at = std::lower_bound(g.keys.begin(), g.keys.end(), h.key) - g.keys.begin();
            ids.push_back({g.channel, r.indices[static_cast<std::size_t>(at)], h.part});
        }
    }
    if (moved) moved->set(std::move(ids));
    return doc;
}

Document dragHandle(const Document& start, const Channel& channel, std::size_t key, KeyPart side, QPointF to,
                    bool broken, double minDt)
{
    if (!channel.editable() || side == KeyPart::Key) return start;
    const Key& k = curveAt(start, channel.ref).keys.at(key);
    const double slope = slopeFromHandle(k.time, channel.toDisplay(k.value), to, side, minDt) / channel.scale();
    double in = slope, out = slope;
    if (broken || k.tangentMode == TangentMode::Broken) {
        in = side == KeyPart::InHandle ? slope : k.inSlope;
        out = side == KeyPart::OutHandle ? slope : k.outSlope;
    }
    return setKeySlopes(start, channel.ref, key, in, out);
}

Document insertKeyAt(const Document& doc, const Channel& channel, double t)
{
    if (!channel.editable()) return doc;
    return insertKeyOnCurve(doc, channel.ref, t);
}

std::vector<KeyId> selectedKeys(const Selection& selection)
{
    std::vector<KeyId> keys;
    for (const KeyId& id : selection.items())
        if (keys.empty() || keys.back().channel != id.channel || keys.back().key != id.key)
            keys.push_back({id.channel, id.key, KeyPart::Key});
    return keys;
}

Document deleteSelected(const Document& doc, const std::vector<Channel>& channels, const Selection& selection)
{
    Document out = doc;
    for (std::size_t c = 0; c < channels.size(); ++c) {
        if (!channels[c].editable()) continue;
        std::vector<std::size_t> keys = selection.keysOf(c);
        if (!keys.empty()) out = deleteKeys(std::move(out), channels[c].ref, std::move(keys));
    }
    return out;
}

Document setSelectedInterpolation(const Document& doc, const std::vector<Channel>& channels, const Selection& selection,
                                  Interpolation interpolation)
{
    Document out = doc;
    for (const KeyId& id : selectedKeys(selection))
        if (id.channel < channels.size() && channels[id.channel].editable())
            out = setInterpolation(std::move(out), channels[id.channel].ref, id.key, interpolation);
    return out;
}

Document setSelectedTangentMode(const Document& doc, const std::vector<Channel>& channels, const Selection& selection,
                                TangentMode mode)
{
    Document out = doc;
    for (const KeyId& id : selectedKeys(selection))
        if (id.channel < channels.size() && channels[id.channel].editable())
            out = setTangentMode(std::move(out), channels[id.channel].ref, id.key, mode);
    return out;
}

Document setSelectedFields(const Document& doc, const std::vector<Channel>& channels, const Selection& selection,
                           const KeyFields& fields)
{
    Document out = doc;
    const std::vector<KeyId> keys = selectedKeys(selection);
    for (const KeyId& id : keys) {
        if (id.channel >= channels.size() || !channels[id.channel].editable()) continue;
        const Channel& ch = channels[id.channel];
        Key k = curveAt(out, ch.ref).keys.at(id.key);
        if (fields.value) k.value = ch.toStored(*fields.value);
        if (fields.inSlope || fields.outSlope) {
            if (fields.inSlope) k.inSlope = *fields.inSlope / ch.scale();
            if (fields.outSlope) k.outSlope = *fields.outSlope / ch.scale();
            // Numeric slopes are the user's: they stop being derived.
            if (fields.inSlope && fields.outSlope && *fields.inSlope == *fields.outSlope)
                k.tangentMode = TangentMode::Free;
            else if (fields.inSlope && !fields.outSlope && k.tangentMode != TangentMode::Broken)
                k.outSlope = k.inSlope, k.tangentMode = TangentMode::Free;
            else if (fields.outSlope && !fields.inSlope && k.tangentMode != TangentMode::Broken)
                k.inSlope = k.outSlope, k.tangentMode = TangentMode::Free;
            else
                k.tangentMode = k.inSlope == k.outSlope ? TangentMode::Free : TangentMode::Broken;
        }
        if (fields.time && keys.size() == 1) k.time = *fields.time;
        out = setKey(std::move(out), ch.ref, id.key, k);
    }
    return out;
}

CopiedKeys copySelected(const Document& doc, const std::vector<Channel>& channels, const Selection& selection)
{
    CopiedKeys copied;
    for (const KeyId& id : selection.items()) {
        if (id.part != KeyPart::Key || id.channel >= channels.size() || channels[id.channel].quat) continue;
        copied.keys.push_back({channels[id.channel].ref, curveAt(doc, channels[id.channel].ref).keys.at(id.key)});
    }
    if (copied.keys.empty()) return copied;
    double first = copied.keys.front().key.time;
    for (const auto& e : copied.keys) first = std::min(first, e.key.time);
    for (auto& e : copied.keys) e.key.time -= first;
    return copied;
}

Document pasteKeys(const Document& doc, const std::vector<Channel>& channels, const CopiedKeys& copied, double at)
{
    Document out = doc;
    for (const auto& e : copied.keys) {
        const auto ch = std::find_if(channels.begin(), channels.end(), [&](const Channel& c) {
            return !c.quat && c.ref.track == e.ref.track && c.ref.curve == e.ref.curve;
        });
        if (ch == channels.end() || !ch->editable()) continue;
        Key k = e.key;
        k.time += at;
        out = insertKey(std::move(out), ch->ref, k);
    }
    return out;
}

}  // namespace kinema::editor
