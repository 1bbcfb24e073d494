#include "editor/timeline_content.h"

#include <algorithm>

#include "graph/evaluate_graph.h"
#include "graph/validate_graph.h"

namespace kinema::editor {

PlayRange shownRange(const Document& doc, ClipId clip, GraphId graph)
{
    if (graph != 0) {
        const int g = doc.graphIndexOf(graph);
        if (g < 0) return {};
        try {
            return {0, GraphEvaluator(doc, *doc.graphs[static_cast<std::size_t>(g)]).naturalDuration()};
        } catch (const GraphError&) {
            return {};  // the graph editor reports why; there is nothing to play
        }
    }
    const int c = clip == 0 ? -1 : doc.clipIndexOf(clip);
    if (c < 0) return {};
    return {0, playDuration(*doc.clips[static_cast<std::size_t>(c)])};
}

std::vector<double> keyTimes(const Document& doc, ClipId clip, const std::vector<NodeId>& nodes)
{
    std::vector<double> times;
    const int c = clip == 0 ? -1 : doc.clipIndexOf(clip);
    if (c < 0) return times;
    for (const Cow<Track>& track : doc.clips[static_cast<std::size_t>(c)]->tracks) {
        if (!nodes.empty() && std::find(nodes.begin(), nodes.end(), track->node) == nodes.end()) continue;
        for (const Cow<Curve>& curve : track->curves)
            for (const Key& k : curve->keys) times.push_back(k.time);
        for (const QuatKey& k : track->rotation->keys) times.push_back(k.time);
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
}

}  // namespace kinema::editor
