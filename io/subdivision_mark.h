#pragma once
// Which meshes are subdivision cages, and at what preview level: the mesh's glTF extras
//   "extras": {"kinema": {"subdivision": {"level": 0..3, "scheme": "loop" | "catmark"}}}
// kept in the document's imported JSON (model/asset.h), so import reads it, a .kinema
// save keeps it and export writes it back (docs/VIEWPORT.md, "Subdivision"). A mark is
// what makes a mesh a cage; its level is the viewport's preview level (0: a cage shown
// unrefined). A mark that cannot be read is ignored with a warning naming the mesh.
#include <optional>
#include <string>
#include <vector>

#include "io/render_asset.h"
#include "io/subdivide.h"
#include "model/asset.h"

namespace kinema {

struct SubdivisionMark {
    int level = 0;
    SubdivScheme scheme = SubdivScheme::Loop;
    bool operator==(const SubdivisionMark&) const = default;
};

struct SubdivisionMarks {
    std::vector<std::optional<SubdivisionMark>> meshes;  // by mesh index
    std::vector<std::string> warnings;
};

SubdivisionMarks subdivisionMarks(const SourceAsset& source);

// The mesh of each of the file's nodes (node i is scene node i), -1 for none.
std::vector<int> meshesOfNodes(const SourceAsset& source);

// The source with mesh `mesh`'s mark set (or removed, for nullopt); the rest of the JSON
// unchanged. Throws std::invalid_argument for a mesh that does not exist or a bad level.
SourceAsset withSubdivisionMark(const SourceAsset& source, int mesh, std::optional<SubdivisionMark> mark);

// What to refine: `level` < 0 takes each cage's own preview level (the viewport); else
// every cage at `level`, and with `all` every mesh (unmarked ones with Loop).
struct SubdivisionChoice {
    int level = -1;
    bool all = false;
};

// The level and scheme mesh `mesh` refines with under `choice` (level 0: left as it is).
SubdivisionMark refinementOf(const SubdivisionMarks& marks, std::size_t mesh, SubdivisionChoice choice);

// `asset` (from renderAsset of `source`) with the chosen meshes' primitives refined. A
// primitive that cannot be refined (too large) keeps its cage, with a warning naming it in
// `asset.warnings`; with `strict`, SubdivError is thrown instead (export refuses).
RenderAsset subdivideAsset(RenderAsset asset, const SubdivisionMarks& marks, SubdivisionChoice choice, bool strict = false);

}  // namespace kinema
