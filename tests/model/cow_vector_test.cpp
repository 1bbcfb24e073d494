// CowVector (model/cow_vector.h) against std::vector as the reference: the same operations
// give the same elements, copies share storage until written, and writing one copy never
// shows in another.
#include "model/cow_vector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "model/cow.h"

namespace kinema {
namespace {

std::vector<int> elements(const CowVector<int>& v) { return {v.begin(), v.end()}; }

CowVector<int> iota(int n)
{
    CowVector<int> v;
    for (int i = 0; i < n; ++i) v.push_back(i);
    return v;
}

TEST(CowVector, BehavesAsAVectorAcrossTreeLevels)
{
    // 0, 1 leaf, 2 and 3 levels: 32 and 1,024 are where the tree grows a level.
    for (int n : {0, 1, 31, 32, 33, 1023, 1024, 1025, 40000}) {
        CowVector<int> v = iota(n);
        std::vector<int> ref(static_cast<std::size_t>(n));
        std::iota(ref.begin(), ref.end(), 0);
        ASSERT_EQ(v.size(), ref.size());
        EXPECT_EQ(elements(v), ref) << n;
        if (n > 0) {
            EXPECT_EQ(v.back(), n - 1);
            EXPECT_EQ(v.at(static_cast<std::size_t>(n / 2)), n / 2);
        }
        EXPECT_THROW((void)v.at(static_cast<std::size_t>(n)), std::out_of_range);
    }
}

TEST(CowVector, RandomOperationsMatchStdVector)
{
    std::mt19937 rng(13);
    CowVector<int> v;
    std::vector<int> ref;
    std::vector<std::pair<CowVector<int>, std::vector<int>>> snapshots;
    for (int step = 0; step < 4000; ++step) {
        const int op = std::uniform_int_distribution<int>(0, 9)(rng);
        const auto pick = [&](std::size_t size) { return std::uniform_int_distribution<std::size_t>(0, size)(rng); };
        if (op < 5 || ref.empty()) {
            v.push_back(step);
            ref.push_back(step);
        } else if (op == 5) {
            v.pop_back();
            ref.pop_back();
        } else if (op == 6) {
            const std::size_t at = pick(ref.size());
            v.insert(v.begin() + static_cast<long>(at), -step);
            ref.insert(ref.begin() + static_cast<long>(at), -step);
        } else if (op == 7) {
            const std::size_t at = pick(ref.size() - 1);
            const std::size_t to = std::min(ref.size(), at + pick(3));
            v.erase(v.begin() + static_cast<long>(at), v.begin() + static_cast<long>(to));
            ref.erase(ref.begin() + static_cast<long>(at), ref.begin() + static_cast<long>(to));
        } else if (op == 8) {
            const std::size_t at = pick(ref.size() - 1);
            v[at] = 7 * step;
            ref[at] = 7 * step;
        } else {
            snapshots.emplace_back(v, ref);
        }
        ASSERT_EQ(v.size(), ref.size()) << "step " << step;
    }
    EXPECT_EQ(elements(v), ref);
    // Every snapshot still holds what it held when taken, and == agrees with std::vector's.
    ASSERT_FALSE(snapshots.empty());
    for (const auto& [copy, expected] : snapshots) {
        EXPECT_EQ(elements(copy), expected);
        EXPECT_EQ(copy == v, expected == ref);
        EXPECT_EQ(copy == CowVector<int>(expected.begin(), expected.end()), true);
    }
}

TEST(CowVector, CopiesShareUntilWrittenAndNeverSeeEachOthersWrites)
{
    const CowVector<int> a = iota(2000);
    CowVector<int> b = a;
    EXPECT_TRUE(b.sharesStorageAt(a, 0));
    EXPECT_TRUE(b.sharesStorageAt(a, 1999));
    b[1000] = -1;
    EXPECT_EQ(a[1000], 1000);
    EXPECT_EQ(b[1000], -1);
    EXPECT_FALSE(b.sharesStorageAt(a, 1000));
    EXPECT_FALSE(b.sharesStorageAt(a, 1023));  // same leaf of 32 (992..1023)
    EXPECT_TRUE(b.sharesStorageAt(a, 991));
    EXPECT_TRUE(b.sharesStorageAt(a, 1024));
    EXPECT_NE(a, b);
    b[1000] = 1000;
    EXPECT_EQ(a, b);  // by value, as std::vector's ==

    // Writing through a non-const iterator and sorting detach just as well.
    CowVector<int> c = a;
    std::sort(c.begin(), c.end(), std::greater<>());
    EXPECT_EQ(a[0], 0);
    EXPECT_EQ(c[0], 1999);
    EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
}

TEST(CowVector, HoldsCowHandlesAsClipsDo)
{
    CowVector<Cow<std::vector<int>>> tracks = {std::vector<int>{1}, std::vector<int>{2, 3}};
    const auto copy = tracks;
    tracks[1].edit().push_back(4);
    EXPECT_EQ(copy[1]->size(), 2u);
    EXPECT_EQ(tracks[1]->size(), 3u);
    EXPECT_TRUE(tracks[0].sharesWith(copy[0]));
}

}  // namespace
}  // namespace kinema
