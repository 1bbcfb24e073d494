#include "graph/mix_batch.h"

// The AVX and AVX-512 loops are GCC's on x86-64: they hand 32- and 64-byte vectors
// between graph/mix_slerp.h's always-inlined kernels, which GCC inlines into the AVX
// functions (its warning that such vectors pass differently without AVX is silenced
// before the includes, where the kernels are written). Clang (the fuzzing build) refuses
// those calls, so it takes the SSE2 and one-at-a-time loops. The widest the CPU has is
// chosen at run time. None of them may fuse a multiply and an add (see CMakeLists.txt).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define KINEMA_MIX_AVX 1
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#include <array>
#include <cstdint>
#include <cstring>

#include "graph/mix_slerp.h"

namespace kinema {

static_assert(sizeof(Quat) == 4 * sizeof(double), "a Quat is x, y, z, w, as the value side holds them");

namespace detail {

namespace {

// The value side's quaternion i (mix_batch.h).
Quat quatAt(const double* b, std::size_t i) { return {b[4 * i], b[4 * i + 1], b[4 * i + 2], b[4 * i + 3]}; }
// Quaternion i of a slerp's start, 32 bytes each: Quats, or numbers as the value side's.
Quat quatFrom(const void* a, std::size_t i)
{
    Quat q;
    std::memcpy(static_cast<void*>(&q), static_cast<const char*>(a) + sizeof(Quat) * i, sizeof q);
    return q;
}

// The slerp branch's test, as mixSlerp makes it after a == b: the dot on the shortest
// path below 0.9995. Where it fails, c gets a harmless 0.5 and kind 0.
void classifyOne(double dot, bool equal, double& c, unsigned char& kind)
{
    const double d = dot < 0 ? -dot : dot;
    const bool slerp = !equal && d < 0.9995;
    kind = slerp ? (dot < 0 ? 2 : 1) : 0;
    c = slerp ? d : 0.5;
}

// mixSlerpBatch's last pass for one quaternion: p s + q1 u on the slerp branch (q1 = b_i,
// negated for kind 2), mixSlerp itself on the others.
void combineOne(const void* a, const double* b, Quat* out, double t, const double* s, const double* u,
                const unsigned char* kind, std::size_t i)
{
    const Quat q = quatAt(b, i), p = quatFrom(a, i);
    if (kind[i] == 0) {
        out[i] = mixSlerp(p, q, t);
        return;
    }
    const Quat q1 = kind[i] == 2 ? -q : q;
    out[i] = {p.x * s[i] + q1.x * u[i], p.y * s[i] + q1.y * u[i], p.z * s[i] + q1.z * u[i], p.w * s[i] + q1.w * u[i]};
}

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

// mixLanesBatch's numbers, a register of V at a time (V = double: one). Each lane takes
// graph/mix.h's steps for a number: the normal parts' sum (lerp = a s + b t, s = 1 - t),
// the fill towards the rest, then the additive parts' sum added.
template <class V>
[[gnu::always_inline]] inline V loadLanes(const double* p)
{
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

template <class V>
[[gnu::always_inline]] inline V lerpLanes(V a, V b, double t)
{
    const double s = 1 - t;
    return a * s + b * t;
}
// The same with s = 1 - t taken before the loop.
template <class V>
[[gnu::always_inline]] inline V lerpLanes(V a, V b, double s, double t)
{
    return a * s + b * t;
}

// The parts as the loop reads them: a fixed number by value whose first part alone
// starts each sum (the common frame: its loops unrolled, its parts in registers), or the
// frame's own lists, any part starting a sum.
template <std::size_t N>
struct FixedParts {
    static_assert(N <= 4, "mixLanesRun keeps at most four normal factors");
    static constexpr bool fixed = true;
    std::array<LanePart, N> parts;
    const LanePart& operator[](std::size_t k) const { return parts[k]; }
    std::size_t size() const { return N; }
};
struct PartList {
    static constexpr bool fixed = false;
    const LanePart* parts;
    std::size_t count;
    const LanePart& operator[](std::size_t k) const { return parts[k]; }
    std::size_t size() const { return count; }
};

template <class V, class Normals, class Additives>
[[gnu::always_inline]] inline std::size_t mixLanesRun(const Normals& normal, const Additives& additive, const LaneFrame& f,
                                                      const double* rest, double* __restrict out, std::size_t i,
                                                      std::size_t n)
{
    constexpr std::size_t lanes = sizeof(V) / sizeof(double);
    const bool anyNormal = f.anyNormal, fill = f.fill, anyAdditive = f.anyAdditive;
    const double restShare = f.restShare, restKeep = 1 - restShare;
    std::array<double, 4> keep{};  // fixed parts: each normal one's 1 - factor
    if constexpr (Normals::fixed)
        for (std::size_t k = 0; k < normal.size(); ++k) keep[k] = 1 - normal[k].factor;
    const bool restRead = fill || !anyNormal;  // else the rest is not used: not read either
    for (; i + lanes <= n; i += lanes) {
        const V v = restRead ? loadLanes<V>(rest + i) : V{};
        V r = v;
        if (anyNormal) {
            for (std::size_t k = 0; k < normal.size(); ++k) {
                const LanePart& p = normal[k];
                const V x = loadLanes<V>(p.x + i);
                if constexpr (Normals::fixed) r = k == 0 ? x : lerpLanes(r, x, keep[k], p.factor);
                else r = p.first ? x : lerpLanes(r, x, p.factor);
            }
        }
        if (fill) r = lerpLanes(r, v, restKeep, restShare);
        if (anyAdditive) {
            V add = V{};
            for (std::size_t k = 0; k < additive.size(); ++k) {
                const LanePart& a = additive[k];
                const V d = loadLanes<V>(a.x + i) - loadLanes<V>(a.ref + i);
                const bool first = Additives::fixed ? k == 0 : a.first;
                add = (first ? V{} : add) + d * a.factor;
            }
            r = r + add;
        }
        std::memcpy(out + i, &r, sizeof r);
    }
    return i;
}

template <class Normals, class Additives>
void mixLanesSse2(const Normals normal, const Additives additive, const LaneFrame& f, const double* rest,
                  double* __restrict out, std::size_t n)
{
    const std::size_t i = mixLanesRun<MixDouble2>(normal, additive, f, rest, out, 0, n);
    mixLanesRun<double>(normal, additive, f, rest, out, i, n);
}

#if KINEMA_MIX_AVX
typedef double MixDouble4 __attribute__((vector_size(32)));

// Four numbers a register (no fused multiply-add: each lane rounds as SSE2's).
template <class Normals, class Additives>
[[gnu::target("avx")]] void mixLanesAvx(const Normals normal, const Additives additive, const LaneFrame& f,
                                        const double* rest, double* __restrict out, std::size_t n)
{
    std::size_t i = mixLanesRun<MixDouble4>(normal, additive, f, rest, out, 0, n);
    i = mixLanesRun<MixDouble2>(normal, additive, f, rest, out, i, n);
    mixLanesRun<double>(normal, additive, f, rest, out, i, n);
}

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

typedef double MixDouble8 __attribute__((vector_size(64)));

// vsqrtpd on all eight lanes, rounded as the other widths round (the current direction).
[[gnu::target("avx512f"), gnu::always_inline]] inline MixDouble8 sqrt8(MixDouble8 v)
{
    return __builtin_ia32_sqrtpd512_mask(v, v, static_cast<unsigned char>(0xff), 4);
}

// Eight lanes per register. The loop is bound by the length of each lane's chain, not by
// the arithmetic units: the processor holds about one chain's worth of waiting
// operations, so twice the lanes per operation took about half the time (perf: from 15%
// of the blend's frame to 8%; docs/PERFORMANCE.md, "Blend mixing, fifth pass").
[[gnu::target("avx512f")]] void slerpWeightsBatchAvx512(const double* c, double t, double* s, double* u, std::size_t n)
{
    const MixDouble8 tv = MixDouble8{} + t;
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        MixDouble8 cv;
        std::memcpy(&cv, c + i, sizeof cv);
        const MixDouble8 sh = sqrt8(halfAngleSineSquared(cv)), ch = sqrt8(halfAngleCosineSquared(cv));
        const WeightsOf<MixDouble8> k = slerpWeightsOfHalves(sh, ch, tv);
        std::memcpy(s + i, &k.s, sizeof k.s);
        std::memcpy(u + i, &k.t, sizeof k.t);
    }
    if (i < n) slerpWeightsBatchAvx(c + i, t, s + i, u + i, n - i);
}

// mixLanesBatch eight numbers a register.
template <class Normals, class Additives>
[[gnu::target("avx512f")]] void mixLanesAvx512(const Normals normal, const Additives additive, const LaneFrame& f,
                                               const double* rest, double* __restrict out, std::size_t n)
{
    std::size_t i = mixLanesRun<MixDouble8>(normal, additive, f, rest, out, 0, n);
    i = mixLanesRun<MixDouble4>(normal, additive, f, rest, out, i, n);
    i = mixLanesRun<MixDouble2>(normal, additive, f, rest, out, i, n);
    mixLanesRun<double>(normal, additive, f, rest, out, i, n);
}

// Four quaternions (x, y, z, w each) as four registers of one component each: a 4 x 4
// transpose, its own inverse.
typedef long long MixLong4 __attribute__((vector_size(32)));

struct QuatLanes4 {
    MixDouble4 x, y, z, w;
};

[[gnu::target("avx"), gnu::always_inline]] inline QuatLanes4 transpose4(MixDouble4 r0, MixDouble4 r1, MixDouble4 r2,
                                                                         MixDouble4 r3)
{
    const MixDouble4 t0 = __builtin_shuffle(r0, r1, MixLong4{0, 4, 2, 6});  // x0 x1 z0 z1
    const MixDouble4 t1 = __builtin_shuffle(r0, r1, MixLong4{1, 5, 3, 7});  // y0 y1 w0 w1
    const MixDouble4 t2 = __builtin_shuffle(r2, r3, MixLong4{0, 4, 2, 6});
    const MixDouble4 t3 = __builtin_shuffle(r2, r3, MixLong4{1, 5, 3, 7});
    return {__builtin_shuffle(t0, t2, MixLong4{0, 1, 4, 5}), __builtin_shuffle(t1, t3, MixLong4{0, 1, 4, 5}),
            __builtin_shuffle(t0, t2, MixLong4{2, 3, 6, 7}), __builtin_shuffle(t1, t3, MixLong4{2, 3, 6, 7})};
}

// The four lanes' kinds (0, or 1 on the slerp branch, 2 with b negated) as four bytes, from
// the lanes' sign masks: one byte of 1 per set bit of the slerp mask, plus one per lane
// also negative.
constexpr std::uint32_t spreadBits(unsigned m)
{
    return (m & 1u) | (m & 2u) << 7 | (m & 4u) << 14 | (m & 8u) << 21;
}
[[gnu::target("avx"), gnu::always_inline]] inline void storeKinds4(unsigned char* kind, MixLong4 slerp, MixLong4 negative)
{
    const auto m = static_cast<unsigned>(__builtin_ia32_movmskpd256(reinterpret_cast<MixDouble4>(slerp)));
    const auto g = static_cast<unsigned>(__builtin_ia32_movmskpd256(reinterpret_cast<MixDouble4>(negative)));
    const std::uint32_t k4 = spreadBits(m) + spreadBits(m & g);
    std::memcpy(kind, &k4, sizeof k4);
}

// Whether one of the four kinds at `kind` is 0 (a lane the scalar form takes).
inline bool anyKindZero4(const unsigned char* kind)
{
    std::uint32_t k4;
    std::memcpy(&k4, kind, sizeof k4);
    return ((k4 - 0x01010101u) & ~k4 & 0x80808080u) != 0;
}

// q with each lane negated where its kind is 2: -x as the scalar form takes it, the sign
// bit flipped (the bits classify4 stored).
[[gnu::target("avx"), gnu::always_inline]] inline QuatLanes4 flipped4(const QuatLanes4& q, const std::uint64_t* flip)
{
    MixLong4 f;
    std::memcpy(&f, flip, sizeof f);
    return {reinterpret_cast<MixDouble4>(reinterpret_cast<MixLong4>(q.x) ^ f),
            reinterpret_cast<MixDouble4>(reinterpret_cast<MixLong4>(q.y) ^ f),
            reinterpret_cast<MixDouble4>(reinterpret_cast<MixLong4>(q.z) ^ f),
            reinterpret_cast<MixDouble4>(reinterpret_cast<MixLong4>(q.w) ^ f)};
}

// classifyOne for four lanes at once, from their dots and whether their ends are equal;
// the sign also as the bit to flip in b.
[[gnu::target("avx"), gnu::always_inline]] inline void classify4(MixDouble4 dot, MixLong4 equal, double* c,
                                                                  unsigned char* kind, std::uint64_t* flip)
{
    const MixDouble4 zero{}, half = MixDouble4{} + 0.5, threshold = MixDouble4{} + 0.9995;
    const MixLong4 signBit = MixLong4{} + static_cast<long long>(std::uint64_t{1} << 63);
    const MixLong4 negative = dot < zero;
    const MixDouble4 d = negative ? -dot : dot;
    const MixLong4 slerp = ~equal & (d < threshold);
    const MixDouble4 cv = slerp ? d : half;
    const MixLong4 bits = negative & signBit;
    std::memcpy(c, &cv, sizeof cv);
    std::memcpy(flip, &bits, sizeof bits);
    storeKinds4(kind, slerp, negative);
}

// Four quaternions of 32 bytes each from q (Quats, or the value side's doubles).
[[gnu::target("avx"), gnu::always_inline]] inline QuatLanes4 load4(const void* q)
{
    const char* p = static_cast<const char*>(q);
    MixDouble4 r0, r1, r2, r3;  // a row each: one 32-byte load (one memcpy of all four is
    std::memcpy(&r0, p, sizeof r0);  // done in 16-byte halves, which the loads then stall on)
    std::memcpy(&r1, p + 32, sizeof r1);
    std::memcpy(&r2, p + 64, sizeof r2);
    std::memcpy(&r3, p + 96, sizeof r3);
    return transpose4(r0, r1, r2, r3);
}

[[gnu::target("avx"), gnu::always_inline]] inline void store4(Quat* q, const QuatLanes4& v)
{
    const QuatLanes4 r = transpose4(v.x, v.y, v.z, v.w);
    std::memcpy(static_cast<void*>(q), &r.x, sizeof r.x);
    std::memcpy(static_cast<void*>(q + 1), &r.y, sizeof r.y);
    std::memcpy(static_cast<void*>(q + 2), &r.z, sizeof r.z);
    std::memcpy(static_cast<void*>(q + 3), &r.w, sizeof r.w);
}

// multiply(a, b) lane by lane, in its order of operations.
[[gnu::target("avx"), gnu::always_inline]] inline QuatLanes4 multiply4(const QuatLanes4& a, const QuatLanes4& b)
{
    return {a.x * b.w + a.w * b.x + a.y * b.z - a.z * b.y, a.y * b.w + a.w * b.y + a.z * b.x - a.x * b.z,
            a.z * b.w + a.w * b.z + a.x * b.y - a.y * b.x, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

[[gnu::target("avx")]] void premultiplyAvx(const Quat* a, const double* b, Quat* out, std::size_t n)
{
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) store4(out + i, multiply4(load4(a + i), load4(b + 4 * i)));
    for (; i < n; ++i) out[i] = multiply(a[i], quatAt(b, i));
}

// mixSlerpToEnd(p, b) lane by lane: each lane's branch (p == b, the shortest path, the
// lerp branch's normalisation) taken by selecting between the branches' results; the
// normalisation is computed only when some lane takes it.
[[gnu::target("avx"), gnu::always_inline]] inline QuatLanes4 toEnd4(const QuatLanes4& p, const QuatLanes4& b)
{
    const MixDouble4 zero{}, one = MixDouble4{} + 1.0, threshold = MixDouble4{} + 0.9995;
    const MixLong4 equal = (p.x == b.x) & (p.y == b.y) & (p.z == b.z) & (p.w == b.w);
    const MixDouble4 c = p.x * b.x + p.y * b.y + p.z * b.z + p.w * b.w;
    const MixLong4 negative = c < zero;
    const QuatLanes4 q{negative ? -b.x : b.x, negative ? -b.y : b.y, negative ? -b.z : b.z, negative ? -b.w : b.w};
    const MixLong4 slerp = (negative ? -c : c) < threshold;
    const MixLong4 lerp = ~(equal | slerp);
    if (__builtin_ia32_movmskpd256(reinterpret_cast<MixDouble4>(lerp)) == 0) {
        return {equal ? p.x : q.x, equal ? p.y : q.y, equal ? p.z : q.z, equal ? p.w : q.w};
    }
    const MixDouble4 f = one / __builtin_ia32_sqrtpd256(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    return {equal ? p.x : slerp ? q.x : q.x * f, equal ? p.y : slerp ? q.y : q.y * f,
            equal ? p.z : slerp ? q.z : q.z * f, equal ? p.w : slerp ? q.w : q.w * f};
}

// mixSlerpToEnd(a, a * add), four at a time.
[[gnu::target("avx")]] void applyAdditiveAvx(Quat* a, const Quat* add, std::size_t n)
{
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        const QuatLanes4 p = load4(a + i);
        store4(a + i, toEnd4(p, multiply4(p, load4(add + i))));
    }
    for (; i < n; ++i) a[i] = mixSlerpToEnd(a[i], multiply(a[i], add[i]));
}

// applyLayerBatch's first pass: the deltas d = ref * b_i, kept, and the branch test of
// slerp(I, d, w) on each (dot(I, d) = d.w), four at a time, as classifyOne takes it.
[[gnu::target("avx")]] void layerClassifyAvx(const Quat* ref, const double* b, Quat* d, std::size_t n, double* c,
                                             unsigned char* kind, std::uint64_t* flip)
{
    const MixDouble4 zero{}, one = MixDouble4{} + 1.0;
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        const QuatLanes4 q = multiply4(load4(ref + i), load4(b + 4 * i));
        store4(d + i, q);
        const MixLong4 identity = (q.x == zero) & (q.y == zero) & (q.z == zero) & (q.w == one);
        classify4(q.w, identity, c + i, kind + i, flip + i);
    }
    for (; i < n; ++i) {
        d[i] = multiply(ref[i], quatAt(b, i));
        classifyOne(d[i].w, d[i] == Quat{}, c[i], kind[i]);
    }
}

// mixSlerpFromIdentity(d, t)'s last step for one delta: (q1 u, s + q1.w u) on the slerp
// branch (q1 = d, negated for kind 2), the function itself on the others.
Quat fromIdentityOne(const Quat& d, double t, double s, double u, unsigned char kind)
{
    if (kind == 0) return mixSlerpFromIdentity(d, t);
    const Quat p = kind == 2 ? -d : d;
    return {p.x * u, p.y * u, p.z * u, s + p.w * u};
}

// applyLayerBatch's last pass: each layer rotation from its delta and weights, applied
// to a, four at a time where all four are on the slerp branch.
[[gnu::target("avx")]] void layerApplyAvx(const Quat* a, const Quat* d, double t, std::size_t n, const double* s,
                                          const double* u, const unsigned char* kind, const std::uint64_t* flip,
                                          const QuatTargets& to)
{
    const auto one = [&](std::size_t l) {
        return mixSlerpToEnd(a[l], multiply(a[l], fromIdentityOne(d[l], t, s[l], u[l], kind[l])));
    };
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        if (anyKindZero4(kind + i)) {
            for (std::size_t l = i; l < i + 4; ++l) to.put(l, one(l));
            continue;
        }
        const QuatLanes4 q = flipped4(load4(d + i), flip + i);
        const MixDouble4 sv = loadLanes<MixDouble4>(s + i), uv = loadLanes<MixDouble4>(u + i);
        const QuatLanes4 add{q.x * uv, q.y * uv, q.z * uv, sv + q.w * uv};
        const QuatLanes4 p = load4(a + i);
        const QuatLanes4 r = toEnd4(p, multiply4(p, add));
        const QuatLanes4 rows = transpose4(r.x, r.y, r.z, r.w);
        to.put4(i, rows.x, rows.y, rows.z, rows.w);
    }
    for (; i < n; ++i) to.put(i, one(i));
}

// mixSlerpBatch's first pass four at a time: the dot, the branch and the sign (classify
// above, lane by lane), the sign also as the bit to flip in b.
[[gnu::target("avx")]] void classifyAvx(const void* a, const double* b, std::size_t n, double* c, unsigned char* kind,
                                        std::uint64_t* flip)
{
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        const QuatLanes4 p = load4(static_cast<const char*>(a) + sizeof(Quat) * i), q = load4(b + 4 * i);
        const MixLong4 equal = (p.x == q.x) & (p.y == q.y) & (p.z == q.z) & (p.w == q.w);
        classify4(p.x * q.x + p.y * q.y + p.z * q.z + p.w * q.w, equal, c + i, kind + i, flip + i);
    }
    for (; i < n; ++i) {
        const Quat p = quatFrom(a, i), q = quatAt(b, i);
        classifyOne(dot(p, q), p == q, c[i], kind[i]);
    }
}

// Its last pass, p s + q1 u, four at a time where all four are on the slerp branch; a group
// of four with another branch in it (equal ends, the lerp branch, NaN) goes lane by lane.
[[gnu::target("avx")]] void combineAvx(const void* a, const double* b, Quat* out, double t, std::size_t n, const double* s,
                                       const double* u, const unsigned char* kind, const std::uint64_t* flip)
{
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        if (anyKindZero4(kind + i)) {
            for (std::size_t l = 0; l < 4; ++l) combineOne(a, b, out, t, s, u, kind, i + l);
            continue;
        }
        const QuatLanes4 p = load4(static_cast<const char*>(a) + sizeof(Quat) * i), q1 = flipped4(load4(b + 4 * i), flip + i);
        const MixDouble4 sv = loadLanes<MixDouble4>(s + i), uv = loadLanes<MixDouble4>(u + i);
        store4(out + i, {p.x * sv + q1.x * uv, p.y * sv + q1.y * uv, p.z * sv + q1.z * uv, p.w * sv + q1.w * uv});
    }
    for (; i < n; ++i) combineOne(a, b, out, t, s, u, kind, i);
}
#endif

using WeightsFn = void (*)(const double*, double, double*, double*, std::size_t);

struct Weights {
    WeightsFn fn;
    std::size_t lanes;
};

Weights chosenWeights()
{
    static const Weights chosen = []() -> Weights {
#if KINEMA_MIX_AVX
        __builtin_cpu_init();
        if (__builtin_cpu_supports("avx512f")) return {slerpWeightsBatchAvx512, 8};
        if (__builtin_cpu_supports("avx")) return {slerpWeightsBatchAvx, 4};
#endif
        return {slerpWeightsBatchSse2, 2};
    }();
    return chosen;
}

}  // namespace

void slerpWeightsBatch(const double* c, double t, double* s, double* u, std::size_t n) { chosenWeights().fn(c, t, s, u, n); }

std::size_t slerpWeightsBatchLanes() { return chosenWeights().lanes; }

bool slerpWeightsBatchOn(std::size_t lanes, const double* c, double t, double* s, double* u, std::size_t n)
{
    if (lanes > chosenWeights().lanes) return false;
    if (lanes == 2) {
        slerpWeightsBatchSse2(c, t, s, u, n);
        return true;
    }
#if KINEMA_MIX_AVX
    if (lanes == 4) {
        slerpWeightsBatchAvx(c, t, s, u, n);
        return true;
    }
    if (lanes == 8) {
        slerpWeightsBatchAvx512(c, t, s, u, n);
        return true;
    }
#endif
    return false;
}

}  // namespace detail

namespace {

void sized(SlerpBatch& b, std::size_t n)
{
    if (b.c.size() >= n) return;
    b.c.resize(n);
    b.s.resize(n);
    b.u.resize(n);
    b.kind.resize(n);
    b.flip.resize(n);
}

}  // namespace

#if KINEMA_MIX_AVX
namespace {
bool hasAvx()
{
    static const bool avx = detail::slerpWeightsBatchLanes() >= 4;
    return avx;
}
}  // namespace
#endif

namespace {

// out[i] = mixSlerp(a_i, b_i, t), a being 32 bytes a quaternion (Quats or numbers; out
// itself when in place: each group is read before it is written).
void mixSlerpInto(const void* a, const double* b, Quat* out, double t, std::size_t n, SlerpBatch& w)
{
    if (!(t > 0 && t < 1)) {  // the ends and odd factors: mixSlerp's own branches
        for (std::size_t i = 0; i < n; ++i) out[i] = mixSlerp(detail::quatFrom(a, i), detail::quatAt(b, i), t);
        return;
    }
    sized(w, n);
    double *c = w.c.data(), *s = w.s.data(), *u = w.u.data();
    unsigned char* kind = w.kind.data();
#if KINEMA_MIX_AVX
    if (hasAvx()) {
        detail::classifyAvx(a, b, n, c, kind, w.flip.data());
        detail::slerpWeightsBatch(c, t, s, u, n);
        return detail::combineAvx(a, b, out, t, n, s, u, kind, w.flip.data());
    }
#endif
    for (std::size_t i = 0; i < n; ++i) {
        const Quat p = detail::quatFrom(a, i), q = detail::quatAt(b, i);
        detail::classifyOne(dot(p, q), p == q, c[i], kind[i]);
    }
    detail::slerpWeightsBatch(c, t, s, u, n);
    for (std::size_t i = 0; i < n; ++i) detail::combineOne(a, b, out, t, s, u, kind, i);
}

}  // namespace

void mixSlerpBatch(Quat* a, const double* b, double t, std::size_t n, SlerpBatch& w) { mixSlerpInto(a, b, a, t, n, w); }

void mixSlerpBatch(const double* a, const double* b, Quat* out, double t, std::size_t n, SlerpBatch& w)
{
    mixSlerpInto(a, b, out, t, n, w);
}

void premultiplyBatch(const Quat* a, const double* b, Quat* out, std::size_t n)
{
#if KINEMA_MIX_AVX
    if (hasAvx()) return detail::premultiplyAvx(a, b, out, n);
#endif
    for (std::size_t i = 0; i < n; ++i) out[i] = multiply(a[i], detail::quatAt(b, i));
}

void applyLayerBatch(const Quat* a, const Quat* ref, const double* b, double w, std::size_t n, Quat* delta,
                     SlerpBatch& s, const QuatTargets& to)
{
#if KINEMA_MIX_AVX
    if (hasAvx() && w > 0 && w < 1) {
        sized(s, n);
        detail::layerClassifyAvx(ref, b, delta, n, s.c.data(), s.kind.data(), s.flip.data());
        detail::slerpWeightsBatch(s.c.data(), w, s.s.data(), s.u.data(), n);
        return detail::layerApplyAvx(a, delta, w, n, s.s.data(), s.u.data(), s.kind.data(), s.flip.data(), to);
    }
#endif
    premultiplyBatch(ref, b, delta, n);
    mixSlerpFromIdentityBatch(delta, w, n, s);
    for (std::size_t i = 0; i < n; ++i) to.put(i, mixSlerpToEnd(a[i], multiply(a[i], delta[i])));
}

void applyAdditiveBatch(Quat* a, const Quat* add, std::size_t n)
{
#if KINEMA_MIX_AVX
    if (hasAvx()) return detail::applyAdditiveAvx(a, add, n);
#endif
    for (std::size_t i = 0; i < n; ++i) a[i] = mixSlerpToEnd(a[i], multiply(a[i], add[i]));
}

namespace {

template <class Normals, class Additives>
void mixLanesOn(const Normals& normal, const Additives& additive, const LaneFrame& f, const double* rest, double* out,
                std::size_t n)
{
#if KINEMA_MIX_AVX
    if (detail::slerpWeightsBatchLanes() >= 8) return detail::mixLanesAvx512(normal, additive, f, rest, out, n);
    if (hasAvx()) return detail::mixLanesAvx(normal, additive, f, rest, out, n);
#endif
    detail::mixLanesSse2(normal, additive, f, rest, out, n);
}

// The common graphs' part counts, fixed at compile time: N normal and A additive parts.
template <std::size_t N, std::size_t A>
bool mixLanesFixed(const LaneFrame& f, const double* rest, double* out, std::size_t n)
{
    if (f.normals != N || f.additives != A) return false;
    const auto firstStarts = [](const LanePart* parts, std::size_t count) {
        for (std::size_t k = 0; k < count; ++k)
            if (parts[k].first != (k == 0)) return false;
        return true;
    };
    if (!firstStarts(f.normal, N) || !firstStarts(f.additive, A)) return false;
    detail::FixedParts<N> normal;
    detail::FixedParts<A> additive;
    for (std::size_t k = 0; k < N; ++k) normal.parts[k] = f.normal[k];
    for (std::size_t k = 0; k < A; ++k) additive.parts[k] = f.additive[k];
    mixLanesOn(normal, additive, f, rest, out, n);
    return true;
}

}  // namespace

void mixLanesBatch(const LaneFrame& f, const double* rest, double* out, std::size_t n)
{
    if (mixLanesFixed<1, 0>(f, rest, out, n) || mixLanesFixed<2, 0>(f, rest, out, n) ||
        mixLanesFixed<1, 1>(f, rest, out, n) || mixLanesFixed<2, 1>(f, rest, out, n))
        return;
    mixLanesOn(detail::PartList{f.normal, f.normals}, detail::PartList{f.additive, f.additives}, f, rest, out, n);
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
    for (std::size_t i = 0; i < n; ++i) detail::classifyOne(q[i].w, q[i] == Quat{}, c[i], kind[i]);  // dot(I, q) = q.w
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
