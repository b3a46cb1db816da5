// The paper's scenario on uneven terrain (docs/terrain.md): robots start from a long trail (the file's
// wandering exploration path, or the chart-straight line, which odometry would drive and which is not a geodesic) and
// learn the shortest path by local pursuit with a fixed separation Δ, shuttling between start and goal. Writes
// every trip's length (terrain_iterations.csv), some trips' paths (terrain_paths.csv) and each surface's
// heights on a grid (terrain_heights_PROBLEM.csv) for make_report.py.
#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/environment/EnvironmentLoader.h"
#include "ompl_ext/spaces/TerrainStateSpace.h"

#include "RunSettings.h"

#include <CLI/CLI.hpp>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Console.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

using namespace ompl_ext;
namespace ob = ompl::base;
namespace fs = std::filesystem;
namespace og = ompl::geometric;
namespace oe = ompl_ext::environment;

namespace
{
    og::PathGeometric chartLine(const ob::SpaceInformationPtr &si, const ob::State *a, const ob::State *b, int pieces)
    {
        og::PathGeometric path(si);
        ob::ScopedState<> s(si);
        const double *p = a->as<ob::RealVectorStateSpace::StateType>()->values;
        const double *q = b->as<ob::RealVectorStateSpace::StateType>()->values;
        for (int i = 0; i <= pieces; ++i)
        {
            const double t = static_cast<double>(i) / pieces;
            s[0] = p[0] + t * (q[0] - p[0]);
            s[1] = p[1] + t * (q[1] - p[1]);
            path.append(s.get());
        }
        return path;
    }

    void writePath(std::ofstream &out, const std::string &problem, const std::string &initial, unsigned int trip,
                   const og::PathGeometric &path)
    {
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const double *v = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
            out << problem << ',' << initial << ',' << trip << ',' << i << ',' << v[0] << ',' << v[1] << '\n';
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Local pursuit on terrain from long initial trails: trip lengths against the reference"};
    app.option_defaults()->always_capture_default();
    std::vector<std::string> files;
    std::string outDir = "results";
    double separation = 1.0, stepFraction = 0.1;
    unsigned int trips = 40;
    app.add_option("environments", files, "terrain environment files")->required()->check(CLI::ExistingFile);
    app.add_option("--out", outDir, "directory for the CSV files")->capture_default_str();
    app.add_option("--separation", separation, "separation Δ between robots (metres along the surface)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--step-fraction", stepFraction, "step ε as a fraction of Δ")
        ->check(CLI::Range(1e-4, 1.0))
        ->capture_default_str();
    app.add_option("--trips", trips, "trips to run")->check(CLI::PositiveNumber)->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    fs::create_directories(outDir);
    benchmarks::RunSettings(app)
        .set("shuttle", true)
        .writeBeside((fs::path(outDir) / "terrain_iterations.csv").string());
    std::ofstream iterations(fs::path(outDir) / "terrain_iterations.csv");
    std::ofstream paths(fs::path(outDir) / "terrain_paths.csv");
    iterations << "problem,initial,trip,length,reference,seconds\n";
    paths << "problem,initial,trip,index,x,y\n";
    iterations.precision(10);
    paths.precision(8);
    const std::set<unsigned int> drawn{0, 1, 2, 5};
    for (const std::string &file : files)
    {
        const oe::Environment env = oe::loadEnvironment(file);
        if (env.spaceType != oe::SpaceType::TERRAIN)
        {
            std::cerr << "ompl_ext_terrain: " << file << " is not a terrain environment\n";
            return 2;
        }
        const og::SimpleSetupPtr setup = env.makeSimpleSetup();
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        const double reference = env.referenceLength();
        const auto pdef = setup->getProblemDefinition();
        const ob::State *goal = pdef->getGoal()->as<ob::GoalState>()->getState();
        for (const std::string initial : {"wandering", "chart_line"})
        {
            og::PathGeometric path = initial == std::string("wandering") ?
                                         env.loadInitialPath(si) :
                                         chartLine(si, pdef->getStartState(0), goal, 40);
            iterations << env.name << ',' << initial << ",0," << path.length() << ',' << reference << ",0\n";
            writePath(paths, env.name, initial, 0, path);
            LocalPursuit::Options options;
            options.separation = separation;
            options.step = stepFraction * separation;
            options.maxIterations = 1;
            options.relativeTolerance = 0.0;
            options.alternateDirection = true;
            const LocalPursuit pursuit(si, options);
            for (unsigned int trip = 1; trip <= trips; ++trip)
            {
                // One trip per call; the direction alternates with the trip, as the robots shuttle.
                if (trip % 2 == 0)
                    path.reverse();
                const auto summary = pursuit.optimize(path);
                if (trip % 2 == 0)
                    path.reverse();
                iterations << env.name << ',' << initial << ',' << trip << ',' << path.length() << ',' << reference
                           << ',' << summary.totalSeconds << '\n';
                if (drawn.count(trip) || trip == trips)
                    writePath(paths, env.name, initial, trip, path);
            }
            std::cout << env.name << " from the " << initial << ": " << path.length() / reference
                      << " of the reference after " << trips << " trips\n";
        }
        // Heights on a 101 x 101 grid, for the shaded pictures.
        const auto &space = *si->getStateSpace()->as<spaces::TerrainStateSpace>();
        std::ofstream heights(fs::path(outDir) / ("terrain_heights_" + env.name + ".csv"));
        heights.precision(6);
        for (int i = 0; i <= 100; ++i)
            for (int j = 0; j <= 100; ++j)
            {
                const Eigen::Vector2d p = env.low + (env.high - env.low).cwiseProduct(Eigen::Vector2d(j, i) / 100.0);
                heights << space.surface()->height(p) << (j < 100 ? "," : "\n");
            }
    }
    return 0;
}
