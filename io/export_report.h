#pragma once
// An export's report as people read it: what `kinema-cli export` prints and the editor's
// export report window shows, from one function so the two never disagree.
#include <string>

#include "io/gltf_export.h"

namespace kinema {

// "wrote OUT", then per track: clip, node index and name, property, keys and interpolation
// (or "skipped"), the largest deviation (" deg" for rotations) and its notes; then the warnings.
std::string exportReportText(const GltfExportReport& report, const std::string& out);

}  // namespace kinema
