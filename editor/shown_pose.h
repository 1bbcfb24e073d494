#pragma once
// What the document model's state asks a pose preview to play: the current graph, or the
// node of it being watched (DocumentModel::watchedGraphNode), else the current clip. The
// viewport uses it; one place decides, so every preview shows the same thing.
#include "editor/viewport_pose.h"

namespace kinema::editor {

class DocumentModel;

void setShownContent(PoseSource& poses, const DocumentModel& model);

}  // namespace kinema::editor
