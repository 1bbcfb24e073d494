// Cow<T> (model/cow.h): copies share, edit() never writes through to another copy.
#include "model/cow.h"

#include <gtest/gtest.h>

#include <vector>

namespace kinema {
namespace {

TEST(Cow, CopiesShareUntilEdited)
{
    Cow<std::vector<int>> a(std::vector<int>{1, 2, 3});
    Cow<std::vector<int>> b = a;
    EXPECT_TRUE(a.sharesWith(b));
    EXPECT_EQ(&a.get(), &b.get());

    b.edit().push_back(4);
    EXPECT_FALSE(a.sharesWith(b));
    EXPECT_EQ(a.get(), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(b.get(), (std::vector<int>{1, 2, 3, 4}));
}

TEST(Cow, EditAlwaysCopiesEvenWhenUnshared)
{
    // A snapshot may hold the old storage through a raw reference taken earlier; edit()
    // must not reuse it.
    Cow<std::vector<int>> a(std::vector<int>{1});
    const std::vector<int>* before = &a.get();
    a.edit().push_back(2);
    EXPECT_NE(&a.get(), before);
    EXPECT_EQ(a.get(), (std::vector<int>{1, 2}));
}

TEST(Cow, EqualityComparesValues)
{
    Cow<std::vector<int>> a(std::vector<int>{1, 2});
    Cow<std::vector<int>> b(std::vector<int>{1, 2});
    EXPECT_FALSE(a.sharesWith(b));
    EXPECT_TRUE(a == b);
    b.edit()[1] = 3;
    EXPECT_FALSE(a == b);
    Cow<std::vector<int>> c = a;
    EXPECT_TRUE(a == c);
}

TEST(Cow, DefaultIsADefaultValue)
{
    Cow<std::vector<int>> a;
    EXPECT_TRUE(a->empty());
    Cow<std::vector<int>> b;
    EXPECT_TRUE(a == b);
    EXPECT_FALSE(a.sharesWith(b));
}

}  // namespace
}  // namespace kinema
