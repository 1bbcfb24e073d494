#include "model/import_clips.h"

#include <map>
#include <unordered_map>
#include <unordered_set>

#include "model/edits.h"
#include "model/validate.h"

namespace kinema {

namespace {
std::string freeClipName(const Document& doc, const std::string& name)
{
    if (doc.clipIndex(name) < 0) return name;
    for (std::size_t n = 1;; ++n) {
        std::string candidate = name + "_" + std::to_string(n);
        if (doc.clipIndex(candidate) < 0) return candidate;
    }
}
}  // namespace

ClipImport importClips(Document into, const Document& from)
{
    ClipImport out;
    std::unordered_map<std::string, NodeId> byName;
    std::unordered_set<std::string> shared;
    for (const Node& n : into.scene->nodes)
        if (!byName.emplace(n.name, n.id).second) shared.insert(n.name);
    const NodeLookup source(*from.scene);
    std::unordered_set<std::string> sharedReported;
    for (const auto& srcClip : from.clips) {
        Clip clip;
        clip.name = freeClipName(into, srcClip->name);
        clip.duration = srcClip->duration;
        clip.fps = srcClip->fps;
        if (clip.name != srcClip->name)
            out.report.push_back("clip \"" + srcClip->name + "\" added as \"" + clip.name + "\": the name is taken");
        std::map<std::string, std::size_t> missing;  // node name -> tracks left out
        for (std::size_t t = 0; t < srcClip->tracks.size(); ++t) {
            const Track& track = *srcClip->tracks[t];
            const int index = source.indexOf(track.node);
            const std::string nodeName = index >= 0 ? from.scene->nodes[static_cast<std::size_t>(index)].name : std::string();
            const auto found = byName.find(nodeName);
            if (index < 0 || found == byName.end()) {
                ++missing[nodeName];
                ++out.tracksLeftOut;
                continue;
            }
            if (shared.count(nodeName) && sharedReported.insert(nodeName).second)
                out.report.push_back("node name \"" + nodeName + "\" is used by several nodes here: its tracks go to the first");
            Track bound = track;
            bound.node = found->second;
            const auto problems = validate(bound, *into.scene, "clip \"" + clip.name + "\", track " + std::to_string(t));
            if (!problems.empty()) {
                out.report.push_back(problems.front().where + " left out: " + problems.front().what);
                ++out.tracksLeftOut;
                continue;
            }
            bound.id = clip.nextTrackId();
            clip.tracks.emplace_back(std::move(bound));
            ++out.tracksAdded;
        }
        for (const auto& [name, count] : missing)
            out.report.push_back("clip \"" + clip.name + "\": " + std::to_string(count) + " track" + (count == 1 ? "" : "s") +
                                 " of node \"" + name + "\" left out: no node of that name here");
        into = addClip(std::move(into), std::move(clip));
        ++out.clipsAdded;
    }
    out.doc = std::move(into);
    return out;
}

}  // namespace kinema
