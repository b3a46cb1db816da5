// Reproduces the paper's two experiments (environments/paper_r2.yaml, paper_s2.yaml) with LocalPursuit, one trip at a
// time, and writes the length of every trip and the paths of the first trips as CSV for make_report.py.
#include "Problems.h"

#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/spaces/SphereStateSpace.h"

#include "RunSettings.h"

#include <CLI/CLI.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

using namespace ompl_ext;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Experiment
    {
        benchmarks::Problem problem;
        double separation;
        bool shuttle;
    };

    void writePath(std::ofstream &out, const std::string &name, unsigned int trip, const og::PathGeometric &path)
    {
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const ob::State *s = path.getState(i);
            out << name << ',' << trip << ',' << i << ',';
            if (name == "paper_s2")
            {
                const auto *p = s->as<spaces::SphereStateSpace::StateType>();
                out << p->x() << ',' << p->y() << ',' << p->z() << '\n';
            }
            else
            {
                const auto *p = s->as<ob::RealVectorStateSpace::StateType>();
                out << p->values[0] << ',' << p->values[1] << ",0\n";
            }
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Reproduce the paper's R² experiment and S² simulation with LocalPursuit"};
    app.option_defaults()->always_capture_default();
    std::string outDir = "results";
    unsigned int trips = 60;
    unsigned int drawnTrips = 7;
    double stepFraction = 0.02;
    app.add_option("--out", outDir, "directory for paper_iterations.csv and paper_paths.csv");
    app.add_option("--trips", trips, "trips (iterations) to run")->check(CLI::PositiveNumber);
    app.add_option("--drawn-trips", drawnTrips, "trips whose paths are written")->check(CLI::NonNegativeNumber);
    app.add_option("--step-fraction", stepFraction, "step ε as a fraction of the separation Δ")
        ->check(CLI::Range(1e-4, 1.0));
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    std::filesystem::create_directories(outDir);
    std::ofstream lengths(outDir + "/paper_iterations.csv");
    std::ofstream paths(outDir + "/paper_paths.csv");
    lengths << std::setprecision(10) << "problem,trip,separation,step,length,optimum,ratio,states,seconds\n";
    paths << std::setprecision(10) << "problem,trip,index,x,y,z\n";

    // Paper §3: three robots 0.5 m apart shuttling between origin and target. §4: separation 0.57 on S².
    const std::vector<Experiment> experiments{{benchmarks::paperR2(), 0.5, true}, {benchmarks::paperS2(), 0.57, false}};
    benchmarks::RunSettings settings(app);
    for (const Experiment &e : experiments)
        settings.set(e.problem.name, nlohmann::json{{"separation", e.separation}, {"shuttle", e.shuttle}});
    settings.writeBeside(outDir + "/paper_iterations.csv");
    for (const Experiment &e : experiments)
    {
        const benchmarks::Problem &p = e.problem;
        LocalPursuit::Options options;
        options.separation = e.separation;
        options.step = stepFraction * e.separation;
        options.maxIterations = 1;
        const LocalPursuit pursuit(p.si, options);

        og::PathGeometric path = p.initial;
        lengths << p.name << ",0," << e.separation << ',' << options.step << ',' << path.length() << ',' << p.optimum
                << ',' << path.length() / p.optimum << ',' << path.getStateCount() << ",0\n";
        writePath(paths, p.name, 0, path);
        for (unsigned int trip = 1; trip <= trips; ++trip)
        {
            // Shuttling: even trips drive back from the target, pursuing the reversed trail.
            const bool back = e.shuttle && trip % 2 == 0;
            if (back)
                path.reverse();
            const LocalPursuit::Summary summary = pursuit.optimize(path);
            if (back)
                path.reverse();
            if (!summary.isSolutionUsable())
            {
                std::cerr << p.name << " trip " << trip << ": " << summary.briefReport() << std::endl;
                return 1;
            }
            lengths << p.name << ',' << trip << ',' << e.separation << ',' << options.step << ',' << path.length()
                    << ',' << p.optimum << ',' << path.length() / p.optimum << ',' << path.getStateCount() << ','
                    << summary.totalSeconds << '\n';
            if (trip <= drawnTrips)
                writePath(paths, p.name, trip, path);
        }
        std::cout << p.name << ": initial " << p.initial.length() << ", after " << trips << " trips " << path.length()
                  << " (optimum " << p.optimum << ")" << std::endl;
    }
    return 0;
}
