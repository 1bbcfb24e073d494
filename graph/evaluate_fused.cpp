// GraphEvaluator's fused pass: when every path mixes the same translation, rotation and
// scale properties (the same scene nodes, each once, in the same order: a graph of clips
// of one rig without masks, the common case), a property's contributions from all paths
// are mixed at once, in registers, instead of path by path through GraphScratch's sums.
// Everything that depends only on the frame is computed once before the pass: which
// paths play (weight != 0), each normal path's factor w / W, the weight sum W and the
// additive weight sum. The operations on each value are graph/mix.h's, in the same order,
// so the results are those of the general pass to the bit (tests/graph/
// graph_fused_test.cpp compares them).
#include <array>
#include <set>
#include <utility>

#include "graph/evaluate_graph.h"
#include "graph/mix_batch.h"

namespace kinema {

namespace {

glm::dvec3 vec3At(const double* v) { return {v[0], v[1], v[2]}; }
Quat quatAt(const double* v) { return {v[0], v[1], v[2], v[3]}; }

// The sums of one frame: what accumulate leaves in a Mixed's weights (graph/mix.h).
struct FrameSums {
    double weight = 0, additiveWeight = 0;
};

struct VectorFrame {
    bool anyNormal = false, fill = false, anyAdditive = false;
    double restShare = 0;
};

// Every path's contribution to translation or scale j and the result, in the order
// accumulate, accumulateAdditive and result take them (graph/mix.h). v holds the rest.
template <class Normals, class Additives>
[[gnu::always_inline]] inline glm::dvec3 mixVector(const Normals& normal, const Additives& additive,
                                                   const VectorFrame& f, std::uint32_t j, const glm::dvec3& v)
{
    glm::dvec3 r = v;
    if (f.anyNormal) {
        for (const VectorPart& n : normal) {
            const glm::dvec3 x = vec3At(n.values + n.offsets[j]);
            r = n.first ? x : detail::lerp(r, x, n.factor);
        }
    }
    if (f.fill) r = detail::lerp(r, v, f.restShare);
    if (f.anyAdditive) {
        glm::dvec3 add(0.0);
        for (const VectorPart& a : additive) {
            const glm::dvec3 d = vec3At(a.values + a.offsets[j]) - a.refs[j];
            add = (a.first ? glm::dvec3(0.0) : add) + d * a.factor;
        }
        r = r + add;
    }
    return r;
}

// The pass over all translations and scales; with N normal and A additive paths fixed at
// compile time (the common graphs), their parts stay in registers.
template <class Normals, class Additives>
void mixVectors(const Normals& normal, const Additives& additive, const VectorFrame& f, const std::uint32_t* targets,
                std::uint32_t count, NodePose* pose)
{
    for (std::uint32_t j = 0; j < count; ++j) {
        NodePose& n = pose[targets[j] >> 1];
        glm::dvec3& v = (targets[j] & 1) ? n.scale : n.translation;
        v = mixVector(normal, additive, f, j, v);
    }
}

template <std::size_t N, std::size_t A>
bool mixVectorsFixed(const std::vector<VectorPart>& normal, const std::vector<VectorPart>& additive,
                     const VectorFrame& f, const std::uint32_t* targets, std::uint32_t count, NodePose* pose)
{
    if (normal.size() != N || additive.size() != A) return false;
    std::array<VectorPart, N> n;
    std::array<VectorPart, A> a;
    for (std::size_t k = 0; k < N; ++k) n[k] = normal[k];
    for (std::size_t k = 0; k < A; ++k) a[k] = additive[k];
    mixVectors(n, a, f, targets, count, pose);
    return true;
}

}  // namespace

bool GraphEvaluator::pathsAligned() const
{
    if (paths_.empty()) return false;
    const std::vector<MixOp>& first = paths_[0].ops;
    std::set<std::pair<int, std::uint32_t>> seen;
    for (const MixOp& op : first) {
        if (op.kind != MixOp::Translation && op.kind != MixOp::Rotation && op.kind != MixOp::Scale) return false;
        if (!seen.emplace(op.kind, op.node).second) return false;  // a property mixed twice by a path
    }
    for (const GraphPath& p : paths_) {
        if (p.ops.size() != first.size()) return false;
        for (std::size_t j = 0; j < first.size(); ++j)
            if (p.ops[j].kind != first[j].kind || p.ops[j].node != first[j].node) return false;
    }
    return true;
}

void GraphEvaluator::evaluateFused(double t, GraphScratch& s, Pose& out) const
{
    // The frame's paths, and accumulate's weight bookkeeping, done once for all ops.
    s.normal.clear();
    s.additive.clear();
    FrameSums sums;
    for (std::size_t pi = 0; pi < paths_.size(); ++pi) {
        const GraphPath& p = paths_[pi];
        const double w = pathWeight(p, t);
        if (w == 0) continue;  // the mixer skips actions of weight 0
        FusedStep st;
        st.values = samplePlayback(p.playback, pathClipTime(p, t), s.playback[pi]);
        st.path = &p;
        st.w = w;
        if (p.additive) {
            st.first = sums.additiveWeight == 0;
            sums.additiveWeight += w;
            s.additive.push_back(st);
        } else {
            st.first = sums.weight == 0;
            sums.weight = st.first ? w : sums.weight + w;
            st.t = w / sums.weight;
            s.normal.push_back(st);
        }
    }
    copyRest(out);
    // The general pass's test per property, the same for all of them here: without a
    // contribution a property stays at rest. (Without a normal one, accu stays {} and
    // result starts from the rest.)
    if (!(sums.weight > 0 || sums.additiveWeight > 0)) return;

    // Translations and scales: every path's contribution and the result in one pass per
    // value, in the order accumulate, accumulateAdditive and result take them (the pose
    // holds the rest, for a frame without a normal contribution and for the fill).
    const GraphPath& shape = paths_[0];
    const std::uint32_t vecs = shape.kindEnd[MixOp::Scale];  // translations, then scales
    const std::uint32_t rotBegin = vecs, rotEnd = shape.kindEnd[MixOp::Rotation];
    const std::uint32_t rots = rotEnd - rotBegin;
    NodePose* pose = out.nodes.data();
    {
        VectorFrame f;
        f.anyNormal = sums.weight != 0;
        f.fill = sums.weight > 0 && sums.weight < 1;
        f.anyAdditive = sums.additiveWeight > 0;
        f.restShare = 1 - sums.weight;
        const auto part = [](const FusedStep& st, double factor) {
            return VectorPart{st.values, st.path->vectorOffsets.data(), st.path->refVectorOps.data(), factor, st.first};
        };
        s.normalVectors.clear();
        s.additiveVectors.clear();
        for (const FusedStep& st : s.normal) s.normalVectors.push_back(part(st, st.t));
        for (const FusedStep& st : s.additive) s.additiveVectors.push_back(part(st, st.w));
        const std::uint32_t* targets = shape.vectorTargets.data();
        const auto& nv = s.normalVectors;
        const auto& av = s.additiveVectors;
        if (nv.size() == 1 && av.empty() && !f.fill) {  // one clip playing: its values
            for (std::uint32_t j = 0; j < vecs; ++j) {
                NodePose& n = pose[targets[j] >> 1];
                ((targets[j] & 1) ? n.scale : n.translation) = vec3At(nv[0].values + nv[0].offsets[j]);
            }
        } else if (!mixVectorsFixed<1, 0>(nv, av, f, targets, vecs, pose) &&
                   !mixVectorsFixed<2, 0>(nv, av, f, targets, vecs, pose) &&
                   !mixVectorsFixed<1, 1>(nv, av, f, targets, vecs, pose) &&
                   !mixVectorsFixed<2, 1>(nv, av, f, targets, vecs, pose)) {
            mixVectors(nv, av, f, targets, vecs, pose);
        }
    }

    // Rotations: one pass per path over its rotations, through the batched slerps; sums
    // by op index in the scratch.
    if (s.quatAccu.size() != rots) {
        s.quatAccu.assign(rots, Quat{});
        s.quatAdd.assign(rots, Quat{});
        s.quatIn.assign(rots, Quat{});
    }
    Quat* __restrict qAccu = s.quatAccu.data();
    Quat* __restrict qAdd = s.quatAdd.data();
    Quat* __restrict qIn = s.quatIn.data();  // one path's rotations, gathered

    for (const FusedStep& st : s.normal) {
        const std::uint32_t* offsets = st.path->rotationOffsets.data();
        const double* x = st.values;
        if (st.first) {
            for (std::uint32_t r = 0; r < rots; ++r) qAccu[r] = quatAt(x + offsets[r]);
            continue;
        }
        for (std::uint32_t r = 0; r < rots; ++r) qIn[r] = quatAt(x + offsets[r]);
        mixSlerpBatch(qAccu, qIn, st.t, rots, s.slerps);
    }

    for (const FusedStep& st : s.additive) {
        const GraphPath& p = *st.path;
        const std::uint32_t* offsets = p.rotationOffsets.data();
        const double* x = st.values;
        const double w = st.w;
        // The deltas from the reference, conj(reference) * value.
        Quat* delta = st.first ? qAdd : qIn;
        for (std::uint32_t r = 0; r < rots; ++r) delta[r] = quatAt(x + offsets[r]);
        premultiplyBatch(p.refRotationOps.data(), delta, rots);
        if (st.first) {
            mixSlerpFromIdentityBatch(qAdd, w, rots, s.slerps);
        } else {
            for (std::uint32_t r = 0; r < rots; ++r) qAdd[r] = mixSlerp(qAdd[r], multiply(qAdd[r], qIn[r]), w);
        }
    }

    // result for rotations, its steps one pass each: the rest-pose fill (the pose holds
    // the rest), then the additive layers' sum.
    if (sums.weight > 0 && sums.weight < 1) {
        for (std::uint32_t r = 0; r < rots; ++r) qIn[r] = pose[shape.rotationNodes[r]].rotation;
        mixSlerpBatch(qAccu, qIn, 1 - sums.weight, rots, s.slerps);
    }
    if (sums.weight == 0)
        for (std::uint32_t r = 0; r < rots; ++r) qAccu[r] = pose[shape.rotationNodes[r]].rotation;
    if (sums.additiveWeight > 0) applyAdditiveBatch(qAccu, qAdd, rots);
    for (std::uint32_t r = 0; r < rots; ++r) pose[shape.rotationNodes[r]].rotation = qAccu[r];
}

}  // namespace kinema
