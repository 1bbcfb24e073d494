#include "io/export_findings.h"

#include <sstream>

namespace kinema {

namespace {

const char* propertyOf(const Track& track)
{
    switch (track.kind) {
    case TrackKind::Translation: return "translation";
    case TrackKind::EulerRotation: return "Euler rotation";
    case TrackKind::QuatRotation: return "rotation";
    case TrackKind::Scale: return "scale";
    case TrackKind::Weights: return "weights";
    case TrackKind::Property: return "property";
    }
    return "";
}

}  // namespace

std::vector<Finding> exportFindings(const Document& doc, const std::string& clip)
{
    std::vector<Finding> out;
    for (Finding& f : diagnose(doc)) {
        if (f.severity != Severity::Error) continue;
        if (!clip.empty() && doc.clips[f.track.clip]->name != clip) continue;
        out.push_back(std::move(f));
    }
    return out;
}

std::string exportFindingWarning(const Document& doc, const Finding& f)
{
    const Clip& clip = *doc.clips[f.track.clip];
    const Track& track = *clip.tracks[f.track.track];
    const int node = doc.scene->indexOf(track.node);
    std::ostringstream s;
    s.precision(6);
    s << "clip \"" << clip.name << "\", node " << node;
    if (node >= 0 && !doc.scene->nodes[static_cast<std::size_t>(node)].name.empty())
        s << " \"" << doc.scene->nodes[static_cast<std::size_t>(node)].name << "\"";
    s << ", track " << f.track.track << " (" << (track.kind == TrackKind::Property ? track.property : propertyOf(track)) << "): " << f.kind;
    if (!f.keys.empty()) {
        constexpr std::size_t kShown = 6;
        s << " at key" << (f.keys.size() > 1 ? "s " : " ");
        for (std::size_t i = 0; i < f.keys.size() && i < kShown; ++i) s << (i ? ", " : "") << f.keys[i];
        if (f.keys.size() > kShown) s << ", ... (" << f.keys.size() << ")";
        s << " (";
        for (std::size_t i = 0; i < f.times.size() && i < kShown; ++i) s << (i ? ", " : "") << f.times[i] << " s";
        if (f.times.size() > kShown) s << ", ...";
        s << ")";
    }
    s << ": " << f.message;
    if (!f.fix.empty())
        s << "; exported as the document plays it; repair: kinema-cli fix --only " << f.fix << " (or kinema-cli export --repair)";
    else
        s << "; no repair can guess what was meant: edit the keys";
    return s.str();
}

}  // namespace kinema
