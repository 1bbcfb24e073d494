#pragma once
// What `kinema-cli fix` does (docs/ROTATION-REPAIR.md): diagnose, apply the repairs the
// findings suggest (or the ones asked for) in a fixed order, diagnose again. A document
// with no findings comes back unchanged, so three.js plays it exactly as before.
#include <optional>
#include <string>
#include <vector>

#include "model/diagnose.h"
#include "model/repair.h"

namespace kinema {

struct RepairPlanOptions {
    // Finding kinds (their suggested repair) and operation names; empty: every repair
    // that diagnose suggests.
    std::vector<std::string> only;
    RepairOptions repair;              // its `tracks` limits every repair to those tracks
    std::optional<EulerOrder> order;   // to-euler, change-order, reinterpret-order need one
};

struct RepairPlanResult {
    Document doc;
    std::vector<RepairChange> changes;
    std::vector<Finding> before, after;  // diagnose() of the input and of the result
};

// One repair operation: what it is called, how a menu shows it, and how it runs. The one
// table of them (repairOperationTable) serves the plan, `kinema-cli fix --only` and the
// editor's Rotation menu alike.
struct RepairOperation {
    std::string name;       // "to-quaternion"
    std::string label;      // "Convert Euler → quaternion" (a menu entry; one undo step's label)
    std::string help;       // a tooltip: what it does to the selected track
    bool needsOrder = false;  // takes an Euler order (to-euler, change-order, reinterpret-order)
    bool explicitOnly = false;  // no finding suggests it: it runs only when asked for
    bool inRotationMenu = false;
    RepairResult (*run)(Document, const RepairOptions&, std::optional<EulerOrder>) = nullptr;
};

// Every operation, in the order a plan applies them.
const std::vector<RepairOperation>& repairOperationTable();
// nullptr when there is no operation of that name.
const RepairOperation* findRepairOperation(const std::string& name);
// The operation names, in the order a plan applies them.
const std::vector<std::string>& repairOperations();
// Runs operation `name` on the tracks of `options`; throws EditError for an unknown name or
// a missing order.
RepairResult runRepairOperation(const std::string& name, Document doc, const RepairOptions& options,
                                std::optional<EulerOrder> order = std::nullopt);

// Throws EditError for an unknown kind or operation, or a missing order.
RepairPlanResult repairDocument(Document doc, const RepairPlanOptions& options = {});

}  // namespace kinema
