// io/subdivide.h: OpenSubdiv refinement checked against facts computed by hand: face and
// vertex counts from Euler's formula and the schemes' split rules (Catmull-Clark: a quad
// into 4; Loop: a triangle into 4, V' = V + E, E' = 2E + 3F), limit points inside the
// cage's convex hull, sharp boundary corners kept, skin weights convex combinations of the
// cage's, and linearity (a morph delta refines as the displaced cage does).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <map>
#include <set>

#include "io/subdivide.h"

namespace kinema {
namespace {

// A cube [-1, 1]^3 as 6 quads, counterclockwise seen from outside.
PolyMesh cube()
{
    PolyMesh m;
    for (int i = 0; i < 8; ++i)
        m.positions.insert(m.positions.end(), {i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f});
    const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : q) {
        m.faceSizes.push_back(4);
        m.faceVerts.insert(m.faceVerts.end(), f, f + 4);
    }
    return m;
}

// The cube as glTF holds it: 24 vertices (4 per face, each face its own UVs), each quad
// as the two triangles (a, b, c), (a, c, d) Blender's exporter writes.
RenderPrimitive cubePrimitive()
{
    const PolyMesh c = cube();
    RenderPrimitive p;
    const float uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int f = 0; f < 6; ++f) {
        const std::uint32_t base = static_cast<std::uint32_t>(p.vertexCount());
        for (int k = 0; k < 4; ++k) {
            const std::size_t v = static_cast<std::size_t>(c.faceVerts[static_cast<std::size_t>(4 * f + k)]);
            p.positions.insert(p.positions.end(), {c.positions[3 * v], c.positions[3 * v + 1], c.positions[3 * v + 2]});
            p.normals.insert(p.normals.end(), {0, 1, 0});
            p.uvs.insert(p.uvs.end(), {uv[k][0] * 0.25f + 0.25f * static_cast<float>(f % 4), uv[k][1] * 0.5f + 0.5f * static_cast<float>(f / 4)});
        }
        p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return p;
}

std::set<std::array<long, 3>> pointSet(const std::vector<float>& xyz)
{
    std::set<std::array<long, 3>> s;  // rounded to 1e-5 so float noise does not matter
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
        s.insert({std::lround(xyz[i] * 1e5), std::lround(xyz[i + 1] * 1e5), std::lround(xyz[i + 2] * 1e5)});
    return s;
}

TEST(Subdivide, CubeCatmullClarkTwoLevelsHas96QuadsInsideTheCage)
{
    const PolyMesh r = subdividePolygons(cube(), 2, SubdivScheme::Catmark);
    ASSERT_EQ(r.faceSizes.size(), 96u);  // 6 * 4^2
    for (int s : r.faceSizes) EXPECT_EQ(s, 4);
    // Closed: V - E + F = 2 with E = 4F / 2, so V = 2 + F = 98.
    EXPECT_EQ(r.vertexCount(), 98u);
    for (float c : r.positions) EXPECT_LT(std::abs(c), 1.0f);  // the limit surface lies strictly inside the cage's box
    // The cube's symmetry survives: every point's mirror images are points too.
    const auto points = pointSet(r.positions);
    for (const auto& p : points) {
        EXPECT_TRUE(points.count({-p[0], p[1], p[2]}));
        EXPECT_TRUE(points.count({p[1], p[2], p[0]}));
    }
    // A face centre's limit point: the middle of the cube's face in x lies on the x axis.
    EXPECT_TRUE(std::any_of(points.begin(), points.end(), [](const auto& p) { return p[1] == 0 && p[2] == 0 && p[0] > 0; }));
}

TEST(Subdivide, LoopOnOneTriangleSplitsIntoFourPerLevel)
{
    PolyMesh tri;
    tri.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    tri.faceSizes = {3};
    tri.faceVerts = {0, 1, 2};
    for (int level = 1; level <= 3; ++level) {
        const PolyMesh r = subdividePolygons(tri, level, SubdivScheme::Loop);
        const std::size_t n = std::size_t(1) << level;  // 2^L segments per edge
        EXPECT_EQ(r.faceSizes.size(), n * n) << level;  // 4^L
        EXPECT_EQ(r.vertexCount(), (n + 1) * (n + 2) / 2) << level;  // a triangular grid
        // Sharp corners (boundary interpolation keeps them) and straight borders: every
        // point is in the triangle, and the three corners are there.
        for (std::size_t v = 0; v < r.vertexCount(); ++v) {
            const float x = r.positions[3 * v], y = r.positions[3 * v + 1];
            EXPECT_EQ(r.positions[3 * v + 2], 0.0f);
            EXPECT_GE(x, -1e-6f);
            EXPECT_GE(y, -1e-6f);
            EXPECT_LE(x + y, 1.0f + 1e-6f);
        }
        const auto points = pointSet(r.positions);
        for (std::array<long, 3> corner : {std::array<long, 3>{0, 0, 0}, std::array<long, 3>{100000, 0, 0}, std::array<long, 3>{0, 100000, 0}})
            EXPECT_TRUE(points.count(corner)) << level;
    }
}

TEST(Subdivide, LoopOnAClosedOctahedronFollowsTheSplitRule)
{
    PolyMesh o;
    o.positions = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
    const int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for (const auto& t : f) {
        o.faceSizes.push_back(3);
        o.faceVerts.insert(o.faceVerts.end(), t, t + 3);
    }
    std::size_t v = 6, e = 12, fc = 8;
    for (int level = 1; level <= 3; ++level) {
        const std::size_t v2 = v + e, e2 = 2 * e + 3 * fc, f2 = 4 * fc;
        v = v2, e = e2, fc = f2;
        const PolyMesh r = subdividePolygons(o, level, SubdivScheme::Loop);
        EXPECT_EQ(r.faceSizes.size(), fc) << level;
        EXPECT_EQ(r.vertexCount(), v) << level;
        for (std::size_t k = 0; k < r.vertexCount(); ++k) {  // inside the octahedron |x|+|y|+|z| <= 1
            const float s = std::abs(r.positions[3 * k]) + std::abs(r.positions[3 * k + 1]) + std::abs(r.positions[3 * k + 2]);
            EXPECT_LE(s, 1.0f + 1e-6f);
        }
    }
}

TEST(Subdivide, TrianglePairsBecomeTheQuadCageWithSeamsWelded)
{
    // The glTF cube (24 vertices, UV seams on every edge, triangle pairs) refines to the
    // same surface as the quad cube: pairs rejoined, seams welded.
    const RenderPrimitive r = subdividePrimitive(cubePrimitive(), 2, SubdivScheme::Catmark);
    const PolyMesh q = subdividePolygons(cube(), 2, SubdivScheme::Catmark);
    EXPECT_EQ(r.indices.size(), 96u * 2 * 3);
    EXPECT_EQ(pointSet(r.positions), pointSet(q.positions));
    // Seams stay seams: a vertex on a cage edge is written once per side (different UVs).
    EXPECT_GT(r.vertexCount(), q.vertexCount());
    EXPECT_EQ(r.uvs.size(), 2 * r.vertexCount());
    // Normals point outwards (counterclockwise faces kept).
    for (std::size_t v = 0; v < r.vertexCount(); ++v) {
        const float dot = r.normals[3 * v] * r.positions[3 * v] + r.normals[3 * v + 1] * r.positions[3 * v + 1] + r.normals[3 * v + 2] * r.positions[3 * v + 2];
        EXPECT_GT(dot, 0.0f);
    }
    // Loop on the same triangles is another surface (the diagonals show).
    const RenderPrimitive l = subdividePrimitive(cubePrimitive(), 2, SubdivScheme::Loop);
    EXPECT_EQ(l.indices.size(), 12u * 16 * 3);
    EXPECT_NE(pointSet(l.positions), pointSet(q.positions));
}

TEST(Subdivide, MorphDeltasRefineLikeTheDisplacedCage)
{
    // Subdivision is linear: refined(P) + refined(D) equals refined(P + D), the latter
    // computed here through the polygon path on a displaced cube.
    RenderPrimitive p = cubePrimitive();
    std::vector<float> delta(p.positions.size());
    for (std::size_t v = 0; v < p.vertexCount(); ++v) delta[3 * v + 1] = p.positions[3 * v] > 0 ? 0.5f : 0.0f;  // lift the +x side
    p.morphPositions = {delta};
    p.morphNormals = {{}};
    const RenderPrimitive r = subdividePrimitive(p, 2, SubdivScheme::Catmark);
    PolyMesh moved = cube();
    for (std::size_t v = 0; v < moved.vertexCount(); ++v) moved.positions[3 * v + 1] += moved.positions[3 * v] > 0 ? 0.5f : 0.0f;
    const PolyMesh q = subdividePolygons(moved, 2, SubdivScheme::Catmark);
    std::vector<float> sum(r.positions.size());
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = r.positions[i] + r.morphPositions[0][i];
    EXPECT_EQ(pointSet(sum), pointSet(q.positions));
}

// A flat 3x3-vertex grid of 8 triangles; vertex i has joint i with weight 1 - i/20 and
// joint 9 with the rest, so neighbours have different joints.
RenderPrimitive skinnedGrid()
{
    RenderPrimitive p;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) {
            const int i = 3 * y + x;
            p.positions.insert(p.positions.end(), {static_cast<float>(x), static_cast<float>(y), 0});
            p.normals.insert(p.normals.end(), {0, 0, 1});
            const float w = 1.0f - static_cast<float>(i) / 20.0f;
            p.joints.insert(p.joints.end(), {static_cast<float>(i), 9, 0, 0});
            p.weights.insert(p.weights.end(), {w, 1 - w, 0, 0});
        }
    for (std::uint32_t y = 0; y < 2; ++y)
        for (std::uint32_t x = 0; x < 2; ++x) {
            const std::uint32_t a = 3 * y + x;
            p.indices.insert(p.indices.end(), {a, a + 1, a + 4, a, a + 4, a + 3});
        }
    return p;
}

TEST(Subdivide, RefinedWeightsAreConvexAndEqualTheCageAtItsVertices)
{
    const RenderPrimitive cage = skinnedGrid();
    for (SubdivScheme scheme : {SubdivScheme::Loop, SubdivScheme::Catmark}) {
        const RenderPrimitive r = subdividePrimitive(cage, 2, scheme);
        ASSERT_EQ(r.weights.size(), 4 * r.vertexCount());
        for (std::size_t v = 0; v < r.vertexCount(); ++v) {
            float sum = 0;
            std::set<int> joints;
            for (std::size_t k = 0; k < 4; ++k) {
                const float w = r.weights[4 * v + k];
                EXPECT_GE(w, 0.0f);
                if (k > 0) {
                    EXPECT_LE(w, r.weights[4 * v + k - 1]);  // strongest first
                }
                sum += w;
                if (w > 0) {
                    EXPECT_TRUE(joints.insert(static_cast<int>(r.joints[4 * v + k])).second) << "a joint twice";
                }
            }
            EXPECT_NEAR(sum, 1.0f, 1e-6f);
        }
        // The grid's four corners are sharp (kept in place) and keep the cage's weights.
        std::size_t found = 0;
        for (std::size_t v = 0; v < r.vertexCount(); ++v)
            for (std::size_t c = 0; c < cage.vertexCount(); ++c) {
                if (r.positions[3 * v] != cage.positions[3 * c] || r.positions[3 * v + 1] != cage.positions[3 * c + 1]) continue;
                ++found;
                EXPECT_EQ(r.joints[4 * v], cage.joints[4 * c]);
                EXPECT_NEAR(r.weights[4 * v], cage.weights[4 * c], 1e-6f);
                EXPECT_NEAR(r.weights[4 * v + 1], cage.weights[4 * c + 1], 1e-6f);
            }
        EXPECT_GE(found, 4u) << toString(scheme);
    }
}

TEST(Subdivide, OneSharedInfluenceStaysExact)
{
    RenderPrimitive p = skinnedGrid();
    for (std::size_t v = 0; v < p.vertexCount(); ++v) {
        p.joints[4 * v] = 3, p.weights[4 * v] = 1;
        p.joints[4 * v + 1] = 0, p.weights[4 * v + 1] = 0;
    }
    const RenderPrimitive r = subdividePrimitive(p, 3, SubdivScheme::Loop);
    for (std::size_t v = 0; v < r.vertexCount(); ++v) {
        EXPECT_EQ(r.joints[4 * v], 3.0f);
        EXPECT_EQ(r.weights[4 * v], 1.0f);
        EXPECT_EQ(r.weights[4 * v + 1], 0.0f);
    }
}

TEST(Subdivide, RefusesBadLevelsShapesAndSizes)
{
    EXPECT_THROW(subdividePolygons(cube(), 4, SubdivScheme::Catmark), SubdivError);
    EXPECT_THROW(subdividePolygons(cube(), -1, SubdivScheme::Catmark), SubdivError);
    EXPECT_THROW(subdividePolygons(cube(), 1, SubdivScheme::Loop), SubdivError);  // quads
    PolyMesh bad = cube();
    bad.faceVerts[5] = 99;
    EXPECT_THROW(subdividePolygons(bad, 1, SubdivScheme::Catmark), SubdivError);
    EXPECT_THROW(subdividePrimitive(cubePrimitive(), 4, SubdivScheme::Loop), SubdivError);
    // 70,000 triangles at level 3 would be 4.48 million: refused before refining.
    RenderPrimitive big;
    for (std::uint32_t t = 0; t < 70000; ++t) {
        const float x = static_cast<float>(t);
        big.positions.insert(big.positions.end(), {x, 0, 0, x + 1, 0, 0, x, 1, 0});
        big.indices.insert(big.indices.end(), {3 * t, 3 * t + 1, 3 * t + 2});
    }
    big.normals.assign(big.positions.size(), 0.0f);
    EXPECT_EQ(refinedTriangleCount(big, 3, SubdivScheme::Loop), 70000u * 64);
    try {
        subdividePrimitive(big, 3, SubdivScheme::Loop);
        ADD_FAILURE() << "no error";
    } catch (const SubdivError& e) {
        EXPECT_NE(std::string(e.what()).find("4480000 triangles"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(subdividePrimitive(big, 0, SubdivScheme::Loop));
}

// Triangle soups over a few vertices: non-manifold edges (3+ triangles), flipped windings,
// repeated and degenerate triangles. Refinement must not crash, and what it gives must be
// finite with every index in range and weights summing to 1. 40 soups by default (well
// under a second); KINEMA_STRESS=1 runs 1,000.
TEST(Subdivide, TriangleSoupsNeverCrash)
{
    const int soups = std::getenv("KINEMA_STRESS") ? 1000 : 40;
    unsigned state = 12345;
    auto next = [&state](unsigned n) {
        state = state * 1103515245u + 12345u;
        return (state >> 16) % n;
    };
    for (int s = 0; s < soups; ++s) {
        RenderPrimitive p;
        const unsigned vertices = 3 + next(8);
        for (unsigned v = 0; v < vertices; ++v) {
            p.positions.insert(p.positions.end(), {static_cast<float>(next(5)), static_cast<float>(next(5)), static_cast<float>(next(5))});
            p.normals.insert(p.normals.end(), {0, 1, 0});
            p.uvs.insert(p.uvs.end(), {static_cast<float>(next(3)), static_cast<float>(next(3))});
            p.joints.insert(p.joints.end(), {static_cast<float>(next(6)), static_cast<float>(next(6)), 0, 0});
            p.weights.insert(p.weights.end(), {0.75f, 0.25f, 0, 0});
        }
        const unsigned triangles = 1 + next(12);
        for (unsigned t = 0; t < 3 * triangles; ++t) p.indices.push_back(next(vertices));
        for (SubdivScheme scheme : {SubdivScheme::Loop, SubdivScheme::Catmark})
            for (int level = 1; level <= 2; ++level) {
                RenderPrimitive r;
                try {
                    r = subdividePrimitive(p, level, scheme);
                } catch (const SubdivError&) {
                    continue;  // refused with a message: allowed
                }
                for (float f : r.positions) ASSERT_TRUE(std::isfinite(f)) << s;
                for (std::uint32_t i : r.indices) ASSERT_LT(i, r.vertexCount()) << s;
                for (std::size_t v = 0; v < r.vertexCount() && !r.weights.empty(); ++v)
                    ASSERT_NEAR(r.weights[4 * v] + r.weights[4 * v + 1] + r.weights[4 * v + 2] + r.weights[4 * v + 3], 1.0f, 1e-5f) << s;
            }
    }
}

}  // namespace
}  // namespace kinema
