// ompl_ext_deadlines ENV... [--runs N] [--seed S] [--out FILE]: how far past its time budget each optimiser entry
// point returns. On every environment, RUNS budgets are drawn log-uniformly from 0.1 to 10 ms; each is given to
// LocalPursuit::optimize (on one of a few raw RRTConnect paths, in turn) and to LocalPursuitPlanner::solve, through
// ompl::base::timedPlannerTerminationCondition, with the caches of ompl_ext's spaces and validators emptied first.
// The motion validator is wrapped to time every check, so that each run also records its longest single motion
// check: the target is that a run returns within its budget plus that. Writes deadlines.csv (one row per run) and
// prints the p50, p99 and largest overshoot per environment and entry point.
#include "ColdCaches.h"
#include "CountingMotionValidator.h"
#include "RawPaths.h"
#include "RunSettings.h"

#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/PlannerRegistry.h"
#include "ompl_ext/environment/EnvironmentLoader.h"

#include <CLI/CLI.hpp>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <vector>

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace oe = ompl_ext::environment;
    namespace bm = ompl_ext::benchmarks;

    constexpr double kLowestBudgetMs = 0.1, kHighestBudgetMs = 10.0;
    /** Raw RRTConnect paths per environment, used in turn, and the time each may take. */
    constexpr unsigned int kRawPaths = 5;
    constexpr double kRawPlanningSeconds = 10.0;

    /** Times every motion check and keeps the longest since the last reset; a CountingMotionValidator, so that
        bm::clearCaches reaches the caches of the check it wraps. */
    class TimingMotionValidator : public bm::CountingMotionValidator
    {
    public:
        using bm::CountingMotionValidator::CountingMotionValidator;

        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            const ompl::time::point start = ompl::time::now();
            const bool valid = bm::CountingMotionValidator::checkMotion(s1, s2);
            longest = std::max(longest, ompl::time::seconds(ompl::time::now() - start));
            return valid;
        }

        bool checkMotion(const ob::State *s1, const ob::State *s2, std::pair<ob::State *, double> &last) const override
        {
            const ompl::time::point start = ompl::time::now();
            const bool valid = bm::CountingMotionValidator::checkMotion(s1, s2, last);
            longest = std::max(longest, ompl::time::seconds(ompl::time::now() - start));
            return valid;
        }

        mutable double longest{0.0};
    };

    double percentile(std::vector<double> values, double p)
    {
        if (values.empty())
            return std::nan("");
        std::sort(values.begin(), values.end());
        const auto index = static_cast<std::size_t>(std::ceil(p * double(values.size()))) - 1;
        return values[std::min(index, values.size() - 1)];
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"How far past its time budget each optimiser entry point returns, on every environment"};
    app.option_defaults()->always_capture_default();
    std::vector<std::string> files;
    std::string out = "results/deadlines.csv";
    unsigned int runs = 1000, seed = 1;
    app.add_option("environments", files, "environment files")->required();
    app.add_option("--runs", runs, "budgets per environment and entry point")->check(CLI::PositiveNumber);
    app.add_option("--seed", seed, "seed of the budgets and of OMPL's random numbers");
    app.add_option("--out", out, "CSV to write");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(seed);
    ompl::RNG rng(seed);

    std::ofstream csv(out);
    if (!csv)
    {
        std::cerr << "ompl_ext_deadlines: cannot write " << out << "\n";
        return 2;
    }
    csv << std::setprecision(10)
        << "environment,entry_point,run,budget_ms,elapsed_ms,overshoot_ms,longest_check_ms,termination,valid\n";
    std::cout << "environment, entry point: overshoot past the budget [ms] p50 / p99 / max; the most by which a run "
                 "exceeded its budget plus its longest motion check [ms]\n";
    for (const std::string &file : files)
    {
        oe::Environment env;
        og::SimpleSetupPtr setup;
        try
        {
            env = oe::loadEnvironment(file);
            setup = env.makeSimpleSetup();
        }
        catch (const std::exception &e)
        {
            std::cerr << "ompl_ext_deadlines: " << e.what() << "\n";
            return 2;
        }
        if (const std::string warning = oe::unsoundCheckWarning(env); !warning.empty())
            std::cerr << "ompl_ext_deadlines: " << env.name << ": " << warning << "\n";
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        auto timing = std::make_shared<TimingMotionValidator>(si, si->getMotionValidator());
        si->setMotionValidator(timing);

        const std::vector<og::PathGeometric> raw = bm::rawRrtConnectPaths(*setup, kRawPaths, kRawPlanningSeconds);
        if (raw.empty())
        {
            std::cerr << "ompl_ext_deadlines: " << env.name << ": RRTConnect found no path\n";
            continue;
        }

        std::map<std::string, std::vector<double>> overshoots, beyondCheck;
        const ompl_ext::LocalPursuit pursuit(si);
        ob::PlannerPtr planner = ompl_ext::makePlanner("localpursuit", si);
        for (unsigned int run = 0; run < runs; ++run)
        {
            const double budgetMs =
                kLowestBudgetMs * std::pow(kHighestBudgetMs / kLowestBudgetMs, rng.uniformReal(0.0, 1.0));
            for (const std::string entry : {"LocalPursuit::optimize", "LocalPursuitPlanner::solve"})
            {
                bm::clearCaches(*si);
                timing->longest = 0.0;
                std::string termination;
                bool valid = false;
                og::PathGeometric path = raw[run % raw.size()];
                const ompl::time::point start = ompl::time::now();
                if (entry == std::string("LocalPursuit::optimize"))
                {
                    const auto summary = pursuit.optimize(path, ob::timedPlannerTerminationCondition(1e-3 * budgetMs));
                    termination = ompl_ext::toString(summary.termination);
                    valid = summary.isSolutionUsable();
                }
                else
                {
                    planner->clear();
                    setup->getProblemDefinition()->clearSolutionPaths();
                    planner->setProblemDefinition(setup->getProblemDefinition());
                    const ob::PlannerStatus status = planner->solve(1e-3 * budgetMs);
                    termination = status.asString();
                    valid = status == ob::PlannerStatus::EXACT_SOLUTION ||
                            status == ob::PlannerStatus::TIMEOUT;  // no path in time is an honest answer
                }
                const double elapsedMs = 1e3 * ompl::time::seconds(ompl::time::now() - start);
                const double overshootMs = elapsedMs - budgetMs, longestMs = 1e3 * timing->longest;
                csv << env.name << ',' << entry << ',' << run << ',' << budgetMs << ',' << elapsedMs << ','
                    << overshootMs << ',' << longestMs << ',' << termination << ',' << valid << '\n';
                overshoots[entry].push_back(overshootMs);
                beyondCheck[entry].push_back(overshootMs - longestMs);
            }
        }
        for (const auto &[entry, values] : overshoots)
            std::cout << std::setw(22) << env.name << ", " << std::setw(26) << entry << ": " << std::setprecision(3)
                      << percentile(values, 0.5) << " / " << percentile(values, 0.99) << " / "
                      << *std::max_element(values.begin(), values.end()) << "; "
                      << *std::max_element(beyondCheck[entry].begin(), beyondCheck[entry].end()) << std::endl;
    }
    bm::RunSettings(app)
        .set("lowest_budget_ms", kLowestBudgetMs)
        .set("highest_budget_ms", kHighestBudgetMs)
        .set("raw_paths", kRawPaths)
        .set("raw_planning_seconds", kRawPlanningSeconds)
        .writeBeside(out);
    return 0;
}
