// ompl_ext_stress: LocalPursuit's guarantees (never longer, every motion valid, endpoints kept) measured over many
// randomised optimisations on every kind of space: random worlds (boxes, circles, polygons, caps, balls), random
// valid input paths (raw RRTConnect paths and random valid polylines, some densely interpolated), random Options
// in their documented ranges and random termination conditions (none, short time limits, and ones that fire after
// a number of polls, mid-iteration). Every output is re-checked independently of the validator the optimiser used:
// FineCollisionCheck (FCL solids, dense samples) on the planar, Dubins, Reeds-Shepp, S² and terrain worlds;
// closed-form segment-ball distances on R^n and SE(3); and every output passes path.check() on its own
// SpaceInformation. Where no sound check exists (Reeds-Shepp, a discrete check at δ = 0) the independent check's
// count of invalid outputs from valid inputs is set beside simplifyMax's on the same inputs, and may not exceed it.
// Each world runs in its own process, so a crash is counted (with the runs it took down) instead of ending the
// campaign. Writes one CSV row per space; exits 1 if any guarantee failed.
#include "FineCollisionCheck.h"
#include "RunSettings.h"
#include "SegmentPointDistance.h"

#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/environment/Environment.h"
#include "ompl_ext/environment/EnvironmentLoader.h"

#include <CLI/CLI.hpp>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

using namespace ompl_ext;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    namespace oe = ompl_ext::environment;
    namespace oc = ompl_ext::collision;

    /** What the runs of one world (or a space) found. */
    struct Tally
    {
        unsigned long runs{0}, longer{0}, invalid{0}, endpointChanged{0}, crashed{0}, exceptions{0}, rejected{0};
        unsigned long failsOwnCheck{0};  ///< outputs that fail path.check() on their own SpaceInformation
        unsigned long invalidInputs{0};  ///< of the invalid outputs, those whose input was already invalid
        /** Under a check that is not sound (discrete, δ = 0): outputs of independently valid inputs that the
            independent check finds invalid. */
        unsigned long invalidUnsound{0};
        unsigned long invalidUnsoundSimplifyMax{0};  ///< the same count for simplifyMax on the same inputs
        double seconds{0.0};

        void add(const Tally &o)
        {
            runs += o.runs;
            longer += o.longer;
            invalid += o.invalid;
            failsOwnCheck += o.failsOwnCheck;
            endpointChanged += o.endpointChanged;
            crashed += o.crashed;
            exceptions += o.exceptions;
            rejected += o.rejected;
            invalidInputs += o.invalidInputs;
            invalidUnsound += o.invalidUnsound;
            invalidUnsoundSimplifyMax += o.invalidUnsoundSimplifyMax;
            seconds += o.seconds;
        }
    };

    /** A world to optimise in: its SpaceInformation, start and goal, and the independent check of an output. */
    struct World
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        std::function<bool(const og::PathGeometric &)> independentlyValid;
        /** As environment::motionCheckIsSound; the R^n and SE(3) ball worlds' discrete checks have a margin that
            covers their sampling gap. */
        bool soundCheck{true};
        /** The space, world seed, check and margin, for --explain. */
        std::string description;
        /** The world as an environment file (worlds made from one), for --explain. */
        const oe::Environment *environment{nullptr};
    };

    /** Set by --explain: a folder where every invalid output (under an unsound check: of a valid input) is written,
        with its input and (for worlds made from an environment) the world as YAML. */
    std::string explainFolder;

    /** Random Options in their documented ranges. */
    LocalPursuit::Options randomOptions(ompl::RNG &rng, double length, bool symmetric)
    {
        LocalPursuit::Options o;
        if (rng.uniformBool())
            o.separation = rng.uniformReal(0.01, 1.0) * length;
        if (rng.uniformBool())
            o.step = rng.uniformReal(0.05, 1.0) * (o.separation > 0.0 ? o.separation : length);
        o.minSeparationFraction = std::pow(10.0, rng.uniformReal(-4.0, 0.0));
        o.maxIterations = static_cast<unsigned int>(std::pow(10.0, rng.uniformReal(0.0, 2.0)));
        if (rng.uniformBool())
            o.relativeTolerance = rng.uniformReal(0.0, 0.05);
        if (rng.uniformBool())
            o.searchResolution = std::pow(10.0, rng.uniformReal(-2.0, 0.0));
        o.alternateDirection = symmetric && rng.uniformReal(0.0, 1.0) < 0.3;
        o.checkAllInputMotions = rng.uniformBool();
        return o;
    }

    /** The independent re-check's samples per resolution step of a motion. */
    constexpr unsigned int kFineSamplesPerStep = 8;
    /** The safety time limit of a run without a termination condition. */
    constexpr double kSafetySeconds = 0.5;

    /** None (within a safety limit of kSafetySeconds), a short time limit, or one that fires after a number of polls.
     */
    ob::PlannerTerminationCondition randomTermination(ompl::RNG &rng)
    {
        const double kind = rng.uniformReal(0.0, 1.0);
        if (kind < 0.4)
            return ob::timedPlannerTerminationCondition(kSafetySeconds);
        if (kind < 0.7)
            return ob::timedPlannerTerminationCondition(std::pow(10.0, rng.uniformReal(-4.0, -1.0)));
        auto polls = std::make_shared<long>(static_cast<long>(std::pow(10.0, rng.uniformReal(0.0, 3.0))));
        return ob::PlannerTerminationCondition([polls] { return --*polls < 0; });
    }

    /** A raw RRTConnect path, or a random valid polyline from start to goal (half of them interpolated densely). */
    bool randomInputPath(ompl::RNG &rng, const World &w, og::PathGeometric &path)
    {
        const ob::State *start = w.pdef->getStartState(0);
        const ob::State *goal = w.pdef->getGoal()->as<ob::GoalState>()->getState();
        path = og::PathGeometric(w.si);
        if (rng.uniformBool())
        {
            path.append(start);
            ob::StateSamplerPtr sampler = w.si->allocStateSampler();
            ob::State *candidate = w.si->allocState();
            for (int attempt = 0; attempt < 300; ++attempt)
            {
                const ob::State *last = path.getState(path.getStateCount() - 1);
                if (path.getStateCount() > 2 && w.si->checkMotion(last, goal))
                {
                    path.append(goal);
                    break;
                }
                sampler->sampleUniformNear(candidate, last, rng.uniformReal(0.5, 3.0));
                if (w.si->isValid(candidate) && w.si->checkMotion(last, candidate))
                    path.append(candidate);
            }
            w.si->freeState(candidate);
        }
        if (path.getStateCount() < 2 || !w.si->equalStates(path.getState(path.getStateCount() - 1), goal))
        {
            auto planner = std::make_shared<og::RRTConnect>(w.si);
            w.pdef->clearSolutionPaths();
            planner->setProblemDefinition(w.pdef);
            planner->setup();
            if (planner->solve(ob::timedPlannerTerminationCondition(0.2)) != ob::PlannerStatus::EXACT_SOLUTION)
                return false;
            path = *w.pdef->getSolutionPath()->as<og::PathGeometric>();
        }
        if (rng.uniformReal(0.0, 1.0) < 0.3)
        {
            // Interpolated states split each motion, and the space's curve between two of them need not be the
            // piece of the original (a Dubins curve between two points of one can be another): keep the denser
            // path only if every motion still passes the check.
            og::PathGeometric dense = path;
            dense.interpolate(static_cast<unsigned int>(path.getStateCount() * rng.uniformInt(2, 20)));
            bool valid = true;
            for (std::size_t i = 0; valid && i + 1 < dense.getStateCount(); ++i)
                valid =
                    w.si->isValid(dense.getState(i + 1)) && w.si->checkMotion(dense.getState(i), dense.getState(i + 1));
            if (valid)
                path = dense;
        }
        return true;
    }

    /** Writes a failure of run \e run in \e w to explainFolder and says so on stderr. */
    void explain(const World &w, unsigned int run, const og::PathGeometric &input, const og::PathGeometric &output)
    {
        std::string name = w.description + " run " + std::to_string(run);
        std::replace_if(
            name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
        const std::string stem = explainFolder + "/" + name;
        std::ofstream inputFile(stem + ".input.path"), outputFile(stem + ".output.path");
        inputFile << std::setprecision(17);
        outputFile << std::setprecision(17);
        input.printAsMatrix(inputFile);
        output.printAsMatrix(outputFile);
        if (w.environment != nullptr)
            oe::saveYamlEnvironment(*w.environment, stem + ".yaml");
        std::cerr << "invalid output: " << w.description << ", run " << run << ": " << stem << ".*\n";
    }

    /** Runs \e runs random optimisations in \e w. */
    Tally runWorld(ompl::RNG &rng, const World &w, unsigned int runs)
    {
        Tally tally;
        const bool symmetric = w.si->getStateSpace()->hasSymmetricDistance();
        unsigned int failures = 0;
        for (unsigned int r = 0; r < runs; ++r)
        {
            og::PathGeometric input(w.si);
            if (!randomInputPath(rng, w, input))
            {
                if (++failures == 2)
                    break;  // start and goal are probably not connected: the next world
                continue;
            }
            ++tally.runs;
            og::PathGeometric path = input;
            const ompl::time::point start = ompl::time::now();
            try
            {
                const LocalPursuit pursuit(w.si, randomOptions(rng, input.length(), symmetric));
                const LocalPursuit::Summary summary = pursuit.optimize(path, randomTermination(rng));
                tally.rejected += summary.isSolutionUsable() ? 0 : 1;
            }
            catch (const std::exception &)
            {
                ++tally.exceptions;
                continue;
            }
            tally.seconds += ompl::time::seconds(ompl::time::now() - start);
            tally.longer += path.length() > input.length() * (1.0 + 1e-12) ? 1 : 0;
            const std::size_t last = path.getStateCount() - 1, inputLast = input.getStateCount() - 1;
            tally.endpointChanged += path.getStateCount() < 2 ||
                                             !w.si->equalStates(path.getState(0), input.getState(0)) ||
                                             !w.si->equalStates(path.getState(last), input.getState(inputLast)) ?
                                         1 :
                                         0;
            tally.failsOwnCheck += path.check() ? 0 : 1;
            const bool outputValid = w.independentlyValid(path);
            if (w.soundCheck)
            {
                if (!outputValid)
                {
                    ++tally.invalid;
                    tally.invalidInputs += w.independentlyValid(input) ? 0 : 1;
                    if (!explainFolder.empty())
                        explain(w, r, input, path);
                }
            }
            else if (w.independentlyValid(input))
            {
                // No sound check exists: the baseline is OMPL's simplifier on the same valid inputs.
                og::PathGeometric simplified = input;
                og::PathSimplifier(w.si).simplifyMax(simplified);
                tally.invalidUnsoundSimplifyMax += w.independentlyValid(simplified) ? 0 : 1;
                tally.invalidUnsound += outputValid ? 0 : 1;
                if (!outputValid && !explainFolder.empty())
                    explain(w, r, input, path);
            }
        }
        return tally;
    }

    // ---- Worlds from environment descriptions (planar, Dubins, Reeds-Shepp, S², terrain) ----

    oc::PlanarObstacle randomPlanarObstacle(ompl::RNG &rng, const Eigen::Vector2d &low, const Eigen::Vector2d &high)
    {
        const Eigen::Vector2d center(rng.uniformReal(low.x(), high.x()), rng.uniformReal(low.y(), high.y()));
        const double kind = rng.uniformReal(0.0, 1.0);
        if (kind < 0.4)
            return oc::Box{
                center, {rng.uniformReal(0.2, 2.0), rng.uniformReal(0.2, 2.0)}, rng.uniformReal(-M_PI, M_PI)};
        if (kind < 0.7)
            return oc::Circle{center, rng.uniformReal(0.2, 1.2)};
        // A convex polygon: 3-7 vertices at increasing angles around the centre.
        oc::Polygon polygon;
        const int n = rng.uniformInt(3, 7);
        const double phase = rng.uniformReal(0.0, 2.0 * M_PI);
        for (int i = 0; i < n; ++i)
        {
            const double angle = phase + 2.0 * M_PI * (i + rng.uniformReal(0.1, 0.9)) / n;
            const double radius = rng.uniformReal(0.4, 1.2);
            polygon.vertices.push_back(center + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
        }
        return polygon;
    }

    /** A random environment of \e space with a valid start and goal, as a World; false if none was found. */
    bool randomEnvironmentWorld(ompl::RNG &rng, const std::string &space, oe::Environment &env, World &world)
    {
        env = oe::Environment();
        env.name = "stress_" + space;
        if (!oe::fromString(space, &env.spaceType))
            throw std::invalid_argument("not an environment space: " + space);
        env.low = {0.0, 0.0};
        env.high = {10.0, 10.0};
        const double margins[] = {0.0, 0.01, 0.05};
        env.clearance = margins[rng.uniformInt(0, 2)];
        const bool planar = env.spaceType != oe::SpaceType::S2 && env.spaceType != oe::SpaceType::TERRAIN;
        if (env.spaceType == oe::SpaceType::R2)
            env.robot =
                rng.uniformBool() ? oc::PlanarRobot::point() : oc::PlanarRobot::disc(rng.uniformReal(0.05, 0.3));
        else if (planar)
            env.robot = oc::PlanarRobot::box(rng.uniformReal(0.3, 1.0), rng.uniformReal(0.2, 0.5));
        if (oe::isCar(env.spaceType))
            env.turningRadius = rng.uniformReal(0.3, 1.5);
        if (planar)
            for (int i = rng.uniformInt(0, 10); i > 0; --i)
                env.obstacles.push_back(randomPlanarObstacle(rng, env.low, env.high));
        if (env.spaceType == oe::SpaceType::S2)
        {
            env.bodyRadius = rng.uniformBool() ? 0.0 : rng.uniformReal(0.01, 0.05);
            for (int i = rng.uniformInt(1, 8); i > 0; --i)
            {
                Eigen::Vector3d c(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
                env.caps.push_back({c.normalized(), rng.uniformReal(0.05, 0.4)});
            }
        }
        if (env.spaceType == oe::SpaceType::TERRAIN)
        {
            env.surface.type = oe::SurfaceType::GAUSSIANS;
            for (int i = rng.uniformInt(1, 5); i > 0; --i)
                env.surface.hills.push_back({{rng.uniformReal(1.0, 9.0), rng.uniformReal(1.0, 9.0)},
                                             rng.uniformReal(0.8, 2.5),
                                             rng.uniformReal(-2.0, 2.0)});
        }
        // The checks this world allows, chosen at random.
        std::vector<oe::MotionCheck> checks{oe::MotionCheck::DISCRETE};
        if (oe::strictestMotionCheck(env) != oe::MotionCheck::DISCRETE)
            checks.push_back(oe::strictestMotionCheck(env));
        if (oe::strictestMotionCheck(env) == oe::MotionCheck::EXACT)
            checks.push_back(oe::MotionCheck::CERTIFIED);
        env.motionCheck = checks[rng.uniformInt(0, static_cast<int>(checks.size()) - 1)];
        const std::size_t dimension = oe::poseDimension(env.spaceType);
        for (int attempt = 0; attempt < 100; ++attempt)
        {
            env.start.clear();
            env.goal.clear();
            for (std::vector<double> *q : {&env.start, &env.goal})
            {
                if (env.spaceType == oe::SpaceType::S2)
                    *q = {rng.uniformReal(-M_PI, M_PI), rng.uniformReal(0.1, M_PI - 0.1)};
                else
                    *q = {rng.uniformReal(0.5, 9.5), rng.uniformReal(0.5, 9.5)};
                if (dimension == 3)
                    q->push_back(rng.uniformReal(-M_PI, M_PI));
            }
            try
            {
                const og::SimpleSetupPtr setup = env.makeSimpleSetup();
                world.si = setup->getSpaceInformation();
                world.pdef = setup->getProblemDefinition();
                // 8 samples per resolution step of the validator: finer than it, and affordable at 10⁵ runs.
                auto fine = std::make_shared<reference::FineCollisionCheck>(env, world.si, kFineSamplesPerStep);
                world.independentlyValid = [fine](const og::PathGeometric &p) { return fine->pathIsFree(p); };
                world.soundCheck = oe::motionCheckIsSound(env);
                world.environment = &env;
                world.description = "check " + std::string(oe::toString(env.motionCheck)) + ", clearance " +
                                    std::to_string(env.clearance);
                return true;
            }
            catch (const oe::EnvironmentError &)
            {
                // start or goal in collision: draw again
            }
        }
        return false;
    }

    // ---- R^n and SE(3) among balls: a discrete check whose margin covers its sampling gap ----

    struct Ball
    {
        Eigen::VectorXd center;
        double radius;
    };

    /** R^n (position = the state) or SE(3) (position = its translation; a ball robot of radius \e body). Valid
        states keep the robot at least \e margin from every ball; motions are checked at steps of at most
        \e sampleStep, which a chord of a ball inflated by the margin cannot cross: its sagitta s²/(8(R+m)) is below
        m. The independent check asks every segment to keep a distance above the ball's radius plus \e body. */
    World ballWorld(ompl::RNG &rng, unsigned int n, bool se3)
    {
        const double margin = 0.05, sampleStep = 0.2, body = se3 ? 0.3 : 0.0;
        const unsigned int positionDimension = se3 ? 3 : n;
        ob::RealVectorBounds bounds(positionDimension);
        bounds.setLow(0.0);
        bounds.setHigh(10.0);
        ob::StateSpacePtr space;
        if (se3)
        {
            auto s = std::make_shared<ob::SE3StateSpace>();
            s->setBounds(bounds);
            space = s;
        }
        else
        {
            auto s = std::make_shared<ob::RealVectorStateSpace>(n);
            s->setBounds(bounds);
            space = s;
        }
        auto balls = std::make_shared<std::vector<Ball>>();
        for (int i = rng.uniformInt(0, 12); i > 0; --i)
        {
            Eigen::VectorXd c(positionDimension);
            for (unsigned int k = 0; k < positionDimension; ++k)
                c[k] = rng.uniformReal(0.0, 10.0);
            balls->push_back({c, rng.uniformReal(0.5, 2.0)});
        }
        const auto position = [se3, positionDimension](const ob::State *s) {
            Eigen::VectorXd p(positionDimension);
            if (se3)
            {
                const auto *t = s->as<ob::SE3StateSpace::StateType>();
                p << t->getX(), t->getY(), t->getZ();
            }
            else
                for (unsigned int k = 0; k < positionDimension; ++k)
                    p[k] = s->as<ob::RealVectorStateSpace::StateType>()->values[k];
            return p;
        };
        World w;
        w.si = std::make_shared<ob::SpaceInformation>(space);
        ob::SpaceInformation *si = w.si.get();
        w.si->setStateValidityChecker([si, balls, position, margin, body](const ob::State *s) {
            if (!si->satisfiesBounds(s))
                return false;
            const Eigen::VectorXd p = position(s);
            for (const Ball &b : *balls)
                if ((p - b.center).norm() < b.radius + body + margin)
                    return false;
            return true;
        });
        w.si->setStateValidityCheckingResolution(sampleStep / space->getMaximumExtent());
        w.si->setup();
        w.pdef = std::make_shared<ob::ProblemDefinition>(w.si);
        ob::ScopedState<> start(space), goal(space);
        for (int attempt = 0; attempt < 1000; ++attempt)
        {
            start.random();
            goal.random();
            if (w.si->isValid(start.get()) && w.si->isValid(goal.get()))
                break;
        }
        w.pdef->setStartAndGoalStates(start, goal);
        w.independentlyValid = [si, balls, position, body](const og::PathGeometric &p) {
            for (std::size_t i = 0; i < p.getStateCount(); ++i)
                if (!si->satisfiesBounds(p.getState(i)))
                    return false;
            for (std::size_t i = 0; i + 1 < p.getStateCount(); ++i)
            {
                const Eigen::VectorXd a = position(p.getState(i)), b = position(p.getState(i + 1));
                for (const Ball &ball : *balls)
                    if (reference::segmentPointDistance(a, b, ball.center) <= ball.radius + body)
                        return false;
            }
            return true;
        };
        return w;
    }

    const std::vector<std::string> kSpaces{"r2",  "r3",     "r5",         "r7", "se2",
                                           "se3", "dubins", "reedsshepp", "s2", "terrain"};

    /** A world running in a child process, which writes its tally to a pipe. */
    struct Child
    {
        pid_t pid;
        FILE *results;
        unsigned int runs;
    };

    /** Starts world \e seed of \e space with up to \e runs optimisations in a child process. */
    Child startWorld(const std::string &space, std::uint_fast32_t seed, unsigned int runs)
    {
        int fds[2];
        if (pipe(fds) != 0)
            throw std::runtime_error("pipe failed");
        std::cout.flush();
        const pid_t pid = fork();
        if (pid == 0)
        {
            close(fds[0]);
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed);
            ompl::RNG rng;
            Tally tally;
            World world;
            oe::Environment env;
            bool made = true;
            if (space[0] == 'r' && space != "reedsshepp" && space != "r2")
                world = ballWorld(rng, static_cast<unsigned int>(std::stoi(space.substr(1))), false);
            else if (space == "se3")
                world = ballWorld(rng, 3, true);
            else
                made = randomEnvironmentWorld(rng, space, env, world);
            world.description = space + " world seed " + std::to_string(seed) + ", " + world.description;
            if (made)
                tally = runWorld(rng, world, runs);
            FILE *out = fdopen(fds[1], "w");
            std::fprintf(out, "%lu %lu %lu %lu %lu %lu %lu %lu %lu %lu %.17g\n", tally.runs, tally.longer,
                         tally.invalid, tally.failsOwnCheck, tally.endpointChanged, tally.exceptions, tally.rejected,
                         tally.invalidInputs, tally.invalidUnsound, tally.invalidUnsoundSimplifyMax, tally.seconds);
            std::fclose(out);
            _exit(0);
        }
        close(fds[1]);
        return {pid, fdopen(fds[0], "r"), runs};
    }

    /** The child's tally; if it died, all its runs count as crashed. */
    Tally finishWorld(const Child &child)
    {
        Tally tally;
        const int read = std::fscanf(child.results, "%lu %lu %lu %lu %lu %lu %lu %lu %lu %lu %lg", &tally.runs,
                                     &tally.longer, &tally.invalid, &tally.failsOwnCheck, &tally.endpointChanged,
                                     &tally.exceptions, &tally.rejected, &tally.invalidInputs, &tally.invalidUnsound,
                                     &tally.invalidUnsoundSimplifyMax, &tally.seconds);
        std::fclose(child.results);
        int status = 0;
        waitpid(child.pid, &status, 0);
        if (read != 11 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        {
            tally = Tally();
            tally.runs = tally.crashed = child.runs;
        }
        return tally;
    }

    /** Worlds first, first + 1, ... of space number \e spaceIndex until \e runs optimisations are assigned
        (\e runsPerWorld each), at most \e jobs at a time. The worlds and their seeds do not depend on jobs. */
    Tally runWorlds(const std::string &space, std::size_t spaceIndex, std::uint_fast32_t seed, unsigned int first,
                    unsigned int runs, unsigned int runsPerWorld, unsigned int jobs)
    {
        Tally tally;
        std::vector<Child> running;
        for (unsigned int world = first, assigned = 0; assigned < runs; ++world)
        {
            const unsigned int count = std::min(runsPerWorld, runs - assigned);
            assigned += count;
            if (running.size() >= jobs)
            {
                tally.add(finishWorld(running.front()));
                running.erase(running.begin());
            }
            running.push_back(startWorld(
                space, seed * 1000003u + static_cast<std::uint_fast32_t>(spaceIndex * 100000 + world), count));
        }
        for (const Child &child : running)
            tally.add(finishWorld(child));
        return tally;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Randomised LocalPursuit runs on every kind of space, each output re-checked independently"};
    app.option_defaults()->always_capture_default();
    unsigned int runs = 100000, runsPerWorld = 50, jobs = 1;
    std::uint_fast32_t seed = 1;
    std::string out = "results/stress.csv";
    std::vector<std::string> spaces = kSpaces;
    app.add_option("--runs", runs, "optimisations in all (split evenly over the spaces)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--runs-per-world", runsPerWorld, "optimisations per random world")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--jobs", jobs, "worlds at a time, one process each")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--seed", seed, "seed; world w of a space is seeded from it")->capture_default_str();
    app.add_option("--spaces", spaces, "spaces to run")->check(CLI::IsMember(kSpaces))->capture_default_str();
    app.add_option("--out", out, "CSV file to write")->capture_default_str();
    app.add_option(
           "--explain", explainFolder,
           "folder to write every invalid output to (under an unsound check: of a valid input), with its input and world")
        ->check(CLI::ExistingDirectory);
    CLI11_PARSE(app, argc, argv);

    std::ofstream csv(out);
    if (!csv)
    {
        std::cerr << "ompl_ext_stress: cannot write " << out << "\n";
        return 2;
    }
    benchmarks::RunSettings(app)
        .set("fine_samples_per_step", kFineSamplesPerStep)
        .set("safety_seconds", kSafetySeconds)
        .writeBeside(out);
    csv << "space,runs,longer,invalid,fails_own_check,endpoint_changed,crashed,exceptions,rejected_input,invalid_inputs,"
           "invalid_unsound_check,invalid_unsound_check_simplifymax,seconds\n";
    Tally total;
    bool clean = true;
    for (std::size_t s = 0; s < spaces.size(); ++s)
    {
        const std::string &space = spaces[s];
        const unsigned int target = runs / static_cast<unsigned int>(spaces.size());
        const ompl::time::point spaceStart = ompl::time::now();
        Tally tally;
        // Worlds where start and goal turn out unconnected give fewer runs: more worlds until the target is met.
        for (unsigned int next = 0, batch = 0; tally.runs < target && batch < 10; ++batch)
        {
            const unsigned int missing = target - static_cast<unsigned int>(tally.runs);
            tally.add(runWorlds(space, s, seed, next, missing, runsPerWorld, jobs));
            next += (missing + runsPerWorld - 1) / runsPerWorld;
        }
        csv << space << ',' << tally.runs << ',' << tally.longer << ',' << tally.invalid << ',' << tally.failsOwnCheck
            << ',' << tally.endpointChanged << ',' << tally.crashed << ',' << tally.exceptions << ',' << tally.rejected
            << ',' << tally.invalidInputs << ',' << tally.invalidUnsound << ',' << tally.invalidUnsoundSimplifyMax
            << ',' << std::setprecision(6) << tally.seconds << '\n';
        std::cout << space << ": " << tally.runs << " runs, " << tally.longer << " longer, " << tally.invalid
                  << " invalid, " << tally.failsOwnCheck << " failing their own check, " << tally.endpointChanged
                  << " endpoints changed, " << tally.crashed << " crashed, " << tally.exceptions << " exceptions, "
                  << tally.rejected << " inputs rejected; " << tally.invalidUnsound
                  << " invalid under an unsound check from valid inputs (simplifyMax on the same inputs: "
                  << tally.invalidUnsoundSimplifyMax << "); " << tally.invalidInputs
                  << " of the invalid had an invalid input, " << std::setprecision(3)
                  << ompl::time::seconds(ompl::time::now() - spaceStart) << " s" << std::endl;
        // Where no sound check exists, pursuit must leave no more invalid outputs than simplifyMax on the same inputs.
        clean = clean &&
                tally.longer + tally.invalid + tally.failsOwnCheck + tally.endpointChanged + tally.crashed +
                        tally.exceptions + tally.rejected ==
                    0 &&
                tally.invalidUnsound <= tally.invalidUnsoundSimplifyMax;
        total.add(tally);
    }
    std::cout << "wrote " << out << " (" << total.runs << " runs)" << std::endl;
    return clean ? 0 : 1;
}
