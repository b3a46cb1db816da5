#ifndef OMPL_EXT_BENCHMARKS_BENCHMARK_LOG_
#define OMPL_EXT_BENCHMARKS_BENCHMARK_LOG_

// OMPL benchmark logs (the .log files ompl::tools::Benchmark writes and ompl_benchmark_statistics reads), as the
// benchmark harness merges them: each run is its own process and writes a one-planner log, and the harness merges
// them into one log per problem.

#include <string>
#include <vector>

namespace ompl_ext::benchmarks
{
    /** \brief One planner's block of an OMPL log. */
    struct PlannerBlock
    {
        std::string name;
        std::vector<std::string> header;  ///< common properties and the run property names
        std::vector<std::string> propertyNames;
        std::vector<std::string> runs;
        std::vector<std::string> progressHeader;  ///< "N progress properties..." and their names
        std::vector<std::string> progressRuns;
    };

    /** \brief A parsed single-planner log: the experiment header (up to the planner count) and the planner's block. */
    struct Log
    {
        std::vector<std::string> header;
        PlannerBlock planner;
    };

    /** \brief Parses a log with one planner block. Throws std::runtime_error (naming \e file) if it has no planner
        count line, std::out_of_range if it ends early. */
    Log readLog(const std::string &file);

    /** \brief Adds \e from's runs to \e block. Each run's log lists only the properties that run has (an unsolved
        run has no solution length, for one), so the block's property names grow to the union and every run's
        values are put under their own names, empty where a run lacks one. */
    void appendRuns(PlannerBlock &block, const PlannerBlock &from);

    /** \brief A run line for a run whose process crashed: status Crash, not solved, the whole time used. */
    std::string crashedRun(const std::vector<std::string> &propertyNames, double timeLimit);

    /** \brief Writes one OMPL log of \e blocks under \e header, with the run count of the whole campaign. */
    void writeLog(const std::string &target, const std::vector<std::string> &header,
                  const std::vector<PlannerBlock> &blocks, unsigned int runs);
}  // namespace ompl_ext::benchmarks

#endif
