#include "VisibilityGraph.h"

#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/environment/EnvironmentLoader.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <filesystem>
#include <utility>
#include <vector>

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace oc = ompl_ext::collision;
    namespace oe = ompl_ext::environment;
    using ompl_ext::LocalPursuit;

    oe::Environment bundled(const std::string &name)
    {
        return oe::loadEnvironment(
            (std::filesystem::path(OMPL_EXT_SOURCE_DIR) / "environments" / (name + ".yaml")).string());
    }

    /** A raw (unsimplified) RRTConnect solution. */
    og::PathGeometric rawPath(const og::SimpleSetupPtr &setup)
    {
        auto planner = std::make_shared<og::RRTConnect>(setup->getSpaceInformation());
        planner->setProblemDefinition(setup->getProblemDefinition());
        planner->setup();
        setup->getProblemDefinition()->clearSolutionPaths();
        EXPECT_TRUE(planner->solve(ob::timedPlannerTerminationCondition(30.0)));
        return *setup->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
    }

    void expectValid(const ob::SpaceInformationPtr &si, const og::PathGeometric &path)
    {
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            ASSERT_TRUE(si->isValid(path.getState(i))) << "state " << i;
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
            ASSERT_TRUE(si->checkMotion(path.getState(i - 1), path.getState(i))) << "motion " << i;
    }
}  // namespace

class LocalPursuitAmongObstacles : public ::testing::TestWithParam<const char *>
{
};

// On the bundled worlds, under the strict motion checks (exact on boxes_r2, certified on the SE(2), Dubins and
// S² worlds, whose files default to faster discrete checks), from raw RRTConnect paths of two runs (at most
// 5 s of pursuit each, the second checking every input motion up front): never longer, every iteration's accepted
// length non-increasing, endpoints kept, every state and motion valid, and the motion checks by step add up.
TEST_P(LocalPursuitAmongObstacles, MonotoneValidAndKeepsEndpoints)
{
    oe::Environment env = bundled(GetParam());
    if (env.motionCheck == oe::MotionCheck::DISCRETE)
        env.motionCheck = oe::MotionCheck::CERTIFIED;
    auto setup = env.makeSimpleSetup();
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
    LocalPursuit pursuit(si);
    for (int run = 0; run < 2; ++run)
    {
        LocalPursuit::Options options;
        options.checkAllInputMotions = run == 1;
        pursuit.setOptions(options);
        og::PathGeometric path = rawPath(setup);
        const og::PathGeometric input = path;
        const LocalPursuit::Summary summary = pursuit.optimize(path, ob::timedPlannerTerminationCondition(5.0));
        ASSERT_TRUE(summary.isSolutionUsable()) << summary.message;
        EXPECT_LE(path.length(), input.length() + 1e-9);
        EXPECT_NEAR(summary.finalLength, path.length(), 1e-9);
        double previous = summary.initialLength;
        for (const auto &iteration : summary.iterations)
            if (iteration.accepted)
            {
                EXPECT_LE(iteration.length, previous + 1e-9);
                previous = iteration.length;
            }
        EXPECT_EQ(si->distance(path.getState(0), input.getState(0)), 0.0);
        EXPECT_EQ(si->distance(path.getStates().back(), input.getState(input.getStateCount() - 1)), 0.0);
        expectValid(si, path);
        EXPECT_LT(path.length(), 0.999 * input.length()) << "a raw RRTConnect path is never taut";
        // Every check is charged to one step, and validating the input costs at most one per motion (exactly one
        // when all are checked up front).
        const LocalPursuit::MotionCheckCounts &byStep = summary.motionChecksByStep;
        EXPECT_EQ(byStep.total(), summary.motionChecks) << summary.fullReport();
        if (options.checkAllInputMotions)
            EXPECT_EQ(byStep.input, input.getStateCount() - 1) << summary.fullReport();
        else
            EXPECT_LE(byStep.input, input.getStateCount() - 1) << summary.fullReport();
        if (!summary.iterations.empty())
        {
            EXPECT_GT(byStep.leader, 0u) << "every trip looks for its leader first";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Worlds, LocalPursuitAmongObstacles,
                         ::testing::Values("boxes_r2", "maze_se2", "bugtrap_se2", "random_polygons_se2",
                                           "dubins_barriers", "s2_caps"),
                         [](const auto &info) { return std::string(info.param); });

namespace
{
    /** boxes_r2 (\e base) with 12 random boxes of sides 0.5 to 2 in place of its own, away from start and goal. */
    oe::Environment randomBoxWorld(const oe::Environment &base, ompl::RNG &rng)
    {
        oe::Environment env = base;
        env.obstacles.clear();
        while (env.obstacles.size() < 12)
        {
            const oc::Box box{{rng.uniformReal(1.0, 9.0), rng.uniformReal(1.0, 9.0)},
                              {rng.uniformReal(0.5, 2.0), rng.uniformReal(0.5, 2.0)},
                              0.0};
            if ((box.center - Eigen::Vector2d(0.5, 0.5)).norm() > 1.8 &&
                (box.center - Eigen::Vector2d(9.5, 9.5)).norm() > 1.8)
                env.obstacles.emplace_back(box);
        }
        return env;
    }

    /** A path in the optimal homotopy class: the visibility-graph path around the obstacles inflated by the
        margin and corners pushed out by a further 0.02, with every segment split at a point pushed sideways where
        that stays valid. */
    og::PathGeometric perturbedOptimalClassPath(const ob::SpaceInformationPtr &si,
                                                const std::vector<oc::PlanarObstacle> &obstacles,
                                                const Eigen::Vector2d &low, const Eigen::Vector2d &high,
                                                const Eigen::Vector2d &start, const Eigen::Vector2d &goal,
                                                double margin, ompl::RNG &rng)
    {
        const ompl_ext::reference::VisibilityGraph loose(obstacles, low, high, 0.02, margin);
        const auto corners = loose.shortestPath(start, goal);
        og::PathGeometric path(si);
        ob::ScopedState<> s(si->getStateSpace());
        for (std::size_t i = 0; i < corners.size(); ++i)
        {
            if (i > 0)
            {
                const Eigen::Vector2d a = corners[i - 1], b = corners[i];
                const Eigen::Vector2d normal = Eigen::Vector2d(a.y() - b.y(), b.x() - a.x()).normalized();
                const Eigen::Vector2d mid = 0.5 * (a + b) + rng.uniformReal(-0.3, 0.3) * normal;
                s[0] = mid.x(), s[1] = mid.y();
                if (si->isValid(s.get()) && si->checkMotion(path.getStates().back(), s.get()))
                {
                    ob::ScopedState<> end(si->getStateSpace());
                    end[0] = b.x(), end[1] = b.y();
                    if (si->checkMotion(s.get(), end.get()))
                        path.append(s.get());
                }
            }
            s[0] = corners[i].x(), s[1] = corners[i].y();
            path.append(s.get());
        }
        return path;
    }
    /** The visibility-graph optimum of \e env's obstacles inflated by its margin: an upper bound on the optimum at
        the margin, above it by at most 1e-5 relative on these worlds. */
    double visibilityGraphOptimum(const oe::Environment &env)
    {
        return ompl_ext::reference::VisibilityGraph::length(
            ompl_ext::reference::VisibilityGraph(env.obstacles, env.low, env.high, 1e-9, env.clearance)
                .shortestPath({env.start[0], env.start[1]}, {env.goal[0], env.goal[1]}));
    }

    /** Pursues a valid path in the optimal homotopy class of \e env (drawn from \e rng) with \e options: it must
        end valid, within 0.1% of the visibility-graph optimum and not below it. */
    void expectPursuitReachesTheOptimum(const oe::Environment &env, ompl::RNG &rng,
                                        const LocalPursuit::Options &options, unsigned int seed)
    {
        const double optimum = visibilityGraphOptimum(env);
        auto setup = env.makeSimpleSetup();
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        og::PathGeometric path =
            perturbedOptimalClassPath(si, env.obstacles, env.low, env.high, {env.start[0], env.start[1]},
                                      {env.goal[0], env.goal[1]}, env.clearance, rng);
        ASSERT_GE(path.getStateCount(), 2u);
        expectValid(si, path);
        const LocalPursuit::Summary summary =
            LocalPursuit(si, options).optimize(path, ob::timedPlannerTerminationCondition(20.0));
        ASSERT_TRUE(summary.isSolutionUsable()) << summary.message;
        EXPECT_GE(path.length(), optimum * (1 - 1e-5)) << "a valid path cannot beat the optimum";
        EXPECT_LT(path.length(), 1.001 * optimum) << "seed " << seed << ": " << summary.briefReport();
        expectValid(si, path);
    }
}  // namespace

// boxes_r2 and random box worlds at the file's clearance margin: from a path in the optimal homotopy class,
// pursuit ends within 0.1% of the visibility-graph optimum of the inflated obstacles.
TEST(LocalPursuitAmongObstacles, ReachesTheVisibilityGraphOptimumOnBoxWorlds)
{
    const oe::Environment base = bundled("boxes_r2");
    ASSERT_GT(base.clearance, 0.0);
    EXPECT_NEAR(visibilityGraphOptimum(base), *base.optimum, 1e-6);
    for (unsigned int seed : {0u, 1u, 2u, 3u})
    {
        ompl::RNG rng(100 + seed);
        expectPursuitReachesTheOptimum(seed > 0 ? randomBoxWorld(base, rng) : base, rng, LocalPursuit::Options(), seed);
    }
}

// At a relative tolerance of 1e-5 and a search resolution of 1e-2 no box world stops at a fixed point of the
// searches' resolution: from a path in the optimal homotopy class every run ends within 0.1% of the optimum (at
// the defaults some stop above it, as the report's optimal-class table shows; seeds 5 and 6 do here at the
// default resolution).
TEST(LocalPursuitAmongObstacles, AFinerSearchReachesTheOptimumOnEveryBoxWorld)
{
    const oe::Environment base = bundled("boxes_r2");
    LocalPursuit::Options options;
    options.relativeTolerance = 1e-5;
    options.searchResolution = 1e-2;
    for (unsigned int seed = 0; seed < 12; ++seed)
    {
        ompl::RNG rng(200 + seed);
        expectPursuitReachesTheOptimum(randomBoxWorld(base, rng), rng, options, seed);
    }
}

// A taut path costs a trip few checks: from each vertex the next is in sight by the path's own checked motion, so
// is the corner search's look-ahead along it, and the vertex after it, found hidden there, is not checked again
// when the trip's trail drops redundant states. Counted on the visibility-graph optimum of box worlds at the
// margin, which pursuit cannot shorten: about 3 checks per motion (at most 4 asked), where checking each of those
// again cost about 5.
TEST(LocalPursuitAmongObstacles, ATautPathCostsATripFewChecksPerMotion)
{
    const oe::Environment base = bundled("boxes_r2");
    for (unsigned int seed : {0u, 1u, 2u})
    {
        ompl::RNG rng(200 + seed);
        const oe::Environment env = seed > 0 ? randomBoxWorld(base, rng) : base;
        auto setup = env.makeSimpleSetup();
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        const auto corners = ompl_ext::reference::VisibilityGraph(env.obstacles, env.low, env.high, 1e-6, env.clearance)
                                 .shortestPath({env.start[0], env.start[1]}, {env.goal[0], env.goal[1]});
        og::PathGeometric path(si);
        ob::ScopedState<> s(si->getStateSpace());
        for (const Eigen::Vector2d &corner : corners)
        {
            s[0] = corner.x(), s[1] = corner.y();
            path.append(s.get());
        }
        ASSERT_GE(path.getStateCount(), 3u) << "seed " << seed << ": the optimum should bend";
        expectValid(si, path);
        const double length = path.length();
        LocalPursuit::Options options;  // one trip that places corners, with the leader at the goal
        options.separation = length;
        options.maxIterations = 1;
        const LocalPursuit::Summary summary = LocalPursuit(si, options).optimize(path);
        ASSERT_TRUE(summary.isSolutionUsable()) << summary.message;
        EXPECT_LE(path.length(), length);
        EXPECT_GT(path.length(), length * (1 - 1e-5)) << "the optimum cannot be shortened";
        const std::size_t motions = summary.initialStates - 1;
        // Less the checks of the input's own motions (where the trip relies on them).
        const unsigned long tripChecks = summary.motionChecks - summary.motionChecksByStep.input;
        EXPECT_LE(tripChecks, 4 * motions) << "seed " << seed << ": " << summary.briefReport();
        expectValid(si, path);
    }
}

// The automatic schedule stops when the gains of two trips in a row at one separation fall geometrically and the
// rest of that series is below a quarter of the tolerance. The prediction must hold: the trips it saves, more trips
// at that separation, would gain less than the tolerance (pursued here until they gain less than 10⁻⁶). From raw
// RRTConnect paths on box worlds and the office floor (SE(3)); at least one run must end by the prediction, or the
// test checks nothing.
TEST(LocalPursuitAmongObstacles, APredictedStopLeavesLessThanTheTolerance)
{
    const oe::Environment boxes = bundled("boxes_r2");
    std::vector<oe::Environment> worlds{boxes, bundled("office_se3")};
    ompl::RNG rng(300);
    for (int i = 0; i < 3; ++i)
        worlds.push_back(randomBoxWorld(boxes, rng));
    unsigned int predicted = 0;
    for (const oe::Environment &env : worlds)
        for (unsigned int run = 0; run < 2; ++run)
        {
            auto setup = env.makeSimpleSetup();
            const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
            og::PathGeometric path = rawPath(setup);
            const LocalPursuit pursuit(si);
            const LocalPursuit::Summary summary = pursuit.optimize(path);
            ASSERT_TRUE(summary.isSolutionUsable()) << summary.message;
            if (summary.message.find("geometrically") == std::string::npos)
                continue;
            ++predicted;
            LocalPursuit::Options sameTrips;
            sameTrips.separation = summary.iterations.back().separation;
            sameTrips.relativeTolerance = 1e-6;
            const double length = path.length();
            const LocalPursuit::Summary more = LocalPursuit(si, sameTrips).optimize(path);
            ASSERT_TRUE(more.isSolutionUsable()) << more.message;
            EXPECT_LT(length - path.length(), pursuit.options().relativeTolerance * length)
                << env.name << " run " << run << ": " << summary.fullReport() << more.fullReport();
        }
    EXPECT_GE(predicted, 1u);
}

namespace
{
    /** Passes checks to \e inner and remembers each motion it was asked about, in the order asked. */
    class RecordingMotionValidator : public ob::MotionValidator
    {
    public:
        RecordingMotionValidator(const ob::SpaceInformationPtr &si, ob::MotionValidatorPtr inner)
          : ob::MotionValidator(si), inner_(std::move(inner))
        {
        }

        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            record(s1, s2);
            return inner_->checkMotion(s1, s2);
        }

        bool checkMotion(const ob::State *s1, const ob::State *s2,
                         std::pair<ob::State *, double> &lastValid) const override
        {
            record(s1, s2);
            return inner_->checkMotion(s1, s2, lastValid);
        }

        /** True if the motion from \e s1 to \e s2 was checked in that direction. */
        bool wasChecked(const ob::State *s1, const ob::State *s2) const
        {
            return std::any_of(asked_.begin(), asked_.end(), [&](const auto &motion) {
                return si_->equalStates(motion.first.get(), s1) && si_->equalStates(motion.second.get(), s2);
            });
        }

    private:
        void record(const ob::State *s1, const ob::State *s2) const
        {
            asked_.emplace_back(ob::ScopedState<>(si_->getStateSpace(), s1),
                                ob::ScopedState<>(si_->getStateSpace(), s2));
        }

        ob::MotionValidatorPtr inner_;
        mutable std::vector<std::pair<ob::ScopedState<>, ob::ScopedState<>>> asked_;
    };
}  // namespace

// Shuttling pursues the reversed path every other iteration. A Reeds-Shepp curve from b to a need not be the
// one from a to b reversed (its words tie), so every motion of the result must have been checked in the
// direction the result takes it.
TEST(LocalPursuitShuttle, ChecksEveryMotionInTheDirectionOfTheResult)
{
    for (std::uint_fast32_t seed : {1u, 2u, 3u})
    {
        ompl::RNG::setSeed(seed);
        oe::Environment env = bundled("barriers_se2");
        env.spaceType = ompl_ext::environment::SpaceType::REEDS_SHEPP;
        env.turningRadius = 1.0;
        env.motionCheck = oe::MotionCheck::DISCRETE;
        auto setup = env.makeSimpleSetup();
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        const og::PathGeometric input = rawPath(setup);
        auto recording = std::make_shared<RecordingMotionValidator>(si, si->getMotionValidator());
        si->setMotionValidator(recording);
        og::PathGeometric path = input;
        LocalPursuit::Options options;
        options.alternateDirection = true;
        options.maxIterations = 6;
        LocalPursuit(si, options).optimize(path, ob::timedPlannerTerminationCondition(10.0));
        EXPECT_LE(path.length(), input.length());
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            EXPECT_TRUE(recording->wasChecked(path.getState(i), path.getState(i + 1)))
                << "seed " << seed << ", motion " << i;
    }
}
