#include "editor/curve_forms.h"

#include <bit>
#include <cstdint>

namespace kinema::editor {

namespace {
// Bit for bit, so that a NaN fallback compares equal to itself rather than rebuilding.
bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same(const Quat& a, const Quat& b) { return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z) && same(a.w, b.w); }
}  // namespace

void CurveForms::update(const Document& doc, const std::vector<Channel>& channels, const std::vector<char>& shown)
{
    // Keeps every curve an entry will name alive (see the header). Every curve of doc was
    // allocated while the old document was held, so none has the address of an old curve
    // an entry still names: such an entry never matches and is rebuilt.
    doc_ = doc;
    if (entries_.size() < channels.size()) entries_.resize(channels.size());
    try {
        refresh(channels, shown);
    } catch (...) {  // a bad channel (ChannelKeys throws EditError): forget every form
        for (Entry& e : entries_) e.source = nullptr;
        throw;
    }
}

void CurveForms::refresh(const std::vector<Channel>& channels, const std::vector<char>& shown)
{
    const Document& doc = doc_;
    for (std::size_t c = 0; c < entries_.size(); ++c) {
        Entry& e = entries_[c];
        if (c >= channels.size() || c >= shown.size() || !shown[c] || channels[c].sampled) {
            e.source = nullptr;
            continue;
        }
        const ChannelKeys keys(doc, channels[c]);
        if (const Curve* curve = keys.curve()) {
            if (e.source == curve && e.component == -1 && same(e.rest, keys.rest())) continue;
            e.form.assign(*curve, keys.rest());
            e.source = curve;
            e.component = -1;
            e.rest = keys.rest();
        } else if (const QuatCurve* quat = keys.quatCurve()) {
            if (e.source == quat && e.component == keys.quatComponent() && same(e.restQuat, keys.restQuat())) continue;
            e.form.assign(*quat, keys.quatComponent(), keys.restQuat());
            e.source = quat;
            e.component = keys.quatComponent();
            e.restQuat = keys.restQuat();
        } else {
            e.source = nullptr;
            continue;
        }
        ++builds_;
    }
}

const PlaybackCurve* CurveForms::form(std::size_t c) const
{
    return c < entries_.size() && entries_[c].source ? &entries_[c].form : nullptr;
}

}  // namespace kinema::editor
