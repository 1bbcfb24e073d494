#pragma once
// Bake graph to clip (the Graph Editor's action and Animation > Bake Graph to Clip):
// graph/bake.h on the current graph, off the GUI thread with a progress dialog
// (background_job.h), the clip added as one undo step "Bake graph to clip"; the graph stays
// current. The document is unchanged when the graph has problems or the user cancels.
#include <QString>

#include <string>

#include "graph/bake.h"

class QWidget;

namespace kinema::editor {

class DocumentModel;

struct GraphBakeOutcome {
    bool baked = false;
    QString report;        // for the status bar: what was made and its deviation, or why not
    std::string clip;      // the new clip's name
    double maxDeviation = 0;         // graph/bake.h's figures
    double maxDeviationDegrees = 0;
};

// Cubic keys within 1e-4 units (quaternion components), as `kinema-cli bake --tolerance 1e-4`.
BakeOptions defaultGraphBakeOptions();

// "<graph> baked", or with " 2", " 3", ... when that clip name is taken.
std::string bakedClipName(const Document& doc, const std::string& graph);

GraphBakeOutcome bakeCurrentGraph(DocumentModel& model, QWidget* parent, BakeOptions options = defaultGraphBakeOptions());

}  // namespace kinema::editor
