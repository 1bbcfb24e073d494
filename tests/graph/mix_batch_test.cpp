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

#include "graph/mix.h"
#include "graph/mix_slerp.h"
#include "model/rotation.h"

namespace kinema {
namespace {

bool sameBits(const Quat& a, const Quat& b) { return std::memcmp(&a, &b, sizeof(Quat)) == 0; }
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// Quaternions as the batches' value side takes them: x, y, z, w each.
std::vector<double> numbers(const std::vector<Quat>& q)
{
    std::vector<double> v;
    for (const Quat& x : q) v.insert(v.end(), {x.x, x.y, x.z, x.w});
    return v;
}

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
        const std::vector<double> a4 = numbers(p.a), b = numbers(p.b);
        for (double t : kTimes) {
            std::vector<Quat> a = p.a, out(n);
            mixSlerpBatch(a.data(), b.data(), t, n, scratch);
            mixSlerpBatch(a4.data(), b.data(), out.data(), t, n, scratch);  // from numbers, into another array
            for (std::size_t i = 0; i < n; ++i) {
                ASSERT_TRUE(sameBits(a[i], mixSlerp(p.a[i], p.b[i], t))) << "n " << n << " i " << i << " t " << t;
                ASSERT_TRUE(sameBits(out[i], a[i])) << "n " << n << " i " << i << " t " << t;
            }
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
        std::vector<Quat> product(n), applied = base;
        premultiplyBatch(base.data(), numbers(add).data(), product.data(), n);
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
    premultiplyBatch(refs.data(), numbers(values).data(), values.data(), 6);
    for (const Quat& q : values) {
        EXPECT_NEAR(q.w, 1, 1e-15);
        EXPECT_NEAR(std::abs(q.x) + std::abs(q.y) + std::abs(q.z), 0, 1e-15);
    }
}

// One additive layer's rotations in two passes (applyLayerBatch) against its three steps
// one at a time: deltas of exactly the identity, deltas on the lerp branch of either sign
// (the from-identity slerp's, and products on the final step's), NaN and zero values,
// every tail of the four-wide loops, and layer weights at and outside (0, 1); 1e-9 puts
// the final products on the lerp branch (the layer rotation all but the identity).
TEST(MixBatch, OneLayerIsItsThreeStepsToTheBit)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    SlerpBatch scratch;
    for (std::size_t n : {1u, 3u, 4u, 5u, 8u, 13u, 600u}) {
        std::mt19937_64 rng(400 + n);
        std::vector<Quat> base(n), ref(n), value(n);
        for (std::size_t i = 0; i < n; ++i) {
            base[i] = randomUnit(rng);
            ref[i] = conjugate(randomUnit(rng));
            switch (i % 29) {  // specials, then whole groups of four on the slerp branch
            case 1: value[i] = conjugate(ref[i]); break;  // a delta of the identity (to rounding)
            case 2: value[i] = multiply(conjugate(ref[i]), nearIdentity(rng, 1e-3)); break;
            case 3: value[i] = multiply(conjugate(ref[i]), -nearIdentity(rng, 1e-3)); break;
            case 4: value[i] = randomUnit(rng); value[i].x = nan; break;
            case 5: value[i] = Quat{0, 0, 0, 0}; break;
            case 6: ref[i] = Quat{}; value[i] = Quat{}; break;  // exactly the identity
            default: value[i] = randomUnit(rng); break;
            }
        }
        if (n >= 8) base[7] = multiply(base[7], Quat{});  // a base the layer leaves alone
        const std::vector<double> b = numbers(value);
        // Written in order into an array, and scattered (reversed) into the rotations of
        // records, as the fused pass writes a pose's nodes.
        struct Record {
            double before;
            Quat rotation;
            double after;
        };
        std::vector<std::uint32_t> reversed(n);
        for (std::size_t i = 0; i < n; ++i) reversed[i] = static_cast<std::uint32_t>(n - 1 - i);
        for (double w : {0.5, 0.3, 1e-9, 1.0, 0.0, 1.5}) {
            std::vector<Quat> out(n), delta(n);
            std::vector<Record> records(n, Record{7, Quat{}, 9});
            QuatTargets inOrder;
            inOrder.base = reinterpret_cast<unsigned char*>(out.data());
            applyLayerBatch(base.data(), ref.data(), b.data(), w, n, delta.data(), scratch, inOrder);
            QuatTargets scattered;
            scattered.base = reinterpret_cast<unsigned char*>(&records[0].rotation);
            scattered.index = reversed.data();
            scattered.stride = sizeof(Record);
            applyLayerBatch(base.data(), ref.data(), b.data(), w, n, delta.data(), scratch, scattered);
            for (std::size_t i = 0; i < n; ++i) {
                const Quat add = mixSlerpFromIdentity(multiply(ref[i], value[i]), w);
                const Quat expected = mixSlerpToEnd(base[i], multiply(base[i], add));
                ASSERT_TRUE(sameBits(out[i], expected)) << "n " << n << " i " << i << " w " << w;
                const Record& r = records[n - 1 - i];
                ASSERT_TRUE(sameBits(r.rotation, expected) && r.before == 7 && r.after == 9) << "n " << n << " i " << i << " w " << w;
            }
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
        mixSlerpBatch(r.data(), numbers(b).data(), t, n, scratch);
        for (std::size_t i = 0; i < n; ++i) {
            const Quat e = slerpFlat(a[i], b[i], t);
            ASSERT_NEAR(r[i].x, e.x, 2e-15) << i;
            ASSERT_NEAR(r[i].y, e.y, 2e-15) << i;
            ASSERT_NEAR(r[i].z, e.z, 2e-15) << i;
            ASSERT_NEAR(r[i].w, e.w, 2e-15) << i;
        }
    }
}

// mixLanesBatch against graph/mix.h's one-number-at-a-time accumulate,
// accumulateAdditive and result (what the general pass does per component), to the bit:
// part counts the batch fixes at compile time and others, a first part in the middle (the
// weights before it summing to 0), the fill (W below 1), W of 0 (the rest stands),
// additive sums of 0 and below, and every tail of the two- and four-wide loops.
struct LaneCase {
    std::vector<double> normalWeights, additiveWeights;
};

TEST(MixBatch, LanesAreTheMixersOneNumberAtATime)
{
    const std::vector<LaneCase> cases = {
        {{1}, {}},             {{0.7}, {}},           {{0.4, 0.6}, {}},      {{0.3f, 0.7f}, {}},
        {{1}, {0.5}},          {{0.25, 0.75}, {1}},   {{0.5, 0.3}, {0.4}},   {{0.2, 0.3, 0.4}, {0.1, 0.6}},
        {{}, {0.8}},           {{}, {0.5, 0.25}},     {{0.5, -0.5}, {0.3}},  {{0.5, -0.5, 0.6}, {}},
        {{0.6}, {0.5, -0.5}},  {{1.5, -0.2}, {-0.3}}, {{0.1, 0.2, 0.3, 0.4, 0.5}, {0.2, 0.2, 0.2}},
    };
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u(-3, 3);
    for (std::size_t n : {1u, 2u, 3u, 5u, 6u, 7u, 9u, 13u, 1000u}) {
        for (std::size_t ci = 0; ci < cases.size(); ++ci) {
            const LaneCase& c = cases[ci];
            std::vector<double> rest(n);
            for (double& x : rest) x = u(rng);
            std::vector<std::vector<double>> xs(c.normalWeights.size() + 2 * c.additiveWeights.size(), std::vector<double>(n));
            for (auto& x : xs)
                for (double& v : x) v = u(rng);
            // The frame as the fused pass builds it (graph/evaluate_fused.cpp).
            std::vector<LanePart> normal, additive;
            double weight = 0, additiveWeight = 0;
            for (std::size_t k = 0; k < c.normalWeights.size(); ++k) {
                const double w = c.normalWeights[k];
                LanePart p{xs[k].data(), nullptr, 0, weight == 0};
                weight = p.first ? w : weight + w;
                p.factor = w / weight;
                normal.push_back(p);
            }
            for (std::size_t k = 0; k < c.additiveWeights.size(); ++k) {
                const std::size_t at = c.normalWeights.size() + 2 * k;
                additive.push_back({xs[at].data(), xs[at + 1].data(), c.additiveWeights[k], additiveWeight == 0});
                additiveWeight += c.additiveWeights[k];
            }
            LaneFrame f;
            f.normal = normal.data();
            f.normals = normal.size();
            f.additive = additive.data();
            f.additives = additive.size();
            f.anyNormal = weight != 0;
            f.fill = weight > 0 && weight < 1;
            f.anyAdditive = additiveWeight > 0;
            f.restShare = 1 - weight;
            std::vector<double> out(n);
            mixLanesBatch(f, rest.data(), out.data(), n);
            for (std::size_t i = 0; i < n; ++i) {
                MixedScalar m;
                for (std::size_t k = 0; k < c.normalWeights.size(); ++k) accumulate(m, xs[k][i], c.normalWeights[k]);
                for (std::size_t k = 0; k < c.additiveWeights.size(); ++k) {
                    const std::size_t at = c.normalWeights.size() + 2 * k;
                    accumulateAdditive(m, xs[at][i] - xs[at + 1][i], c.additiveWeights[k]);
                }
                ASSERT_TRUE(sameBits(out[i], result(m, rest[i]))) << "case " << ci << " n " << n << " i " << i;
            }
        }
    }
    // By hand: 0.25 of 4 then 0.75 of 8 is 7; a layer of weight 0.5 adding 2 - 1 makes it 7.5.
    const double a = 4, b = 8, x = 2, ref = 1, rest = 100;
    const LanePart normal[] = {{&a, nullptr, 1, true}, {&b, nullptr, 0.75, false}};
    const LanePart layer[] = {{&x, &ref, 0.5, true}};
    LaneFrame f;
    f.normal = normal;
    f.normals = 2;
    f.additive = layer;
    f.additives = 1;
    f.anyNormal = f.anyAdditive = true;
    double out = 0;
    mixLanesBatch(f, &rest, &out, 1);
    EXPECT_EQ(out, 7.5);
}

}  // namespace
}  // namespace kinema
