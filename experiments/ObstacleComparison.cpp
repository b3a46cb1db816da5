// Optimiser comparison among obstacles (docs/collision.md): on each environment, the
// same raw RRTConnect paths (or, with --initial, one given path) are shortened by PathSimplifier::simplifyMax,
// LocalPursuit and shortcut-then-pursuit (simplifyMax, then LocalPursuit, which never lengthens, so it is never longer
// than simplifyMax), side by side in one run, under the environment's own motion check. Every output is then re-checked
// under the strictest check the problem has (exact for point/disc robots among primitives, else certified), since
// discrete checks let paths cut corners, and by an independent fine check (FineCollisionCheck: FCL collision of solid
// primitives at 50 samples per resolution step). For LocalPursuit it also records when its anytime iterates first
// reached simplifyMax's length on the same raw path. Writes obstacle_comparison.csv.
#include "ColdCaches.h"
#include "CountingMotionValidator.h"
#include "FineCollisionCheck.h"
#include "RunSettings.h"
#include "VisibilityGraph.h"

#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/environment/EnvironmentLoader.h"

#include <CLI/CLI.hpp>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

using namespace ompl_ext;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    namespace oe = ompl_ext::environment;
    namespace oc = ompl_ext::collision;
    namespace fs = std::filesystem;

    /** Seconds RRTConnect may take for a raw path. */
    constexpr double kRawPlanningSeconds = 10.0;
    /** The independent re-check's samples per resolution step of a motion. */
    constexpr unsigned int kFineSamplesPerStep = ompl_ext::reference::FineCollisionCheck::kDefaultSamplesPerSegment;
    /** clearance_cost.csv: the margins, as multiples of the environment's, at which the optimum is computed. */
    const std::vector<double> kClearanceCostFactors{0.0, 0.5, 1.0, 2.0, 5.0};

    using Optimizer = std::function<void(og::PathGeometric &)>;

    /** \e path's states on \e si (the same state layout), so that check() uses si's validators. */
    og::PathGeometric onSpace(const ob::SpaceInformationPtr &si, const og::PathGeometric &path)
    {
        og::PathGeometric copy(si);
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            copy.append(path.getState(i));
        return copy;
    }

    /** What the command line asks for. */
    struct Settings
    {
        std::vector<std::string> files;
        std::string out{"results/obstacle_comparison.csv"};
        unsigned int runs{20};
        std::uint_fast32_t seed{1};
        double timeLimit{10.0}, clearance{-1.0};
        std::string check{"file"};
        std::string initial;  ///< a path to start every run from instead of RRTConnect's (one environment only)
    };

    /** A point robot in R² among boxes and polygons: the visibility graph gives the optimum. */
    bool hasVisibilityGraphOptimum(const oe::Environment &env)
    {
        return env.spaceType == oe::SpaceType::R2 && env.robot.type == oc::PlanarRobot::Type::POINT &&
               !env.obstacles.empty() && std::all_of(env.obstacles.begin(), env.obstacles.end(), [](const auto &o) {
                   return std::holds_alternative<oc::Box>(o) || std::holds_alternative<oc::Polygon>(o);
               });
    }

    /** What the margin costs in length: the visibility-graph optimum at 0, ½, 1, 2 and 5 times the margin. */
    void writeClearanceCost(const oe::Environment &env, std::ostream &cost)
    {
        for (const double factor : kClearanceCostFactors)
        {
            const ompl_ext::reference::VisibilityGraph graph(env.obstacles, env.low, env.high, 1e-9,
                                                             factor * env.clearance);
            cost << env.name << ',' << factor * env.clearance << ','
                 << ompl_ext::reference::VisibilityGraph::length(
                        graph.shortestPath({env.start[0], env.start[1]}, {env.goal[0], env.goal[1]}))
                 << '\n';
        }
    }

    /** The problem in \e file with the command line's motion check and margin. */
    oe::Environment loadProblem(const Settings &settings, const std::string &file, std::ostream &cost)
    {
        oe::Environment env = oe::loadEnvironment(file);
        if (hasVisibilityGraphOptimum(env) && env.clearance > 0.0)
            writeClearanceCost(env, cost);
        oe::chooseMotionCheck(env, settings.check, settings.clearance);
        if (!settings.initial.empty())
        {
            env.initialPath = settings.initial;
            const double defaultMargin = env.clearance;
            if (oe::fitMarginToInitialPath(env))
                std::cerr << "ompl_ext_compare_obstacles: " << env.name << ": the default margin " << defaultMargin
                          << " lowered to " << env.clearance << ", where the initial path is valid" << std::endl;
        }
        if (const std::string warning = oe::unsoundCheckWarning(env); !warning.empty())
            std::cerr << "ompl_ext_compare_obstacles: " << env.name << ": " << warning << std::endl;
        return env;
    }

    /** settings.runs raw RRTConnect attempts on \e env (or settings.initial, the same path every run), each path
        optimised by every method, one CSV row per method and path; returns how many attempts found a path (a run in
        which RRTConnect finds none within kRawPlanningSeconds is reported and left out, so a row may count fewer
        paths). */
    unsigned int compareOnProblem(const Settings &settings, const oe::Environment &env, std::ostream &csv)
    {
        const og::SimpleSetupPtr setup = env.makeSimpleSetup();
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        auto counter = std::make_shared<benchmarks::CountingMotionValidator>(si, si->getMotionValidator());
        si->setMotionValidator(counter);

        // The strictest check this problem has, on its own SpaceInformation (same state layout).
        oe::Environment strictEnv = env;
        strictEnv.motionCheck = oe::strictestMotionCheck(env);
        const ob::SpaceInformationPtr strict = strictEnv.makeSimpleSetup()->getSpaceInformation();
        // The same at half the margin: what a discrete check at δ must at least keep.
        oe::Environment strictHalfEnv = strictEnv;
        strictHalfEnv.setClearance(0.5 * env.clearance);
        const ob::SpaceInformationPtr strictHalf = strictHalfEnv.makeSimpleSetup()->getSpaceInformation();

        const reference::FineCollisionCheck fine(env, si, kFineSamplesPerStep);

        og::PathSimplifier simplifier(si);
        // LocalPursuit's anytime iterates: when did one first reach simplifyMax's length on this raw path?
        double simplifyMaxLength = 0.0, secondsToSimplifyMax = std::nan("");
        ompl::time::point pursuitStart = ompl::time::now();
        LocalPursuit::Options options;
        options.iterationCallback = [&](const og::PathGeometric &p) {
            if (std::isnan(secondsToSimplifyMax) && p.length() <= simplifyMaxLength)
                secondsToSimplifyMax = ompl::time::seconds(ompl::time::now() - pursuitStart);
            return ompl_ext::CallbackReturn::CONTINUE;
        };
        const LocalPursuit pursuit(si, options);
        const auto ptc = [&] { return ob::timedPlannerTerminationCondition(settings.timeLimit); };
        const std::vector<std::pair<std::string, Optimizer>> methods{
            {"simplifyMax", [&](og::PathGeometric &p) { simplifier.simplifyMax(p); }},
            {"LocalPursuit", [&](og::PathGeometric &p) { pursuit.optimize(p, ptc()); }},
            {"simplifyMax+LocalPursuit",
             [&](og::PathGeometric &p) {
                 simplifier.simplifyMax(p);
                 pursuit.optimize(p, ptc());
             }},
        };
        const auto optimizeAll = [&](unsigned int run, const og::PathGeometric &raw) {
            for (const auto &[name, optimize] : methods)
            {
                og::PathGeometric path = raw;
                counter->count = 0;
                secondsToSimplifyMax = std::nan("");
                benchmarks::clearCaches(*si);
                const ompl::time::point start = ompl::time::now();
                pursuitStart = start;
                optimize(path);
                const double seconds = ompl::time::seconds(ompl::time::now() - start);
                const unsigned long checks = counter->count;
                csv << env.name << ',' << run << ',' << name << ',' << oe::toString(env.motionCheck) << ','
                    << oe::toString(strictEnv.motionCheck) << ',' << raw.length() << ',' << path.length() << ','
                    << path.getStateCount() << ',' << (env.optimum ? *env.optimum : std::nan("")) << ',' << seconds
                    << ',' << checks << ',' << path.check() << ',' << onSpace(strict, path).check() << ','
                    << fine.pathIsFree(path) << ',' << env.clearance << ',' << onSpace(strictHalf, path).check() << ','
                    << (name == "LocalPursuit" && path.length() <= simplifyMaxLength ?
                            (std::isnan(secondsToSimplifyMax) ? seconds : secondsToSimplifyMax) :
                            std::nan(""))
                    << '\n';
                if (name == "simplifyMax")
                    simplifyMaxLength = path.length();
            }
        };
        unsigned int compared = 0;
        std::optional<og::PathGeometric> initialPath;
        if (!settings.initial.empty())
        {
            oe::Environment given = env;
            given.initialPath = settings.initial;
            initialPath = given.loadInitialPath(si);  // throws, naming the file and row, if it is not valid here
        }
        for (unsigned int run = 0; run < settings.runs; ++run)
        {
            if (initialPath)
            {
                ++compared;
                optimizeAll(run, *initialPath);
                continue;
            }
            auto planner = std::make_shared<og::RRTConnect>(si);
            planner->setProblemDefinition(setup->getProblemDefinition());
            planner->setup();
            setup->getProblemDefinition()->clearSolutionPaths();
            if (planner->solve(ob::timedPlannerTerminationCondition(kRawPlanningSeconds)) !=
                ob::PlannerStatus::EXACT_SOLUTION)
            {
                std::cerr << env.name << ": RRTConnect found no path in run " << run << ", left out" << std::endl;
                continue;
            }
            ++compared;
            optimizeAll(run, *setup->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>());
        }
        return compared;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Compare LocalPursuit with PathSimplifier among obstacles, on the same raw RRTConnect paths"};
    app.option_defaults()->always_capture_default();
    Settings settings;
    app.add_option("environments", settings.files, "environment files")->required()->check(CLI::ExistingFile);
    app.add_option("--out", settings.out, "CSV file to write")->capture_default_str();
    app.add_option("--runs", settings.runs, "raw paths per environment")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--seed", settings.seed, "seed of OMPL's random numbers")->capture_default_str();
    app.add_option("--time", settings.timeLimit, "seconds allowed per optimisation")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--clearance", settings.clearance, "clearance margin δ (default: the environment file's)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--motion-check", settings.check,
                   "motion check for the optimisers: the file's own, one for all, or the strictest the problem has")
        ->check(CLI::IsMember(oe::motionCheckChoices()))
        ->capture_default_str();
    app.add_option("--initial", settings.initial,
                   "start every run from this path (printAsMatrix rows) instead of an RRTConnect path; one environment")
        ->check(CLI::ExistingFile);
    CLI11_PARSE(app, argc, argv);
    if (!settings.initial.empty() && settings.files.size() != 1)
    {
        std::cerr << "--initial needs exactly one environment, got " << settings.files.size() << std::endl;
        return 2;
    }
    ompl::RNG::setSeed(settings.seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const fs::path out(settings.out);
    if (out.has_parent_path())
        fs::create_directories(out.parent_path());

    benchmarks::RunSettings run(app);
    run.set("raw_planner", "RRTConnect")
        .set("raw_planning_seconds", kRawPlanningSeconds)
        .set("fine_samples_per_step", kFineSamplesPerStep)
        .set("clearance_cost_factors", kClearanceCostFactors)
        .set("inflated_arc_segments", oc::kInflatedArcSegments);
    run.writeBeside(out.string());
    std::ofstream csv(out);
    csv << std::setprecision(10)
        << "problem,run,method,motion_check,strict_check,initial_length,final_length,final_states,optimum,seconds,"
           "motion_checks,valid,valid_strict,valid_fine,clearance,valid_strict_half,seconds_to_simplifymax\n";
    // What the margin costs in length, where the visibility graph gives the optimum (point robots in R² among
    // boxes and polygons): clearance_cost.csv beside the output, if any problem has such an optimum.
    std::ostringstream cost;
    cost << std::setprecision(12);
    for (const std::string &file : settings.files)
    {
        try
        {
            const oe::Environment env = loadProblem(settings, file, cost);
            const unsigned int compared = compareOnProblem(settings, env, csv);
            std::cout << env.name << ": " << compared << " of " << settings.runs << " raw paths compared" << std::endl;
            if (compared == 0)
                return 1;
        }
        catch (const std::exception &e)
        {
            std::cerr << "ompl_ext_compare_obstacles: " << e.what() << std::endl;
            return 1;
        }
    }
    if (!cost.str().empty())
    {
        const fs::path costFile = fs::path(out).replace_filename("clearance_cost.csv");
        std::ofstream(costFile) << "problem,clearance,optimum\n" << cost.str();
        run.writeBeside(costFile.string());
    }
    return 0;
}
