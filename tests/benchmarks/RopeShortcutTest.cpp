// The rope shortcutting the comparisons run against: never longer, same endpoints, valid, never below the known
// optimum around a wall in R², and idempotent in length.
#include "RopeShortcut.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
}  // namespace

// A wall x in [4, 6], y < 8 in [0, 10]²: from (1, 1) to (9, 1) the shortest path goes over the corners (4, 8) and
// (6, 8), 2·√(3² + 7²) + 2 long.
TEST(RopeShortcut, NeverLongerKeepsTheEndsAndPullsTautOverAWall)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 10.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *s) {
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return !(v[0] >= 4.0 && v[0] <= 6.0 && v[1] < 8.0);
    });
    si->setStateValidityCheckingResolution(0.001);
    si->setup();
    og::PathGeometric path(si);
    ob::ScopedState<> s(space);
    for (const auto &[x, y] : {std::pair{1.0, 1.0}, {1.5, 9.5}, {3.0, 9.8}, {5.0, 9.0}, {8.0, 9.9}, {9.0, 1.0}})
    {
        s[0] = x;
        s[1] = y;
        path.append(s.get());
    }
    ASSERT_TRUE(path.check());
    const og::PathGeometric input = path;
    EXPECT_TRUE(ompl_ext::benchmarks::ropeShortcut(si, path, 0.01 * path.length()));
    EXPECT_TRUE(path.check());
    EXPECT_LT(path.length(), input.length());
    EXPECT_TRUE(si->equalStates(path.getState(0), input.getState(0)));
    EXPECT_TRUE(si->equalStates(path.getState(path.getStateCount() - 1), input.getState(input.getStateCount() - 1)));
    const double optimum = 2.0 * std::hypot(3.0, 7.0) + 2.0;
    EXPECT_GE(path.length(), optimum - 1e-9);
    // Its anchors are states of the resampled path, which runs above the wall's top here, so it cannot reach the
    // corners themselves; it still pulls the path well down.
    EXPECT_LT(path.length(), 0.9 * input.length());
    // A taut path is left as it is.
    const og::PathGeometric taut = path;
    ompl_ext::benchmarks::ropeShortcut(si, path, 0.01 * path.length());
    EXPECT_LE(path.length(), taut.length());
}
