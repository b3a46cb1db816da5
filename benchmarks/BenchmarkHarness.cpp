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
#include "ompl_ext/LocalPursuitPlanner.h"
#include "ompl_ext/environment/EnvironmentLoader.h"

#include <CLI/CLI.hpp>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace
{
    namespace fs = std::filesystem;
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace oe = ompl_ext::environment;

    /** The planners the harness knows: command-line name → the name in the logs. */
    const std::map<std::string, std::string> kPlannerNames{{"rrtconnect", "RRTConnect"},
                                                           {"rrtstar", "RRTstar"},
                                                           {"informedrrtstar", "InformedRRTstar"},
                                                           {"bitstar", "BITstar"},
                                                           {"abitstar", "ABITstar"},
                                                           {"aitstar", "AITstar"},
                                                           {"localpursuit", "LocalPursuitPlanner"},
                                                           {"localpursuit_simplify", "LocalPursuitPlanner_simplify"}};

    ob::PlannerPtr makeOmplPlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        if (name == "rrtconnect")
            return std::make_shared<og::RRTConnect>(si);
        if (name == "rrtstar")
            return std::make_shared<og::RRTstar>(si);
        if (name == "informedrrtstar")
            return std::make_shared<og::InformedRRTstar>(si);
        if (name == "bitstar" || name == "abitstar" || name == "aitstar")
        {
            ob::PlannerPtr tree = name == "bitstar"  ? ob::PlannerPtr(std::make_shared<og::BITstar>(si)) :
                                  name == "abitstar" ? ob::PlannerPtr(std::make_shared<og::ABITstar>(si)) :
                                                       ob::PlannerPtr(std::make_shared<og::AITstar>(si));
            // These planners' vertex and edge counts are read from their own data structures while they plan,
            // which is not thread-safe under the benchmark's progress thread: keep only the best cost.
            auto &properties =
                const_cast<ob::Planner::PlannerProgressProperties &>(tree->getPlannerProgressProperties());
            for (auto it = properties.begin(); it != properties.end();)
                it = it->first.rfind("best cost", 0) == 0 ? std::next(it) : properties.erase(it);
            return tree;
        }
        if (name == "localpursuit" || name == "localpursuit_simplify")
        {
            auto lpp = std::make_shared<ompl_ext::LocalPursuitPlanner>(si);
            lpp->setSimplifySeed(name == "localpursuit_simplify");
            return lpp;
        }
        throw std::invalid_argument("unknown planner '" + name + "'");
    }

    /** A planner by its command-line name, named as in the logs. */
    ob::PlannerPtr makePlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        ob::PlannerPtr planner = makeOmplPlanner(name, si);
        planner->setName(kPlannerNames.at(name));
        return planner;
    }

    const std::vector<std::string> kPlanners{"rrtconnect", "rrtstar", "informedrrtstar", "bitstar",
                                             "abitstar",   "aitstar", "localpursuit",    "localpursuit_simplify"};

    /** One planner's block of an OMPL log. */
    struct PlannerBlock
    {
        std::string name;
        std::vector<std::string> header;  ///< common properties and the run property names
        std::vector<std::string> propertyNames;
        std::vector<std::string> runs;
        std::vector<std::string> progressHeader;  ///< "N progress properties..." and their names
        std::vector<std::string> progressRuns;
    };

    /** A parsed single-planner log: the experiment header (up to the planner count) and the planner's block. */
    struct Log
    {
        std::vector<std::string> header;
        PlannerBlock planner;
    };

    int leadingNumber(const std::string &line)
    {
        return std::stoi(line.substr(0, line.find(' ')));
    }

    Log readLog(const std::string &file)
    {
        std::ifstream in(file);
        std::vector<std::string> lines;
        for (std::string line; std::getline(in, line);)
            lines.push_back(line);
        Log log;
        std::size_t i = 0;
        const auto isPlannerCount = [](const std::string &line) {
            const auto space = line.find(' ');
            return space != std::string::npos && space > 0 && line.substr(space) == " planners" &&
                   std::all_of(line.begin(), line.begin() + static_cast<long>(space), ::isdigit);
        };
        while (i < lines.size() && !isPlannerCount(lines[i]))
            log.header.push_back(lines[i++]);
        if (i >= lines.size())
            throw std::runtime_error("malformed log " + file);
        ++i;  // "1 planners"
        PlannerBlock &p = log.planner;
        p.name = lines.at(i++);
        const int common = leadingNumber(lines.at(i));
        for (int k = 0; k <= common; ++k)
            p.header.push_back(lines.at(i++));
        const int properties = leadingNumber(lines.at(i));
        p.header.push_back(lines.at(i++));
        for (int k = 0; k < properties; ++k)
        {
            p.propertyNames.push_back(lines.at(i));
            p.header.push_back(lines.at(i++));
        }
        const int runs = leadingNumber(lines.at(i++));
        for (int k = 0; k < runs; ++k)
            p.runs.push_back(lines.at(i++));
        if (lines.at(i) != ".")
        {
            const int progress = leadingNumber(lines.at(i));
            for (int k = 0; k <= progress; ++k)
                p.progressHeader.push_back(lines.at(i++));
            const int progressRuns = leadingNumber(lines.at(i++));
            for (int k = 0; k < progressRuns; ++k)
                p.progressRuns.push_back(lines.at(i++));
        }
        return log;
    }

    /** A run line for a run whose process crashed: status Crash, not solved, the whole time used. */
    std::string crashedRun(const std::vector<std::string> &propertyNames, double timeLimit)
    {
        std::ostringstream line;
        for (const std::string &name : propertyNames)
        {
            if (name == "solved BOOLEAN" || name == "approximate solution BOOLEAN")
                line << "0";
            else if (name == "status ENUM")
                line << static_cast<int>(ob::PlannerStatus::CRASH);
            else if (name == "time REAL")
                line << timeLimit;
            line << "; ";
        }
        return line.str();
    }

    struct Shard
    {
        unsigned int index{0}, count{1};
    };
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Benchmark planners on environment files with ompl::tools::Benchmark; one .log per problem"};
    std::vector<std::string> files;
    std::vector<std::string> planners = kPlanners;
    double timeLimit = 1.0, memoryLimit = 4096.0, progressInterval = 0.05, clearance = -1.0;
    unsigned int runs = 10, seed = 1;
    unsigned int jobs = 1;
    std::string shardText = "0/1", out = "results/logs", check = "file";
    std::vector<std::string> paramTexts;
    app.add_option("environments", files, "environment files (.yaml or OMPL.app .cfg)")
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--planners", planners, "planners to run")->check(CLI::IsMember(kPlanners))->capture_default_str();
    app.add_option("--time", timeLimit, "seconds per run")->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--runs", runs, "runs per planner and problem")->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--seed", seed, "seed; run r of a planner uses a seed derived from it")->capture_default_str();
    app.add_option("--progress-interval", progressInterval, "seconds between progress samples")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--param", paramTexts, "planner parameter, e.g. rrtstar.range=0.5 (repeatable)");
    app.add_option("--jobs", jobs, "runs at a time, one process each (give each a core of its own)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--shard", shardText, "run only shard i of n (0-based), e.g. 1/4")->capture_default_str();
    app.add_option("--out", out, "directory for the .log files")->capture_default_str();
    app.add_option("--clearance", clearance, "clearance margin δ (default: the environment file's)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--motion-check", check,
                   "motion check for every planner: the file's own, or the strictest the problem has (exact for "
                   "point/disc robots among primitives, else certified; Reeds-Shepp keeps discrete)")
        ->check(CLI::IsMember({"file", "strict"}))
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    Shard shard;
    {
        const auto slash = shardText.find('/');
        try
        {
            if (slash == std::string::npos)
                throw std::invalid_argument(shardText);
            shard = {static_cast<unsigned int>(std::stoul(shardText.substr(0, slash))),
                     static_cast<unsigned int>(std::stoul(shardText.substr(slash + 1)))};
        }
        catch (const std::exception &)
        {
            std::cerr << "ompl_ext_benchmark: --shard must be i/n with 0 <= i < n, got '" << shardText << "'\n";
            return 2;
        }
        if (shard.count == 0 || shard.index >= shard.count)
        {
            std::cerr << "ompl_ext_benchmark: --shard must be i/n with 0 <= i < n, got '" << shardText << "'\n";
            return 2;
        }
    }
    for (const std::string &file : files)
        try
        {
            oe::loadEnvironment(file);
        }
        catch (const std::exception &e)
        {
            std::cerr << "ompl_ext_benchmark: " << e.what() << "\n";
            return 2;
        }
    // Planner parameters, "planner.name=value", checked against a planner built on the first problem. The check
    // runs in a child process: building a planner starts OMPL's generator, which then could not be seeded.
    std::map<std::string, std::vector<std::pair<std::string, std::string>>> plannerParams;
    for (const std::string &text : paramTexts)
    {
        const auto dot = text.find('.'), equals = text.find('=');
        if (dot == std::string::npos || equals == std::string::npos || equals < dot)
        {
            std::cerr << "ompl_ext_benchmark: --param must be planner.name=value, got '" << text << "'\n";
            return 2;
        }
        const std::string planner = text.substr(0, dot), name = text.substr(dot + 1, equals - dot - 1),
                          value = text.substr(equals + 1);
        if (std::find(kPlanners.begin(), kPlanners.end(), planner) == kPlanners.end())
        {
            std::cerr << "ompl_ext_benchmark: --param " << text << ": unknown planner '" << planner << "'\n";
            return 2;
        }
        plannerParams[planner].emplace_back(name, value);
    }
    if (!plannerParams.empty())
    {
        std::cout.flush();
        const pid_t pid = fork();
        if (pid == 0)
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            const og::SimpleSetupPtr setup = oe::loadEnvironment(files.front()).makeSimpleSetup();
            for (const auto &[planner, params] : plannerParams)
            {
                const ob::PlannerPtr probe = makePlanner(planner, setup->getSpaceInformation());
                for (const auto &[name, value] : params)
                    if (!probe->params().hasParam(name) || !probe->params().setParam(name, value))
                    {
                        std::vector<std::string> known;
                        probe->params().getParamNames(known);
                        std::ostringstream list;
                        for (const std::string &k : known)
                            list << " " << k;
                        std::cerr << "ompl_ext_benchmark: --param " << planner << "." << name << "=" << value << ": "
                                  << (probe->params().hasParam(name) ?
                                          planner + " rejects value '" + value + "' for '" + name + "'" :
                                          planner + " has no parameter '" + name + "'; it has:" + list.str())
                                  << "\n";
                        _exit(2);
                    }
            }
            _exit(0);
        }
        int status = 0;
        waitpid(pid, &status, 0);
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
            return 2;
    }
    // Fault injection for the harness's own test: OMPL_EXT_BENCHMARK_ABORT="planner/run" aborts that run's process.
    const char *abortUnit = std::getenv("OMPL_EXT_BENCHMARK_ABORT");

    fs::create_directories(out);
    const fs::path scratch = fs::path(out) / (".units." + std::to_string(::getpid()));
    fs::create_directories(scratch);

    unsigned long unit = 0;
    for (const std::string &file : files)
    {
        const std::string problem = fs::path(file).stem().string();
        struct Unit
        {
            std::string planner;
            unsigned int run;
            unsigned long index;
            std::string log;
        };
        std::vector<Unit> units;
        for (const std::string &planner : planners)
            for (unsigned int run = 0; run < runs; ++run, ++unit)
                if (unit % shard.count == shard.index)
                    units.push_back(
                        {planner, run, unit,
                         (scratch / (problem + "." + planner + "." + std::to_string(run) + ".log")).string()});

        // Run the units, at most `jobs` processes at a time.
        std::map<std::string, std::vector<std::pair<unsigned int, std::string>>> unitLogs;  // planner → (run, log)
        std::map<std::string, std::vector<unsigned int>> crashes;
        std::map<pid_t, const Unit *> running;
        const auto reap = [&] {
            int status = 0;
            const pid_t pid = wait(&status);
            const Unit &u = *running.at(pid);
            running.erase(pid);
            if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(u.log))
                unitLogs[u.planner].emplace_back(u.run, u.log);
            else
            {
                crashes[u.planner].push_back(u.run);
                std::cerr << problem << ": " << u.planner << " run " << u.run << " crashed ("
                          << (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status)) :
                                                    "exit " + std::to_string(WEXITSTATUS(status)))
                          << "), recorded as a failed run\n";
            }
        };
        for (const Unit &u : units)
        {
            while (running.size() >= jobs)
                reap();
            std::cout.flush();
            const pid_t pid = fork();
            if (pid == 0)
            {
                ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
                ompl::RNG::setSeed(seed * 1000003u + static_cast<unsigned int>(u.index));
                oe::Environment env = oe::loadEnvironment(file);
                if (clearance >= 0.0)
                    env.setClearance(clearance);
                if (check == "strict")
                    env.motionCheck = oe::strictestMotionCheck(env);
                og::SimpleSetupPtr setup = env.makeSimpleSetup();
                ompl::tools::Benchmark benchmark(*setup, problem);
                // The settings the report states, stored in the log (and by ompl_benchmark_statistics in the
                // experiments table).
                std::ostringstream interval, margin;
                interval << progressInterval;
                margin << std::setprecision(17) << env.clearance;
                benchmark.addExperimentParameter("jobs", "INTEGER", std::to_string(jobs));
                benchmark.addExperimentParameter("progress_interval", "REAL", interval.str());
                benchmark.addExperimentParameter("motion_check", "TEXT", oe::toString(env.motionCheck));
                benchmark.addExperimentParameter("clearance", "REAL", margin.str());
                const ob::PlannerPtr planner = makePlanner(u.planner, setup->getSpaceInformation());
                for (const auto &[name, value] : plannerParams[u.planner])
                    planner->params().setParam(name, value);
                benchmark.addPlanner(planner);
                if (abortUnit != nullptr && u.planner + "/" + std::to_string(u.run) == abortUnit)
                    std::abort();
                // OMPL's simplification is recorded for RRTConnect only ("simplified solution length").
                const ompl::tools::Benchmark::Request request(timeLimit, memoryLimit, 1, progressInterval, false, false,
                                                              u.planner == "rrtconnect");
                benchmark.benchmark(request);
                // The run's final path, for the report's pictures (printAsMatrix rows).
                if (setup->getProblemDefinition()->hasExactSolution())
                {
                    std::ofstream path(u.log.substr(0, u.log.size() - 4) + ".path");
                    path << std::setprecision(17);
                    setup->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>()->printAsMatrix(path);
                }
                _exit(benchmark.saveResultsToFile(u.log.c_str()) ? 0 : 3);
            }
            running[pid] = &u;
        }
        while (!running.empty())
            reap();
        for (auto &[planner, logs] : unitLogs)
            std::sort(logs.begin(), logs.end());
        if (unitLogs.empty() && crashes.empty())
            continue;

        // Merge the units into one log for the problem, planners in the order given.
        std::vector<std::string> header;
        std::vector<PlannerBlock> blocks;
        for (const std::string &planner : planners)
        {
            PlannerBlock block;
            for (const auto &[run, file] : unitLogs[planner])
            {
                Log log = readLog(file);
                if (header.empty())
                    header = log.header;
                if (block.name.empty())
                    block = log.planner;
                else
                {
                    block.runs.insert(block.runs.end(), log.planner.runs.begin(), log.planner.runs.end());
                    block.progressRuns.insert(block.progressRuns.end(), log.planner.progressRuns.begin(),
                                              log.planner.progressRuns.end());
                }
            }
            if (!crashes[planner].empty() && block.name.empty())
            {
                block.name = "geometric_" + kPlannerNames.at(planner);
                block.propertyNames = {"solved BOOLEAN", "status ENUM", "time REAL"};
                block.header = {"0 common properties", "3 properties for each run"};
                block.header.insert(block.header.end(), block.propertyNames.begin(), block.propertyNames.end());
            }
            for (std::size_t k = 0; k < crashes[planner].size(); ++k)
            {
                block.runs.push_back(crashedRun(block.propertyNames, timeLimit));
                if (!block.progressHeader.empty())
                    block.progressRuns.emplace_back();
            }
            if (!block.name.empty())
                blocks.push_back(block);
        }
        if (header.empty())
        {
            std::cerr << problem << ": every run crashed; no log written\n";
            continue;
        }
        const std::string target =
            (fs::path(out) /
             (problem + (shard.count > 1 ? ".shard" + std::to_string(shard.index) : std::string()) + ".log"))
                .string();
        std::ofstream merged(target);
        for (const std::string &line : header)
            merged << (line.find(" runs per planner") != std::string::npos ?
                           std::to_string(runs) + " runs per planner" :
                           line)
                   << "\n";
        merged << blocks.size() << " planners\n";
        for (const PlannerBlock &block : blocks)
        {
            merged << block.name << "\n";
            for (const std::string &line : block.header)
                merged << line << "\n";
            merged << block.runs.size() << " runs\n";
            for (const std::string &line : block.runs)
                merged << line << "\n";
            if (!block.progressHeader.empty())
            {
                for (const std::string &line : block.progressHeader)
                    merged << line << "\n";
                merged << block.progressRuns.size() << " runs\n";
                for (const std::string &line : block.progressRuns)
                    merged << line << "\n";
            }
            merged << ".\n";
        }
        std::cout << "wrote " << target << std::endl;
        // Keep each run's final path: out/paths/PROBLEM.PLANNER.RUN.path.
        fs::create_directories(fs::path(out) / "paths");
        for (const auto &[planner, units] : unitLogs)
            for (const auto &[run, file] : units)
            {
                const fs::path path = fs::path(file).replace_extension(".path");
                if (fs::exists(path))
                    fs::copy_file(path, fs::path(out) / "paths" / path.filename(),
                                  fs::copy_options::overwrite_existing);
            }
    }
    fs::remove_all(scratch);
    return 0;
}
