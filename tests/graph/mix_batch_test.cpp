// The batched slerps (graph/mix_batch.h) against the one-at-a-time mixSlerp and
// mixSlerpFromIdentity they stand for: equal to the bit, on every branch (a == b, the
// lerp branch past dot 0.9995, negative dots, NaN, t at and outside its ends), and at
// every batch length (the AVX loop's tail of one to three). mixSlerp itself is checked
// against libm and three.js (mix_slerp_test, conformance slerp_test); one case here also
// holds the batch to libm's slerpFlat directly.
#include "graph/mix_batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "graph/mix_slerp.h"
#include "model/rotation.h"

namespace kinema {
namespace {

bool sameBits(const Quat& a, const Quat& b) { return std::memcmp(&a, &b, sizeof(Quat)) == 0; }
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

Quat randomUnit(std::mt19937_64& rng)
{
    std::normal_distribution<double> g;
    return normalize(Quat{g(rng), g(rng), g(rng), g(rng)});
}

// Pairs on every branch of mixSlerp: generic, equal, within the lerp threshold, opposite
// hemispheres, a NaN, a zero quaternion and the identity.
struct Pairs {
    std::vector<Quat> a, b;
};
Pairs pairs(std::size_t n, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    Pairs p;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i) {
        const Quat a = randomUnit(rng);
        Quat b = randomUnit(rng);
        switch (i % 8) {
        case 1: b = a; break;
        case 2: b = normalize(a + Quat{1e-3, -2e-3, 1e-3, 0}); break;  // dot above 0.9995
        case 3: b = -b; break;
        case 4: b = -normalize(a + Quat{0.2, 0.1, -0.3, 0.05}); break;  // near -a
        case 5: b.y = nan; break;
        case 6: b = Quat{}; break;
        case 7: b = Quat{0, 0, 0, 0}; break;
        default: break;
        }
        p.a.push_back(a);
        p.b.push_back(b);
    }
    return p;
}

const double kTimes[] = {0.3, 0.5, 1e-9, 1 - 1e-12, 0, 1, -0.25, 1.5, std::numeric_limits<double>::quiet_NaN()};

TEST(MixBatch, WeightsEqualTheScalarWeightsOnEveryWidthAndTail)
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> dot(0, 0.9995);
    for (std::size_t n : {1u, 2u, 3u, 4u, 5u, 7u, 8u, 9u, 1000u, 1003u}) {
        std::vector<double> c(n), s(n), u(n), s2(n), u2(n);
        for (double& x : c) x = dot(rng);
        c[0] = 0;  // half a turn apart
        for (double t : {0.3, 1e-9, 1 - 1e-12, 0.5}) {
            detail::slerpWeightsBatch(c.data(), t, s.data(), u.data(), n);
            detail::slerpWeightsBatchSse2(c.data(), t, s2.data(), u2.data(), n);
            for (std::size_t i = 0; i < n; ++i) {
                const detail::SlerpWeights k = detail::slerpWeights(c[i], t);
                ASSERT_TRUE(sameBits(s[i], k.s) && sameBits(u[i], k.t)) << "n " << n << " i " << i << " t " << t;
                ASSERT_TRUE(sameBits(s2[i], k.s) && sameBits(u2[i], k.t)) << "sse2 n " << n << " i " << i;
            }
        }
    }
    RecordProperty("avx", detail::slerpWeightsBatchUsesAvx() ? "yes" : "no");
}

TEST(MixBatch, MixSlerpBatchIsMixSlerpToTheBit)
{
    SlerpBatch scratch;
    for (std::size_t n : {1u, 3u, 4u, 6u, 17u, 800u}) {
        const Pairs p = pairs(n, 100 + n);
        for (double t : kTimes) {
            std::vector<Quat> a = p.a;
            mixSlerpBatch(a.data(), p.b.data(), t, n, scratch);
            for (std::size_t i = 0; i < n; ++i)
                ASSERT_TRUE(sameBits(a[i], mixSlerp(p.a[i], p.b[i], t))) << "n " << n << " i " << i << " t " << t;
        }
    }
}

TEST(MixBatch, FromIdentityBatchIsMixSlerpFromIdentityToTheBit)
{
    SlerpBatch scratch;
    for (std::size_t n : {1u, 2u, 5u, 8u, 801u}) {
        const Pairs p = pairs(n, 200 + n);
        for (double t : kTimes) {
            std::vector<Quat> q = p.b;
            mixSlerpFromIdentityBatch(q.data(), t, n, scratch);
            for (std::size_t i = 0; i < n; ++i)
                ASSERT_TRUE(sameBits(q[i], mixSlerpFromIdentity(p.b[i], t))) << "n " << n << " i " << i << " t " << t;
        }
    }
}

TEST(MixBatch, MixSlerpBatchHoldsLibmsSlerpFlat)
{
    // Independent of mixSlerp: three.js's slerpFlat with libm's acos and sines
    // (model/rotation.h), on unit pairs of every dot, within mix_slerp_test's 2e-15.
    std::mt19937_64 rng(7);
    const std::size_t n = 2000;
    std::vector<Quat> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
        a[i] = randomUnit(rng);
        b[i] = randomUnit(rng);
    }
    SlerpBatch scratch;
    for (double t : {0.1, 0.5, 0.77}) {
        std::vector<Quat> r = a;
        mixSlerpBatch(r.data(), b.data(), t, n, scratch);
        for (std::size_t i = 0; i < n; ++i) {
            const Quat e = slerpFlat(a[i], b[i], t);
            ASSERT_NEAR(r[i].x, e.x, 2e-15) << i;
            ASSERT_NEAR(r[i].y, e.y, 2e-15) << i;
            ASSERT_NEAR(r[i].z, e.z, 2e-15) << i;
            ASSERT_NEAR(r[i].w, e.w, 2e-15) << i;
        }
    }
}

}  // namespace
}  // namespace kinema
