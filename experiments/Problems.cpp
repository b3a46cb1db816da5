#include "Problems.h"

#include "SegmentPointDistance.h"

#include "ompl_ext/spaces/CurveBoundsMotionValidator.h"
#include "ompl_ext/spaces/DubinsStateSpace.h"
#include "ompl_ext/spaces/SphereStateSpace.h"

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace ompl_ext::benchmarks
{
    namespace
    {
        /** Space information whose only constraint is the space's bounds. */
        ob::SpaceInformationPtr boundedSpaceInformation(const ob::StateSpacePtr &space)
        {
            auto si = std::make_shared<ob::SpaceInformation>(space);
            const ob::SpaceInformation *raw = si.get();
            si->setStateValidityChecker([raw](const ob::State *s) { return raw->satisfiesBounds(s); });
            return si;
        }

        ob::RealVectorBounds planarBounds(double lowX, double highX, double lowY, double highY)
        {
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0, lowX);
            bounds.setHigh(0, highX);
            bounds.setLow(1, lowY);
            bounds.setHigh(1, highY);
            return bounds;
        }

        Problem se2Like(const std::string &name, const std::shared_ptr<ob::SE2StateSpace> &space)
        {
            space->setBounds(planarBounds(-2.0, 6.0, -3.0, 4.0));
            auto si = boundedSpaceInformation(space);
            if (name == "dubins_open")
                si->setMotionValidator(std::make_shared<spaces::CurveBoundsMotionValidator>(
                    si, std::make_shared<ob::DubinsMotionValidator>(si)));
            si->setup();
            ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
            start->setXY(0.0, 0.0);
            start->setYaw(0.0);
            goal->setXY(3.75, 0.75);
            goal->setYaw(M_PI / 2.0);
            const double optimum = si->distance(start.get(), goal.get());
            return {name, si, start, goal, optimum, og::PathGeometric(si)};
        }

        /** A ball (a disc in the plane) obstacle. */
        struct Ball
        {
            Eigen::VectorXd center;
            double radius;
        };
        using Balls = std::shared_ptr<const std::vector<Ball>>;

        /** Obstacles per user-space world, and how many worlds are drawn before giving up on one whose direct
            start-goal motion is blocked. */
        constexpr int kUserSpaceBalls = 12;
        constexpr int kWorldAttempts = 100;
        /** The arm robot: its body's radius and the arm's length at h = 0. */
        constexpr double kBodyRadius = 0.3;
        constexpr double kArmBaseLength = 0.5;
        /** The arm robot's independent check: samples per discrete-check step. */
        constexpr unsigned int kIndependentSamplesPerStep = 16;

        /** kUserSpaceBalls balls of radius 1 to 2 in [0, 10]^n, each centred at t·(1, ..., 1) for t in [2.5, 7.5]
            plus Gaussian noise (σ = 0.4) per coordinate: they crowd the diagonal, where the start and goal are. */
        Balls diagonalBalls(ompl::RNG &rng, unsigned int n)
        {
            auto balls = std::make_shared<std::vector<Ball>>();
            for (int i = 0; i < kUserSpaceBalls; ++i)
            {
                const double t = rng.uniformReal(2.5, 7.5);
                Eigen::VectorXd center(n);
                for (unsigned int k = 0; k < n; ++k)
                    center[k] = t + rng.gaussian(0.0, 0.4);
                balls->push_back({center, rng.uniformReal(1.0, 2.0)});
            }
            return balls;
        }

        /** Draws states with \e draw until \e si accepts one; throws after 10⁴ attempts. */
        ob::ScopedState<> drawValidState(const ob::SpaceInformationPtr &si,
                                         const std::function<void(ob::State *)> &draw)
        {
            ob::ScopedState<> state(si->getStateSpace());
            for (int attempt = 0; attempt < 10000; ++attempt)
            {
                draw(state.get());
                if (si->isValid(state.get()))
                    return state;
            }
            throw std::runtime_error("no valid state drawn for a user-space problem");
        }

        /** Space information with \e valid as its validity checker and OMPL's discrete motion check at steps of
            kUserSpaceCheckStep. */
        ob::SpaceInformationPtr discretelyChecked(const ob::StateSpacePtr &space,
                                                  const std::function<bool(const ob::State *)> &valid)
        {
            auto si = std::make_shared<ob::SpaceInformation>(space);
            const ob::SpaceInformation *raw = si.get();
            si->setStateValidityChecker(
                [raw, valid](const ob::State *s) { return raw->satisfiesBounds(s) && valid(s); });
            si->setStateValidityCheckingResolution(kUserSpaceCheckStep / space->getMaximumExtent());
            si->setup();
            return si;
        }

        /** Draws a world with \e makeWorld (fresh each attempt), then a start with \e drawStart and a goal with
            \e drawGoal, until the direct motion between them is blocked. */
        UserSpaceProblem blockedProblem(ompl::RNG &rng, const std::function<UserSpaceProblem(ompl::RNG &)> &makeWorld,
                                        const std::function<void(ompl::RNG &, ob::State *)> &drawStart,
                                        const std::function<void(ompl::RNG &, ob::State *)> &drawGoal)
        {
            for (int attempt = 0; attempt < kWorldAttempts; ++attempt)
            {
                UserSpaceProblem problem = makeWorld(rng);
                try
                {
                    problem.start = drawValidState(problem.si, [&](ob::State *s) { drawStart(rng, s); });
                    problem.goal = drawValidState(problem.si, [&](ob::State *s) { drawGoal(rng, s); });
                }
                catch (const std::runtime_error &)
                {
                    continue;
                }
                if (!problem.si->checkMotion(problem.start.get(), problem.goal.get()))
                    return problem;
            }
            throw std::runtime_error("no user-space world with a blocked direct motion drawn");
        }

        /** The arm robot's clearance at \e state: the smallest distance of its body or arm to a disc. */
        double armClearance(const ob::State *state, const std::vector<Ball> &discs)
        {
            const auto *compound = state->as<ob::CompoundState>();
            const double *xy = compound->as<ob::RealVectorStateSpace::StateType>(0)->values;
            const double theta = compound->as<ob::SO2StateSpace::StateType>(1)->value;
            const double lift = compound->as<ob::RealVectorStateSpace::StateType>(2)->values[0];
            const Eigen::Vector2d body(xy[0], xy[1]);
            const Eigen::Vector2d tip =
                body + (kArmBaseLength + lift) * Eigen::Vector2d(std::cos(theta), std::sin(theta));
            double clearance = std::numeric_limits<double>::infinity();
            for (const Ball &disc : discs)
                clearance = std::min({clearance, (body - disc.center).norm() - disc.radius - kBodyRadius,
                                      reference::segmentPointDistance(body, tip, disc.center) - disc.radius});
            return clearance;
        }
    }  // namespace

    Problem paperR2()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(planarBounds(-1.0, 5.0, -2.0, 3.0));
        auto si = boundedSpaceInformation(space);
        si->setup();
        og::PathGeometric initial(si);
        ob::ScopedState<> s(space);
        for (auto [x, y] : {std::pair{0.0, 0.0}, {0.5, 1.2}, {1.5, 1.6}, {2.5, 0.2}, {3.2, -0.4}, {3.75, 0.75}})
        {
            s[0] = x;
            s[1] = y;
            initial.append(s.get());
        }
        ob::ScopedState<> start(space), goal(space);
        start = initial.getState(0);
        goal = initial.getState(initial.getStateCount() - 1);
        return {"paper_r2", si, start, goal, std::hypot(3.75, 0.75), initial};
    }

    Problem paperS2()
    {
        auto space = std::make_shared<spaces::SphereStateSpace>();
        auto si = boundedSpaceInformation(space);
        si->setup();
        ob::ScopedState<spaces::SphereStateSpace> start(space), via(space), goal(space);
        start->setLongitudeColatitude(M_PI, M_PI / 2.0);
        via->setLongitudeColatitude(4.2, 1.1);
        goal->setLongitudeColatitude(0.55, 2.2);
        og::PathGeometric initial(si, start.get(), via.get());
        initial.append(goal.get());
        const double optimum = si->distance(start.get(), goal.get());
        return {"paper_s2", si, ob::ScopedState<>(start), ob::ScopedState<>(goal), optimum, initial};
    }

    Problem se2Open()
    {
        return se2Like("se2_open", std::make_shared<ob::SE2StateSpace>());
    }

    Problem dubinsOpen()
    {
        return se2Like("dubins_open", std::make_shared<ompl_ext::spaces::DubinsStateSpace>(0.5));
    }

    std::vector<Problem> openSpaceProblems()
    {
        return {paperR2(), paperS2(), se2Open(), dubinsOpen()};
    }

    UserSpaceProblem ballsRn(unsigned int n, std::uint_fast32_t seed)
    {
        const auto makeWorld = [n](ompl::RNG &rng) {
            auto space = std::make_shared<ob::RealVectorStateSpace>(n);
            space->setBounds(0.0, 10.0);
            const Balls balls = diagonalBalls(rng, n);
            const auto position = [n](const ob::State *s) {
                return Eigen::VectorXd(
                    Eigen::Map<const Eigen::VectorXd>(s->as<ob::RealVectorStateSpace::StateType>()->values, n));
            };
            UserSpaceProblem problem{
                "r" + std::to_string(n) + "_balls",
                discretelyChecked(space,
                                  [balls, position](const ob::State *s) {
                                      const Eigen::VectorXd p = position(s);
                                      return std::all_of(balls->begin(), balls->end(), [&](const Ball &b) {
                                          return (p - b.center).norm() >= b.radius + kUserSpaceMargin;
                                      });
                                  }),
                ob::ScopedState<>(space),
                ob::ScopedState<>(space),
                nullptr,
                [balls, position](const ob::State *s) {
                    double nearest = std::numeric_limits<double>::infinity();
                    for (const Ball &b : *balls)
                        nearest = std::min(nearest, (position(s) - b.center).norm() - b.radius);
                    return nearest;
                }};
            const ob::SpaceInformation *si = problem.si.get();
            problem.independentlyValid = [si, balls, position](const og::PathGeometric &path) {
                if (path.getStateCount() == 0)
                    return false;
                for (std::size_t i = 0; i < path.getStateCount(); ++i)
                    if (!si->satisfiesBounds(path.getState(i)))
                        return false;
                // Every segment (a one-state path: its state) keeps off every ball.
                for (std::size_t i = 0; i == 0 || i + 1 < path.getStateCount(); ++i)
                {
                    const Eigen::VectorXd a = position(path.getState(i)),
                                          b = position(path.getState(std::min(i + 1, path.getStateCount() - 1)));
                    for (const Ball &ball : *balls)
                        if (reference::segmentPointDistance(a, b, ball.center) <= ball.radius)
                            return false;
                }
                return true;
            };
            return problem;
        };
        const auto corner = [n](double low, double high) {
            return [n, low, high](ompl::RNG &rng, ob::State *s) {
                for (unsigned int k = 0; k < n; ++k)
                    s->as<ob::RealVectorStateSpace::StateType>()->values[k] = rng.uniformReal(low, high);
            };
        };
        ompl::RNG rng(seed);
        return blockedProblem(rng, makeWorld, corner(0.0, 2.0), corner(8.0, 10.0));
    }

    UserSpaceProblem armAmongDiscs(std::uint_fast32_t seed, double margin)
    {
        const auto makeWorld = [margin](ompl::RNG &rng) {
            auto space = std::make_shared<ob::CompoundStateSpace>();
            auto plane = std::make_shared<ob::RealVectorStateSpace>(2);
            plane->setBounds(0.0, 10.0);
            auto lift = std::make_shared<ob::RealVectorStateSpace>(1);
            lift->setBounds(0.0, 1.0);
            space->addSubspace(plane, 1.0);
            space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 0.5);
            space->addSubspace(lift, 1.0);
            space->lock();
            const Balls discs = diagonalBalls(rng, 2);
            UserSpaceProblem problem{
                "r2_so2_r_arm",
                discretelyChecked(space,
                                  [discs, margin](const ob::State *s) { return armClearance(s, *discs) >= margin; }),
                ob::ScopedState<>(space),
                ob::ScopedState<>(space),
                nullptr,
                [discs](const ob::State *s) { return armClearance(s, *discs); }};
            const ob::SpaceInformation *si = problem.si.get();
            problem.independentlyValid = [si, discs](const og::PathGeometric &path) {
                const auto free = [&](const ob::State *s) {
                    return si->satisfiesBounds(s) && armClearance(s, *discs) > 0.0;
                };
                if (path.getStateCount() <= 1)
                    return path.getStateCount() == 1 && free(path.getState(0));
                ob::State *sample = si->allocState();
                bool valid = true;
                for (std::size_t i = 0; valid && i + 1 < path.getStateCount(); ++i)
                {
                    const ob::State *a = path.getState(i), *b = path.getState(i + 1);
                    const auto samples =
                        std::max(1u, static_cast<unsigned int>(std::ceil(kIndependentSamplesPerStep *
                                                                         si->distance(a, b) / kUserSpaceCheckStep)));
                    for (unsigned int k = 0; valid && k <= samples; ++k)
                    {
                        si->getStateSpace()->interpolate(a, b, double(k) / samples, sample);
                        valid = free(sample);
                    }
                }
                si->freeState(sample);
                return valid;
            };
            return problem;
        };
        const auto corner = [](double low, double high) {
            return [low, high](ompl::RNG &rng, ob::State *s) {
                auto *compound = s->as<ob::CompoundState>();
                for (unsigned int k = 0; k < 2; ++k)
                    compound->as<ob::RealVectorStateSpace::StateType>(0)->values[k] = rng.uniformReal(low, high);
                compound->as<ob::SO2StateSpace::StateType>(1)->value = rng.uniformReal(-M_PI, M_PI);
                compound->as<ob::RealVectorStateSpace::StateType>(2)->values[0] = rng.uniformReal(0.0, 1.0);
            };
        };
        ompl::RNG rng(seed);
        return blockedProblem(rng, makeWorld, corner(0.0, 2.0), corner(8.0, 10.0));
    }

    std::vector<UserSpaceProblem> userSpaceProblems(std::uint_fast32_t seed)
    {
        return {ballsRn(3, seed), ballsRn(7, seed + 1), armAmongDiscs(seed + 2)};
    }
}  // namespace ompl_ext::benchmarks
