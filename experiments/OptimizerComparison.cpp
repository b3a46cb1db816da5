// Optimiser comparison v1 (the open-space half of the optimiser comparison): the same raw RRTConnect paths on the
// obstacle-free problems, each shortened by PathSimplifier's methods and by LocalPursuit, side by side in one run; the
// same on spaces an OMPL user brings (R³, R⁷ and a compound space among balls, OMPL's discrete motion check), with an
// independent re-check; plus the cost of each optimiser against the input path's size. Writes
// optimizer_comparison.csv, spaces_comparison.csv and scaling.csv.
#include "ColdCaches.h"
#include "CountingMotionValidator.h"
#include "Problems.h"

#include "ompl_ext/LocalPursuit.h"

#include "RunSettings.h"

#include <CLI/CLI.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>

using namespace ompl_ext;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** LocalPursuit(fixed), the paper's regime: the separation is this fraction of the input's length... */
    constexpr double kFixedSeparationFraction = 0.1;
    /** ...and the step this fraction of the separation. */
    constexpr double kFixedStepFraction = 0.1;
    /** Seconds RRTConnect may take for a raw path. */
    constexpr double kRawPlanningSeconds = 5.0;
    /** Input sizes of the scaling run; from kSingleRepetitionStates states on, each optimiser runs once. */
    const std::vector<unsigned int> kScalingStates{10, 30, 100, 300, 1000, 3000, 10000};
    constexpr unsigned int kSingleRepetitionStates = 3000;

    /** Shortens a path in place; returns the seconds it spent validating its input (0 if it does not). */
    using Optimizer = std::function<double(og::PathGeometric &)>;

    struct Method
    {
        std::string name;
        std::function<Optimizer(const ob::SpaceInformationPtr &)> make;
    };

    const std::vector<Method> &methods()
    {
        static const std::vector<Method> all{
            {"shortcutPath",
             [](const ob::SpaceInformationPtr &si) {
                 auto ps = std::make_shared<og::PathSimplifier>(si);
                 return Optimizer([ps](og::PathGeometric &p) {
                     ps->shortcutPath(p);
                     return 0.0;
                 });
             }},
            {"reduceVertices",
             [](const ob::SpaceInformationPtr &si) {
                 auto ps = std::make_shared<og::PathSimplifier>(si);
                 return Optimizer([ps](og::PathGeometric &p) {
                     ps->reduceVertices(p);
                     return 0.0;
                 });
             }},
            {"simplifyMax",
             [](const ob::SpaceInformationPtr &si) {
                 auto ps = std::make_shared<og::PathSimplifier>(si);
                 return Optimizer([ps](og::PathGeometric &p) {
                     ps->simplifyMax(p);
                     return 0.0;
                 });
             }},
            {"LocalPursuit",
             [](const ob::SpaceInformationPtr &si) {
                 auto lp = std::make_shared<LocalPursuit>(si);
                 return Optimizer([lp](og::PathGeometric &p) { return lp->optimize(p).inputCheckSeconds; });
             }},
            {"LocalPursuit(fixed)",
             [](const ob::SpaceInformationPtr &si) {
                 return Optimizer([si](og::PathGeometric &p) {
                     LocalPursuit::Options options;
                     options.separation = kFixedSeparationFraction * p.length();
                     options.step = kFixedStepFraction * options.separation;
                     options.maxIterations = 1000;
                     options.relativeTolerance = 1e-6;
                     return LocalPursuit(si, options).optimize(p).inputCheckSeconds;
                 });
             }},
        };
        return all;
    }

    struct Timing
    {
        double seconds;              ///< median wall time
        double inputCheckSeconds;    ///< median time the optimiser spent validating its input
        unsigned long motionChecks;  ///< motion checks of the first run (with a counter; else 0)
    };

    double median(std::vector<double> values)
    {
        std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
        return values[values.size() / 2];
    }

    /** Times \e repeats runs of \e optimize on copies of \e input; \e result gets the first run's path, and
        \e counter (if given, the space's motion validator) counts that run's motion checks. */
    Timing timeOptimizer(const Optimizer &optimize, const og::PathGeometric &input, unsigned int repeats,
                         og::PathGeometric &result, const benchmarks::CountingMotionValidator *counter = nullptr)
    {
        std::vector<double> seconds, checking;
        unsigned long motionChecks = 0;
        for (unsigned int r = 0; r < repeats; ++r)
        {
            og::PathGeometric path = input;
            const unsigned long checksBefore = counter != nullptr ? counter->count : 0;
            benchmarks::clearCaches(*input.getSpaceInformation());
            const ompl::time::point start = ompl::time::now();
            checking.push_back(optimize(path));
            seconds.push_back(ompl::time::seconds(ompl::time::now() - start));
            if (r == 0)
            {
                result = path;
                motionChecks = counter != nullptr ? counter->count - checksBefore : 0;
            }
        }
        return {median(seconds), median(checking), motionChecks};
    }

    /** A raw (unsimplified) RRTConnect path from \e start to \e goal. */
    bool planRaw(const ob::SpaceInformationPtr &si, const ob::ScopedState<> &start, const ob::ScopedState<> &goal,
                 og::PathGeometric &path)
    {
        og::SimpleSetup ss(si);
        ss.setStartAndGoalStates(start, goal);
        ss.setPlanner(std::make_shared<og::RRTConnect>(si));
        if (ss.solve(kRawPlanningSeconds) != ob::PlannerStatus::EXACT_SOLUTION)
            return false;
        path = ss.getSolutionPath();
        return true;
    }

    /** A zig-zag path of \e n states from (0, 0) to (3.75, 0.75) (paper_r2's ends), y random in [-1.5, 2.5]. */
    og::PathGeometric zigzag(const ob::SpaceInformationPtr &si, unsigned int n, ompl::RNG &rng)
    {
        og::PathGeometric path(si);
        ob::ScopedState<> s(si->getStateSpace());
        for (unsigned int i = 0; i < n; ++i)
        {
            const double t = double(i) / (n - 1);
            s[0] = 3.75 * t;
            s[1] = (i == 0 || i + 1 == n) ? 0.75 * t : rng.uniformReal(-1.5, 2.5);
            path.append(s.get());
        }
        return path;
    }

    /** Gets one row of the comparison: the run, the optimiser's name, the raw path, its result and the timing. */
    using RowWriter = std::function<void(unsigned int run, const std::string &method, const og::PathGeometric &raw,
                                         const og::PathGeometric &result, const Timing &timing)>;

    /** On \e runs raw RRTConnect paths from \e start to \e goal, times every optimiser (counting motion checks with
        \e counter, if given) and hands each result to \e write; false, naming \e problem, if RRTConnect finds none. */
    bool compareOnRawPaths(const std::string &problem, const ob::SpaceInformationPtr &si,
                           const ob::ScopedState<> &start, const ob::ScopedState<> &goal,
                           const std::vector<std::pair<std::string, Optimizer>> &optimizers, unsigned int runs,
                           unsigned int repeats, const benchmarks::CountingMotionValidator *counter,
                           const RowWriter &write)
    {
        for (unsigned int run = 0; run < runs; ++run)
        {
            og::PathGeometric raw(si);
            if (!planRaw(si, start, goal, raw))
            {
                std::cerr << problem << ": RRTConnect found no path in run " << run << std::endl;
                return false;
            }
            for (const auto &[name, optimize] : optimizers)
            {
                og::PathGeometric result(si);
                write(run, name, raw, result, timeOptimizer(optimize, raw, repeats, result, counter));
            }
        }
        std::cout << problem << ": " << runs << " raw paths compared" << std::endl;
        return true;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Compare LocalPursuit with PathSimplifier on the same raw RRTConnect paths"};
    app.option_defaults()->always_capture_default();
    std::string outDir = "results";
    unsigned int runs = 20;
    unsigned int repeats = 5;
    std::uint_fast32_t seed = 1;
    app.add_option("--out", outDir, "directory for optimizer_comparison.csv, spaces_comparison.csv and scaling.csv");
    app.add_option("--runs", runs, "raw paths per problem")->check(CLI::PositiveNumber);
    app.add_option("--repeats", repeats, "timed repetitions of each optimiser on each path (median kept)")
        ->check(CLI::PositiveNumber);
    app.add_option("--seed", seed, "seed of OMPL's random number generator");
    CLI11_PARSE(app, argc, argv);
    ompl::RNG::setSeed(seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::filesystem::create_directories(outDir);
    benchmarks::RunSettings settings(app);
    settings.set("raw_planner", "RRTConnect")
        .set("raw_planning_seconds", kRawPlanningSeconds)
        .set("fixed_separation_fraction", kFixedSeparationFraction)
        .set("fixed_step_fraction", kFixedStepFraction)
        .set("scaling_states", kScalingStates)
        .set("single_repetition_states", kSingleRepetitionStates);
    settings.writeBeside(outDir + "/optimizer_comparison.csv");
    settings.writeBeside(outDir + "/scaling.csv");
    settings.set("user_space_margin", benchmarks::kUserSpaceMargin)
        .set("user_space_check_step", benchmarks::kUserSpaceCheckStep);
    settings.writeBeside(outDir + "/spaces_comparison.csv");

    std::ofstream out(outDir + "/optimizer_comparison.csv");
    out << std::setprecision(10)
        << "problem,run,method,initial_length,initial_states,final_length,final_states,optimum,seconds,"
           "input_check_seconds,valid\n";
    for (const benchmarks::Problem &problem : benchmarks::openSpaceProblems())
    {
        std::vector<std::pair<std::string, Optimizer>> optimizers;
        for (const Method &m : methods())
            optimizers.emplace_back(m.name, m.make(problem.si));
        const auto write = [&](unsigned int run, const std::string &name, const og::PathGeometric &raw,
                               const og::PathGeometric &result, const Timing &timing) {
            out << problem.name << ',' << run << ',' << name << ',' << raw.length() << ',' << raw.getStateCount() << ','
                << result.length() << ',' << result.getStateCount() << ',' << problem.optimum << ',' << timing.seconds
                << ',' << timing.inputCheckSeconds << ',' << result.check() << '\n';
        };
        if (!compareOnRawPaths(problem.name, problem.si, problem.start, problem.goal, optimizers, runs, repeats,
                               nullptr, write))
            return 1;
    }

    // Cost against input size, on R² without obstacles.
    std::ofstream scaling(outDir + "/scaling.csv");
    scaling << std::setprecision(10) << "method,states,seconds,final_length,optimum\n";
    const benchmarks::Problem r2 = benchmarks::paperR2();
    ompl::RNG rng(seed);
    for (const unsigned int n : kScalingStates)
    {
        const og::PathGeometric input = zigzag(r2.si, n, rng);
        const double optimum = r2.si->distance(input.getState(0), input.getState(n - 1));
        for (const Method &m : methods())
        {
            og::PathGeometric result(r2.si);
            const Timing timing =
                timeOptimizer(m.make(r2.si), input, n >= kSingleRepetitionStates ? 1 : repeats, result);
            scaling << m.name << ',' << n << ',' << timing.seconds << ',' << result.length() << ',' << optimum << '\n';
        }
    }
    std::cout << "scaling written" << std::endl;

    // Spaces a user brings: simplifyMax and LocalPursuit under the user's own discrete check, re-checked independently.
    std::ofstream spaces(outDir + "/spaces_comparison.csv");
    spaces << std::setprecision(10)
           << "problem,run,method,initial_length,initial_states,final_length,final_states,seconds,motion_checks,valid,"
              "valid_independent\n";
    for (const benchmarks::UserSpaceProblem &problem : benchmarks::userSpaceProblems(seed))
    {
        auto counter =
            std::make_shared<benchmarks::CountingMotionValidator>(problem.si, problem.si->getMotionValidator());
        problem.si->setMotionValidator(counter);
        std::vector<std::pair<std::string, Optimizer>> optimizers;
        for (const Method &m : methods())
            if (m.name == "simplifyMax" || m.name == "LocalPursuit")
                optimizers.emplace_back(m.name, m.make(problem.si));
        const auto write = [&](unsigned int run, const std::string &name, const og::PathGeometric &raw,
                               const og::PathGeometric &result, const Timing &timing) {
            spaces << problem.name << ',' << run << ',' << name << ',' << raw.length() << ',' << raw.getStateCount()
                   << ',' << result.length() << ',' << result.getStateCount() << ',' << timing.seconds << ','
                   << timing.motionChecks << ',' << result.check() << ',' << problem.independentlyValid(result) << '\n';
        };
        if (!compareOnRawPaths(problem.name, problem.si, problem.start, problem.goal, optimizers, runs, repeats,
                               counter.get(), write))
            return 1;
    }
    return 0;
}
