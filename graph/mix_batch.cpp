#include "graph/mix_batch.h"

// The AVX loop is GCC's on x86-64: it hands 32-byte vectors between graph/mix_slerp.h's
// always-inlined kernels, which GCC inlines into the AVX function (its warning that such
// vectors pass differently without AVX is silenced before the includes, where the kernels
// are written). Clang (the fuzzing build) refuses those calls, so it takes the SSE2 loop.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define KINEMA_MIX_AVX 1
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#include <cstring>

#include "graph/mix_slerp.h"

namespace kinema {

namespace detail {

namespace {

#if KINEMA_MIX_AVX
typedef double MixDouble4 __attribute__((vector_size(32)));

// AVX without FMA on purpose: a fused multiply-add rounds once where SSE2 rounds twice,
// and the lanes must give the SSE2 path's bits.
[[gnu::target("avx")]] void slerpWeightsBatchAvx(const double* c, double t, double* s, double* u, std::size_t n)
{
    const MixDouble4 tv = MixDouble4{} + t;
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        MixDouble4 cv;
        std::memcpy(&cv, c + i, sizeof cv);
        const MixDouble4 sh = __builtin_ia32_sqrtpd256(halfAngleSineSquared(cv));
        const MixDouble4 ch = __builtin_ia32_sqrtpd256(halfAngleCosineSquared(cv));
        const WeightsOf<MixDouble4> k = slerpWeightsOfHalves(sh, ch, tv);
        std::memcpy(s + i, &k.s, sizeof k.s);
        std::memcpy(u + i, &k.t, sizeof k.t);
    }
    if (i < n) slerpWeightsBatchSse2(c + i, t, s + i, u + i, n - i);
}
#endif

using WeightsFn = void (*)(const double*, double, double*, double*, std::size_t);

WeightsFn chosenWeights()
{
    static const WeightsFn fn = [] {
#if KINEMA_MIX_AVX
        __builtin_cpu_init();
        if (__builtin_cpu_supports("avx")) return slerpWeightsBatchAvx;
#endif
        return slerpWeightsBatchSse2;
    }();
    return fn;
}

}  // namespace

void slerpWeightsBatchSse2(const double* c, double t, double* s, double* u, std::size_t n)
{
    const MixDouble2 tv{t, t};
    std::size_t i = 0;
    for (; i + 2 <= n; i += 2) {
        MixDouble2 cv;
        std::memcpy(&cv, c + i, sizeof cv);
        const SlerpWeights2 k = slerpWeights(cv, tv);
        std::memcpy(s + i, &k.s, sizeof k.s);
        std::memcpy(u + i, &k.t, sizeof k.t);
    }
    if (i < n) {
        const SlerpWeights k = slerpWeights(c[i], t);
        s[i] = k.s;
        u[i] = k.t;
    }
}

void slerpWeightsBatch(const double* c, double t, double* s, double* u, std::size_t n) { chosenWeights()(c, t, s, u, n); }

bool slerpWeightsBatchUsesAvx() { return chosenWeights() != slerpWeightsBatchSse2; }

}  // namespace detail

namespace {

void sized(SlerpBatch& b, std::size_t n)
{
    if (b.c.size() >= n) return;
    b.c.resize(n);
    b.s.resize(n);
    b.u.resize(n);
    b.kind.resize(n);
}

// The slerp branch's test, as mixSlerp makes it after a == b: the dot on the shortest
// path below 0.9995. Where it fails, c gets a harmless 0.5 and kind 0.
void classify(double dot, bool equal, double& c, unsigned char& kind)
{
    const double d = dot < 0 ? -dot : dot;
    const bool slerp = !equal && d < 0.9995;
    kind = slerp ? (dot < 0 ? 2 : 1) : 0;
    c = slerp ? d : 0.5;
}

}  // namespace

void mixSlerpBatch(Quat* a, const Quat* b, double t, std::size_t n, SlerpBatch& w)
{
    if (!(t > 0 && t < 1)) {  // the ends and odd factors: mixSlerp's own branches
        for (std::size_t i = 0; i < n; ++i) a[i] = mixSlerp(a[i], b[i], t);
        return;
    }
    sized(w, n);
    double *c = w.c.data(), *s = w.s.data(), *u = w.u.data();
    unsigned char* kind = w.kind.data();
    for (std::size_t i = 0; i < n; ++i) classify(dot(a[i], b[i]), a[i] == b[i], c[i], kind[i]);
    detail::slerpWeightsBatch(c, t, s, u, n);
    for (std::size_t i = 0; i < n; ++i) {
        if (kind[i] == 0) {
            a[i] = mixSlerp(a[i], b[i], t);
            continue;
        }
        const Quat q1 = kind[i] == 2 ? -b[i] : b[i];
        const Quat& p = a[i];
        a[i] = {p.x * s[i] + q1.x * u[i], p.y * s[i] + q1.y * u[i], p.z * s[i] + q1.z * u[i], p.w * s[i] + q1.w * u[i]};
    }
}

void mixSlerpFromIdentityBatch(Quat* q, double t, std::size_t n, SlerpBatch& w)
{
    if (!(t > 0 && t < 1)) {
        for (std::size_t i = 0; i < n; ++i) q[i] = mixSlerpFromIdentity(q[i], t);
        return;
    }
    sized(w, n);
    double *c = w.c.data(), *s = w.s.data(), *u = w.u.data();
    unsigned char* kind = w.kind.data();
    for (std::size_t i = 0; i < n; ++i) classify(q[i].w, q[i] == Quat{}, c[i], kind[i]);  // dot(I, q) = q.w
    detail::slerpWeightsBatch(c, t, s, u, n);
    for (std::size_t i = 0; i < n; ++i) {
        if (kind[i] == 0) {
            q[i] = mixSlerpFromIdentity(q[i], t);
            continue;
        }
        const Quat p = kind[i] == 2 ? -q[i] : q[i];
        q[i] = {p.x * u[i], p.y * u[i], p.z * u[i], s[i] + p.w * u[i]};
    }
}

}  // namespace kinema
