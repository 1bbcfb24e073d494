#include "editor/shown_pose.h"

#include "editor/document_model.h"

namespace kinema::editor {

void setShownContent(PoseSource& poses, const DocumentModel& model)
{
    const int graph = model.currentGraphIndex();
    poses.setContent(model.document(), graph >= 0 ? -1 : model.currentClipIndex(), graph, graph >= 0 ? model.watchedGraphNode() : 0);
}

}  // namespace kinema::editor
