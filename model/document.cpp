#include "model/document.h"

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

}  // namespace kinema
