// GraphEvaluator's fused pass: when every path mixes the same translation, rotation and
// scale properties (the same scene nodes, each once, in the same order: a graph of clips
// of one rig without masks, the common case), a property's contributions from all paths
// are mixed at once, in registers, instead of path by path through GraphScratch's sums.
// Everything that depends only on the frame is computed once before the pass: which
// paths play (weight != 0), each normal path's factor w / W, the weight sum W and the
// additive weight sum. The operations on each value are graph/mix.h's, in the same order,
// so the results are those of the general pass to the bit (tests/graph/
// graph_fused_test.cpp compares them).
#include <algorithm>
#include <array>
#include <cstring>
#include <set>
#include <utility>

#include "graph/evaluate_graph.h"
#include "graph/mix_batch.h"

namespace kinema {

namespace {

glm::dvec3 vec3At(const double* v) { return {v[0], v[1], v[2]}; }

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

// Translations and scales placed from numbers: op j's at values + offsets[j].
void placeVectors(const double* values, const std::uint32_t* offsets, const std::uint32_t* targets, std::uint32_t count,
                  NodePose* pose)
{
    for (std::uint32_t j = 0; j < count; ++j) {
        NodePose& n = pose[targets[j] >> 1];
        ((targets[j] & 1) ? n.scale : n.translation) = vec3At(values + offsets[j]);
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

void GraphEvaluator::layOutFused()
{
    const GraphPath& shape = paths_[0];
    const std::uint32_t vecs = shape.kindEnd[MixOp::Scale];
    const std::uint32_t rots = shape.kindEnd[MixOp::Rotation] - vecs;
    FusedLayout l;
    const auto everyPath = [&](const auto& same) {
        for (const GraphPath& p : paths_)
            if (!same(p)) return false;
        return true;
    };
    // Translations and scales: one run, distinct slots of 3, the same in every path.
    if (vecs > 0 && everyPath([&](const GraphPath& p) { return p.vectorOffsets == shape.vectorOffsets; })) {
        const std::uint32_t begin = *std::min_element(shape.vectorOffsets.begin(), shape.vectorOffsets.end());
        std::vector<char> taken(vecs, 0);
        bool run = true;
        for (const std::uint32_t offset : shape.vectorOffsets) {
            const std::uint32_t d = offset - begin;
            run = run && d % 3 == 0 && d / 3 < vecs && !taken[d / 3];
            if (run) taken[d / 3] = 1;
        }
        if (run) {
            l.vectors = true;
            l.vectorBegin = begin;
            l.vectorLanes = 3 * vecs;
            l.restLanes.assign(l.vectorLanes, 0.0);
            for (std::uint32_t j = 0; j < vecs; ++j) {
                const std::uint32_t slot = shape.vectorOffsets[j] - begin, target = shape.vectorTargets[j];
                const NodePose& rest = rest_.nodes[target >> 1];
                const glm::dvec3& v = (target & 1) ? rest.scale : rest.translation;
                l.vectorSlots.push_back(slot);
                for (int c = 0; c < 3; ++c) l.restLanes[slot + static_cast<std::uint32_t>(c)] = v[c];
            }
            for (GraphPath& p : paths_) {
                if (!p.additive) continue;
                p.refLanes.assign(l.vectorLanes, 0.0);
                for (std::uint32_t j = 0; j < vecs; ++j)
                    for (int c = 0; c < 3; ++c) p.refLanes[l.vectorSlots[j] + static_cast<std::uint32_t>(c)] = p.refVectorOps[j][c];
            }
        }
    }
    // Rotations: op r at the run's start + 4 r, in every path.
    l.rotations = rots > 0 && everyPath([&](const GraphPath& p) {
        if (p.rotationOffsets != shape.rotationOffsets) return false;
        for (std::uint32_t r = 0; r < rots; ++r)
            if (p.rotationOffsets[r] != shape.rotationOffsets[0] + 4 * r) return false;
        return true;
    });
    if (l.rotations) l.rotationBegin = shape.rotationOffsets[0];
    for (const std::uint32_t node : shape.rotationNodes) {
        const Quat& q = rest_.nodes[node].rotation;
        l.restRotations.insert(l.restRotations.end(), {q.x, q.y, q.z, q.w});
    }
    layout_ = std::move(l);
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
    const auto rots = static_cast<std::uint32_t>(shape.rotationOffsets.size());
    NodePose* pose = out.nodes.data();
    VectorFrame f;
    f.anyNormal = sums.weight != 0;
    f.fill = sums.weight > 0 && sums.weight < 1;
    f.anyAdditive = sums.additiveWeight > 0;
    f.restShare = 1 - sums.weight;
    const std::uint32_t* targets = shape.vectorTargets.data();
    const bool alone = s.normal.size() == 1 && s.additive.empty() && !f.fill;  // one clip playing: its values
    if (layout_.vectors) {
        // The run of numbers mixed in one pass (or one clip's own), then placed.
        const double* mixed = s.normal.empty() ? nullptr : s.normal[0].values + layout_.vectorBegin;
        if (!alone) {
            s.normalLanes.clear();
            s.additiveLanes.clear();
            for (const FusedStep& st : s.normal) s.normalLanes.push_back({st.values + layout_.vectorBegin, nullptr, st.t, st.first});
            for (const FusedStep& st : s.additive)
                s.additiveLanes.push_back({st.values + layout_.vectorBegin, st.path->refLanes.data(), st.w, st.first});
            LaneFrame lanes;
            lanes.normal = s.normalLanes.data();
            lanes.normals = s.normalLanes.size();
            lanes.additive = s.additiveLanes.data();
            lanes.additives = s.additiveLanes.size();
            lanes.anyNormal = f.anyNormal;
            lanes.fill = f.fill;
            lanes.anyAdditive = f.anyAdditive;
            lanes.restShare = f.restShare;
            s.vectorLanes.resize(layout_.vectorLanes);
            mixLanesBatch(lanes, layout_.restLanes.data(), s.vectorLanes.data(), layout_.vectorLanes);
            mixed = s.vectorLanes.data();
        }
        placeVectors(mixed, layout_.vectorSlots.data(), targets, vecs, pose);
    } else {
        const auto part = [](const FusedStep& st, double factor) {
            return VectorPart{st.values, st.path->vectorOffsets.data(), st.path->refVectorOps.data(), factor, st.first};
        };
        s.normalVectors.clear();
        s.additiveVectors.clear();
        for (const FusedStep& st : s.normal) s.normalVectors.push_back(part(st, st.t));
        for (const FusedStep& st : s.additive) s.additiveVectors.push_back(part(st, st.w));
        const auto& nv = s.normalVectors;
        const auto& av = s.additiveVectors;
        if (alone) {
            placeVectors(nv[0].values, nv[0].offsets, targets, vecs, pose);
        } else if (!mixVectorsFixed<1, 0>(nv, av, f, targets, vecs, pose) &&
                   !mixVectorsFixed<2, 0>(nv, av, f, targets, vecs, pose) &&
                   !mixVectorsFixed<1, 1>(nv, av, f, targets, vecs, pose) &&
                   !mixVectorsFixed<2, 1>(nv, av, f, targets, vecs, pose)) {
            mixVectors(nv, av, f, targets, vecs, pose);
        }
    }

    if (rots == 0) return;
    // Rotations: one pass per path over its rotations, through the batched slerps; sums
    // by op index in the scratch. A path's rotations are read where they were sampled, or
    // gathered first (FusedLayout).
    if (s.quatAccu.size() != rots) {
        s.quatAccu.assign(rots, Quat{});
        s.quatAdd.assign(rots, Quat{});
        s.quatIn.assign(rots, Quat{});
        s.quatValues.assign(4 * std::size_t{rots}, 0.0);
    }
    Quat* __restrict qAccu = s.quatAccu.data();
    Quat* __restrict qAdd = s.quatAdd.data();
    Quat* __restrict qDelta = s.quatIn.data();  // a later additive path's deltas
    const std::size_t quatBytes = sizeof(Quat) * rots;
    const auto rotationsOf = [&](const FusedStep& st) -> const double* {
        if (layout_.rotations) return st.values + layout_.rotationBegin;
        const std::uint32_t* offsets = st.path->rotationOffsets.data();
        double* g = s.quatValues.data();
        for (std::uint32_t r = 0; r < rots; ++r) std::memcpy(g + 4 * r, st.values + offsets[r], sizeof(Quat));
        return g;
    };

    if (alone) {  // one clip playing: its rotations, placed
        const double* x = rotationsOf(s.normal[0]);
        for (std::uint32_t r = 0; r < rots; ++r)
            pose[shape.rotationNodes[r]].rotation = {x[4 * r], x[4 * r + 1], x[4 * r + 2], x[4 * r + 3]};
        return;
    }
    // A sum's first rotations are read where they lie (gathered ones are copied, as the
    // gathering buffer is reused) until the next path mixes them into the sum.
    const double* start = nullptr;
    for (const FusedStep& st : s.normal) {
        const double* x = rotationsOf(st);
        if (st.first) {
            start = x;
            if (!layout_.rotations) {
                std::memcpy(static_cast<void*>(qAccu), x, quatBytes);
                start = nullptr;
            }
        } else if (start) {
            mixSlerpBatch(start, x, qAccu, st.t, rots, s.slerps);
            start = nullptr;
        } else {
            mixSlerpBatch(qAccu, x, st.t, rots, s.slerps);
        }
    }
    if (start) std::memcpy(static_cast<void*>(qAccu), start, quatBytes);

    // result for rotations, its steps one pass each: the rest-pose fill, then the additive
    // layers' sum. The layers' sum is its own (qAdd), so it may come after the fill; one
    // layer alone is summed and applied in one go.
    const double* restRotations = layout_.restRotations.data();
    if (sums.weight > 0 && sums.weight < 1) mixSlerpBatch(qAccu, restRotations, 1 - sums.weight, rots, s.slerps);
    if (sums.weight == 0) std::memcpy(static_cast<void*>(qAccu), restRotations, quatBytes);
    if (s.additive.size() == 1 && sums.additiveWeight > 0) {  // into the pose
        const FusedStep& st = s.additive[0];
        QuatTargets to;
        to.base = reinterpret_cast<unsigned char*>(&pose[0].rotation);
        to.index = shape.rotationNodes.data();
        to.stride = sizeof(NodePose);
        applyLayerBatch(qAccu, st.path->refRotationOps.data(), rotationsOf(st), st.w, rots, qAdd, s.slerps, to);
        return;
    } else {
        for (const FusedStep& st : s.additive) {
            // The deltas from the reference, conj(reference) * value.
            premultiplyBatch(st.path->refRotationOps.data(), rotationsOf(st), st.first ? qAdd : qDelta, rots);
            if (st.first) {
                mixSlerpFromIdentityBatch(qAdd, st.w, rots, s.slerps);
            } else {
                for (std::uint32_t r = 0; r < rots; ++r) qAdd[r] = mixSlerp(qAdd[r], multiply(qAdd[r], qDelta[r]), st.w);
            }
        }
        if (sums.additiveWeight > 0) applyAdditiveBatch(qAccu, qAdd, rots);
    }
    for (std::uint32_t r = 0; r < rots; ++r) pose[shape.rotationNodes[r]].rotation = qAccu[r];
}

}  // namespace kinema
