#pragma once
// The mixer's slerps over many properties at one t (the blend graph's fused pass,
// graph/evaluate_fused.cpp): each result equals graph/mix_slerp.h's mixSlerp or
// mixSlerpFromIdentity to the bit. Done in three passes so that the weights, whose sines
// and arctangent are long chains of dependent multiplications, are computed in one tight
// loop that the processor can overlap across properties (four per AVX register where the
// CPU has AVX, else two per SSE2 register): the dots and branch tests first, then the
// weights, then the combinations. docs/PERFORMANCE.md, "Blend mixing, fourth pass".
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "model/quat.h"

namespace kinema {

// What the passes keep between them; reused from frame to frame (no allocation once sized).
struct SlerpBatch {
    std::vector<double> c, s, u;
    std::vector<unsigned char> kind;  // 0: the scalar mixSlerp; 1, 2: the slerp branch, 2 with b negated
    std::vector<std::uint64_t> flip;  // the four-wide passes: b's sign bits to flip (kind 2)
};

// The value side b of each batch holds its quaternions as 4 doubles each (x, y, z, w,
// as the playback runtime's sampled values hold them), so that the fused pass reads a
// path's rotations where they were sampled; b_i is the one at b + 4 i.

// a[i] = mixSlerp(a[i], b_i, t) for i < n.
void mixSlerpBatch(Quat* a, const double* b, double t, std::size_t n, SlerpBatch& scratch);
// out[i] = mixSlerp(a_i, b_i, t) for i < n, a held as b is (a path's rotations where they
// were sampled, so that the first of a sum is not copied first).
void mixSlerpBatch(const double* a, const double* b, Quat* out, double t, std::size_t n, SlerpBatch& scratch);
// q[i] = mixSlerpFromIdentity(q[i], t) for i < n.
void mixSlerpFromIdentityBatch(Quat* q, double t, std::size_t n, SlerpBatch& scratch);

// The additive layer's quaternion steps, four at a time where the CPU has AVX, each equal
// to its one-at-a-time form to the bit:
// out[i] = multiply(a[i], b_i) (a layer's delta from its reference: a = conj(reference));
void premultiplyBatch(const Quat* a, const double* b, Quat* out, std::size_t n);
// a[i] = mixSlerpToEnd(a[i], multiply(a[i], add[i])) (graph/mix.h's result: base * add).
void applyAdditiveBatch(Quat* a, const Quat* add, std::size_t n);
// Where a batch writes its quaternion i: at base + index[i] * stride bytes (the rotation of
// pose node index[i], say), or at base + i * sizeof(Quat) without an index.
struct QuatTargets {
    unsigned char* base = nullptr;
    const std::uint32_t* index = nullptr;
    std::size_t stride = sizeof(Quat);
    unsigned char* at(std::size_t i) const { return base + (index ? std::size_t{index[i]} : i) * stride; }
    [[gnu::always_inline]] void put(std::size_t i, const Quat& q) const { std::memcpy(at(i), &q, sizeof q); }
    // Four quaternions i .. i + 3, one 32-byte row each.
    template <class Row>
    [[gnu::always_inline]] void put4(std::size_t i, const Row& r0, const Row& r1, const Row& r2, const Row& r3) const
    {
        std::memcpy(at(i), &r0, sizeof r0);
        std::memcpy(at(i + 1), &r1, sizeof r1);
        std::memcpy(at(i + 2), &r2, sizeof r2);
        std::memcpy(at(i + 3), &r3, sizeof r3);
    }
};

// A frame's one additive layer, the three steps above in two passes (delta: n of scratch),
// written where `to` says: mixSlerpToEnd(a[i], a[i] * mixSlerpFromIdentity(multiply(ref[i], b_i), w)).
void applyLayerBatch(const Quat* a, const Quat* ref, const double* b, double w, std::size_t n, Quat* delta,
                     SlerpBatch& scratch, const QuatTargets& to);

// The fused pass's translations and scales as one run of numbers: every path's values at
// the same places (graph/evaluate_fused.cpp). Each number out[k] is what graph/mix.h's
// accumulate, accumulateAdditive and result leave it, in their order of operations, two or
// four numbers per register (each lane's result is the one-at-a-time form's to the bit).
struct LanePart {
    const double* x = nullptr;    // the path's numbers
    const double* ref = nullptr;  // an additive path's reference, number by number
    double factor = 0;            // a normal path's w / W, an additive one's w
    bool first = false;           // it starts its sum
};
struct LaneFrame {
    const LanePart* normal = nullptr;
    std::size_t normals = 0;
    const LanePart* additive = nullptr;
    std::size_t additives = 0;
    bool anyNormal = false;    // W != 0: the normal parts' sum stands, else the rest
    bool fill = false;         // 0 < W < 1: mixed towards the rest by restShare = 1 - W
    bool anyAdditive = false;  // the additive weights' sum > 0: the additive parts are added
    double restShare = 0;
};
void mixLanesBatch(const LaneFrame& frame, const double* rest, double* out, std::size_t n);

namespace detail {
// s[i], u[i] = slerpWeights(c[i], t) for i < n (0 <= c[i] < 0.9995, 0 < t < 1), on the
// widest registers the CPU has (2 lanes: SSE2, 4: AVX, 8: AVX-512).
void slerpWeightsBatch(const double* c, double t, double* s, double* u, std::size_t n);
std::size_t slerpWeightsBatchLanes();
// The same on registers of `lanes` lanes; false (and nothing written) if the CPU or the
// compiler has no such loop. For the test that compares the widths.
bool slerpWeightsBatchOn(std::size_t lanes, const double* c, double t, double* s, double* u, std::size_t n);
}  // namespace detail

}  // namespace kinema
