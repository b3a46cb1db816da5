// ompl_ext_benchmark: runs ompl::tools::Benchmark on environment files for a list of planners and writes one
// OMPL .log per problem (results/logs/PROBLEM.log), ready for ompl_benchmark_statistics / Planner Arena, and
// each run's final path (results/logs/paths/PROBLEM.PLANNER.RUN.path) for the report's pictures.
//
// Every run of every planner is its own child process (fork), so a planner that crashes or aborts (BIT* under
// the progress thread, an OMPL assertion) costs only that run, which is recorded with status "Crash". The
// child seeds OMPL's generator from --seed and the run's index, so the same seed gives the same runs. The
// units (problem, planner, run) can be split with --shard i/n; shards write PROBLEM.shardI.log, which
// `ompl_benchmark_statistics -a` merges into one database; --jobs N runs N processes at a time on one machine.
// Planner parameters are set with --param planner.name=value (OMPL's ParamSet names, e.g. rrtstar.range=0.5).
// For the harness's own test, the environment variable OMPL_EXT_BENCHMARK_ABORT=planner/run aborts that run.
#include "BenchmarkLog.h"

#include "ompl_ext/LocalPursuitPlanner.h"
#include "ompl_ext/PlannerRegistry.h"
#include "ompl_ext/arm/MotionBenchMakerSetup.h"
#include "ompl_ext/environment/EnvironmentLoader.h"

#include <CLI/CLI.hpp>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

namespace
{
    namespace fs = std::filesystem;
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace oe = ompl_ext::environment;
    using ompl_ext::benchmarks::Log;
    using ompl_ext::benchmarks::PlannerBlock;

    /** Harness configurations beyond the registry's planners: LocalPursuitPlanner seeded by simplified RRTConnect
        paths (kSimplifiedSeed), and seeded by planner X (kSeedPrefix + X: localpursuit_rrtconnect, the fresh
        RRTConnect seeds, or an asymptotically optimal planner resumed in slices, e.g. localpursuit_bitstar). */
    const std::string kSimplifiedSeed = "localpursuit_simplify";
    const std::string kSeedPrefix = "localpursuit_";

    /** The default comparison: RRTConnect, the asymptotically optimal planners and our planner's seedings (its
        default, fresh RRTConnect seeds, and those simplified). */
    const std::vector<std::string> kDefaultPlanners{
        "rrtconnect", "rrtstar",      "informedrrtstar",          "bitstar",      "abitstar",
        "aitstar",    "localpursuit", kSeedPrefix + "rrtconnect", kSimplifiedSeed};

    /** The seed planner a configuration names (localpursuit_X), or empty. */
    std::string seedPlannerOf(const std::string &name)
    {
        if (name == kSimplifiedSeed)
            return "rrtconnect";
        return name.rfind(kSeedPrefix, 0) == 0 ? name.substr(kSeedPrefix.size()) : std::string();
    }

    /** Every name --planners accepts: the registry's, kSimplifiedSeed, localpursuit_rrtconnect and one
        localpursuit_X per asymptotically optimal planner X. */
    std::vector<std::string> harnessPlannerNames()
    {
        std::vector<std::string> names = ompl_ext::plannerNames();
        names.push_back(kSimplifiedSeed);
        names.push_back(kSeedPrefix + "rrtconnect");
        for (const std::string &optimal :
             ompl_ext::plannerNames([](const ompl_ext::RegisteredPlanner &p) { return p.asymptoticallyOptimal; }))
            names.push_back(kSeedPrefix + optimal);
        return names;
    }

    /** The planner's name in the logs. */
    std::string logName(const std::string &name)
    {
        if (name == kSimplifiedSeed)
            return "LocalPursuitPlanner_simplify";
        if (const std::string seed = seedPlannerOf(name); !seed.empty())
            return "LocalPursuitPlanner_" + ompl_ext::registeredPlanner(seed).displayName;
        return ompl_ext::registeredPlanner(name).displayName;
    }

    /** A planner by its command-line name, named as in the logs. */
    ob::PlannerPtr makePlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        const std::string seedPlanner = seedPlannerOf(name);
        ob::PlannerPtr planner = ompl_ext::makePlanner(seedPlanner.empty() ? name : "localpursuit", si);
        if (!seedPlanner.empty())
            planner->as<ompl_ext::LocalPursuitPlanner>()->setSeedPlanner(seedPlanner);
        if (name == kSimplifiedSeed)
            planner->as<ompl_ext::LocalPursuitPlanner>()->setSimplifySeed(true);
        if (name == "bitstar" || name == "abitstar" || name == "aitstar")
        {
            // These planners' vertex and edge counts are read from their own data structures while they plan,
            // which is not thread-safe under the benchmark's progress thread: keep only the best cost.
            auto &properties =
                const_cast<ob::Planner::PlannerProgressProperties &>(planner->getPlannerProgressProperties());
            for (auto it = properties.begin(); it != properties.end();)
                it = it->first.rfind("best cost", 0) == 0 ? std::next(it) : properties.erase(it);
        }
        planner->setName(logName(name));
        return planner;
    }

    struct Shard
    {
        unsigned int index{0}, count{1};
    };

    /** Planner parameters from --param: planner → (name, value). */
    using PlannerParams = std::map<std::string, std::vector<std::pair<std::string, std::string>>>;

    /** What the command line asks for. */
    struct Settings
    {
        std::vector<std::string> files;
        std::vector<std::string> planners = kDefaultPlanners;
        double timeLimit{1.0}, memoryLimit{4096.0}, progressInterval{0.05}, clearance{-1.0};
        unsigned int runs{10}, seed{1}, jobs{1};
        std::string shardText{"0/1"}, out{"results/logs"}, check{"file"};
        std::vector<std::string> paramTexts;
        Shard shard;
        PlannerParams plannerParams;
    };

    /** One planner run of one problem, run in its own process. */
    struct Unit
    {
        std::string planner;
        unsigned int run;
        unsigned long index;  ///< over all problems, planners and runs: selects the shard and the seed
        std::string log;      ///< the run's own .log (and .path) in the scratch directory
    };

    /** What a problem's units left: planner → (run, log) for those that finished, and the runs that crashed. */
    struct UnitResults
    {
        std::map<std::string, std::vector<std::pair<unsigned int, std::string>>> logs;
        std::map<std::string, std::vector<unsigned int>> crashes;
    };

    [[noreturn]] void usageError(const std::string &message)
    {
        std::cerr << "ompl_ext_benchmark: " << message << "\n";
        std::exit(2);
    }

    Shard parseShard(const std::string &text)
    {
        const std::string problem = "--shard must be i/n with 0 <= i < n, got '" + text + "'";
        const auto slash = text.find('/');
        if (slash == std::string::npos)
            usageError(problem);
        Shard shard;
        try
        {
            shard = {static_cast<unsigned int>(std::stoul(text.substr(0, slash))),
                     static_cast<unsigned int>(std::stoul(text.substr(slash + 1)))};
        }
        catch (const std::exception &)
        {
            usageError(problem);
        }
        if (shard.count == 0 || shard.index >= shard.count)
            usageError(problem);
        return shard;
    }

    /** "planner.name=value" texts by planner; the planner must be one --planners accepts. */
    PlannerParams parsePlannerParams(const std::vector<std::string> &texts)
    {
        const std::vector<std::string> known = harnessPlannerNames();
        PlannerParams params;
        for (const std::string &text : texts)
        {
            const auto dot = text.find('.'), equals = text.find('=');
            if (dot == std::string::npos || equals == std::string::npos || equals < dot)
                usageError("--param must be planner.name=value, got '" + text + "'");
            const std::string planner = text.substr(0, dot);
            if (std::find(known.begin(), known.end(), planner) == known.end())
                usageError("--param " + text + ": unknown planner '" + planner +
                           "' (known: " + CLI::detail::join(known, ", ") + ")");
            params[planner].emplace_back(text.substr(dot + 1, equals - dot - 1), text.substr(equals + 1));
        }
        return params;
    }

    /** \brief One problem of the harness under the settings' motion check and margin, and how to set it up. */
    struct Problem
    {
        std::string name;     ///< the log's name: the environment file's stem, or a request's scene and number
        std::string check;    ///< the motion check's name
        double clearance{0};  ///< the margin δ it runs at
        std::string warning;  ///< one line if the check is not sound, else empty
        /** The SimpleSetup. Only a unit's process calls it: a SimpleSetup draws OMPL's random seeds, which the
            parent must not do before it forks the seeded units. */
        std::function<og::SimpleSetupPtr()> setUp;
    };

    /** \brief \e file (an environment file or a MotionBenchMaker request) as \e settings ask. */
    Problem loadProblem(const Settings &settings, const std::string &file)
    {
        if (ompl_ext::arm::isMotionBenchMakerRequest(file))
        {
            ompl_ext::arm::MotionBenchMakerSetupOptions options;
            options.motionCheck = ompl_ext::arm::armMotionCheckNamed(settings.check);
            if (settings.clearance >= 0.0)
                options.margin = settings.clearance;
            const auto arm = std::make_shared<const ompl_ext::arm::MotionBenchMakerSetup>(
                ompl_ext::arm::makeMotionBenchMakerSetup(file, options));
            return {"panda_" + arm->name, ompl_ext::arm::toString(arm->motionCheck), arm->margin,
                    ompl_ext::arm::unsoundCheckWarning(arm->motionCheck), [arm] { return arm->makeSimpleSetup(); }};
        }
        auto env = std::make_shared<oe::Environment>(oe::loadEnvironment(file));
        oe::chooseMotionCheck(*env, settings.check, settings.clearance);
        return {fs::path(file).stem().string(), oe::toString(env->motionCheck), env->clearance,
                oe::unsoundCheckWarning(*env), [env] { return env->makeSimpleSetup(); }};
    }

    /** Checks every parameter against a planner built on the first problem, in a child process: building a
        planner starts OMPL's generator, which then could not be seeded. Exits with a message on the first
        unknown parameter or rejected value. */
    void checkPlannerParams(const Settings &settings)
    {
        if (settings.plannerParams.empty())
            return;
        std::cout.flush();
        const pid_t pid = fork();
        if (pid == 0)
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            const og::SimpleSetupPtr setup = loadProblem(settings, settings.files.front()).setUp();
            for (const auto &[planner, params] : settings.plannerParams)
            {
                const ob::PlannerPtr probe = makePlanner(planner, setup->getSpaceInformation());
                for (const auto &[name, value] : params)
                    if (!probe->params().hasParam(name) || !probe->params().setParam(name, value))
                    {
                        std::vector<std::string> known;
                        probe->params().getParamNames(known);
                        std::cerr << "ompl_ext_benchmark: --param " << planner << "." << name << "=" << value << ": "
                                  << (probe->params().hasParam(name) ?
                                          planner + " rejects value '" + value + "' for '" + name + "'" :
                                          planner + " has no parameter '" + name +
                                              "'; it has: " + CLI::detail::join(known, ", "))
                                  << "\n";
                        _exit(2);
                    }
            }
            _exit(0);
        }
        int status = 0;
        waitpid(pid, &status, 0);
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
            std::exit(2);
    }

    /** The units of \e problem this shard runs; \e next is the running unit index over all problems. */
    std::vector<Unit> unitsOf(const Settings &settings, const std::string &problem, const fs::path &scratch,
                              unsigned long &next)
    {
        std::vector<Unit> units;
        for (const std::string &planner : settings.planners)
            for (unsigned int run = 0; run < settings.runs; ++run, ++next)
                if (next % settings.shard.count == settings.shard.index)
                    units.push_back(
                        {planner, run, next,
                         (scratch / (problem + "." + planner + "." + std::to_string(run) + ".log")).string()});
        return units;
    }

    /** The body of a unit's process: one ompl::tools::Benchmark run, its log and its final path. */
    [[noreturn]] void runUnit(const Settings &settings, const std::string &file, const std::string &problem,
                              const Unit &unit)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        ompl::RNG::setSeed(settings.seed * 1000003u + static_cast<unsigned int>(unit.index));
        const Problem loaded = loadProblem(settings, file);
        const og::SimpleSetupPtr setup = loaded.setUp();
        ompl::tools::Benchmark benchmark(*setup, problem);
        // The settings the report states, stored in the log (and by ompl_benchmark_statistics in the experiments
        // table).
        std::ostringstream interval, margin;
        interval << settings.progressInterval;
        margin << std::setprecision(17) << loaded.clearance;
        benchmark.addExperimentParameter("jobs", "INTEGER", std::to_string(settings.jobs));
        benchmark.addExperimentParameter("progress_interval", "REAL", interval.str());
        benchmark.addExperimentParameter("motion_check", "TEXT", loaded.check);
        benchmark.addExperimentParameter("clearance", "REAL", margin.str());
        const ob::PlannerPtr planner = makePlanner(unit.planner, setup->getSpaceInformation());
        if (const auto params = settings.plannerParams.find(unit.planner); params != settings.plannerParams.end())
            for (const auto &[name, value] : params->second)
                planner->params().setParam(name, value);
        benchmark.addPlanner(planner);
        // Fault injection for the harness's own test: OMPL_EXT_BENCHMARK_ABORT="planner/run" aborts that run.
        if (const char *abortUnit = std::getenv("OMPL_EXT_BENCHMARK_ABORT");
            abortUnit != nullptr && unit.planner + "/" + std::to_string(unit.run) == abortUnit)
            std::abort();
        // OMPL's simplification is recorded for RRTConnect only ("simplified solution length").
        const ompl::tools::Benchmark::Request request(settings.timeLimit, settings.memoryLimit, 1,
                                                      settings.progressInterval, false, false,
                                                      unit.planner == "rrtconnect");
        benchmark.benchmark(request);
        // The run's final path, for the report's pictures (printAsMatrix rows).
        if (setup->getProblemDefinition()->hasExactSolution())
        {
            std::ofstream path(unit.log.substr(0, unit.log.size() - 4) + ".path");
            path << std::setprecision(17);
            setup->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>()->printAsMatrix(path);
        }
        _exit(benchmark.saveResultsToFile(unit.log.c_str()) ? 0 : 3);
    }

    /** Runs \e units, at most settings.jobs processes at a time; a process that fails counts as a crash. */
    UnitResults runUnits(const Settings &settings, const std::string &file, const std::string &problem,
                         const std::vector<Unit> &units)
    {
        UnitResults results;
        std::map<pid_t, const Unit *> running;
        const auto reap = [&] {
            int status = 0;
            const pid_t pid = wait(&status);
            const Unit &unit = *running.at(pid);
            running.erase(pid);
            if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(unit.log))
                results.logs[unit.planner].emplace_back(unit.run, unit.log);
            else
            {
                results.crashes[unit.planner].push_back(unit.run);
                std::cerr << problem << ": " << unit.planner << " run " << unit.run << " crashed ("
                          << (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status)) :
                                                    "exit " + std::to_string(WEXITSTATUS(status)))
                          << "), recorded as a failed run\n";
            }
        };
        for (const Unit &unit : units)
        {
            while (running.size() >= settings.jobs)
                reap();
            std::cout.flush();
            const pid_t pid = fork();
            if (pid == 0)
                runUnit(settings, file, problem, unit);
            running[pid] = &unit;
        }
        while (!running.empty())
            reap();
        for (auto &[planner, logs] : results.logs)
            std::sort(logs.begin(), logs.end());
        return results;
    }

    /** One block per planner (in the order given), from its units' logs and a failed run per crash; \e header
        becomes the experiment header of the first log read (empty if every run crashed). */
    std::vector<PlannerBlock> mergeBlocks(const Settings &settings, const UnitResults &results,
                                          std::vector<std::string> &header)
    {
        std::vector<PlannerBlock> blocks;
        for (const std::string &planner : settings.planners)
        {
            PlannerBlock block;
            if (const auto logs = results.logs.find(planner); logs != results.logs.end())
                for (const auto &[run, file] : logs->second)
                {
                    Log log = ompl_ext::benchmarks::readLog(file);
                    if (header.empty())
                        header = log.header;
                    if (block.name.empty())
                        block = log.planner;
                    else
                        ompl_ext::benchmarks::appendRuns(block, log.planner);
                }
            const auto crashes = results.crashes.find(planner);
            const std::size_t crashed = crashes == results.crashes.end() ? 0 : crashes->second.size();
            if (crashed > 0 && block.name.empty())
            {
                block.name = "geometric_" + logName(planner);
                block.propertyNames = {"solved BOOLEAN", "status ENUM", "time REAL"};
                block.header = {"0 common properties", "3 properties for each run"};
                block.header.insert(block.header.end(), block.propertyNames.begin(), block.propertyNames.end());
            }
            for (std::size_t k = 0; k < crashed; ++k)
            {
                block.runs.push_back(ompl_ext::benchmarks::crashedRun(block.propertyNames, settings.timeLimit));
                if (!block.progressHeader.empty())
                    block.progressRuns.emplace_back();
            }
            if (!block.name.empty())
                blocks.push_back(block);
        }
        return blocks;
    }

    /** Keeps each run's final path: OUT/paths/PROBLEM.PLANNER.RUN.path. */
    void keepPaths(const std::string &out, const UnitResults &results)
    {
        fs::create_directories(fs::path(out) / "paths");
        for (const auto &[planner, units] : results.logs)
            for (const auto &[run, file] : units)
            {
                const fs::path path = fs::path(file).replace_extension(".path");
                if (fs::exists(path))
                    fs::copy_file(path, fs::path(out) / "paths" / path.filename(),
                                  fs::copy_options::overwrite_existing);
            }
    }

    /** Runs this shard's units of one problem (\e file, named \e problem) and writes its log (none if every run
        crashed). */
    void benchmarkProblem(const Settings &settings, const std::string &file, const std::string &problem,
                          const fs::path &scratch, unsigned long &nextUnit)
    {
        const std::vector<Unit> units = unitsOf(settings, problem, scratch, nextUnit);
        const UnitResults results = runUnits(settings, file, problem, units);
        if (results.logs.empty() && results.crashes.empty())
            return;  // no unit of this problem in this shard
        std::vector<std::string> header;
        const std::vector<PlannerBlock> blocks = mergeBlocks(settings, results, header);
        if (header.empty())
        {
            std::cerr << problem << ": every run crashed; no log written\n";
            return;
        }
        const Shard &shard = settings.shard;
        const std::string target =
            (fs::path(settings.out) /
             (problem + (shard.count > 1 ? ".shard" + std::to_string(shard.index) : std::string()) + ".log"))
                .string();
        ompl_ext::benchmarks::writeLog(target, header, blocks, settings.runs);
        std::cout << "wrote " << target << std::endl;
        keepPaths(settings.out, results);
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Benchmark planners on environment files with ompl::tools::Benchmark; one .log per problem"};
    Settings settings;
    app.add_option("environments", settings.files,
                   "environment files (.yaml or OMPL.app .cfg) or MotionBenchMaker requests (requestNNNN.yaml)")
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--planners", settings.planners, "planners to run")
        ->check(CLI::IsMember(harnessPlannerNames()))
        ->capture_default_str();
    app.add_option("--time", settings.timeLimit, "seconds per run")->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--runs", settings.runs, "runs per planner and problem")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--seed", settings.seed, "seed; run r of a planner uses a seed derived from it")
        ->capture_default_str();
    app.add_option("--progress-interval", settings.progressInterval, "seconds between progress samples")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--param", settings.paramTexts, "planner parameter, e.g. rrtstar.range=0.5 (repeatable)");
    app.add_option("--jobs", settings.jobs, "runs at a time, one process each (give each a core of its own)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--shard", settings.shardText, "run only shard i of n (0-based), e.g. 1/4")->capture_default_str();
    app.add_option("--out", settings.out, "directory for the .log files")->capture_default_str();
    app.add_option("--clearance", settings.clearance, "clearance margin δ (default: the environment file's)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--motion-check", settings.check,
                   "motion check for every planner: the file's own, one by name, or the strictest the problem "
                   "has (exact for point/disc robots among primitives, else certified; Reeds-Shepp keeps discrete)")
        ->check(CLI::IsMember(oe::motionCheckChoices()))
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    settings.shard = parseShard(settings.shardText);
    std::vector<std::string> problemNames;  // each file is loaded here once, to check it and name its log
    for (const std::string &file : settings.files)
        try
        {
            const Problem problem = loadProblem(settings, file);
            problemNames.push_back(problem.name);
            if (!problem.warning.empty())
                std::cerr << "ompl_ext_benchmark: " << problem.name << ": " << problem.warning << std::endl;
        }
        catch (const std::exception &e)
        {
            usageError(e.what());
        }
    settings.plannerParams = parsePlannerParams(settings.paramTexts);
    checkPlannerParams(settings);

    fs::create_directories(settings.out);
    const fs::path scratch = fs::path(settings.out) / (".units." + std::to_string(::getpid()));
    fs::create_directories(scratch);
    unsigned long nextUnit = 0;
    for (std::size_t i = 0; i < settings.files.size(); ++i)
        benchmarkProblem(settings, settings.files[i], problemNames[i], scratch, nextUnit);
    fs::remove_all(scratch);
    return 0;
}
