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

// The operation names, in the order a plan applies them.
const std::vector<std::string>& repairOperations();

// Throws EditError for an unknown kind or operation, or a missing order.
RepairPlanResult repairDocument(Document doc, const RepairPlanOptions& options = {});

}  // namespace kinema
