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
#include <string>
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
// `spacing` 8 puts a special case in every group of four; a larger one leaves whole
// groups on the slerp branch (the four-wide passes' fast path), both dot signs.
Pairs pairs(std::size_t n, std::uint64_t seed, std::size_t spacing = 8)
{
    std::mt19937_64 rng(seed);
    Pairs p;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i) {
        const Quat a = randomUnit(rng);
        Quat b = randomUnit(rng);
        if (spacing > 8 && i % spacing >= 8) {
            p.a.push_back(a);
            p.b.push_back(dot(a, b) < 0 && i % 3 == 0 ? b : -b);
            continue;
        }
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
    int widths = 0;
    for (std::size_t lanes : {2u, 4u, 8u}) {
        std::vector<double> probe(1, 0.5), ps(1), pu(1);
        if (!detail::slerpWeightsBatchOn(lanes, probe.data(), 0.5, ps.data(), pu.data(), 1)) continue;
        ++widths;
        for (std::size_t n : {1u, 2u, 3u, 4u, 5u, 7u, 8u, 9u, 15u, 1000u, 1003u}) {
            std::vector<double> c(n), s(n), u(n);
            for (double& x : c) x = dot(rng);
            c[0] = 0;  // half a turn apart
            for (double t : {0.3, 1e-9, 1 - 1e-12, 0.5}) {
                ASSERT_TRUE(detail::slerpWeightsBatchOn(lanes, c.data(), t, s.data(), u.data(), n));
                for (std::size_t i = 0; i < n; ++i) {
                    const detail::SlerpWeights k = detail::slerpWeights(c[i], t);
                    ASSERT_TRUE(sameBits(s[i], k.s) && sameBits(u[i], k.t))
                        << "lanes " << lanes << " n " << n << " i " << i << " t " << t;
                }
            }
        }
    }
    EXPECT_GE(widths, 1);  // SSE2 is always there
    EXPECT_FALSE(detail::slerpWeightsBatchOn(3, nullptr, 0.5, nullptr, nullptr, 0));
    RecordProperty("lanes", std::to_string(detail::slerpWeightsBatchLanes()));
}

TEST(MixBatch, MixSlerpBatchIsMixSlerpToTheBit)
{
    SlerpBatch scratch;
    for (std::size_t n : {1u, 3u, 4u, 6u, 17u, 800u, 1001u}) {
        const Pairs p = pairs(n, 100 + n, n == 1001 ? 29 : 8);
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

// The additive layer's quaternion steps against multiply and mixSlerpToEnd, on every
// branch: a delta of exactly the identity (a == a * add), sums that put the product in
// the lerp branch (dot past 0.9995), negative dots, NaN and zero quaternions; lengths
// with every tail of the four-wide loop.
Quat nearIdentity(std::mt19937_64& rng, double size)
{
    std::uniform_real_distribution<double> u(-size, size);
    return normalize(Quat{u(rng), u(rng), u(rng), 1});
}

TEST(MixBatch, AdditiveStepsAreTheirOneAtATimeFormsToTheBit)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t n : {1u, 3u, 4u, 5u, 8u, 13u, 600u}) {
        std::mt19937_64 rng(300 + n);
        std::vector<Quat> base(n), add(n);
        for (std::size_t i = 0; i < n; ++i) {
            base[i] = randomUnit(rng);
            switch (i % 7) {
            case 1: add[i] = Quat{}; break;                 // the product is the base itself
            case 2: add[i] = nearIdentity(rng, 1e-3); break;  // the lerp branch
            case 3: add[i] = -nearIdentity(rng, 1e-3); break;  // and its negative dot
            case 4: add[i] = randomUnit(rng); add[i].z = nan; break;
            case 5: add[i] = Quat{0, 0, 0, 0}; break;
            default: add[i] = randomUnit(rng); break;
            }
        }
        std::vector<Quat> product = add, applied = base;
        premultiplyBatch(base.data(), product.data(), n);
        applyAdditiveBatch(applied.data(), add.data(), n);
        int lerps = 0;
        for (std::size_t i = 0; i < n; ++i) {
            ASSERT_TRUE(sameBits(product[i], multiply(base[i], add[i]))) << "n " << n << " i " << i;
            const Quat b = multiply(base[i], add[i]);
            ASSERT_TRUE(sameBits(applied[i], mixSlerpToEnd(base[i], b))) << "n " << n << " i " << i;
            const double c = dot(base[i], b);
            if (!(base[i] == b) && (c < 0 ? -c : c) >= 0.9995) ++lerps;
        }
        if (n >= 8) {
            EXPECT_GT(lerps, 0) << "n " << n;  // the lerp branch was taken
        }
    }
    // Independent of mixSlerpToEnd: an add that is a turn of 0.5 rad about z applied to
    // the identity gives that turn, and a delta of a rotation from itself is the identity.
    const double h = 0.25;
    const Quat turn{0, 0, std::sin(h), std::cos(h)};
    std::vector<Quat> id(5, Quat{}), adds(5, turn);
    applyAdditiveBatch(id.data(), adds.data(), 5);
    for (const Quat& q : id) EXPECT_TRUE(sameBits(q, turn));
    std::vector<Quat> refs(6), values(6);
    std::mt19937_64 rng(9);
    for (std::size_t i = 0; i < 6; ++i) {
        values[i] = randomUnit(rng);
        refs[i] = conjugate(values[i]);
    }
    premultiplyBatch(refs.data(), values.data(), 6);
    for (const Quat& q : values) {
        EXPECT_NEAR(q.w, 1, 1e-15);
        EXPECT_NEAR(std::abs(q.x) + std::abs(q.y) + std::abs(q.z), 0, 1e-15);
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
