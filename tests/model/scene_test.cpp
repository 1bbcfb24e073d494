// Scene (model/scene.h): ids, lookups and the rest pose.
#include "model/scene.h"

#include <gtest/gtest.h>

#include "model/pose.h"

namespace kinema {
namespace {

Scene threeNodes()
{
    Scene s;
    Node a;
    a.id = 4;
    a.name = "a";
    Node b;
    b.id = 9;
    b.name = "b";
    b.parent = 4;
    Node c;
    c.id = 2;
    c.name = "c";
    c.parent = 9;
    s.nodes = {a, b, c};
    return s;
}

TEST(Scene, IndexOfFindsByIdNotPosition)
{
    const Scene s = threeNodes();
    EXPECT_EQ(s.indexOf(4), 0);
    EXPECT_EQ(s.indexOf(9), 1);
    EXPECT_EQ(s.indexOf(2), 2);
    EXPECT_EQ(s.indexOf(1), -1);
    EXPECT_EQ(s.indexOf(kNoNode), -1);
}

TEST(Scene, NextFreeIdIsAboveEveryId)
{
    EXPECT_EQ(threeNodes().nextFreeId(), 10u);
    EXPECT_EQ(Scene{}.nextFreeId(), 1u);  // ids start at 1
}

TEST(Scene, NodeDefaultsAreTheIdentity)
{
    const Node n;
    EXPECT_EQ(n.translation, glm::dvec3(0.0));
    EXPECT_EQ(n.rotation, (Quat{0, 0, 0, 1}));
    EXPECT_EQ(n.scale, glm::dvec3(1.0));
}

}  // namespace
}  // namespace kinema
