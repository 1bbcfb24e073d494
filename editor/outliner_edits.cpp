#include "editor/outliner_edits.h"

#include <variant>

#include "model/blend_graph_edits.h"
#include "model/edits.h"

namespace kinema::editor {

namespace {

template <class Taken>
std::string uniqueName(const std::string& base, Taken taken)
{
    if (!taken(base)) return base;
    for (int i = 1;; ++i) {
        std::string name = base + "_" + std::to_string(i);
        if (!taken(name)) return name;
    }
}

std::size_t clipIndex(const Document& doc, ClipId clip)
{
    const int index = doc.clipIndexOf(clip);
    if (index < 0) throw EditError("no clip with id " + std::to_string(clip));
    return static_cast<std::size_t>(index);
}

std::size_t graphIndex(const Document& doc, GraphId graph)
{
    const int index = doc.graphIndexOf(graph);
    if (index < 0) throw EditError("no graph with id " + std::to_string(graph));
    return static_cast<std::size_t>(index);
}

}  // namespace

std::string uniqueClipName(const Document& doc, const std::string& base)
{
    return uniqueName(base, [&](const std::string& n) { return doc.clipIndex(n) >= 0; });
}

std::string uniqueGraphName(const Document& doc, const std::string& base)
{
    return uniqueName(base, [&](const std::string& n) { return doc.graphIndex(n) >= 0; });
}

Document newClip(Document doc)
{
    Clip clip;
    clip.name = uniqueClipName(doc, "clip");
    clip.duration = 1;
    clip.fps = 30;
    return addClip(std::move(doc), std::move(clip));
}

Document duplicateClip(Document doc, ClipId clip)
{
    Clip copy = *doc.clips[clipIndex(doc, clip)];
    copy.name = uniqueClipName(doc, copy.name + "_copy");
    copy.id = 0;  // addClip gives the next free id; the tracks keep theirs (unique per clip)
    return addClip(std::move(doc), std::move(copy));
}

Document renameClipAndUses(Document doc, ClipId clip, std::string name)
{
    const std::size_t index = clipIndex(doc, clip);
    const std::string old = doc.clips[index]->name;
    if (name == old) return doc;
    doc = renameClip(std::move(doc), index, name);
    for (std::size_t g = 0; g < doc.graphs.size(); ++g) {
        const BlendGraph graph = *doc.graphs[g];  // a copy: the edits below replace the original
        for (const GraphNode& node : graph.nodes) {
            const auto* play = std::get_if<ClipNode>(&node.params);
            if (!play || play->clip != old) continue;
            ClipNode renamed = *play;
            renamed.clip = name;
            doc = setGraphNodeParams(std::move(doc), g, node.id, renamed);
        }
    }
    return doc;
}

Document removeClipById(Document doc, ClipId clip)
{
    const std::size_t index = clipIndex(doc, clip);
    return removeClip(std::move(doc), index);
}

Document newGraph(Document doc)
{
    BlendGraph graph;
    graph.name = uniqueGraphName(doc, "graph");
    GraphNode output;
    output.id = 1;
    output.name = "output";
    output.params = OutputNode{};
    graph.nodes.push_back(output);
    return addGraph(std::move(doc), std::move(graph));
}

Document duplicateGraph(Document doc, GraphId graph)
{
    BlendGraph copy = *doc.graphs[graphIndex(doc, graph)];
    copy.name = uniqueGraphName(doc, copy.name + "_copy");
    copy.id = 0;
    return addGraph(std::move(doc), std::move(copy));
}

Document renameGraphById(Document doc, GraphId graph, std::string name)
{
    const std::size_t index = graphIndex(doc, graph);
    return renameGraph(std::move(doc), index, std::move(name));
}

Document removeGraphById(Document doc, GraphId graph)
{
    const std::size_t index = graphIndex(doc, graph);
    return removeGraph(std::move(doc), index);
}

}  // namespace kinema::editor
