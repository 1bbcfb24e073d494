#pragma once
// The mixer's slerps over many properties at one t (the blend graph's fused pass,
// graph/evaluate_fused.cpp): each result equals graph/mix_slerp.h's mixSlerp or
// mixSlerpFromIdentity to the bit. Done in three passes so that the weights, whose sines
// and arctangent are long chains of dependent multiplications, are computed in one tight
// loop that the processor can overlap across properties (four per AVX register where the
// CPU has AVX, else two per SSE2 register): the dots and branch tests first, then the
// weights, then the combinations. docs/PERFORMANCE.md, "Blend mixing, fourth pass".
#include <cstddef>
#include <vector>

#include "model/quat.h"

namespace kinema {

// What the passes keep between them; reused from frame to frame (no allocation once sized).
struct SlerpBatch {
    std::vector<double> c, s, u;
    std::vector<unsigned char> kind;  // 0: the scalar mixSlerp; 1, 2: the slerp branch, 2 with b negated
};

// a[i] = mixSlerp(a[i], b[i], t) for i < n.
void mixSlerpBatch(Quat* a, const Quat* b, double t, std::size_t n, SlerpBatch& scratch);
// q[i] = mixSlerpFromIdentity(q[i], t) for i < n.
void mixSlerpFromIdentityBatch(Quat* q, double t, std::size_t n, SlerpBatch& scratch);

namespace detail {
// s[i], u[i] = slerpWeights(c[i], t) for i < n (0 <= c[i] < 0.9995, 0 < t < 1), on the
// widest registers the CPU has, and on SSE2 alone (for the test that compares the two).
void slerpWeightsBatch(const double* c, double t, double* s, double* u, std::size_t n);
void slerpWeightsBatchSse2(const double* c, double t, double* s, double* u, std::size_t n);
bool slerpWeightsBatchUsesAvx();
}  // namespace detail

}  // namespace kinema
