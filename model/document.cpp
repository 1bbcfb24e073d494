#include "model/document.h"

#include <algorithm>

namespace kinema {

int Document::clipIndex(const std::string& name) const
{
    for (std::size_t i = 0; i < clips.size(); ++i)
        if (clips[i]->name == name) return static_cast<int>(i);
    return -1;
}

int Document::graphIndex(const std::string& name) const
{
    for (std::size_t i = 0; i < graphs.size(); ++i)
        if (graphs[i]->name == name) return static_cast<int>(i);
    return -1;
}

int Document::clipIndexOf(ClipId id) const
{
    for (std::size_t i = 0; i < clips.size(); ++i)
        if (clips[i]->id == id) return static_cast<int>(i);
    return -1;
}

int Document::graphIndexOf(GraphId id) const
{
    for (std::size_t i = 0; i < graphs.size(); ++i)
        if (graphs[i]->id == id) return static_cast<int>(i);
    return -1;
}

ClipId Document::nextClipId() const
{
    ClipId next = 1;
    for (const auto& clip : clips) next = std::max(next, static_cast<ClipId>(clip->id + 1));
    return next;
}

GraphId Document::nextGraphId() const
{
    GraphId next = 1;
    for (const auto& graph : graphs) next = std::max(next, static_cast<GraphId>(graph->id + 1));
    return next;
}

}  // namespace kinema
