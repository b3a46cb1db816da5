// LocalPursuit under OMPL's discrete motion check (Options::discreteRecheckFactor): on OMPL's own test circles,
// every motion it adds passes a check at the refined resolution, and fewer outputs cut into a circle (by the closed
// form, which shares nothing with the optimiser) than with the refinement off; where the input itself fails the
// refined check, the refinement steps aside and the result is the unrefined one; and the final recheck never returns
// a path less valid than the input.
#include "FineCollisionCheck.h"

#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/environment/EnvironmentLoader.h"

#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <Eigen/Core>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    using ompl_ext::LocalPursuit;

    struct Circle
    {
        double x, y, r;
    };

    /** OMPL's tests/resources/circle_obstacles.txt (bundled in experiments/data): id x y r after two header lines. */
    std::vector<Circle> omplTestCircles()
    {
        std::ifstream in(std::string(OMPL_EXT_SOURCE_DIR) + "/experiments/data/circle_obstacles.txt");
        std::string header;
        std::getline(in, header);
        std::getline(in, header);
        std::vector<Circle> circles;
        int id;
        Circle c;
        while (in >> id >> c.x >> c.y >> c.r)
            circles.push_back(c);
        return circles;
    }

    /** As OMPL's 2DcirclesSetup: a point, valid outside every circle, resolution \e resolution of the extent. */
    ob::SpaceInformationPtr circlesWorld(const std::vector<Circle> &circles, double low, double high, double resolution)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(low, high);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([circles](const ob::State *s) {
            const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            for (const Circle &c : circles)
                if ((v[0] - c.x) * (v[0] - c.x) + (v[1] - c.y) * (v[1] - c.y) < c.r * c.r)
                    return false;
            return true;
        });
        si->setStateValidityCheckingResolution(resolution);
        si->setup();
        return si;
    }

    Eigen::Vector2d xy(const ob::State *s)
    {
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return {v[0], v[1]};
    }

    /** Closed form: does a segment of \e path enter a circle? */
    bool cutsACircle(const og::PathGeometric &path, const std::vector<Circle> &circles)
    {
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const Eigen::Vector2d a = xy(path.getState(i)), d = xy(path.getState(i + 1)) - a;
            for (const Circle &c : circles)
            {
                const Eigen::Vector2d centre(c.x, c.y);
                const double t =
                    d.squaredNorm() > 0.0 ? std::clamp((centre - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
                if ((a + t * d - centre).norm() < c.r)
                    return true;
            }
        }
        return false;
    }

    /** The motion's states at \e factor times the discrete check's samples, all valid? (The test's own sampling.) */
    bool passesRefined(const ob::SpaceInformationPtr &si, const ob::State *a, const ob::State *b, unsigned int factor)
    {
        const unsigned int n = factor * si->getStateSpace()->validSegmentCount(a, b);
        ob::ScopedState<> x(si->getStateSpace());
        for (unsigned int k = 0; k <= n; ++k)
        {
            si->getStateSpace()->interpolate(a, b, double(k) / n, x.get());
            if (!si->isValid(x.get()))
                return false;
        }
        return true;
    }
}  // namespace

TEST(DiscreteRecheck, FewerCutsOnOmplsTestCirclesAndEveryAddedMotionPassesTheRefinedCheck)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::vector<Circle> circles = omplTestCircles();
    ASSERT_EQ(circles.size(), 70u);
    const ob::SpaceInformationPtr si = circlesWorld(circles, 0.0, 70.0, 0.002);
    ASSERT_NE(dynamic_cast<const ob::DiscreteMotionValidator *>(si->getMotionValidator().get()), nullptr);
    ob::StateSamplerPtr sampler = si->allocStateSampler();
    int cutsRefined = 0, cutsPlain = 0, paths = 0;
    for (int attempt = 0; paths < 12 && attempt < 200; ++attempt)
    {
        ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
        sampler->sampleUniform(start.get());
        sampler->sampleUniform(goal.get());
        if (!si->isValid(start.get()) || !si->isValid(goal.get()) || si->distance(start.get(), goal.get()) < 40.0 ||
            si->checkMotion(start.get(), goal.get()))
            continue;
        og::SimpleSetup ss(si);
        ss.setStartAndGoalStates(start, goal);
        ss.setPlanner(std::make_shared<og::RRTConnect>(si));
        if (ss.solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION)
            continue;
        const og::PathGeometric raw = ss.getSolutionPath();
        bool rawPassesRefined = true;
        for (std::size_t i = 0; i + 1 < raw.getStateCount(); ++i)
            rawPassesRefined = rawPassesRefined && passesRefined(si, raw.getState(i), raw.getState(i + 1), 4);
        if (!rawPassesRefined)
            continue;
        ++paths;
        og::PathGeometric refined = raw, plain = raw;
        const LocalPursuit::Summary summary = LocalPursuit(si).optimize(refined);
        LocalPursuit::Options off;
        off.discreteRecheckFactor = 1;
        LocalPursuit(si, off).optimize(plain);
        EXPECT_TRUE(summary.isSolutionUsable());
        EXPECT_TRUE(refined.check());
        EXPECT_LE(refined.length(), raw.length());
        EXPECT_LT(refined.length(), raw.length()) << "pursuit shortens a raw RRTConnect path";
        for (std::size_t i = 0; i + 1 < refined.getStateCount(); ++i)
            EXPECT_TRUE(passesRefined(si, refined.getState(i), refined.getState(i + 1),
                                      LocalPursuit::kDefaultDiscreteRecheckFactor))
                << "path " << paths << ", motion " << i;
        cutsRefined += cutsACircle(refined, circles);
        cutsPlain += cutsACircle(plain, circles);
    }
    ASSERT_EQ(paths, 12);
    EXPECT_GT(cutsPlain, 0) << "without the refinement some outputs cut into a circle: the draws test something";
    EXPECT_LT(cutsRefined, cutsPlain);
}

// A motion that passes the discrete check's samples but cuts a circle between them: the input fails the refined
// check itself, so the refinement steps aside and the result is exactly the unrefined one.
TEST(DiscreteRecheck, StepsAsideWhenTheInputFailsTheRefinedCheck)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::vector<Circle> circles{{0.0, 0.0, 1.0}};
    // Extent √200 ≈ 14.14: a discrete step of 0.5. From x = -2.75 at y = 0.97 the samples fall at x = ±0.25, just
    // outside the circle (which spans |x| < 0.243 there); a quarter step (x = -0.125) is inside.
    const ob::SpaceInformationPtr si = circlesWorld(circles, -5.0, 5.0, 0.5 / std::sqrt(200.0));
    og::PathGeometric input(si);
    ob::ScopedState<> s(si->getStateSpace());
    for (const auto &[x, y] : {std::pair{-2.75, 0.97}, {3.25, 0.97}, {3.25, 3.0}, {-2.0, 4.0}})
    {
        s[0] = x;
        s[1] = y;
        input.append(s.get());
    }
    ASSERT_TRUE(input.check());
    ASSERT_TRUE(cutsACircle(input, circles));
    ASSERT_FALSE(passesRefined(si, input.getState(0), input.getState(1), 4));
    og::PathGeometric automatic = input, plain = input;
    LocalPursuit(si).optimize(automatic);
    LocalPursuit::Options off;
    off.discreteRecheckFactor = 1;
    LocalPursuit(si, off).optimize(plain);
    ASSERT_EQ(automatic.getStateCount(), plain.getStateCount());
    for (std::size_t i = 0; i < plain.getStateCount(); ++i)
        EXPECT_EQ(xy(automatic.getState(i)), xy(plain.getState(i))) << "state " << i;
    EXPECT_LT(plain.length(), input.length());
}

TEST(DiscreteRecheck, IsANamedParameter)
{
    const ob::SpaceInformationPtr si = circlesWorld({}, 0.0, 1.0, 0.01);
    LocalPursuit pursuit(si);
    EXPECT_TRUE(pursuit.params().setParam("discrete_recheck_factor", "8"));
    EXPECT_EQ(pursuit.options().discreteRecheckFactor, 8u);
}

// A raw Reeds-Shepp path the stress campaign found (tests/data/recheck): its third motion grazes a circle, with its
// states valid at 8 times the check's resolution but not at 16. Pursuit's taut path there cuts the circle between
// the refined check's samples. The final recheck finds the path found less valid than the input, falls back to the
// input and runs again with the refined check twice as fine: the path returned is shorter than the input and free
// under the independent reference check at 8 samples per resolution step (FCL; no code shared with the checker),
// as the input is.
TEST(DiscreteRecheck, TheFinalRecheckNeverReturnsAPathLessValidThanTheInput)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const auto env = ompl_ext::environment::loadEnvironment(std::string(OMPL_EXT_SOURCE_DIR) +
                                                            "/tests/data/recheck/reedsshepp_graze.yaml");
    const auto setup = env.makeSimpleSetup();
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
    const og::PathGeometric input = env.loadInitialPath(si);
    const ompl_ext::reference::FineCollisionCheck fine(env, si, 8);
    ASSERT_TRUE(fine.pathIsFree(input));
    og::PathGeometric unchecked = input, path = input;
    LocalPursuit::Options off;
    off.discreteRecheckFactor = 1;
    LocalPursuit(si, off).optimize(unchecked);
    ASSERT_FALSE(fine.pathIsFree(unchecked)) << "without the refined check the taut path cuts the circle";
    const auto summary = LocalPursuit(si).optimize(path);
    ASSERT_TRUE(summary.isSolutionUsable()) << summary.message;
    EXPECT_EQ(summary.finalRecheck.factor, 4 * 2 * LocalPursuit::kDefaultDiscreteRecheckFactor) << summary.message;
    EXPECT_NE(summary.message.find("run again at discreteRecheckFactor 8"), std::string::npos) << summary.message;
    EXPECT_TRUE(path.check());
    EXPECT_TRUE(fine.pathIsFree(path)) << summary.fullReport();
    EXPECT_LT(path.length(), 0.95 * input.length());
    EXPECT_EQ(summary.initialLength, input.length());
}
