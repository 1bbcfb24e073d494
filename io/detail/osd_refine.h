#pragma once
// The one place Kinema calls OpenSubdiv (Far, CPU): a welded polygon cage with its
// primvars in, its uniform refinement at a level out.
//
// - `smooth`: `dim` floats per vertex (positions, morph target deltas), refined with the
//   scheme's vertex rules and then placed on the limit surface (PrimvarRefiner::Limit).
//   Subdivision is linear in the data, so refining P + sum w_i D_i gives the refined P
//   plus sum w_i times the refined D_i: morph targets of the refined mesh are exact.
// - `skin`: up to 4 (joint, weight) pairs per vertex, refined as a *varying* primvar
//   (PrimvarRefiner::InterpolateVarying: linear, a child of a vertex copies it, of an edge
//   averages its ends, of a face averages its corners), so every refined weight set is a
//   convex combination of the cage's and equals the cage's at a cage vertex; then the 4
//   largest influences are kept and renormalised to sum 1.
// - `uv`: a face-varying channel (values and an index per face corner), so UV seams stay
//   seams; refined with FVAR_LINEAR_CORNERS_ONLY (Blender's "Keep Corners") and put at
//   the limit like positions.
// Boundaries: VTX_BOUNDARY_EDGE_AND_CORNER (Blender's default), so an open mesh keeps its
// border and corners. Throws std::runtime_error with OpenSubdiv's message when it refuses
// the topology.
#include <array>
#include <vector>

namespace kinema::subdiv {

enum class Scheme { Loop, Catmark };

struct Influence {
    int joint = 0;
    float weight = 0;
};
using Skin = std::array<Influence, 4>;

struct Cage {
    int vertexCount = 0;
    std::vector<int> faceSizes;  // 3 or 4 (Loop: 3 only)
    std::vector<int> faceVerts;  // counterclockwise, as glTF winds front faces
    int dim = 0;
    std::vector<float> smooth;   // vertexCount * dim
    std::vector<Skin> skin;      // empty, or one per vertex
    std::vector<float> uvValues;  // 2 per value; empty when none
    std::vector<int> uvIndices;   // one per face corner (parallel to faceVerts)
};

struct Refined {
    int vertexCount = 0;
    std::vector<int> faceSizes;
    std::vector<int> faceVerts;
    std::vector<float> smooth;  // at the limit surface
    std::vector<Skin> skin;
    std::vector<float> uvValues;
    std::vector<int> uvIndices;
};

// level >= 1; the caller has checked sizes (io/subdivide.h).
Refined refine(const Cage& cage, Scheme scheme, int level);

}  // namespace kinema::subdiv
