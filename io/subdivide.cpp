#include "io/subdivide.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

#include "io/detail/osd_refine.h"

namespace kinema {

namespace {

subdiv::Scheme osdScheme(SubdivScheme s) { return s == SubdivScheme::Loop ? subdiv::Scheme::Loop : subdiv::Scheme::Catmark; }

void checkLevel(int level)
{
    if (level < 0 || level > kMaxSubdivLevel)
        throw SubdivError("subdivision level " + std::to_string(level) + " is out of range (0 to " + std::to_string(kMaxSubdivLevel) + ")");
}

template <class T>
void appendBytes(std::string& key, const T* p, std::size_t n)
{
    key.append(reinterpret_cast<const char*>(p), n * sizeof(T));
}

// glTF vertices that differ only in what a seam or a hard edge splits (UV, normal) become
// one cage vertex: the key is the bytes of position, joints, weights and morph deltas.
struct Welded {
    std::vector<int> of;     // glTF vertex -> welded vertex
    std::vector<int> first;  // welded vertex -> its first glTF vertex
};

Welded weld(const RenderPrimitive& p)
{
    Welded w;
    const std::size_t n = p.vertexCount();
    w.of.resize(n);
    std::unordered_map<std::string, int> seen;
    seen.reserve(n);
    std::string key;
    for (std::size_t v = 0; v < n; ++v) {
        key.clear();
        appendBytes(key, p.positions.data() + 3 * v, 3);
        if (!p.weights.empty()) {
            appendBytes(key, p.joints.data() + 4 * v, 4);
            appendBytes(key, p.weights.data() + 4 * v, 4);
        }
        for (const auto& d : p.morphPositions) appendBytes(key, d.data() + 3 * v, 3);
        auto [it, fresh] = seen.emplace(key, static_cast<int>(w.first.size()));
        if (fresh) w.first.push_back(static_cast<int>(v));
        w.of[v] = it->second;
    }
    return w;
}

// Cage faces over welded vertices; each face's glTF corners kept for its UVs. Degenerate
// triangles (two corners welded together) have no area and are left out.
struct Faces {
    std::vector<int> sizes;
    std::vector<int> verts;    // welded
    std::vector<int> corners;  // glTF vertex per corner
};

Faces cageFaces(const RenderPrimitive& p, const Welded& w, SubdivScheme scheme)
{
    Faces f;
    const std::size_t triangles = p.indices.size() / 3;
    auto corner = [&](std::size_t t, int k) { return static_cast<int>(p.indices[3 * t + static_cast<std::size_t>(k)]); };
    auto welded = [&](std::size_t t, int k) { return w.of[static_cast<std::size_t>(corner(t, k))]; };
    auto degenerate = [&](std::size_t t) { return welded(t, 0) == welded(t, 1) || welded(t, 1) == welded(t, 2) || welded(t, 2) == welded(t, 0); };
    auto push = [&](std::initializer_list<int> glTFCorners) {
        f.sizes.push_back(static_cast<int>(glTFCorners.size()));
        for (int c : glTFCorners) {
            f.corners.push_back(c);
            f.verts.push_back(w.of[static_cast<std::size_t>(c)]);
        }
    };
    for (std::size_t t = 0; t < triangles; ++t) {
        if (degenerate(t)) continue;
        if (scheme == SubdivScheme::Catmark && t + 1 < triangles && !degenerate(t + 1)) {
            // Triangle t has an edge u->v that t+1 has as v->u: rotate t to (a, b, c) with
            // that edge as c->a; t+1's other corner d closes the quad (a, b, c, d).
            bool paired = false;
            for (int e = 0; e < 3 && !paired; ++e) {
                const int u = welded(t, e), v = welded(t, (e + 1) % 3);
                for (int k = 0; k < 3 && !paired; ++k) {
                    if (welded(t + 1, k) != v || welded(t + 1, (k + 1) % 3) != u) continue;
                    const int c = corner(t, e), a = corner(t, (e + 1) % 3), b = corner(t, (e + 2) % 3);
                    const int d = corner(t + 1, (k + 2) % 3);
                    if (w.of[static_cast<std::size_t>(d)] == w.of[static_cast<std::size_t>(b)]) continue;
                    push({a, b, c, d});
                    paired = true;
                }
            }
            if (paired) {
                ++t;
                continue;
            }
        }
        push({corner(t, 0), corner(t, 1), corner(t, 2)});
    }
    return f;
}

std::size_t trianglesAfter(const Faces& f, int level, SubdivScheme scheme)
{
    std::size_t out = 0;
    const std::size_t grow = std::size_t(1) << (2 * level);  // 4^level
    for (int size : f.sizes) {
        if (level == 0) out += static_cast<std::size_t>(size - 2);
        else if (scheme == SubdivScheme::Loop) out += grow;
        else if (size == 4) out += 2 * grow;
        else out += 2 * 3 * (grow / 4);  // a triangle: 3 quads at level 1, then 4 per level
    }
    return out;
}

void checkSize(const Faces& f, int level, SubdivScheme scheme)
{
    const std::size_t n = trianglesAfter(f, level, scheme);
    if (n > kMaxRefinedTriangles)
        throw SubdivError("refined to level " + std::to_string(level) + " it would have " + std::to_string(n) + " triangles, more than the limit of " +
                          std::to_string(kMaxRefinedTriangles) + "; choose a lower level");
}

// Area-weighted normals of the refined triangles, per refined (welded) vertex.
std::vector<float> faceNormals(const std::vector<float>& pos, const std::vector<std::uint32_t>& tri, std::size_t vertices)
{
    std::vector<double> n(vertices * 3, 0.0);
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
        const float* a = &pos[3 * tri[t]];
        const float* b = &pos[3 * tri[t + 1]];
        const float* c = &pos[3 * tri[t + 2]];
        const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
        const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
        const double cross[3] = {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
        for (std::size_t k = 0; k < 3; ++k)
            for (int c3 = 0; c3 < 3; ++c3) n[3 * tri[t + k] + static_cast<std::size_t>(c3)] += cross[c3];
    }
    std::vector<float> out(n.size());
    for (std::size_t v = 0; v < vertices; ++v) {
        const double len = std::sqrt(n[3 * v] * n[3 * v] + n[3 * v + 1] * n[3 * v + 1] + n[3 * v + 2] * n[3 * v + 2]);
        for (std::size_t c = 0; c < 3; ++c) out[3 * v + c] = len > 0 ? static_cast<float>(n[3 * v + c] / len) : (c == 1 ? 1.0f : 0.0f);
    }
    return out;
}

}  // namespace

const char* toString(SubdivScheme scheme) { return scheme == SubdivScheme::Loop ? "loop" : "catmark"; }

PolyMesh subdividePolygons(const PolyMesh& cage, int level, SubdivScheme scheme)
{
    checkLevel(level);
    Faces f;
    f.sizes = cage.faceSizes;
    f.verts = cage.faceVerts;
    std::size_t corners = 0;
    for (int s : cage.faceSizes) {
        if (s != 3 && s != 4) throw SubdivError("a face has " + std::to_string(s) + " vertices; 3 or 4 expected");
        if (scheme == SubdivScheme::Loop && s != 3) throw SubdivError("Loop subdivision needs triangles; a face has 4 vertices");
        corners += static_cast<std::size_t>(s);
    }
    if (corners != cage.faceVerts.size()) throw SubdivError("the face sizes do not add up to the face vertex count");
    for (int v : cage.faceVerts)
        if (v < 0 || static_cast<std::size_t>(v) >= cage.vertexCount()) throw SubdivError("a face vertex index is out of range");
    checkSize(f, level, scheme);
    if (level == 0) return cage;
    subdiv::Cage c;
    c.vertexCount = static_cast<int>(cage.vertexCount());
    c.faceSizes = cage.faceSizes;
    c.faceVerts = cage.faceVerts;
    c.dim = 3;
    c.smooth = cage.positions;
    subdiv::Refined r;
    try {
        r = subdiv::refine(c, osdScheme(scheme), level);
    } catch (const std::runtime_error& e) {
        throw SubdivError(e.what());
    }
    return PolyMesh{std::move(r.faceSizes), std::move(r.faceVerts), std::move(r.smooth)};
}

std::size_t refinedTriangleCount(const RenderPrimitive& prim, int level, SubdivScheme scheme)
{
    checkLevel(level);
    return trianglesAfter(cageFaces(prim, weld(prim), scheme), level, scheme);
}

RenderPrimitive subdividePrimitive(const RenderPrimitive& prim, int level, SubdivScheme scheme)
{
    checkLevel(level);
    if (level == 0) return prim;
    const Welded w = weld(prim);
    const Faces f = cageFaces(prim, w, scheme);
    checkSize(f, level, scheme);
    const std::size_t targets = prim.morphPositions.size();
    bool targetNormals = false;
    for (const auto& n : prim.morphNormals) targetNormals = targetNormals || !n.empty();

    subdiv::Cage c;
    c.vertexCount = static_cast<int>(w.first.size());
    c.faceSizes = f.sizes;
    c.faceVerts = f.verts;
    c.dim = static_cast<int>(3 + 3 * targets * (targetNormals ? 2 : 1));
    const std::size_t dim = static_cast<std::size_t>(c.dim);
    c.smooth.resize(w.first.size() * dim);
    for (std::size_t v = 0; v < w.first.size(); ++v) {
        const std::size_t g = static_cast<std::size_t>(w.first[v]);
        float* row = &c.smooth[v * dim];
        std::memcpy(row, &prim.positions[3 * g], 3 * sizeof(float));
        for (std::size_t t = 0; t < targets; ++t) {
            std::memcpy(row + 3 + 3 * t, &prim.morphPositions[t][3 * g], 3 * sizeof(float));
            if (targetNormals && !prim.morphNormals[t].empty()) std::memcpy(row + 3 + 3 * targets + 3 * t, &prim.morphNormals[t][3 * g], 3 * sizeof(float));
        }
        if (!prim.weights.empty()) {
            subdiv::Skin s{};
            for (std::size_t k = 0; k < 4; ++k) s[k] = {static_cast<int>(prim.joints[4 * g + k]), prim.weights[4 * g + k]};
            c.skin.push_back(s);
        }
    }
    const bool hasUv = !prim.uvs.empty();
    if (hasUv) {
        // One face-varying value per distinct (cage vertex, uv): a seam is where they differ.
        std::unordered_map<std::string, int> values;
        std::string key;
        for (int g : f.corners) {
            key.clear();
            appendBytes(key, &w.of[static_cast<std::size_t>(g)], 1);
            appendBytes(key, &prim.uvs[2 * static_cast<std::size_t>(g)], 2);
            auto [it, fresh] = values.emplace(key, static_cast<int>(c.uvValues.size() / 2));
            if (fresh) c.uvValues.insert(c.uvValues.end(), {prim.uvs[2 * static_cast<std::size_t>(g)], prim.uvs[2 * static_cast<std::size_t>(g) + 1]});
            c.uvIndices.push_back(it->second);
        }
    }
    subdiv::Refined r;
    try {
        r = subdiv::refine(c, osdScheme(scheme), level);
    } catch (const std::runtime_error& e) {
        throw SubdivError(e.what());
    }

    // A glTF vertex per distinct (refined vertex, uv value) that a face corner uses.
    RenderPrimitive out;
    out.baseColor = prim.baseColor;
    out.image = prim.image;
    out.index = prim.index;
    std::unordered_map<long long, std::uint32_t> vertexOf;
    std::vector<int> refinedOf;  // glTF vertex -> refined vertex
    std::vector<std::uint32_t> cornerVertex(r.faceVerts.size());
    for (std::size_t k = 0; k < r.faceVerts.size(); ++k) {
        const long long uvIndex = hasUv ? r.uvIndices[k] : 0;
        const long long key = static_cast<long long>(r.faceVerts[k]) * (static_cast<long long>(r.uvValues.size() / 2) + 1) + uvIndex;
        auto [it, fresh] = vertexOf.emplace(key, static_cast<std::uint32_t>(refinedOf.size()));
        if (fresh) {
            refinedOf.push_back(r.faceVerts[k]);
            if (hasUv) out.uvs.insert(out.uvs.end(), {r.uvValues[2 * static_cast<std::size_t>(uvIndex)], r.uvValues[2 * static_cast<std::size_t>(uvIndex) + 1]});
        }
        cornerVertex[k] = it->second;
    }
    std::vector<std::uint32_t> refinedTriangles;  // over refined vertices, for the normals
    for (std::size_t face = 0, k = 0; face < r.faceSizes.size(); k += static_cast<std::size_t>(r.faceSizes[face]), ++face) {
        auto tri = [&](std::size_t a, std::size_t b, std::size_t cc) {
            out.indices.insert(out.indices.end(), {cornerVertex[k + a], cornerVertex[k + b], cornerVertex[k + cc]});
            refinedTriangles.insert(refinedTriangles.end(), {static_cast<std::uint32_t>(r.faceVerts[k + a]), static_cast<std::uint32_t>(r.faceVerts[k + b]),
                                                             static_cast<std::uint32_t>(r.faceVerts[k + cc])});
        };
        tri(0, 1, 2);
        if (r.faceSizes[face] == 4) tri(0, 2, 3);
    }
    std::vector<float> refinedPositions(static_cast<std::size_t>(r.vertexCount) * 3);
    for (std::size_t v = 0; v < static_cast<std::size_t>(r.vertexCount); ++v)
        std::memcpy(&refinedPositions[3 * v], &r.smooth[v * dim], 3 * sizeof(float));
    const std::vector<float> normals = faceNormals(refinedPositions, refinedTriangles, static_cast<std::size_t>(r.vertexCount));
    const std::size_t n = refinedOf.size();
    out.positions.resize(3 * n);
    out.normals.resize(3 * n);
    out.morphPositions.assign(targets, std::vector<float>(3 * n));
    out.morphNormals.assign(targets, std::vector<float>());
    for (std::size_t t = 0; t < targets; ++t)
        if (!prim.morphNormals[t].empty()) out.morphNormals[t].resize(3 * n);
    if (!r.skin.empty()) {
        out.joints.resize(4 * n);
        out.weights.resize(4 * n);
    }
    for (std::size_t v = 0; v < n; ++v) {
        const std::size_t rv = static_cast<std::size_t>(refinedOf[v]);
        const float* row = &r.smooth[rv * dim];
        std::memcpy(&out.positions[3 * v], row, 3 * sizeof(float));
        std::memcpy(&out.normals[3 * v], &normals[3 * rv], 3 * sizeof(float));
        for (std::size_t t = 0; t < targets; ++t) {
            std::memcpy(&out.morphPositions[t][3 * v], row + 3 + 3 * t, 3 * sizeof(float));
            if (!out.morphNormals[t].empty()) std::memcpy(&out.morphNormals[t][3 * v], row + 3 + 3 * targets + 3 * t, 3 * sizeof(float));
        }
        if (!r.skin.empty())
            for (std::size_t k = 0; k < 4; ++k) {
                out.joints[4 * v + k] = static_cast<float>(r.skin[rv][k].joint);
                out.weights[4 * v + k] = r.skin[rv][k].weight;
            }
    }
    return out;
}

}  // namespace kinema
