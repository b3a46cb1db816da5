#include "FineCollisionCheck.h"

#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/environment/EnvironmentLoader.h"
#include "ompl_ext/formation/FormationSimulator.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>

using namespace ompl_ext;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace fs = std::filesystem;
namespace oe = ompl_ext::environment;
namespace of = ompl_ext::formation;

namespace
{
    const fs::path kSource(OMPL_EXT_SOURCE_DIR);

    const oe::Environment &bundled(const std::string &name)
    {
        static std::map<std::string, oe::Environment> loaded;
        auto it = loaded.find(name);
        if (it == loaded.end())
            it = loaded.emplace(name, oe::loadEnvironment((kSource / "environments" / name).string())).first;
        return it->second;
    }

    og::SimpleSetupPtr paperSetup()
    {
        return bundled("paper_r2.yaml").makeSimpleSetup();
    }

    /** The trails of \e summary that the independent reference check (FCL, dense samples; no code shared with the
        validity checker the robots moved by) finds colliding or out of bounds in \e env. */
    unsigned int collidingTrails(const oe::Environment &env, const ob::SpaceInformationPtr &si,
                                 const of::FormationSimulator::Summary &summary)
    {
        return reference::FineCollisionCheck(env, si).collidingPaths(summary.trails);
    }

    /** A wandering trail from (0, 0) to (3.75, 0.75) in the paper's world: a few random waypoints. */
    og::PathGeometric wanderingTrail(const ob::SpaceInformationPtr &si, std::uint_fast32_t seed)
    {
        ompl::RNG rng(seed);
        og::PathGeometric path(si);
        ob::ScopedState<> s(si);
        s[0] = 0.0;
        s[1] = 0.0;
        path.append(s.get());
        for (int i = 1; i <= 4; ++i)
        {
            s[0] = 3.75 * i / 5.0 + rng.uniformReal(-0.3, 0.3);
            s[1] = rng.uniformReal(-1.5, 2.5);
            path.append(s.get());
        }
        s[0] = 3.75;
        s[1] = 0.75;
        path.append(s.get());
        return path;
    }

    /** One LocalPursuit iteration on \e leader (the path-level counterpart of one follower's trip). */
    double pursueOnce(const ob::SpaceInformationPtr &si, og::PathGeometric leader, double separation, double step)
    {
        LocalPursuit::Options options;
        options.separation = separation;
        options.step = step;
        options.maxIterations = 1;
        options.relativeTolerance = 0.0;
        LocalPursuit(si, options).optimize(leader);
        return leader.length();
    }

    class FormationSeeds : public ::testing::TestWithParam<std::uint_fast32_t>
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
    };
}  // namespace

TEST_P(FormationSeeds, HolonomicTripsMatchLocalPursuitIterations)
{
    const auto setup = paperSetup();
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
    const og::PathGeometric trail = wanderingTrail(si, GetParam());
    for (const unsigned int robots : {2u, 3u})
    {
        of::FormationSimulator::Options options;
        options.robots = robots;
        options.separation = 0.5;
        options.timeStep = 0.01;
        options.trips = 4;
        const auto summary = of::FormationSimulator(si, options).run(trail);
        ASSERT_EQ(summary.trails.size(), 1 + options.trips * (robots - 1));
        // Trail k is laid following trail k-1, reversed when k opens a trip (the order reverses at the target).
        for (std::size_t k = 1; k < summary.trails.size(); ++k)
        {
            og::PathGeometric leader = summary.trails[k - 1];
            if (k > 1 && (k - 1) % (robots - 1) == 0)
                leader.reverse();
            EXPECT_NEAR(summary.trails[k].length(), pursueOnce(si, leader, options.separation, options.timeStep),
                        options.timeStep)
                << "trail " << k << " of " << robots << " robots";
        }
    }
}

TEST_P(FormationSeeds, TrailsNeverLengthenNoCollisionsAndAllArrive)
{
    const auto setup = paperSetup();
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
    const og::PathGeometric trail = wanderingTrail(si, GetParam());
    // Holonomic: Theorem 1, up to rounding. Unicycles turning at 4 rad/s or more: up to 5 steps per trail
    // (slower turn rates cost more; results/REPORT.md measures it).
    for (const auto &[kinematics, turnRate, tolerance] :
         {std::tuple{of::Kinematics::HOLONOMIC, std::numeric_limits<double>::infinity(), 1e-9},
          std::tuple{of::Kinematics::UNICYCLE, 4.0, 0.05}, std::tuple{of::Kinematics::UNICYCLE, 16.0, 0.05}})
    {
        of::FormationSimulator::Options options;
        options.robots = 3;
        options.separation = 0.5;
        options.kinematics = kinematics;
        options.maxTurnRate = turnRate;
        options.trips = 5;
        const auto summary = of::FormationSimulator(si, options).run(trail);
        EXPECT_TRUE(summary.allAtTarget);
        EXPECT_EQ(collidingTrails(bundled("paper_r2.yaml"), si, summary), 0u);
        EXPECT_EQ(summary.trips.size(), 5u);
        for (std::size_t k = 1; k < summary.trails.size(); ++k)
            EXPECT_LE(summary.trails[k].length(), summary.trails[k - 1].length() + tolerance)
                << "trail " << k << ", turn rate " << turnRate;
        // After an odd number of trips every robot is at the target.
        const og::PathGeometric &newest = summary.trails.back();
        EXPECT_NEAR(
            si->distance(newest.getState(newest.getStateCount() - 1), trail.getState(trail.getStateCount() - 1)), 0.0,
            1e-12);
    }
}

INSTANTIATE_TEST_SUITE_P(Seeds, FormationSeeds, ::testing::Values(1u, 2u, 3u));

TEST(FormationSimulator, AmongObstaclesWithLocalSensingNoCollisions)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto setup = bundled("boxes_r2.yaml").makeSimpleSetup();
    ompl::RNG rng(4);
    setup->setPlanner(std::make_shared<og::RRTConnect>(setup->getSpaceInformation()));
    ASSERT_EQ(setup->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    og::PathGeometric raw = setup->getSolutionPath();
    for (const auto kinematics : {of::Kinematics::HOLONOMIC, of::Kinematics::UNICYCLE})
    {
        of::FormationSimulator::Options options;
        options.robots = 3;
        options.separation = 0.5;
        options.kinematics = kinematics;
        options.maxTurnRate = 8.0;
        options.sensingRange = 1.0;  // shorter than the boxes: robots lose sight of each other behind them
        options.trips = 2;
        const auto summary = of::FormationSimulator(setup->getSpaceInformation(), options).run(raw);
        EXPECT_TRUE(summary.allAtTarget);
        EXPECT_EQ(collidingTrails(bundled("boxes_r2.yaml"), setup->getSpaceInformation(), summary), 0u);
        EXPECT_LT(summary.trails.back().length(), raw.length());
        unsigned int lost = 0;
        for (const auto &trip : summary.trips)
            lost += trip.lostSight;
        EXPECT_GT(lost, 0u) << "the sensing range should hide the predecessor somewhere";
    }
}

TEST(FormationSimulator, OnTerrainAtUnitSpeedAlongTheSurface)
{
    // terrain_hills from the chart line: lengths are surface lengths (TerrainStateSpace::distance), robots move
    // along local surface geodesics (holonomic) or turn in the chart (unicycles) at unit surface speed.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto env = oe::loadEnvironment((kSource / "environments/terrain_hills.yaml").string());
    const auto setup = env.makeSimpleSetup();
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
    // The chart-straight line (not a surface geodesic: 4% longer here).
    og::PathGeometric line(si);
    ob::ScopedState<> s(si);
    for (int i = 0; i <= 40; ++i)
    {
        s[0] = env.start[0] + (env.goal[0] - env.start[0]) * i / 40.0;
        s[1] = env.start[1] + (env.goal[1] - env.start[1]) * i / 40.0;
        line.append(s.get());
    }
    ASSERT_GT(line.length(), 1.02 * *env.bestKnown);
    for (const auto kinematics : {of::Kinematics::HOLONOMIC, of::Kinematics::UNICYCLE})
    {
        of::FormationSimulator::Options options;
        options.robots = 3;
        options.separation = 1.0;
        options.timeStep = 0.02;
        options.kinematics = kinematics;
        options.maxTurnRate = 8.0;
        options.trips = 3;
        const auto summary = of::FormationSimulator(si, options).run(line);
        EXPECT_TRUE(summary.allAtTarget);
        EXPECT_EQ(collidingTrails(env, si, summary), 0u);
        for (std::size_t k = 1; k < summary.trails.size(); ++k)
            EXPECT_LE(summary.trails[k].length(), summary.trails[k - 1].length() + 5 * options.timeStep)
                << "trail " << k;
        // Unit surface speed: a robot that never waits or joins covers dt of surface per step.
        const og::PathGeometric &first = summary.trails[1];
        EXPECT_NEAR(si->distance(first.getState(1), first.getState(2)), options.timeStep, 1e-3 * options.timeStep);
        EXPECT_LT(summary.trails.back().length(), line.length());
        EXPECT_GT(summary.trails.back().length(), *env.bestKnown * (1.0 - 1e-3));
    }
}

TEST(FormationSimulator, BadParametersGiveClearErrors)
{
    const auto setup = paperSetup();
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
    const auto expectError = [&](of::FormationSimulator::Options options, const std::string &needle) {
        try
        {
            of::FormationSimulator(si, options);
            ADD_FAILURE() << "no error for " << needle;
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    of::FormationSimulator::Options options;
    options.robots = 0;
    expectError(options, "robots must be >= 1");
    options = {};
    options.separation = 0.0;
    expectError(options, "separation must be");
    options = {};
    options.separation = -1.0;
    expectError(options, "separation must be");
    options = {};
    options.maxTurnRate = 0.0;
    expectError(options, "maxTurnRate must be > 0");
    options = {};
    options.timeStep = std::nan("");
    expectError(options, "timeStep must be");

    // Start in collision: a trail starting inside a box of boxes_r2.
    const auto boxes = oe::loadEnvironment((kSource / "environments/boxes_r2.yaml").string());
    const auto boxSetup = boxes.makeSimpleSetup();
    og::PathGeometric bad(boxSetup->getSpaceInformation());
    ob::ScopedState<> s(boxSetup->getSpaceInformation());
    const auto &box = std::get<ompl_ext::collision::Box>(boxes.obstacles.front());
    s[0] = box.center.x();
    s[1] = box.center.y();
    bad.append(s.get());
    s[0] = boxes.goal[0];
    s[1] = boxes.goal[1];
    bad.append(s.get());
    try
    {
        of::FormationSimulator(boxSetup->getSpaceInformation(), {}).run(bad);
        ADD_FAILURE() << "a start in collision should be rejected";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("start is in collision"), std::string::npos) << e.what();
    }
    og::PathGeometric one(si);
    one.append(setup->getProblemDefinition()->getStartState(0));
    EXPECT_THROW(of::FormationSimulator(si, {}).run(one), std::invalid_argument);
}
