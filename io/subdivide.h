#pragma once
// Subdivision surfaces with OpenSubdiv (docs/VIEWPORT.md, "Subdivision"), without Qt.
//
// A glTF primitive is triangles. Which scheme refines it:
// - Loop (the default, and for every mesh under `--subdivide-all`): each triangle becomes
//   4 per level.
// - Catmull-Clark when the mesh's mark says "catmark": consecutive triangles 2k, 2k+1 that
//   share an edge (opposite directions, as Blender's exporter writes a triangulated quad)
//   are paired back into a quad; a triangle left unpaired stays a triangle (Catmull-Clark
//   makes it 3 quads). The refined quads are written as 2 triangles each.
// Vertices the file split only for a UV seam or a normal (same position, joints, weights
// and morph deltas) are welded first, so refinement does not open the seam; UVs are
// face-varying. Positions and morph deltas go to the limit surface, normals are made again
// from the refined faces, joints and weights are a varying primvar (io/detail/osd_refine.h).
//
// Limits: level 0..3 (0 returns the cage as is) and at most kMaxRefinedTriangles a
// primitive, checked from the cage's face count before anything is allocated.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/render_asset.h"

namespace kinema {

enum class SubdivScheme { Loop, Catmark };

inline constexpr int kMaxSubdivLevel = 3;
inline constexpr std::size_t kMaxRefinedTriangles = 4'000'000;

struct SubdivError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

const char* toString(SubdivScheme scheme);  // "loop", "catmark"

// A polygon mesh (faces of 3 or 4 vertices, counterclockwise): the cage or its refinement.
struct PolyMesh {
    std::vector<int> faceSizes;
    std::vector<int> faceVerts;
    std::vector<float> positions;  // xyz per vertex
    std::size_t vertexCount() const { return positions.size() / 3; }
};

// `level` 1..3 refinements of a polygon cage, vertices at the limit surface. Throws
// SubdivError (bad level, a Loop face that is not a triangle, an index out of range, too big).
PolyMesh subdividePolygons(const PolyMesh& cage, int level, SubdivScheme scheme);

// How many triangles `prim` refines to at `level` (Catmull-Clark pairs counted as quads).
std::size_t refinedTriangleCount(const RenderPrimitive& prim, int level, SubdivScheme scheme);

// The primitive refined to `level` (0: a copy). Material, colour and image are kept.
// Throws SubdivError naming what is wrong (a bad level, too many triangles).
RenderPrimitive subdividePrimitive(const RenderPrimitive& prim, int level, SubdivScheme scheme);

}  // namespace kinema
