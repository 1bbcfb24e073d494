#pragma once
// Rotation (and tangent) diagnosis of a document: what other tools exported wrongly, per
// clip and track, with key indices and times, a severity and the repair that fixes it
// (model/repair.h; docs/ROTATION-REPAIR.md has each kind's rule and severity). A clean
// document has no findings.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "model/document.h"
#include "model/edits.h"

namespace kinema {

enum class Severity : unsigned char { Error, Warning, Info };
std::string_view toString(Severity severity);

struct Finding {
    TrackRef track;
    std::string kind;      // "quaternion-sign-flip", "cubic-norm-dip", "rotation-gap", ...
    Severity severity = Severity::Warning;
    std::vector<std::size_t> keys;
    std::vector<double> times;
    std::string message;
    std::string fix;       // the repair operation ("hemisphere", ...); empty: none can guess
};

// Every kind docs/ROTATION-REPAIR.md lists, in the order fix applies their repairs.
const std::vector<std::string>& findingKinds();

std::vector<Finding> diagnose(const Document& doc);

}  // namespace kinema
