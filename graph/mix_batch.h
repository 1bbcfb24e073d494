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
#include <vector>

#include "model/quat.h"

namespace kinema {

// What the passes keep between them; reused from frame to frame (no allocation once sized).
struct SlerpBatch {
    std::vector<double> c, s, u;
    std::vector<unsigned char> kind;  // 0: the scalar mixSlerp; 1, 2: the slerp branch, 2 with b negated
    std::vector<std::uint64_t> flip;  // the four-wide passes: b's sign bits to flip (kind 2)
};

// a[i] = mixSlerp(a[i], b[i], t) for i < n.
void mixSlerpBatch(Quat* a, const Quat* b, double t, std::size_t n, SlerpBatch& scratch);
// q[i] = mixSlerpFromIdentity(q[i], t) for i < n.
void mixSlerpFromIdentityBatch(Quat* q, double t, std::size_t n, SlerpBatch& scratch);

// The additive layer's quaternion steps, four at a time where the CPU has AVX, each equal
// to its one-at-a-time form to the bit:
// b[i] = multiply(a[i], b[i]) (a layer's delta from its reference: a = conj(reference));
void premultiplyBatch(const Quat* a, Quat* b, std::size_t n);
// a[i] = mixSlerpToEnd(a[i], multiply(a[i], add[i])) (graph/mix.h's result: base * add).
void applyAdditiveBatch(Quat* a, const Quat* add, std::size_t n);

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
