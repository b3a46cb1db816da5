// ompl_ext_throughput ENV... [--optimizations N] [--seed S] [--out FILE]: optimisations per second at 1 and 2 threads
// sharing one SpaceInformation (as OMPL's ParallelPlan and MoveIt's parallel planning share it). Per environment, a
// few raw RRTConnect paths are planned once; then N optimisations (the paths in turn) run on 1 thread, and the same
// N on 2 threads that take them from one counter. Each output is compared with the single-thread one of its path.
// Writes throughput.csv.
#include "RawPaths.h"
#include "RunSettings.h"

#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/environment/EnvironmentLoader.h"

#include <CLI/CLI.hpp>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <atomic>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <thread>
#include <vector>

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace oe = ompl_ext::environment;

    constexpr unsigned int kRawPaths = 4;
    constexpr double kRawPlanningSeconds = 10.0;

    /** Bit-for-bit equal states (the same coordinates in the same order). */
    bool identical(const ob::SpaceInformationPtr &si, const og::PathGeometric &a, const og::PathGeometric &b)
    {
        if (a.getStateCount() != b.getStateCount())
            return false;
        std::vector<double> x, y;
        for (std::size_t i = 0; i < a.getStateCount(); ++i)
        {
            si->getStateSpace()->copyToReals(x, a.getState(i));
            si->getStateSpace()->copyToReals(y, b.getState(i));
            if (x != y)
                return false;
        }
        return true;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Optimisations per second at 1 and 2 threads sharing one SpaceInformation"};
    app.option_defaults()->always_capture_default();
    std::vector<std::string> files;
    std::string out = "results/throughput.csv";
    unsigned int optimizations = 200, seed = 1;
    app.add_option("environments", files, "environment files")->required();
    app.add_option("--optimizations", optimizations, "optimisations per environment and thread count")
        ->check(CLI::PositiveNumber);
    app.add_option("--seed", seed, "seed of OMPL's random numbers");
    app.add_option("--out", out, "CSV to write");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(seed);

    std::ofstream csv(out);
    if (!csv)
    {
        std::cerr << "ompl_ext_throughput: cannot write " << out << "\n";
        return 2;
    }
    csv << std::setprecision(10) << "environment,threads,optimizations,seconds,per_second,matching_outputs\n";
    std::cout << "environment: optimisations per second at 1 and 2 threads, and their ratio ("
              << std::thread::hardware_concurrency() << " hardware threads)\n";
    bool allMatch = true;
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
            std::cerr << "ompl_ext_throughput: " << e.what() << "\n";
            return 2;
        }
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        const std::vector<og::PathGeometric> raw =
            ompl_ext::benchmarks::rawRrtConnectPaths(*setup, kRawPaths, kRawPlanningSeconds);
        std::vector<og::PathGeometric> alone = raw;
        for (og::PathGeometric &path : alone)
            ompl_ext::LocalPursuit(si).optimize(path);
        if (raw.empty())
        {
            std::cerr << "ompl_ext_throughput: " << env.name << ": RRTConnect found no path\n";
            continue;
        }
        double perSecond[3] = {0.0, 0.0, 0.0};
        for (unsigned int threads = 1; threads <= 2; ++threads)
        {
            std::atomic<unsigned int> next{0}, matching{0};
            const auto work = [&] {
                const ompl_ext::LocalPursuit pursuit(si);
                for (unsigned int i = next++; i < optimizations; i = next++)
                {
                    og::PathGeometric path = raw[i % raw.size()];
                    pursuit.optimize(path);
                    matching += identical(si, path, alone[i % raw.size()]) ? 1 : 0;
                }
            };
            const ompl::time::point start = ompl::time::now();
            std::vector<std::thread> pool;
            for (unsigned int t = 0; t < threads; ++t)
                pool.emplace_back(work);
            for (std::thread &thread : pool)
                thread.join();
            const double seconds = ompl::time::seconds(ompl::time::now() - start);
            perSecond[threads] = optimizations / seconds;
            allMatch = allMatch && matching == optimizations;
            csv << env.name << ',' << threads << ',' << optimizations << ',' << seconds << ',' << perSecond[threads]
                << ',' << matching << '\n';
        }
        std::cout << std::setw(22) << env.name << ": " << std::setprecision(4) << perSecond[1] << " / " << perSecond[2]
                  << " per s, x" << perSecond[2] / perSecond[1] << std::endl;
    }
    ompl_ext::benchmarks::RunSettings(app)
        .set("raw_paths", kRawPaths)
        .set("raw_planning_seconds", kRawPlanningSeconds)
        .set("hardware_threads", std::thread::hardware_concurrency())
        .writeBeside(out);
    if (!allMatch)
        std::cerr << "ompl_ext_throughput: some outputs on 2 threads differ from the single-thread ones\n";
    return allMatch ? 0 : 1;
}
