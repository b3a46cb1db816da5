#include "TestSpaces.h"

#include "ompl_ext/Trail.h"

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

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

// LocalPursuit hands a path's arc lengths from one trip to the next and reports the last as the path's length: on
// every test space it must be exactly PathGeometric::length(), and a trail given arcs must take them as they are.
TEST(Trail, ArcLengthsSumTheSpacesDistancesAsPathLengthDoes)
{
    for (const std::string &name : ompl_ext::test::spaceNames())
        for (std::uint_fast32_t seed : {1u, 2u, 3u})
        {
            const auto si = ompl_ext::test::makeSpaceInformation(name);
            ompl::RNG rng(seed);
            const og::PathGeometric path = ompl_ext::test::randomPath(si, rng, 6);
            const std::vector<double> arcs = Trail::arcLengths(*si, path);
            ASSERT_EQ(arcs.size(), path.getStateCount());
            EXPECT_EQ(arcs.front(), 0.0);
            EXPECT_EQ(arcs.back(), path.length()) << name << ", seed " << seed;
            const Trail trail(si, path, arcs);
            for (std::size_t i = 0; i < arcs.size(); ++i)
                EXPECT_EQ(trail.vertexArc(i), arcs[i]);
        }
}

TEST(Trail, RejectsArcsThatDoNotMatchThePath)
{
    const auto si = ompl_ext::test::makeSpaceInformation("r2");
    ompl::RNG rng(1);
    const og::PathGeometric path = ompl_ext::test::randomPath(si, rng, 3);
    EXPECT_THROW(Trail(si, path, {0.0, 1.0}), std::invalid_argument);
    EXPECT_THROW(Trail(si, og::PathGeometric(si), {}), std::invalid_argument);
}
