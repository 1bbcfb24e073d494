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

// Translations and scales placed from numbers: op j's at values + offsets[j].
void placeVectors(const double* values, const std::uint32_t* offsets, const std::uint32_t* targets, std::uint32_t count,
                  NodePose* pose)
{
    for (std::uint32_t j = 0; j < count; ++j) {
        NodePose& n = pose[targets[j] >> 1];
        ((targets[j] & 1) ? n.scale : n.translation) = vec3At(values + offsets[j]);
    }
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
    // Translations and scales: one run, distinct slots of 3, the same in every path; else
    // each path's are gathered into a run in op order.
    l.vectorLanes = 3 * vecs;
    for (std::uint32_t j = 0; j < vecs; ++j) l.vectorSlots.push_back(3 * j);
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
            for (std::uint32_t j = 0; j < vecs; ++j) l.vectorSlots[j] = shape.vectorOffsets[j] - begin;
        }
    }
    // Each number's rest, and each additive path's reference, at its place in the run.
    const auto inRun = [&](std::vector<double>& lanes, std::uint32_t j, const glm::dvec3& v) {
        for (int c = 0; c < 3; ++c) lanes[l.vectorSlots[j] + static_cast<std::uint32_t>(c)] = v[c];
    };
    l.restLanes.assign(l.vectorLanes, 0.0);
    for (std::uint32_t j = 0; j < vecs; ++j) {
        const std::uint32_t target = shape.vectorTargets[j];
        const NodePose& rest = rest_.nodes[target >> 1];
        inRun(l.restLanes, j, (target & 1) ? rest.scale : rest.translation);
    }
    for (GraphPath& p : paths_) {
        if (!p.additive) continue;
        p.refLanes.assign(l.vectorLanes, 0.0);
        for (std::uint32_t j = 0; j < vecs; ++j) inRun(p.refLanes, j, p.refVec[p.ops[j].track]);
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
    LaneFrame f;
    f.anyNormal = sums.weight != 0;
    f.fill = sums.weight > 0 && sums.weight < 1;
    f.anyAdditive = sums.additiveWeight > 0;
    f.restShare = 1 - sums.weight;
    const std::uint32_t* targets = shape.vectorTargets.data();
    const bool alone = s.normal.size() == 1 && s.additive.empty() && !f.fill;  // one clip playing: its values
    if (alone) {
        const FusedStep& st = s.normal[0];
        if (layout_.vectors)
            placeVectors(st.values + layout_.vectorBegin, layout_.vectorSlots.data(), targets, vecs, pose);
        else
            placeVectors(st.values, st.path->vectorOffsets.data(), targets, vecs, pose);
    } else if (vecs > 0) {
        // Each path's run of numbers, where it was sampled or gathered (the k-th of the
        // frame's paths into the k-th part of the scratch), mixed in one pass, then placed.
        const std::size_t lanes = layout_.vectorLanes;
        if (!layout_.vectors) s.vectorGather.resize(lanes * (s.normal.size() + s.additive.size()));
        const auto runOf = [&](const FusedStep& st, std::size_t k) -> const double* {
            if (layout_.vectors) return st.values + layout_.vectorBegin;
            double* g = s.vectorGather.data() + k * lanes;
            const std::uint32_t* offsets = st.path->vectorOffsets.data();
            for (std::uint32_t j = 0; j < vecs; ++j) std::memcpy(g + 3 * j, st.values + offsets[j], 3 * sizeof(double));
            return g;
        };
        s.normalLanes.clear();
        s.additiveLanes.clear();
        for (const FusedStep& st : s.normal) s.normalLanes.push_back({runOf(st, s.normalLanes.size()), nullptr, st.t, st.first});
        for (const FusedStep& st : s.additive)
            s.additiveLanes.push_back({runOf(st, s.normal.size() + s.additiveLanes.size()), st.path->refLanes.data(), st.w, st.first});
        f.normal = s.normalLanes.data();
        f.normals = s.normalLanes.size();
        f.additive = s.additiveLanes.data();
        f.additives = s.additiveLanes.size();
        s.vectorLanes.resize(lanes);
        mixLanesBatch(f, layout_.restLanes.data(), s.vectorLanes.data(), lanes);
        placeVectors(s.vectorLanes.data(), layout_.vectorSlots.data(), targets, vecs, pose);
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
