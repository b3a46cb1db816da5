// A SpaceInformation shared by several threads, as OMPL's ParallelPlan and MoveIt's parallel planning share it: on
// every bundled environment (planar exact and certified checks, Dubins, Reeds-Shepp, S², terrain, SE(3)), eight
// threads each optimise their own paths at once, and every output must equal, state for state and bit for bit, the
// one a single thread gives. The ThreadSanitizer build of this binary (OMPL_EXT_TSAN, .ci/run) must report nothing.
#include "TestSpaces.h"

#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/PlannerRegistry.h"
#include "ompl_ext/environment/EnvironmentLoader.h"

#include <gtest/gtest.h>
#include <ompl/tools/multiplan/ParallelPlan.h>
#include <ompl/util/Console.h>

#include <filesystem>
#include <thread>
#include <vector>

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace oe = ompl_ext::environment;
    namespace fs = std::filesystem;

    constexpr unsigned int kThreads = 8;
    /** Distinct raw paths per environment; thread t optimises path t % kPaths. */
    constexpr unsigned int kPaths = 2;
    constexpr double kPlanningSeconds = 10.0;

    std::vector<fs::path> environments()
    {
        std::vector<fs::path> files;
        for (const auto &entry : fs::directory_iterator(fs::path(OMPL_EXT_SOURCE_DIR) / "environments"))
            if (entry.path().extension() == ".yaml")
                files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        return files;
    }

    /** Raw RRTConnect paths of \e setup's problem (as many as it finds, up to kPaths). */
    std::vector<og::PathGeometric> rawPaths(og::SimpleSetup &setup)
    {
        std::vector<og::PathGeometric> paths;
        for (unsigned int k = 0; k < kPaths; ++k)
        {
            ob::PlannerPtr planner = ompl_ext::makePlanner("rrtconnect", setup.getSpaceInformation());
            setup.getProblemDefinition()->clearSolutionPaths();
            planner->setProblemDefinition(setup.getProblemDefinition());
            planner->setup();
            if (planner->solve(kPlanningSeconds) == ob::PlannerStatus::EXACT_SOLUTION)
                paths.push_back(*setup.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>());
        }
        return paths;
    }
}  // namespace

class ThreadSafety : public ::testing::TestWithParam<fs::path>
{
};

TEST_P(ThreadSafety, EightThreadsOnOneSpaceInformationGiveWhatOneThreadGives)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const oe::Environment env = oe::loadEnvironment(GetParam().string());
    const og::SimpleSetupPtr setup = env.makeSimpleSetup();
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
    const std::vector<og::PathGeometric> inputs = rawPaths(*setup);
    ASSERT_FALSE(inputs.empty()) << "RRTConnect found no path";

    std::vector<og::PathGeometric> alone;
    for (const og::PathGeometric &input : inputs)
    {
        og::PathGeometric path = input;
        ompl_ext::LocalPursuit(si).optimize(path);
        alone.push_back(path);
    }
    std::vector<og::PathGeometric> together(kThreads, og::PathGeometric(si));
    std::vector<ompl_ext::LocalPursuit::Summary> summaries(kThreads);
    std::vector<std::thread> threads;
    for (unsigned int t = 0; t < kThreads; ++t)
        threads.emplace_back([&, t] {
            together[t] = inputs[t % inputs.size()];
            summaries[t] = ompl_ext::LocalPursuit(si).optimize(together[t]);
        });
    for (std::thread &thread : threads)
        thread.join();
    for (unsigned int t = 0; t < kThreads; ++t)
    {
        EXPECT_TRUE(summaries[t].isSolutionUsable()) << "thread " << t << ": " << summaries[t].message;
        EXPECT_TRUE(ompl_ext::test::identicalStates(si, together[t], alone[t % inputs.size()]))
            << "thread " << t << ": " << together[t].length() << " against " << alone[t % inputs.size()].length();
    }
}

INSTANTIATE_TEST_SUITE_P(BundledEnvironments, ThreadSafety, ::testing::ValuesIn(environments()),
                         [](const ::testing::TestParamInfo<fs::path> &info) { return info.param.stem().string(); });

// LocalPursuitPlanner under OMPL's ParallelPlan: two instances solve one problem definition at once.
TEST(ThreadSafetyParallelPlan, TwoLocalPursuitPlannersSolveOneProblemAtOnce)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    for (const char *name : {"maze_se2.yaml", "office_se3.yaml", "dubins_barriers.yaml"})
    {
        SCOPED_TRACE(name);
        const oe::Environment env =
            oe::loadEnvironment((fs::path(OMPL_EXT_SOURCE_DIR) / "environments" / name).string());
        const og::SimpleSetupPtr setup = env.makeSimpleSetup();
        ompl::tools::ParallelPlan parallel(setup->getProblemDefinition());
        for (int k = 0; k < 2; ++k)
            parallel.addPlanner(ompl_ext::makePlanner("localpursuit", setup->getSpaceInformation()));
        const ob::PlannerStatus status = parallel.solve(2.0, false);
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
        const auto *solution = setup->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
        EXPECT_TRUE(solution->check());
    }
}
