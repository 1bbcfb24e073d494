// GraphEvaluator's fused pass: when every path mixes the same translation, rotation and
// scale properties (the same scene nodes, each once, in the same order: a graph of clips
// of one rig without masks, the common case), a property's contributions from all paths
// are mixed at once, in registers, instead of path by path through GraphScratch's sums.
// Everything that depends only on the frame is computed once before the pass: which
// paths play (weight != 0), each normal path's factor w / W, the weight sum W and the
// additive weight sum. The operations on each value are graph/mix.h's, in the same order,
// so the results are those of the general pass to the bit (tests/graph/
// graph_fused_test.cpp compares them).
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
        st.ops = p.ops.data();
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
        const FusedStep* normal = s.normal.data();
        const FusedStep* additive = s.additive.data();
        const std::size_t normals = s.normal.size(), additives = s.additive.size();
        const bool anyNormal = sums.weight != 0, fill = sums.weight > 0 && sums.weight < 1;
        const bool anyAdditive = sums.additiveWeight > 0;
        const double restShare = 1 - sums.weight;
        for (std::uint32_t j = 0; j < vecs; ++j) {
            NodePose& n = pose[shape.ops[j].node];
            glm::dvec3& v = shape.ops[j].kind == MixOp::Translation ? n.translation : n.scale;
            glm::dvec3 r = v;
            if (anyNormal) {
                for (std::size_t k = 0; k < normals; ++k) {
                    const glm::dvec3 x = vec3At(normal[k].values + normal[k].ops[j].offset);
                    r = normal[k].first ? x : detail::lerp(r, x, normal[k].t);
                }
            }
            if (fill) r = detail::lerp(r, v, restShare);
            if (anyAdditive) {
                glm::dvec3 add(0.0);
                for (std::size_t k = 0; k < additives; ++k) {
                    const FusedStep& a = additive[k];
                    const MixOp& op = a.ops[j];
                    const glm::dvec3 d = vec3At(a.values + op.offset) - a.path->refVec[op.track];
                    add = (a.first ? glm::dvec3(0.0) : add) + d * a.w;
                }
                r = r + add;
            }
            v = r;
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
        const MixOp* ops = st.ops;
        const double* x = st.values;
        if (st.first) {
            for (std::uint32_t r = 0; r < rots; ++r) qAccu[r] = quatAt(x + ops[rotBegin + r].offset);
            continue;
        }
        for (std::uint32_t r = 0; r < rots; ++r) qIn[r] = quatAt(x + ops[rotBegin + r].offset);
        mixSlerpBatch(qAccu, qIn, st.t, rots, s.slerps);
    }

    for (const FusedStep& st : s.additive) {
        const GraphPath& p = *st.path;
        const MixOp* ops = st.ops;
        const double* x = st.values;
        const double w = st.w;
        // The deltas from the reference, conj(reference) * value.
        Quat* delta = st.first ? qAdd : qIn;
        for (std::uint32_t r = 0; r < rots; ++r) delta[r] = quatAt(x + ops[rotBegin + r].offset);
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
        for (std::uint32_t r = 0; r < rots; ++r) qIn[r] = pose[shape.ops[rotBegin + r].node].rotation;
        mixSlerpBatch(qAccu, qIn, 1 - sums.weight, rots, s.slerps);
    }
    if (sums.weight == 0)
        for (std::uint32_t r = 0; r < rots; ++r) qAccu[r] = pose[shape.ops[rotBegin + r].node].rotation;
    if (sums.additiveWeight > 0) applyAdditiveBatch(qAccu, qAdd, rots);
    for (std::uint32_t r = 0; r < rots; ++r) pose[shape.ops[rotBegin + r].node].rotation = qAccu[r];
}

}  // namespace kinema
