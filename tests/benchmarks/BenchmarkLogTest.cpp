// The harness's merge of one-planner logs (benchmarks/BenchmarkLog.h), on logs OMPL's own ompl::tools::Benchmark
// writes: a solved run's log lists more properties than an unsolved one's, and the merged log must put every value
// under its own name, in either order, and be accepted by ompl_benchmark_statistics.

#include "BenchmarkLog.h"
#include "ScratchDirectory.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;
namespace bm = ompl_ext::benchmarks;
namespace fs = std::filesystem;

namespace
{
    /** One PRM run of ompl::tools::Benchmark on the unit square from (0.1, 0.1) to (0.9, 0.9), written to \e file.
        With \e blockedStart, the start is in collision: the planner returns INVALID_START with no path at all, and
        the log lists no solution properties. */
    void writeOneRunLog(const std::string &file, bool blockedStart)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 1.0);
        og::SimpleSetup setup(space);
        setup.setStateValidityChecker([blockedStart](const ob::State *s) {
            return !blockedStart || s->as<ob::RealVectorStateSpace::StateType>()->values[0] > 0.2;
        });
        ob::ScopedState<> start(space), goal(space);
        start[0] = start[1] = 0.1;
        goal[0] = goal[1] = 0.9;
        setup.setStartAndGoalStates(start, goal);
        ot::Benchmark benchmark(setup, "merge");
        benchmark.addPlanner(std::make_shared<og::PRM>(setup.getSpaceInformation()));
        ot::Benchmark::Request request(0.2, 1024.0, 1);
        request.displayProgress = false;
        request.saveConsoleOutput = false;
        benchmark.benchmark(request);
        ASSERT_TRUE(benchmark.saveResultsToFile(file.c_str()));
    }

    /** The values of a run line, by property name. */
    std::map<std::string, std::string> byName(const std::vector<std::string> &names, const std::string &line)
    {
        std::map<std::string, std::string> values;
        std::size_t start = 0;
        for (const std::string &name : names)
        {
            const std::size_t end = line.find(';', start);
            if (end == std::string::npos)
                break;
            const std::size_t first = line.find_first_not_of(' ', start);
            values[name] = first < end ? line.substr(first, end - first) : "";
            start = end + 1;
        }
        return values;
    }
}  // namespace

TEST(BenchmarkLog, MergedRunsKeepEachValueUnderItsOwnName)
{
    const ompl_ext::test::ScratchDirectory scratch("ompl_ext_benchmark_log_");
    const fs::path &dir = scratch.path();
    const std::string solvedFile = (dir / "solved.log").string(), unsolvedFile = (dir / "unsolved.log").string();
    writeOneRunLog(solvedFile, false);
    writeOneRunLog(unsolvedFile, true);
    const bm::Log solved = bm::readLog(solvedFile), unsolved = bm::readLog(unsolvedFile);
    ASSERT_EQ(solved.planner.runs.size(), 1u);
    ASSERT_EQ(unsolved.planner.runs.size(), 1u);
    // The case this test is about: OMPL lists fewer properties for an unsolved run.
    ASSERT_LT(unsolved.planner.propertyNames.size(), solved.planner.propertyNames.size());
    const auto solvedValues = byName(solved.planner.propertyNames, solved.planner.runs[0]);
    const auto unsolvedValues = byName(unsolved.planner.propertyNames, unsolved.planner.runs[0]);
    ASSERT_EQ(solvedValues.at("solved BOOLEAN"), "1");
    ASSERT_EQ(unsolvedValues.at("solved BOOLEAN"), "0");

    for (const bool unsolvedFirst : {false, true})
    {
        SCOPED_TRACE(unsolvedFirst ? "unsolved run first" : "solved run first");
        bm::PlannerBlock block = unsolvedFirst ? unsolved.planner : solved.planner;
        bm::appendRuns(block, unsolvedFirst ? solved.planner : unsolved.planner);
        const std::string mergedFile = (dir / (unsolvedFirst ? "merged_b.log" : "merged_a.log")).string();
        bm::writeLog(mergedFile, solved.header, {block}, 2);

        // Read back as a file: the header's property names and each line's values, matched by name.
        const bm::Log merged = bm::readLog(mergedFile);
        ASSERT_EQ(merged.planner.runs.size(), 2u);
        const std::vector<std::string> &names = merged.planner.propertyNames;
        EXPECT_EQ(names.size(), solved.planner.propertyNames.size());
        const auto first = byName(names, merged.planner.runs[0]), second = byName(names, merged.planner.runs[1]);
        const auto &mergedSolved = unsolvedFirst ? second : first;
        const auto &mergedUnsolved = unsolvedFirst ? first : second;
        for (const std::string &name : names)
        {
            EXPECT_EQ(mergedSolved.at(name), solvedValues.at(name)) << name;
            const auto original = unsolvedValues.find(name);
            EXPECT_EQ(mergedUnsolved.at(name), original == unsolvedValues.end() ? "" : original->second) << name;
        }

        // The consumer the logs are for.
        if (std::system("command -v ompl_benchmark_statistics > /dev/null 2>&1") == 0)
        {
            const std::string database = (dir / (unsolvedFirst ? "b.db" : "a.db")).string();
            const std::string command =
                "ompl_benchmark_statistics " + mergedFile + " -d " + database + " > /dev/null 2>&1";
            EXPECT_EQ(std::system(command.c_str()), 0) << command;
        }
    }
}

TEST(BenchmarkLog, ALogWithoutAPlannerCountIsRejectedNamingTheFile)
{
    const ompl_ext::test::ScratchDirectory scratch("ompl_ext_benchmark_log_");
    const fs::path file = scratch.path() / "not_a_log.log";
    std::ofstream(file) << "OMPL version 1.5.2\nexperiment merge\n";
    try
    {
        bm::readLog(file.string());
        ADD_FAILURE() << "no exception";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}
