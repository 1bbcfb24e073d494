#include "io/detail/osd_refine.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace kinema::subdiv {

namespace {

using namespace OpenSubdiv;

// OpenSubdiv reports through a process-wide callback; keep the message per thread (the
// editor refines for the viewport and in an export job at the same time).
thread_local std::string lastError;

void installCallbacks()
{
    static std::once_flag once;
    std::call_once(once, [] {
        Far::SetErrorCallback([](Far::ErrorType, const char* message) { lastError = message; });
        Far::SetWarningCallback([](const char*) {});
    });
}

// `dim` floats of one vertex inside a flat buffer: the primvar shape PrimvarRefiner wants.
struct Row {
    float* p;
    int dim;
    void Clear() { std::fill(p, p + dim, 0.0f); }
    void AddWithWeight(const Row& src, float w)
    {
        for (int c = 0; c < dim; ++c) p[c] += w * src.p[c];
    }
};

struct Rows {
    float* base;
    int dim;
    Row operator[](int i) const { return Row{base + static_cast<std::ptrdiff_t>(i) * dim, dim}; }
};

// Influences while refining: a varying face point of a quad mixes up to 16 pairs, so 16
// slots; when full, the smallest gives way (it is at most 1/17 of the sum).
struct Mix {
    std::array<Influence, 16> in{};
    int n = 0;
    void Clear() { n = 0; }
    void add(int joint, float w)
    {
        for (int k = 0; k < n; ++k)
            if (in[static_cast<std::size_t>(k)].joint == joint) {
                in[static_cast<std::size_t>(k)].weight += w;
                return;
            }
        if (n < 16) {
            in[static_cast<std::size_t>(n++)] = {joint, w};
            return;
        }
        auto smallest = std::min_element(in.begin(), in.end(), [](const Influence& a, const Influence& b) { return a.weight < b.weight; });
        if (smallest->weight < w) *smallest = {joint, w};
    }
    void AddWithWeight(const Mix& src, float w)
    {
        for (int k = 0; k < src.n; ++k)
            if (src.in[static_cast<std::size_t>(k)].weight != 0.0f) add(src.in[static_cast<std::size_t>(k)].joint, w * src.in[static_cast<std::size_t>(k)].weight);
    }
};

Skin strongestFour(Mix m)
{
    std::sort(m.in.begin(), m.in.begin() + m.n, [](const Influence& a, const Influence& b) {
        return a.weight != b.weight ? a.weight > b.weight : a.joint < b.joint;
    });
    Skin s{};
    float sum = 0;
    for (int k = 0; k < std::min(m.n, 4); ++k) {
        s[static_cast<std::size_t>(k)] = m.in[static_cast<std::size_t>(k)];
        sum += s[static_cast<std::size_t>(k)].weight;
    }
    if (sum > 0)
        for (Influence& i : s) i.weight /= sum;
    return s;
}

}  // namespace

Refined refine(const Cage& cage, Scheme scheme, int level)
{
    installCallbacks();
    lastError.clear();
    Sdc::Options sdc;
    sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    sdc.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
    Far::TopologyDescriptor desc;
    desc.numVertices = cage.vertexCount;
    desc.numFaces = static_cast<int>(cage.faceSizes.size());
    desc.numVertsPerFace = cage.faceSizes.data();
    desc.vertIndicesPerFace = cage.faceVerts.data();
    Far::TopologyDescriptor::FVarChannel uv;
    const bool hasUv = !cage.uvIndices.empty();
    if (hasUv) {
        uv.numValues = static_cast<int>(cage.uvValues.size() / 2);
        uv.valueIndices = cage.uvIndices.data();
        desc.numFVarChannels = 1;
        desc.fvarChannels = &uv;
    }
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    const Sdc::SchemeType type = scheme == Scheme::Loop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK;
    std::unique_ptr<Far::TopologyRefiner> refiner(Factory::Create(desc, Factory::Options(type, sdc)));
    if (!refiner) throw std::runtime_error("OpenSubdiv refuses the mesh: " + (lastError.empty() ? std::string("bad topology") : lastError));
    Far::TopologyRefiner::UniformOptions uniform(level);
    uniform.fullTopologyInLastLevel = true;  // PrimvarRefiner::Limit needs it
    refiner->RefineUniform(uniform);
    const Far::PrimvarRefiner primvars(*refiner);

    // Every level's vertices one after another, as OpenSubdiv's Far tutorials lay them out.
    const int dim = cage.dim;
    std::vector<float> smooth(static_cast<std::size_t>(refiner->GetNumVerticesTotal()) * static_cast<std::size_t>(dim));
    std::copy(cage.smooth.begin(), cage.smooth.end(), smooth.begin());
    std::vector<Mix> mix(cage.skin.empty() ? 0 : static_cast<std::size_t>(refiner->GetNumVerticesTotal()));
    for (std::size_t v = 0; v < cage.skin.size(); ++v)
        for (const Influence& i : cage.skin[v])
            if (i.weight != 0.0f) mix[v].add(i.joint, i.weight);
    std::vector<float> uvs(hasUv ? static_cast<std::size_t>(refiner->GetNumFVarValuesTotal(0)) * 2 : 0);
    std::copy(cage.uvValues.begin(), cage.uvValues.end(), uvs.begin());
    std::size_t vStart = 0, uvStart = 0;
    for (int l = 1; l <= level; ++l) {
        const std::size_t vCount = static_cast<std::size_t>(refiner->GetLevel(l - 1).GetNumVertices());
        const std::size_t uvCount = hasUv ? static_cast<std::size_t>(refiner->GetLevel(l - 1).GetNumFVarValues(0)) : 0;
        if (dim > 0) {
            const Rows src{smooth.data() + vStart * static_cast<std::size_t>(dim), dim};
            Rows dst{smooth.data() + (vStart + vCount) * static_cast<std::size_t>(dim), dim};
            primvars.Interpolate(l, src, dst);
        }
        if (!mix.empty()) {
            Mix* dst = mix.data() + vStart + vCount;
            primvars.InterpolateVarying(l, mix.data() + vStart, dst);
        }
        if (hasUv) {
            const Rows src{uvs.data() + uvStart * 2, 2};
            Rows dst{uvs.data() + (uvStart + uvCount) * 2, 2};
            primvars.InterpolateFaceVarying(l, src, dst, 0);
        }
        vStart += vCount;
        uvStart += uvCount;
    }

    const Far::TopologyLevel& last = refiner->GetLevel(level);
    Refined out;
    out.vertexCount = last.GetNumVertices();
    for (int f = 0; f < last.GetNumFaces(); ++f) {
        const Far::ConstIndexArray verts = last.GetFaceVertices(f);
        out.faceSizes.push_back(verts.size());
        for (int k = 0; k < verts.size(); ++k) out.faceVerts.push_back(verts[k]);
        if (hasUv) {
            const Far::ConstIndexArray values = last.GetFaceFVarValues(f, 0);
            for (int k = 0; k < values.size(); ++k) out.uvIndices.push_back(values[k]);
        }
    }
    out.smooth.assign(static_cast<std::size_t>(out.vertexCount) * static_cast<std::size_t>(dim), 0.0f);
    if (dim > 0) {
        const Rows src{smooth.data() + vStart * static_cast<std::size_t>(dim), dim};
        Rows dst{out.smooth.data(), dim};
        primvars.Limit(src, dst);
    }
    if (!mix.empty())
        for (std::size_t v = 0; v < static_cast<std::size_t>(out.vertexCount); ++v) out.skin.push_back(strongestFour(mix[vStart + v]));
    if (hasUv) {
        out.uvValues.assign(static_cast<std::size_t>(last.GetNumFVarValues(0)) * 2, 0.0f);
        const Rows src{uvs.data() + uvStart * 2, 2};
        Rows dst{out.uvValues.data(), 2};
        primvars.LimitFaceVarying(src, dst, 0);
    }
    if (!lastError.empty()) throw std::runtime_error("OpenSubdiv: " + lastError);
    return out;
}

}  // namespace kinema::subdiv
