// The robots themselves (paper §1-3): N robots shuttling between start and target by local pursuit, simulated by
// formation::FormationSimulator. Writes, for the paper's R² scenario (3 robots 0.5 m apart, 7 trips):
//   formation_trajectories.csv  every robot at every time step
//   formation_trails.csv        every trail laid, its length, and LocalPursuit's path-level iteration beside it
//   formation_trail_points.csv  the trails' points, for the pictures
// and the paper's future-work questions: formation_sweep.csv (trips to within 1% of the optimum against Δ and N,
// holonomic and unicycles with several turn rates), and formation_obstacles.csv (a run among obstacles with a
// limited sensing range). Each 'collisions' column counts the trails that the independent reference check
// (reference/FineCollisionCheck) finds colliding.
#include "FineCollisionCheck.h"
#include "RunSettings.h"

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

    /** The paper's run (§3): robots, separation, trips and the unicycles' turn rate. */
    struct PaperRun
    {
        unsigned int robots{3};
        double separation{0.5};
        unsigned int trips{7};
        double unicycleTurnRate{4.0};
    };
    /** The open questions' sweep: trips at most, robot counts, separations (holonomic) and turn rates (unicycles
        with the paper's robots and separation). */
    struct Sweep
    {
        unsigned int trips{40};
        std::vector<unsigned int> robots{2, 3, 5};
        std::vector<double> separations{0.1, 0.25, 0.5, 1.0, 2.0};
        std::vector<double> turnRates{1.0, 2.0, 4.0, 8.0, 16.0};
    };
    /** The run among obstacles: the paper's robots and separation, a limited sensing range. */
    struct ObstacleRun
    {
        unsigned int trips{10};
        double unicycleTurnRate{8.0};
        double sensingRange{2.0};
        double rawPlanningSeconds{5.0};
    };
    /** The trails' points are written every this many states. */
    constexpr std::size_t kTrailPointStride = 5;

    const char *name(of::Kinematics kinematics)
    {
        return kinematics == of::Kinematics::UNICYCLE ? "unicycle" : "holonomic";
    }

    of::FormationSimulator::Options simulatorOptions(unsigned int robots, double separation, double dt,
                                                     unsigned int trips, of::Kinematics kinematics, double turnRate)
    {
        of::FormationSimulator::Options options;
        options.robots = robots;
        options.separation = separation;
        options.timeStep = dt;
        options.trips = trips;
        options.kinematics = kinematics;
        options.maxTurnRate =
            kinematics == of::Kinematics::UNICYCLE ? turnRate : std::numeric_limits<double>::infinity();
        return options;
    }

    /** The trails of \e summary (the initial one included) that collide or leave the bounds under the independent
        reference check, which shares no code with the validity checker the robots moved by. */
    unsigned int collidingTrails(const oe::Environment &env, const ob::SpaceInformationPtr &si,
                                 const of::FormationSimulator::Summary &summary)
    {
        return reference::FineCollisionCheck(env, si).collidingPaths(summary.trails);
    }

    /** The paper's run, unicycles and holonomic robots: formation_trajectories.csv, formation_trails.csv (with the
        path-level LocalPursuit beside each trail) and formation_trail_points.csv. */
    void runPaper(const oe::Environment &env, const PaperRun &run, double dt, const fs::path &outDir)
    {
        const og::SimpleSetupPtr setup = env.makeSimpleSetup();
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        const og::PathGeometric initial = env.loadInitialPath(si);
        const double optimum = env.referenceLength();
        std::ofstream trajectories(outDir / "formation_trajectories.csv");
        std::ofstream trails(outDir / "formation_trails.csv");
        std::ofstream points(outDir / "formation_trail_points.csv");
        trajectories << "kinematics,time,robot,trip,x,y,theta\n";
        trails << "kinematics,trail,trip,robot,length,path_level,optimum,min_separation,collisions\n";
        points << "kinematics,trail,x,y\n";
        for (const auto kinematics : {of::Kinematics::UNICYCLE, of::Kinematics::HOLONOMIC})
        {
            const auto options =
                simulatorOptions(run.robots, run.separation, dt, run.trips, kinematics, run.unicycleTurnRate);
            const auto summary = of::FormationSimulator(si, options).run(initial);
            const unsigned int collisions = collidingTrails(env, si, summary);
            const std::vector<double> pathLevel =
                pathLevelTrails(si, initial, options.robots, options.trips, options.separation, dt);
            for (const auto &s : summary.trajectory)
                trajectories << name(kinematics) << ',' << s.time << ',' << s.robot << ',' << s.trip << ',' << s.x
                             << ',' << s.y << ',' << s.theta << '\n';
            std::size_t trail = 1;
            for (const auto &trip : summary.trips)
                for (std::size_t k = 1; k < trip.order.size(); ++k, ++trail)
                    trails << name(kinematics) << ',' << trail << ',' << trip.trip << ',' << trip.order[k] << ','
                           << trip.trailLengths[k] << ',' << (trail <= pathLevel.size() ? pathLevel[trail - 1] : 0.0)
                           << ',' << optimum << ',' << trip.minSeparation << ',' << collisions << '\n';
            for (std::size_t t = 0; t < summary.trails.size(); ++t)
                for (std::size_t i = 0; i < summary.trails[t].getStateCount(); i += kTrailPointStride)
                {
                    const double *v = summary.trails[t].getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
                    points << name(kinematics) << ',' << t << ',' << v[0] << ',' << v[1] << '\n';
                }
            std::cout << name(kinematics) << ": newest trail after " << run.trips << " trips "
                      << summary.trails.back().length() / optimum << " of the optimum, colliding trails " << collisions
                      << "\n";
        }
    }

    /** The paper's open questions: Δ and N (holonomic), and the cost of non-holonomic following (ω_max), into
        formation_sweep.csv. */
    void runSweep(const oe::Environment &env, const PaperRun &paper, const Sweep &sweep, double dt,
                  const fs::path &outDir)
    {
        const og::SimpleSetupPtr setup = env.makeSimpleSetup();
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        const og::PathGeometric initial = env.loadInitialPath(si);
        const double optimum = env.referenceLength();
        std::ofstream csv(outDir / "formation_sweep.csv");
        csv << "robots,separation,kinematics,max_turn_rate,trips_to_1pct,ratio_after_7_trips,collisions\n";
        const auto runOne = [&](unsigned int robots, double separation, of::Kinematics kinematics, double turnRate) {
            const auto options = simulatorOptions(robots, separation, dt, sweep.trips, kinematics, turnRate);
            const auto summary = of::FormationSimulator(si, options).run(initial);
            const double afterPaperTrips = summary.trips.size() >= paper.trips ?
                                               summary.trips[paper.trips - 1].trailLengths.back() / optimum :
                                               0.0;
            csv << robots << ',' << separation << ',' << name(kinematics) << ',' << options.maxTurnRate << ','
                << tripsToWithin(summary, optimum, 0.01) << ',' << afterPaperTrips << ','
                << collidingTrails(env, si, summary) << '\n';
        };
        for (const unsigned int robots : sweep.robots)
            for (const double separation : sweep.separations)
                runOne(robots, separation, of::Kinematics::HOLONOMIC, std::numeric_limits<double>::infinity());
        for (const double turnRate : sweep.turnRates)
            runOne(paper.robots, paper.separation, of::Kinematics::UNICYCLE, turnRate);
    }

    /** Among obstacles with local sensing: holonomic robots and unicycles on a raw RRTConnect path, into
        formation_obstacles.csv. False if RRTConnect finds no path. */
    bool runAmongObstacles(const oe::Environment &world, const PaperRun &paper, const ObstacleRun &run, double dt,
                           const fs::path &outDir)
    {
        const og::SimpleSetupPtr ws = world.makeSimpleSetup();
        ws->setPlanner(std::make_shared<og::RRTConnect>(ws->getSpaceInformation()));
        if (ws->solve(run.rawPlanningSeconds) != ob::PlannerStatus::EXACT_SOLUTION)
            return false;
        og::PathGeometric raw = ws->getSolutionPath();
        raw.interpolate();
        std::ofstream out(outDir / "formation_obstacles.csv");
        out << "problem,kinematics,sensing_range,trip,newest_trail,reference,lost_sight_steps,min_separation,"
               "collisions\n";
        for (const auto kinematics : {of::Kinematics::HOLONOMIC, of::Kinematics::UNICYCLE})
        {
            auto options =
                simulatorOptions(paper.robots, paper.separation, dt, run.trips, kinematics, run.unicycleTurnRate);
            options.sensingRange = run.sensingRange;
            const auto summary = of::FormationSimulator(ws->getSpaceInformation(), options).run(raw);
            const unsigned int collisions = collidingTrails(world, ws->getSpaceInformation(), summary);
            for (const auto &trip : summary.trips)
                out << world.name << ',' << name(kinematics) << ',' << options.sensingRange << ',' << trip.trip << ','
                    << trip.trailLengths.back() << ',' << world.referenceLength() << ',' << trip.lostSight << ','
                    << trip.minSeparation << ',' << collisions << '\n';
        }
        return true;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Simulate robot formations running local pursuit (paper §1-3)"};
    app.option_defaults()->always_capture_default();
    std::string outDir = "results", paper = "environments/paper_r2.yaml", obstacles = "environments/boxes_r2.yaml";
    double dt = 0.01;
    app.add_option("--out", outDir, "directory for the CSV files");
    app.add_option("--paper", paper, "the paper's R² problem")->check(CLI::ExistingFile);
    app.add_option("--obstacles", obstacles, "a world with obstacles for the sensing run")->check(CLI::ExistingFile);
    app.add_option("--time-step", dt, "simulation step dt [s]")->check(CLI::PositiveNumber);
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);  // the obstacle run's initial path
    fs::create_directories(outDir);
    const PaperRun paperRun;
    const Sweep sweep;
    const ObstacleRun obstacleRun;
    benchmarks::RunSettings settings(app);
    settings.set("robots", paperRun.robots)
        .set("separation", paperRun.separation)
        .set("trips", paperRun.trips)
        .set("unicycle_turn_rate", paperRun.unicycleTurnRate)
        .set("sweep_trips", sweep.trips)
        .set("obstacle_trips", obstacleRun.trips)
        .set("obstacle_unicycle_turn_rate", obstacleRun.unicycleTurnRate)
        .set("sensing_range", obstacleRun.sensingRange);
    for (const char *csv : {"formation_trajectories.csv", "formation_trails.csv", "formation_trail_points.csv",
                            "formation_sweep.csv", "formation_obstacles.csv"})
        settings.writeBeside((fs::path(outDir) / csv).string());

    const oe::Environment env = oe::loadEnvironment(paper);
    runPaper(env, paperRun, dt, outDir);
    runSweep(env, paperRun, sweep, dt, outDir);
    if (!runAmongObstacles(oe::loadEnvironment(obstacles), paperRun, obstacleRun, dt, outDir))
    {
        std::cerr << "ompl_ext_formation: no initial path on " << obstacles << "\n";
        return 1;
    }
    return 0;
}
