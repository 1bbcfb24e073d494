#pragma once
// Export of refined meshes (docs/EXPORT.md, "Subdivided export"): in the JSON being
// exported, each refined primitive's attributes, indices and morph targets are replaced by
// new accessors in `bin` (buffer 0); material, extras and the mesh's skin and weights stay.
// What the refinement cannot carry (TANGENT, TEXCOORD_1, COLOR_0, JOINTS_1, ...) is left
// out with a warning. The refined mesh's kinema.subdivision mark is taken out: it is no
// longer a cage. The cage's own accessors stay in the file, unused (the validator lists
// them as information, UNUSED_OBJECT).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "io/subdivision_mark.h"
#include "model/document.h"

namespace kinema::gltf {

// Throws SubdivError when a mesh would be too large (naming it); warns when `choice`
// refines nothing.
void subdivideMeshes(nlohmann::json& j, std::string& bin, const Document& doc, SubdivisionChoice choice, std::vector<std::string>& warnings);

}  // namespace kinema::gltf
