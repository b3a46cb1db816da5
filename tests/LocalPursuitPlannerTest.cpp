#include "LogCatcher.h"

#include "ompl_ext/LocalPursuitPlanner.h"
#include "ompl_ext/environment/EnvironmentLoader.h"

#include <gtest/gtest.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <fstream>
#include <sstream>

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace oe = ompl_ext::environment;
    using ompl_ext::LocalPursuitPlanner;

    /** Appends every cost the planner reports to the problem (its intermediate solutions) to \e reported. */
    void recordReportedCosts(og::SimpleSetup &setup, std::vector<double> &reported)
    {
        setup.getProblemDefinition()->setIntermediateSolutionCallback(
            [&reported](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost cost) {
                reported.push_back(cost.value());
            });
    }

    const std::string kBoxesFile = (std::filesystem::path(OMPL_EXT_SOURCE_DIR) / "environments/boxes_r2.yaml").string();

    og::SimpleSetupPtr boxes()
    {
        return oe::loadEnvironment(kBoxesFile).makeSimpleSetup();
    }

    /** Fires once \e planner has pursued \e seeds seeds, or after 60 s (a safety net only). */
    ob::PlannerTerminationCondition afterSeeds(const LocalPursuitPlanner &planner, unsigned int seeds)
    {
        return ob::plannerOrTerminationCondition(
            ob::PlannerTerminationCondition([&planner, seeds] { return planner.iterations() >= seeds; }),
            ob::timedPlannerTerminationCondition(60.0));
    }

    /** boxes_r2's exact optimum at its own margin, as its file records it (the visibility graph's). */
    double boxesOptimum()
    {
        return oe::loadEnvironment(kBoxesFile).optimum.value();
    }
}  // namespace

// Reports a valid path whose cost is the best cost, every solution it reports is better than the one before (the
// seed path first, then pursued ones), and it solves again after clear(). Each solve stops after three seeds (60 s
// at most, a safety net that a working build never reaches), so the test counts work, not time. Three solves, so
// three seeds of OMPL's generator. (How good the path is after how long, and how closely the planner keeps a time
// limit, are measured in the benchmarks, not here.)
TEST(LocalPursuitPlanner, SolvesAndImprovesOnItsSeeds)
{
    auto setup = boxes();
    auto planner = std::make_shared<LocalPursuitPlanner>(setup->getSpaceInformation());
    setup->setPlanner(planner);
    setup->setup();
    std::vector<double> reported;
    recordReportedCosts(*setup, reported);
    for (int round = 0; round < 3; ++round)
    {
        reported.clear();
        ASSERT_EQ(setup->solve(afterSeeds(*planner, 3)), ob::PlannerStatus::EXACT_SOLUTION);
        const og::PathGeometric &path = setup->getSolutionPath();
        EXPECT_TRUE(path.getStateCount() >= 2 && path.check());
        EXPECT_NEAR(path.length(), planner->bestCost(), 1e-9);
        EXPECT_GE(planner->iterations(), 1u);
        ASSERT_GE(reported.size(), 2u) << "the seed path, then at least its pursued version";
        for (std::size_t i = 1; i < reported.size(); ++i)
            EXPECT_LT(reported[i], reported[i - 1]);
        EXPECT_NEAR(reported.back(), path.length(), 1e-9);
        EXPECT_GE(path.length(), boxesOptimum() * (1 - 1e-9)) << "no valid path beats the exact optimum";
        setup->clear();
        EXPECT_EQ(planner->iterations(), 0u);
    }
}

// With an asymptotically optimal seed planner, resumed in slices: every cost reported is at most the best seed
// path's cost (so at most that planner's own best) when it is reported, costs only fall, and it solves again after
// clear(). Without the quick RRTConnect seed, two or more seeds pursued means the planner improved after its first
// solution, so its tree was kept across slices. Each solve stops after two seeds. Three rounds per planner, so three
// seeds of OMPL's generator.
// (Running the AO planner alone for comparison needs the same random sequence, which OMPL 1.5 cannot re-seed
// within one process; the seed planner's own best is read instead.)
TEST(LocalPursuitPlanner, GlobalSeedsNeverReportWorseThanTheirPlanner)
{
    for (const auto &[seedPlanner, quickFirstSeed] :
         {std::pair{"rrtstar", false}, std::pair{"bitstar", false}, std::pair{"informedrrtstar", true}})
    {
        auto setup = boxes();
        auto planner = std::make_shared<LocalPursuitPlanner>(setup->getSpaceInformation());
        planner->setSeedPlanner(seedPlanner);
        planner->setSeedSlice(0.05);
        planner->setQuickFirstSeed(quickFirstSeed);
        setup->setPlanner(planner);
        setup->setup();
        std::vector<std::pair<double, double>> reported;  // (cost reported, seed planner's best then)
        setup->getProblemDefinition()->setIntermediateSolutionCallback(
            [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost cost) {
                reported.emplace_back(cost.value(), planner->seedCost());
            });
        for (int round = 0; round < 3; ++round)
        {
            reported.clear();
            ASSERT_EQ(setup->solve(afterSeeds(*planner, 2)), ob::PlannerStatus::EXACT_SOLUTION) << seedPlanner;
            ASSERT_GE(reported.size(), 2u) << seedPlanner;
            for (std::size_t i = 0; i < reported.size(); ++i)
            {
                EXPECT_LE(reported[i].first, reported[i].second * (1 + 1e-12)) << seedPlanner << " report " << i;
                if (i > 0)
                {
                    EXPECT_LT(reported[i].first, reported[i - 1].first) << seedPlanner;
                    EXPECT_LE(reported[i].second, reported[i - 1].second) << seedPlanner;
                }
            }
            EXPECT_LE(planner->bestCost(), planner->seedCost()) << seedPlanner;
            EXPECT_GE(planner->iterations(), 2u) << seedPlanner;
            const og::PathGeometric &path = setup->getSolutionPath();
            EXPECT_TRUE(path.check()) << seedPlanner;
            EXPECT_NEAR(path.length(), planner->bestCost(), 1e-9) << seedPlanner;
            EXPECT_GE(path.length(), boxesOptimum() * (1 - 1e-9)) << "no valid path beats the exact optimum";
            setup->clear();
            EXPECT_EQ(planner->iterations(), 0u);
            EXPECT_TRUE(std::isinf(planner->seedCost()));
        }
    }
}

// The default seed planner, Informed RRT*, samples informed subsets, which OMPL supports on R^n, SE(2) and SE(3)
// only (on the sphere its sampler fails an assertion). There the planner says so and seeds with RRTConnect
// instead: the user still gets a pursued path.
TEST(LocalPursuitPlanner, FallsBackToRRTConnectSeedsWhereTheSeedPlannerFails)
{
    auto setup =
        oe::loadEnvironment((std::filesystem::path(OMPL_EXT_SOURCE_DIR) / "environments/s2_caps.yaml").string())
            .makeSimpleSetup();
    auto planner = std::make_shared<LocalPursuitPlanner>(setup->getSpaceInformation());
    setup->setPlanner(planner);
    ompl_ext::test::LogCatcher warnings(ompl::msg::LOG_WARN);
    ASSERT_EQ(setup->solve(afterSeeds(*planner, 2)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(setup->getSolutionPath().check());
    EXPECT_GE(planner->iterations(), 2u) << "fresh RRTConnect seeds, one after another";
    EXPECT_NE(warnings.text().find("the seed planner informedrrtstar samples informed sets"), std::string::npos)
        << warnings.text();
}

// Fresh RRTConnect seeds on maze_se2 find several homotopy classes; a seed predicted to converge to a worse one
// than the best so far is abandoned before pursuit converges, and the costs reported still only fall. Three or more
// solves, so as many seeds of OMPL's generator; at least one abandoned seed among them. Each solve runs 3 s past its
// first path (at most 30 s in all): that path takes milliseconds, but took over 3 s in a sanitizer build on a
// machine shared with two other builds.
TEST(LocalPursuitPlanner, AbandonsSeedsPredictedNotToBeatTheBest)
{
    auto setup =
        oe::loadEnvironment((std::filesystem::path(OMPL_EXT_SOURCE_DIR) / "environments/maze_se2.yaml").string())
            .makeSimpleSetup();
    auto planner = std::make_shared<LocalPursuitPlanner>(setup->getSpaceInformation());
    planner->setSeedPlanner("rrtconnect");
    // A seed is judged from its third accepted iteration on: a finer tolerance gives every seed more of them.
    ASSERT_TRUE(planner->params().setParam("relative_tolerance", "1e-6"));
    setup->setPlanner(planner);
    setup->setup();
    std::vector<double> reported;
    recordReportedCosts(*setup, reported);
    unsigned int abandoned = 0;
    // At least three solves; more (at most ten) until a seed was abandoned, for slow (sanitizer) builds.
    for (int round = 0; round < 10 && (round < 3 || abandoned == 0); ++round)
    {
        reported.clear();
        std::optional<ompl::time::point> firstPath;
        const ob::ProblemDefinitionPtr &pdef = setup->getProblemDefinition();
        const ob::PlannerTerminationCondition pastFirstPath([&] {
            if (!firstPath && pdef->hasExactSolution())
                firstPath = ompl::time::now();
            return firstPath && ompl::time::seconds(ompl::time::now() - *firstPath) > 3.0;
        });
        ASSERT_EQ(
            setup->solve(ob::plannerOrTerminationCondition(pastFirstPath, ob::timedPlannerTerminationCondition(30.0))),
            ob::PlannerStatus::EXACT_SOLUTION);
        for (std::size_t i = 1; i < reported.size(); ++i)
            EXPECT_LT(reported[i], reported[i - 1]);
        EXPECT_LE(planner->abandonedSeeds(), planner->iterations());
        EXPECT_TRUE(setup->getSolutionPath().check());
        abandoned += planner->abandonedSeeds();
        setup->clear();
        EXPECT_EQ(planner->abandonedSeeds(), 0u);
    }
    EXPECT_GE(abandoned, 1u);
}

TEST(LocalPursuitPlanner, StopsWhenTheObjectiveIsSatisfied)
{
    auto setup = boxes();
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(setup->getSpaceInformation());
    objective->setCostThreshold(ob::Cost(1e9));  // any path satisfies it
    setup->setOptimizationObjective(objective);
    auto planner = std::make_shared<LocalPursuitPlanner>(setup->getSpaceInformation());
    setup->setPlanner(planner);
    // A budget of 60 s, of which a planner that stops as it should uses milliseconds (half of it is not flaky).
    const ompl::time::point start = ompl::time::now();
    ASSERT_EQ(setup->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner->iterations(), 0u) << "the first seed path already satisfies the objective";
    EXPECT_LT(ompl::time::seconds(ompl::time::now() - start), 30.0) << "it stopped instead of using the whole budget";
}

TEST(LocalPursuitPlanner, ParametersAndProgressProperties)
{
    auto setup = boxes();
    LocalPursuitPlanner planner(setup->getSpaceInformation());
    const auto &properties = planner.getPlannerProgressProperties();
    EXPECT_EQ(properties.count("best cost REAL"), 1u);
    EXPECT_EQ(properties.count("iterations INTEGER"), 1u);
    EXPECT_EQ(planner.getSeedPlanner(), "informedrrtstar") << "the default";
    EXPECT_TRUE(planner.getQuickFirstSeed()) << "the default";
    EXPECT_TRUE(planner.params().setParam("seed_planner", "prm"));
    EXPECT_EQ(planner.getSeedPlanner(), "prm");
    EXPECT_FALSE(planner.params().setParam("seed_planner", "astar"));
    EXPECT_TRUE(planner.getAbandonHopelessSeeds()) << "the default";
    EXPECT_TRUE(planner.params().setParam("abandon_hopeless_seeds", "0"));
    EXPECT_FALSE(planner.getAbandonHopelessSeeds());
    EXPECT_EQ(properties.count("abandoned seeds INTEGER"), 1u);
    EXPECT_TRUE(planner.params().setParam("quick_first_seed", "0"));
    EXPECT_FALSE(planner.getQuickFirstSeed());
    EXPECT_TRUE(planner.params().setParam("seed_planner", "aitstar"));
    EXPECT_EQ(planner.getSeedPlanner(), "aitstar");
    EXPECT_EQ(properties.count("seed cost REAL"), 1u);
    EXPECT_TRUE(planner.params().setParam("seed_slice", "0.25"));
    EXPECT_DOUBLE_EQ(planner.getSeedSlice(), 0.25);
    for (const char *bad : {"0", "-1"})
    {
        EXPECT_FALSE(planner.params().setParam("seed_slice", bad)) << bad;
    }
    // OMPL's ParamSet cannot parse "nan" or "inf" itself; the setter rejects them.
    for (const double bad : {0.0, std::nan(""), std::numeric_limits<double>::infinity()})
    {
        try
        {
            planner.setSeedSlice(bad);
            ADD_FAILURE() << "the slice " << bad << " was accepted";
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_NE(std::string(e.what()).find("seed_slice must be a finite number of seconds > 0"), std::string::npos)
                << e.what();
        }
    }
    EXPECT_DOUBLE_EQ(planner.getSeedSlice(), 0.25);
    EXPECT_TRUE(planner.params().setParam("simplify_seed", "1"));
    EXPECT_TRUE(planner.getSimplifySeed());
    EXPECT_TRUE(planner.params().setParam("separation", "0.5"));
    EXPECT_DOUBLE_EQ(planner.pursuit().options().separation, 0.5);
    EXPECT_FALSE(planner.params().setParam("separation", "-1"));
    EXPECT_TRUE(planner.getSpecs().optimizingPaths);
    EXPECT_FALSE(planner.getSpecs().approximateSolutions);
}

// Runs in ompl::tools::Benchmark beside RRTConnect, and its .log holds its runs and progress properties.
TEST(LocalPursuitPlanner, WorksInOmplBenchmark)
{
    auto setup = boxes();
    ompl::tools::Benchmark benchmark(*setup, "boxes_r2");
    benchmark.addPlanner(std::make_shared<LocalPursuitPlanner>(setup->getSpaceInformation()));
    benchmark.addPlanner(std::make_shared<og::RRTConnect>(setup->getSpaceInformation()));
    // 2 s per run: enough for a first solution in a sanitizer build too.
    ompl::tools::Benchmark::Request request(2.0, 1000.0, 2, 0.05, false, false, true);
    benchmark.benchmark(request);
    const std::string file = (std::filesystem::temp_directory_path() / "ompl_ext_planner_test.log").string();
    ASSERT_TRUE(benchmark.saveResultsToFile(file.c_str()));
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    const std::string log = text.str();
    EXPECT_NE(log.find("geometric_LocalPursuitPlanner"), std::string::npos);
    EXPECT_NE(log.find("best cost REAL"), std::string::npos);
    EXPECT_NE(log.find("2 runs"), std::string::npos);
    const auto &experiment = benchmark.getRecordedExperimentData();
    ASSERT_EQ(experiment.planners.size(), 2u);
    for (const auto &run : experiment.planners[0].runs)
    {
        ASSERT_EQ(run.at("solved BOOLEAN"), "1");
        ASSERT_EQ(run.count("solution length REAL"), 1u);
        // Quality against time is the benchmark's business; here only: a sane, valid-length solution.
        EXPECT_LT(std::stod(run.at("solution length REAL")), 1.5 * boxesOptimum());
        EXPECT_GE(std::stod(run.at("solution length REAL")), boxesOptimum() * (1 - 1e-9));
    }
    EXPECT_FALSE(experiment.planners[0].runsProgressData.empty());
}
