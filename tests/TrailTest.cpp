#include "TestSpaces.h"

#include "ompl_ext/Trail.h"

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_ext::Trail;

// An L-shaped trail in R²: (0,0) → (3,0) → (3,4), vertices at arcs 0, 3 and 7.
TEST(Trail, FindsVerticesAndPointsByArcLength)
{
    const auto si = ompl_ext::test::makeSpaceInformation("r2");
    og::PathGeometric path(si);
    ob::ScopedState<> s(si->getStateSpace());
    for (auto [x, y] : {std::pair{0.0, 0.0}, {3.0, 0.0}, {3.0, 4.0}})
    {
        s[0] = x, s[1] = y;
        path.append(s.get());
    }
    const Trail trail(si, path);
    EXPECT_DOUBLE_EQ(trail.length(), 7.0);
    EXPECT_EQ(trail.vertexAt(3.0), 1u);
    EXPECT_EQ(trail.vertexAt(2.0), Trail::kNoVertex);
    EXPECT_DOUBLE_EQ(trail.nextVertexArc(1.0), 3.0);
    EXPECT_DOUBLE_EQ(trail.nextVertexArc(3.0), 7.0);
    EXPECT_DOUBLE_EQ(trail.nextVertexArc(7.0), 7.0);
    EXPECT_EQ(trail.nextVertexIndex(-1.0), 0u);
    EXPECT_EQ(trail.nextVertexIndex(0.0), 1u);
    EXPECT_EQ(trail.nextVertexIndex(3.0), 2u);
    EXPECT_EQ(trail.nextVertexIndex(7.0), trail.vertexCount());
    EXPECT_DOUBLE_EQ(trail.previousVertexArc(5.0), 3.0);
    EXPECT_DOUBLE_EQ(trail.previousVertexArc(3.0), 3.0);
    EXPECT_DOUBLE_EQ(trail.previousVertexArc(2.9), 0.0);
    EXPECT_DOUBLE_EQ(trail.previousVertexArc(-1.0), 0.0);
    trail.pointAt(5.0, s.get());
    EXPECT_DOUBLE_EQ(s[0], 3.0);
    EXPECT_DOUBLE_EQ(s[1], 2.0);
}
