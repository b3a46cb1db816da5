// The robots themselves (paper §1-3): N robots shuttling between start and target by local pursuit, simulated by
// formation::FormationSimulator. Writes, for the paper's R² scenario (3 robots 0.5 m apart, 7 trips):
//   formation_trajectories.csv  every robot at every time step
//   formation_trails.csv        every trail laid, its length, and LocalPursuit's path-level iteration beside it
//   formation_trail_points.csv  the trails' points, for the pictures
// and the paper's future-work questions: formation_sweep.csv (trips to within 1% of the optimum against Δ and N,
// holonomic and unicycles with several turn rates), and formation_obstacles.csv (a run among obstacles with a
// limited sensing range).
#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/environment/EnvironmentLoader.h"
#include "ompl_ext/formation/FormationSimulator.h"

#include <CLI/CLI.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>

using namespace ompl_ext;
namespace ob = ompl::base;
namespace fs = std::filesystem;
namespace og = ompl::geometric;
namespace oe = ompl_ext::environment;
namespace of = ompl_ext::formation;

namespace
{
    /** The path-level counterpart: one LocalPursuit iteration per trail the formation lays, in the direction the
        robots travel (the order reverses at every trip). */
    std::vector<double> pathLevelTrails(const ob::SpaceInformationPtr &si, og::PathGeometric path, unsigned int robots,
                                        unsigned int trips, double separation, double step)
    {
        LocalPursuit::Options options;
        options.separation = separation;
        options.step = step;
        options.maxIterations = 1;
        options.relativeTolerance = 0.0;
        const LocalPursuit pursuit(si, options);
        std::vector<double> lengths;
        for (unsigned int trip = 1; trip <= trips; ++trip)
        {
            if (trip > 1)
                path.reverse();
            for (unsigned int k = 1; k < robots; ++k)
            {
                pursuit.optimize(path);
                lengths.push_back(path.length());
            }
        }
        return lengths;
    }

    /** Trips until the newest trail is within \e tolerance of \e optimum (0 if never). */
    unsigned int tripsToWithin(const of::FormationSimulator::Summary &summary, double optimum, double tolerance)
    {
        for (const auto &trip : summary.trips)
            if (trip.trailLengths.size() > 1 && trip.trailLengths.back() <= (1.0 + tolerance) * optimum)
                return trip.trip;
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Simulate robot formations running local pursuit (paper §1-3)"};
    std::string outDir = "results", paper = "environments/paper_r2.yaml", obstacles = "environments/boxes_r2.yaml";
    double dt = 0.01;
    app.add_option("--out", outDir, "directory for the CSV files")->capture_default_str();
    app.add_option("--paper", paper, "the paper's R² problem")->check(CLI::ExistingFile)->capture_default_str();
    app.add_option("--obstacles", obstacles, "a world with obstacles for the sensing run")
        ->check(CLI::ExistingFile)
        ->capture_default_str();
    app.add_option("--time-step", dt, "simulation step dt [s]")->check(CLI::PositiveNumber)->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);  // the obstacle run's initial path
    fs::create_directories(outDir);

    const oe::Environment env = oe::loadEnvironment(paper);
    const og::SimpleSetupPtr setup = env.makeSimpleSetup();
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
    const og::PathGeometric initial = env.loadInitialPath(si);
    const double optimum = env.referenceLength();

    // The paper's run: 3 unicycles, 0.5 m apart, 7 trips (turn rate 4 rad/s), and holonomic robots beside them.
    std::ofstream trajectories(fs::path(outDir) / "formation_trajectories.csv");
    std::ofstream trails(fs::path(outDir) / "formation_trails.csv");
    std::ofstream points(fs::path(outDir) / "formation_trail_points.csv");
    trajectories << "kinematics,time,robot,trip,x,y,theta\n";
    trails << "kinematics,trail,trip,robot,length,path_level,optimum,min_separation,collisions\n";
    points << "kinematics,trail,x,y\n";
    for (const auto kinematics : {of::Kinematics::UNICYCLE, of::Kinematics::HOLONOMIC})
    {
        of::FormationSimulator::Options options;
        options.robots = 3;
        options.separation = 0.5;
        options.timeStep = dt;
        options.trips = 7;
        options.kinematics = kinematics;
        options.maxTurnRate = kinematics == of::Kinematics::UNICYCLE ? 4.0 : std::numeric_limits<double>::infinity();
        const auto summary = of::FormationSimulator(si, options).run(initial);
        const std::string name = kinematics == of::Kinematics::UNICYCLE ? "unicycle" : "holonomic";
        const std::vector<double> pathLevel =
            pathLevelTrails(si, initial, options.robots, options.trips, options.separation, dt);
        for (const auto &s : summary.trajectory)
            trajectories << name << ',' << s.time << ',' << s.robot << ',' << s.trip << ',' << s.x << ',' << s.y << ','
                         << s.theta << '\n';
        std::size_t trail = 1;
        for (const auto &trip : summary.trips)
            for (std::size_t k = 1; k < trip.order.size(); ++k, ++trail)
                trails << name << ',' << trail << ',' << trip.trip << ',' << trip.order[k] << ','
                       << trip.trailLengths[k] << ',' << (trail <= pathLevel.size() ? pathLevel[trail - 1] : 0.0) << ','
                       << optimum << ',' << trip.minSeparation << ',' << summary.collisions << '\n';
        for (std::size_t t = 0; t < summary.trails.size(); ++t)
            for (std::size_t i = 0; i < summary.trails[t].getStateCount(); i += 5)
            {
                const double *v = summary.trails[t].getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
                points << name << ',' << t << ',' << v[0] << ',' << v[1] << '\n';
            }
        std::cout << name << ": newest trail after 7 trips " << summary.trails.back().length() / optimum
                  << " of the optimum, collisions " << summary.collisions << "\n";
    }

    // The paper's open questions: Δ and N (holonomic), and the cost of non-holonomic following (ω_max).
    std::ofstream sweep(fs::path(outDir) / "formation_sweep.csv");
    sweep << "robots,separation,kinematics,max_turn_rate,trips_to_1pct,ratio_after_7_trips,collisions\n";
    const auto runSweep = [&](unsigned int robots, double separation, of::Kinematics kinematics, double turnRate) {
        of::FormationSimulator::Options options;
        options.robots = robots;
        options.separation = separation;
        options.timeStep = dt;
        options.trips = 40;
        options.kinematics = kinematics;
        options.maxTurnRate = turnRate;
        const auto summary = of::FormationSimulator(si, options).run(initial);
        double afterSeven = summary.trips.size() >= 7 ? summary.trips[6].trailLengths.back() / optimum : 0.0;
        sweep << robots << ',' << separation << ','
              << (kinematics == of::Kinematics::UNICYCLE ? "unicycle" : "holonomic") << ',' << turnRate << ','
              << tripsToWithin(summary, optimum, 0.01) << ',' << afterSeven << ',' << summary.collisions << '\n';
    };
    for (const unsigned int robots : {2u, 3u, 5u})
        for (const double separation : {0.1, 0.25, 0.5, 1.0, 2.0})
            runSweep(robots, separation, of::Kinematics::HOLONOMIC, std::numeric_limits<double>::infinity());
    for (const double turnRate : {1.0, 2.0, 4.0, 8.0, 16.0})
        runSweep(3, 0.5, of::Kinematics::UNICYCLE, turnRate);

    // Among obstacles with local sensing: 3 holonomic robots and 3 unicycles on a raw RRTConnect path.
    {
        const oe::Environment world = oe::loadEnvironment(obstacles);
        const og::SimpleSetupPtr ws = world.makeSimpleSetup();
        ws->setPlanner(std::make_shared<og::RRTConnect>(ws->getSpaceInformation()));
        if (ws->solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION)
        {
            std::cerr << "ompl_ext_formation: no initial path on " << obstacles << "\n";
            return 1;
        }
        og::PathGeometric raw = ws->getSolutionPath();
        raw.interpolate();
        std::ofstream out(fs::path(outDir) / "formation_obstacles.csv");
        out << "problem,kinematics,sensing_range,trip,newest_trail,reference,lost_sight_steps,min_separation,"
               "collisions\n";
        for (const auto kinematics : {of::Kinematics::HOLONOMIC, of::Kinematics::UNICYCLE})
        {
            of::FormationSimulator::Options options;
            options.robots = 3;
            options.separation = 0.5;
            options.timeStep = dt;
            options.trips = 10;
            options.kinematics = kinematics;
            options.maxTurnRate =
                kinematics == of::Kinematics::UNICYCLE ? 8.0 : std::numeric_limits<double>::infinity();
            options.sensingRange = 2.0;
            const auto summary = of::FormationSimulator(ws->getSpaceInformation(), options).run(raw);
            for (const auto &trip : summary.trips)
                out << world.name << ',' << (kinematics == of::Kinematics::UNICYCLE ? "unicycle" : "holonomic") << ','
                    << options.sensingRange << ',' << trip.trip << ',' << trip.trailLengths.back() << ','
                    << world.referenceLength() << ',' << trip.lostSight << ',' << trip.minSeparation << ','
                    << summary.collisions << '\n';
        }
    }
    return 0;
}
