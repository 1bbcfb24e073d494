#pragma once
// The editor's side of the rotation repairs (model/repair_plan.h, docs/ROTATION-REPAIR.md):
// run a plan on the document's current value and push the result as one undo entry,
// then say what changed with the same facts `kinema-cli fix` prints.
#include <QString>

#include <optional>
#include <string>
#include <vector>

#include "model/repair_plan.h"

namespace kinema::editor {

class DocumentModel;

struct AppliedRepair {
    bool changed = false;   // false: the document was equal to the input; nothing was pushed
    std::vector<RepairChange> changes;
    QString report;         // one line per change, or why nothing changed
};

// Pushes a repair's result with `label` when it changed the document, and says what changed.
AppliedRepair pushRepair(DocumentModel& model, RepairResult result, const std::string& label);
// Runs one repair (model/repair.h, by its repairOperations() name) on exactly `track`, the
// way naming a track does (degrees-to-radians converts it whether flagged or not), and
// pushes it as above. Throws EditError when the operation does not apply to the track.
AppliedRepair applyOperation(DocumentModel& model, const std::string& operation, TrackRef track,
                             std::optional<EulerOrder> order, const std::string& label);

// One line per change: clip, track, node, operation, keys changed/added, max deviation.
QString describeChanges(const Document& doc, const std::vector<RepairChange>& changes);

// The plan that repairs one finding, on its track only. Only meaningful when f.fix is set.
RepairPlanOptions fixOptions(const Finding& f);
// Why a finding has no automatic fix (for the disabled Fix action's tooltip); empty when it has one.
QString whyNoFix(const Finding& f);

}  // namespace kinema::editor
