// The user-space problems of ompl_ext_compare (experiments/Problems.h): worlds whose direct motion is blocked, an
// independent check that rejects paths through an obstacle and accepts what the discrete check proves free, and
// LocalPursuit's guarantees there under the user's own check, on several seeds.

#include "Problems.h"

#include "ompl_ext/LocalPursuit.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace bm = ompl_ext::benchmarks;

namespace
{
    constexpr unsigned int kSeeds = 4;

    og::PathGeometric rawPath(const bm::UserSpaceProblem &problem)
    {
        og::SimpleSetup ss(problem.si);
        ss.setStartAndGoalStates(problem.start, problem.goal);
        ss.setPlanner(std::make_shared<og::RRTConnect>(problem.si));
        EXPECT_EQ(ss.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << problem.name;
        return ss.getSolutionPath();
    }

    /** The path start → \e via → goal. */
    og::PathGeometric through(const bm::UserSpaceProblem &problem, const ob::State *via)
    {
        og::PathGeometric path(problem.si, problem.start.get(), via);
        path.append(problem.goal.get());
        return path;
    }
}  // namespace

TEST(UserSpaceProblems, DirectMotionBlockedAndIndependentCheckRejectsAPathThroughAnObstacle)
{
    for (unsigned int seed = 1; seed <= kSeeds; ++seed)
        for (const bm::UserSpaceProblem &problem : bm::userSpaceProblems(seed))
        {
            SCOPED_TRACE(problem.name + " seed " + std::to_string(seed));
            EXPECT_TRUE(problem.si->isValid(problem.start.get()));
            EXPECT_TRUE(problem.si->isValid(problem.goal.get()));
            EXPECT_FALSE(problem.si->checkMotion(problem.start.get(), problem.goal.get()));
            // A state in contact (found by sampling, the independent check deciding): a path through it fails
            // both checks.
            ob::ScopedState<> contact(problem.si->getStateSpace());
            bool found = false;
            for (int attempt = 0; attempt < 100000 && !found; ++attempt)
            {
                contact.random();
                found = !problem.independentlyValid(og::PathGeometric(problem.si, contact.get()));
            }
            ASSERT_TRUE(found);
            const og::PathGeometric bad = through(problem, contact.get());
            EXPECT_FALSE(problem.independentlyValid(bad));
            EXPECT_FALSE(bad.check());
        }
}

TEST(UserSpaceProblems, TheDiscreteCheckIsSoundForThePointRobotOnRn)
{
    for (unsigned int seed = 1; seed <= kSeeds; ++seed)
        for (const unsigned int n : {3u, 7u})
        {
            const bm::UserSpaceProblem problem = bm::ballsRn(n, seed);
            SCOPED_TRACE(problem.name + " seed " + std::to_string(seed));
            const og::PathGeometric raw = rawPath(problem);
            ASSERT_TRUE(raw.check());
            EXPECT_TRUE(problem.independentlyValid(raw));
        }
}

TEST(UserSpaceProblems, PursuitNeverLengthensAndStaysValidUnderBothChecks)
{
    for (unsigned int seed = 1; seed <= kSeeds; ++seed)
        for (const bm::UserSpaceProblem &problem : bm::userSpaceProblems(seed))
        {
            SCOPED_TRACE(problem.name + " seed " + std::to_string(seed));
            og::PathGeometric path = rawPath(problem);
            const double before = path.length();
            const bool independentBefore = problem.independentlyValid(path);
            const ompl_ext::LocalPursuit::Summary summary = ompl_ext::LocalPursuit(problem.si).optimize(path);
            EXPECT_TRUE(summary.isSolutionUsable()) << summary.message;
            EXPECT_LE(path.length(), before);
            EXPECT_TRUE(problem.si->equalStates(path.getState(0), problem.start.get()));
            EXPECT_TRUE(problem.si->equalStates(path.getState(path.getStateCount() - 1), problem.goal.get()));
            EXPECT_TRUE(path.check());
            if (independentBefore)
            {
                EXPECT_TRUE(problem.independentlyValid(path));
            }
        }
}
