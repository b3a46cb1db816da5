// Convergence from the optimal homotopy class (docs/collision.md): on box worlds whose
// optimum the visibility graph gives at the clearance margin (the environment file's own world and seeded random
// ones whose optimum bends), a path in the optimal class (the visibility-graph path around obstacles inflated a little
// further, each segment split at a point pushed sideways where that stays valid) is shortened by LocalPursuit and by
// PathSimplifier::simplifyMax under the file's motion check. Every output is re-checked by the independent fine check.
// Writes optimal_class.csv: each output's length against the optimum.
#include "FineCollisionCheck.h"
#include "RunSettings.h"
#include "VisibilityGraph.h"

#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/environment/EnvironmentLoader.h"

#include <CLI/CLI.hpp>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    namespace oe = ompl_ext::environment;
    namespace oc = ompl_ext::collision;

    /** Boxes in a random world, their sizes' range, and how far their centres keep from the start and goal. */
    constexpr std::size_t kBoxesPerWorld = 12;
    constexpr double kMinBoxSize = 0.5, kMaxBoxSize = 2.0, kKeepAway = 1.8;
    /** The optimal-class path's corners keep this much more than the margin; its splits move up to this sideways. */
    constexpr double kLooseInflation = 0.02, kSidewaysShift = 0.3;
    /** The independent re-check's samples per resolution step of a motion. */
    constexpr unsigned int kFineSamplesPerStep = ompl_ext::reference::FineCollisionCheck::kDefaultSamplesPerSegment;
    /** LocalPursuit(tight) runs with this relative tolerance (the default, 10⁻³, stops once an iteration gains less
        than 0.1%: from a path this close to the optimum, about where it starts) and search resolution (the
        default, 1, cannot resolve some views that open just past a vertex, which then stays put). */
    constexpr double kTightRelativeTolerance = 1e-5, kTightSearchResolution = 1e-2;

    /** \e base with kBoxesPerWorld random axis-aligned boxes in place of its obstacles, away from start and goal. */
    oe::Environment randomBoxWorld(const oe::Environment &base, ompl::RNG &rng)
    {
        oe::Environment env = base;
        env.obstacles.clear();
        env.optimum.reset();
        const Eigen::Vector2d start(base.start[0], base.start[1]), goal(base.goal[0], base.goal[1]);
        while (env.obstacles.size() < kBoxesPerWorld)
        {
            const Eigen::Vector2d center(rng.uniformReal(base.low.x() + 1.0, base.high.x() - 1.0),
                                         rng.uniformReal(base.low.y() + 1.0, base.high.y() - 1.0));
            if ((center - start).norm() > kKeepAway && (center - goal).norm() > kKeepAway)
                env.obstacles.emplace_back(
                    oc::Box{center,
                            {rng.uniformReal(kMinBoxSize, kMaxBoxSize), rng.uniformReal(kMinBoxSize, kMaxBoxSize)},
                            0.0});
        }
        return env;
    }

    /** A path in the optimal homotopy class of \e env, or an empty one if the world has no path. */
    og::PathGeometric optimalClassPath(const oe::Environment &env, const ob::SpaceInformationPtr &si, ompl::RNG &rng)
    {
        const auto corners =
            ompl_ext::reference::VisibilityGraph(env.obstacles, env.low, env.high, kLooseInflation, env.clearance)
                .shortestPath({env.start[0], env.start[1]}, {env.goal[0], env.goal[1]});
        og::PathGeometric path(si);
        ob::ScopedState<> s(si->getStateSpace()), end(si->getStateSpace());
        for (std::size_t i = 0; i < corners.size(); ++i)
        {
            if (i > 0)
            {
                const Eigen::Vector2d a = corners[i - 1], b = corners[i];
                const Eigen::Vector2d normal = Eigen::Vector2d(a.y() - b.y(), b.x() - a.x()).normalized();
                const Eigen::Vector2d mid = 0.5 * (a + b) + rng.uniformReal(-kSidewaysShift, kSidewaysShift) * normal;
                s[0] = mid.x(), s[1] = mid.y();
                end[0] = b.x(), end[1] = b.y();
                if (si->isValid(s.get()) && si->checkMotion(path.getStates().back(), s.get()) &&
                    si->checkMotion(s.get(), end.get()))
                    path.append(s.get());
            }
            s[0] = corners[i].x(), s[1] = corners[i].y();
            path.append(s.get());
        }
        return path;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"LocalPursuit and simplifyMax from paths in the optimal homotopy class of box worlds"};
    app.option_defaults()->always_capture_default();
    std::string file, out{"results/optimal_class.csv"};
    unsigned int worlds{20};
    std::uint_fast32_t seed{1};
    app.add_option("environment", file, "a point robot among boxes in R² (its world is the first)")
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--out", out, "CSV file to write")->capture_default_str();
    app.add_option("--worlds", worlds, "worlds: the file's and random ones")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--seed", seed, "seed of OMPL's random numbers")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    ompl::RNG::setSeed(seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const oe::Environment base = oe::loadEnvironment(file);
    if (base.spaceType != oe::SpaceType::R2 || base.robot.type != oc::PlanarRobot::Type::POINT)
    {
        std::cerr << file << ": a point robot in R² is needed, for the visibility graph's optimum\n";
        return 2;
    }
    if (std::filesystem::path(out).has_parent_path())
        std::filesystem::create_directories(std::filesystem::path(out).parent_path());
    ompl_ext::benchmarks::RunSettings(app)
        .set("boxes_per_world", kBoxesPerWorld)
        .set("box_sizes", std::vector<double>{kMinBoxSize, kMaxBoxSize})
        .set("loose_inflation", kLooseInflation)
        .set("sideways_shift", kSidewaysShift)
        .set("fine_samples_per_step", kFineSamplesPerStep)
        .set("tight_relative_tolerance", kTightRelativeTolerance)
        .set("tight_search_resolution", kTightSearchResolution)
        .writeBeside(out);
    std::ofstream csv(out);
    csv << std::setprecision(12)
        << "world,method,motion_check,clearance,optimum,initial_length,final_length,final_states,seconds,valid,"
           "valid_fine\n";
    ompl::RNG rng;
    for (unsigned int world = 0; world < worlds;)
    {
        const oe::Environment env = world == 0 ? base : randomBoxWorld(base, rng);
        const auto optimal = ompl_ext::reference::VisibilityGraph(env.obstacles, env.low, env.high, 1e-9, env.clearance)
                                 .shortestPath({env.start[0], env.start[1]}, {env.goal[0], env.goal[1]});
        const og::SimpleSetupPtr setup = env.makeSimpleSetup();
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        const og::PathGeometric input = optimalClassPath(env, si, rng);
        if (optimal.size() < 3 || input.getStateCount() < 3 || !input.check())
        {
            if (world == 0)
            {
                std::cerr << file << ": no valid path that bends in the optimal class\n";
                return 1;
            }
            continue;  // a random world without a path, or whose optimum is straight: draw another
        }
        const ompl_ext::reference::FineCollisionCheck fine(env, si, kFineSamplesPerStep);
        og::PathSimplifier simplifier(si);
        const ompl_ext::LocalPursuit pursuit(si);
        ompl_ext::LocalPursuit::Options tight;
        tight.relativeTolerance = kTightRelativeTolerance;
        tight.searchResolution = kTightSearchResolution;
        const ompl_ext::LocalPursuit tightPursuit(si, tight);
        for (const std::string method : {"simplifyMax", "LocalPursuit", "LocalPursuit(tight)"})
        {
            og::PathGeometric path = input;
            const ompl::time::point start = ompl::time::now();
            if (method == "simplifyMax")
                simplifier.simplifyMax(path);
            else
                (method == "LocalPursuit" ? pursuit : tightPursuit).optimize(path);
            const double seconds = ompl::time::seconds(ompl::time::now() - start);
            csv << world << ',' << method << ',' << oe::toString(env.motionCheck) << ',' << env.clearance << ','
                << ompl_ext::reference::VisibilityGraph::length(optimal) << ',' << input.length() << ','
                << path.length() << ',' << path.getStateCount() << ',' << seconds << ',' << path.check() << ','
                << fine.pathIsFree(path) << '\n';
        }
        ++world;
    }
    std::cout << file << ": " << worlds << " worlds compared" << std::endl;
    return 0;
}
