// ompl_ext_optimize ENV [--initial PATH] [--planner NAME] [--motion-check NAME] [--seed N] [--out FILE]: plan (or read)
// an initial path in an environment file or a MotionBenchMaker request, shorten it by local pursuit, print the
// Summary and write the path (printAsMatrix).
#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/PlannerRegistry.h"
#include "ompl_ext/arm/MotionBenchMakerSetup.h"
#include "ompl_ext/environment/EnvironmentLoader.h"

#include <CLI/CLI.hpp>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace oe = ompl_ext::environment;
    namespace oa = ompl_ext::arm;
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{
        "Shorten a path by local pursuit in an environment (YAML or OMPL.app .cfg) or a MotionBenchMaker request"};
    std::string environmentFile, initialFile, plannerName = "rrtconnect", outFile, motionCheck = "file";
    unsigned int seed = 1;
    double planTime = 5.0, optimizeTime = 10.0, clearance = -1.0;
    bool verbose = false;
    std::string urdf, srdf;
    app.add_option("environment", environmentFile,
                   "environment file (.yaml, .yml or .cfg), or a MotionBenchMaker request (requestNNNN.yaml)")
        ->required();
    app.add_option("--urdf", urdf, "MotionBenchMaker request: the spherised arm (default: the Panda beside it)");
    app.add_option("--srdf", srdf, "MotionBenchMaker request: the arm's SRDF (default: the Panda's beside it)");
    app.add_option("--initial", initialFile,
                   "initial path (printAsMatrix rows); default: the file's initial_path, else plan one");
    // Any registered planner but LocalPursuitPlanner, whose paths are already pursued.
    const std::vector<std::string> names =
        ompl_ext::plannerNames([](const ompl_ext::RegisteredPlanner &p) { return p.name != "localpursuit"; });
    app.add_option("--planner", plannerName, "planner for the initial path")
        ->check(CLI::IsMember(names))
        ->capture_default_str();
    app.add_option("--seed", seed, "seed of OMPL's random numbers")->capture_default_str();
    app.add_option("--plan-time", planTime, "seconds to plan the initial path")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--time", optimizeTime, "seconds allowed for the optimisation")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--out", outFile, "write the optimised path here (default: standard output)");
    app.add_option("--clearance", clearance,
                   "clearance margin δ (default: the environment file's; on an OMPL.app .cfg 1% of the robot's "
                   "narrowest extent, at most half the start's and goal's clearance, halved where --initial needs)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--motion-check", motionCheck,
                   "motion check: the file's own (an OMPL.app .cfg's is the strictest, at its default margin), "
                   "one by name, the strictest the problem has, or OMPL.app's own (omplapp: discrete at 1%, "
                   "δ = 0, not sound)")
        ->check(CLI::IsMember(oe::motionCheckChoices()))
        ->capture_default_str();
    app.add_flag("--verbose", verbose, "show OMPL's log messages");
    CLI11_PARSE(app, argc, argv);

    ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(seed);
    try
    {
        const bool arm = oa::isMotionBenchMakerRequest(environmentFile);
        if (arm && !initialFile.empty())
            throw std::invalid_argument("--initial is not available for a MotionBenchMaker request");
        std::optional<oe::Environment> env;
        og::SimpleSetupPtr setup;
        if (arm)
        {
            oa::MotionBenchMakerSetupOptions options{urdf, srdf, oa::armMotionCheckNamed(motionCheck), std::nullopt};
            if (clearance >= 0.0)
                options.margin = clearance;
            const oa::MotionBenchMakerSetup problem = oa::makeMotionBenchMakerSetup(environmentFile, options);
            std::cerr << "ompl_ext_optimize: motion check " << oa::toString(problem.motionCheck) << ", clearance "
                      << problem.margin << "\n";
            if (const std::string warning = oa::unsoundCheckWarning(problem.motionCheck); !warning.empty())
                std::cerr << "ompl_ext_optimize: " << warning << "\n";
            setup = problem.makeSimpleSetup();
        }
        else
        {
            env = oe::loadEnvironment(environmentFile);
            if (!initialFile.empty())
                env->initialPath = initialFile;
            oe::chooseMotionCheck(*env, motionCheck, clearance);
            const double defaultMargin = env->clearance;
            const bool lowered = oe::fitMarginToInitialPath(*env);
            std::cerr << "ompl_ext_optimize: motion check " << oe::toString(env->motionCheck) << ", clearance "
                      << env->clearance;
            if (lowered)
                std::cerr << " (the default " << defaultMargin << " lowered to where the initial path is valid)";
            std::cerr << "\n";
            if (const std::string warning = oe::unsoundCheckWarning(*env); !warning.empty())
                std::cerr << "ompl_ext_optimize: " << warning << "\n";
            setup = env->makeSimpleSetup();
        }
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();

        og::PathGeometric path(si);
        if (env && !env->initialPath.empty())
            path = env->loadInitialPath(si);
        else
        {
            ob::PlannerPtr planner = ompl_ext::makePlanner(plannerName, si);
            planner->setProblemDefinition(setup->getProblemDefinition());
            planner->setup();
            const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(planTime));
            if (status != ob::PlannerStatus::EXACT_SOLUTION)
            {
                std::cerr << "ompl_ext_optimize: " << plannerName << " found no exact solution in " << planTime
                          << " s (" << status.asString() << ")\n";
                return 2;
            }
            path = *setup->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
        }

        const ompl_ext::LocalPursuit pursuit(si);
        const ompl_ext::LocalPursuit::Summary summary =
            pursuit.optimize(path, ob::timedPlannerTerminationCondition(optimizeTime));
        std::cerr << summary.fullReport() << "\n";
        if (env && !std::isnan(env->referenceLength()))
            std::cerr << "length / reference (" << (env->optimum ? "optimum" : "best known")
                      << "): " << path.length() / env->referenceLength() << "\n";
        if (outFile.empty())
            path.printAsMatrix(std::cout << std::setprecision(17));
        else
        {
            std::ofstream out(outFile);
            if (!out)
            {
                std::cerr << "ompl_ext_optimize: cannot write '" << outFile << "'\n";
                return 1;
            }
            out << std::setprecision(17);
            path.printAsMatrix(out);
        }
        return summary.isSolutionUsable() ? 0 : 3;
    }
    catch (const std::exception &e)
    {
        std::cerr << "ompl_ext_optimize: " << e.what() << "\n";
        return 1;
    }
}
