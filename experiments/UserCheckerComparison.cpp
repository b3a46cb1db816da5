// The optimisers on the user's own checker: problems set up as OMPL's own tests and demos set them up (their
// validity checker, OMPL's DiscreteMotionValidator at their resolution, no margin), the same raw RRTConnect paths
// shortened by simplifyMax, rope shortcutting, LocalPursuit and simplifyMax + LocalPursuit, and every output
// re-checked by code that shares nothing with the checker: in closed form among circles, balls and the hypercube's
// valid boxes, and at 20 times the resolution for the kinematic chain and the arm. Writes user_checker_comparison.csv.
//
//   circles      a point among OMPL's 70 test circles (tests/resources/circle_obstacles.txt), resolution 0.002, as
//                OMPL's path-simplifier test (2DcirclesSetup.h); also OMPL's two test paths to simplify
//   balls_r3/r7  a point among 12 balls near the diagonal of [0, 10]^n, discrete step 0.2
//   chain10/20   OMPL's KinematicChain demo: a planar chain of n links in its narrow horn, workspace distance,
//                per-joint interpolation, OMPL's default resolution
//   hypercube6/8 OMPL's Hypercube demo: valid only within 0.1 of a path of edges from 0 to 1, resolution 0.001
//   arm_r2_so2_r the spaces comparison's compound R² × SO(2) × R disc robot with an arm among discs, no margin
#include "ColdCaches.h"
#include "Problems.h"
#include "ShorteningMethods.h"
#include "RunSettings.h"
#include "SegmentPointDistance.h"

#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/collision/ClearanceMotionValidator.h"

#include <KinematicChain.h>

#include <CLI/CLI.hpp>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace bm = ompl_ext::benchmarks;

    /** Seconds RRTConnect may take for a raw path; on the narrow passages of chain20 and hypercube8, more. */
    constexpr double kRawPlanningSeconds = 10.0;
    constexpr double kHardRawPlanningSeconds = 60.0;
    /** The chain's independent re-check: samples per sample of the discrete check. */
    constexpr unsigned int kDenseFactor = 20;

    /** What the independent re-check found: whether the path leaves the valid set between or at its states, and
        how far (the deepest penetration where a closed form gives it, else the fraction of dense samples that are
        invalid). */
    struct Cut
    {
        bool cuts{false};
        double depth{0.0};
    };

    struct UserProblem
    {
        UserProblem(std::string problemName, const ob::StateSpacePtr &space)
          : name(std::move(problemName)), si(std::make_shared<ob::SpaceInformation>(space)), start(space), goal(space)
        {
        }

        std::string name;
        ob::SpaceInformationPtr si;
        ob::ScopedState<> start, goal;
        double plannerRange{0.0};                           ///< RRTConnect's range (0: its default)
        double planningSeconds{kRawPlanningSeconds};        ///< RRTConnect's time for a raw path
        std::function<Cut(const og::PathGeometric &)> cut;  ///< the independent re-check
        std::vector<og::PathGeometric> givenPaths;          ///< inputs besides the raw paths (OMPL's own)
        /** Where the user's checker tells an exact clearance: how far the robot moves per unit of distance, for
            collision::ClearanceMotionValidator (0: no certified variant). */
        double sweepPerDistance{0.0};
    };

    // ---- points among balls (circles in R²) ----

    struct Ball
    {
        Eigen::VectorXd center;
        double radius;
    };

    /** The user's checker: valid outside every ball (squared distance >= r², as OMPL's Circles2D::noOverlap); its
        clearance is the exact distance to the nearest ball (EXACT, as OMPL's specs say). */
    class BallsChecker : public ob::StateValidityChecker
    {
    public:
        BallsChecker(const ob::SpaceInformationPtr &si, std::vector<Ball> balls)
          : ob::StateValidityChecker(si), balls_(std::move(balls))
        {
            specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
        }

        double clearance(const ob::State *state) const override
        {
            const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            double nearest = std::numeric_limits<double>::infinity();
            for (const Ball &b : balls_)
            {
                double d2 = 0.0;
                for (Eigen::Index k = 0; k < b.center.size(); ++k)
                    d2 += (b.center[k] - v[k]) * (b.center[k] - v[k]);
                nearest = std::min(nearest, std::sqrt(d2) - b.radius);
            }
            return std::max(0.0, nearest);
        }

        bool isValid(const ob::State *state) const override
        {
            const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            for (const Ball &b : balls_)
            {
                double d2 = 0.0;
                for (Eigen::Index k = 0; k < b.center.size(); ++k)
                    d2 += (b.center[k] - v[k]) * (b.center[k] - v[k]);
                if (d2 < b.radius * b.radius)
                    return false;
            }
            return true;
        }

    private:
        std::vector<Ball> balls_;
    };

    Eigen::VectorXd point(const ob::State *s, unsigned int n)
    {
        return Eigen::Map<const Eigen::VectorXd>(s->as<ob::RealVectorStateSpace::StateType>()->values, n);
    }

    /** Closed form: the deepest any segment of the path enters any ball. */
    Cut ballsCut(const og::PathGeometric &path, const std::vector<Ball> &balls, unsigned int n)
    {
        Cut cut;
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const Eigen::VectorXd a = point(path.getState(i), n), b = point(path.getState(i + 1), n);
            for (const Ball &ball : balls)
            {
                const double depth = ball.radius - ompl_ext::reference::segmentPointDistance(a, b, ball.center);
                if (depth > 0.0)
                {
                    cut.cuts = true;
                    cut.depth = std::max(cut.depth, depth);
                }
            }
        }
        return cut;
    }

    /** A valid start and goal at least half the extent apart whose straight motion the checker rejects. */
    void drawEnds(UserProblem &p)
    {
        ob::StateSamplerPtr sampler = p.si->allocStateSampler();
        for (int attempt = 0; attempt < 100000; ++attempt)
        {
            sampler->sampleUniform(p.start.get());
            sampler->sampleUniform(p.goal.get());
            if (p.si->isValid(p.start.get()) && p.si->isValid(p.goal.get()) &&
                p.si->distance(p.start.get(), p.goal.get()) > 0.5 * p.si->getMaximumExtent() &&
                !p.si->checkMotion(p.start.get(), p.goal.get()))
                return;
        }
        throw std::runtime_error(p.name + ": no start and goal drawn");
    }

    UserProblem ballsProblem(const std::string &name, std::vector<Ball> balls, const ob::RealVectorBounds &bounds,
                             double resolution)
    {
        const auto n = static_cast<unsigned int>(bounds.low.size());
        auto space = std::make_shared<ob::RealVectorStateSpace>(n);
        space->setBounds(bounds);
        UserProblem p(name, space);
        p.si->setStateValidityChecker(std::make_shared<BallsChecker>(p.si, balls));
        p.si->setStateValidityCheckingResolution(resolution);
        p.si->setup();
        p.cut = [balls, n](const og::PathGeometric &path) { return ballsCut(path, balls, n); };
        p.sweepPerDistance = 1.0;  // a point on R^n moves as far as its Euclidean distance
        return p;
    }

    /** OMPL's test circles (id x y r, after two header lines), bounded by their bounding box as Circles2D is. */
    UserProblem circles(const std::string &dataDirectory)
    {
        std::ifstream in(dataDirectory + "/circle_obstacles.txt");
        if (!in)
            throw std::runtime_error("cannot open " + dataDirectory + "/circle_obstacles.txt");
        std::string header;
        std::getline(in, header);
        std::getline(in, header);
        std::vector<Ball> balls;
        int id;
        double x, y, r;
        ob::RealVectorBounds bounds(2);
        bounds.setLow(std::numeric_limits<double>::infinity());
        bounds.setHigh(-std::numeric_limits<double>::infinity());
        while (in >> id >> x >> y >> r)
        {
            balls.push_back({Eigen::Vector2d(x, y), r});
            bounds.low[0] = std::min(bounds.low[0], x - r);
            bounds.low[1] = std::min(bounds.low[1], y - r);
            bounds.high[0] = std::max(bounds.high[0], x + r);
            bounds.high[1] = std::max(bounds.high[1], y + r);
        }
        UserProblem p = ballsProblem("circles", balls, bounds, 0.002);
        drawEnds(p);
        // OMPL's own two paths to simplify (x y rows, blank-line separated, after two header lines).
        std::ifstream paths(dataDirectory + "/circle_paths_to_simplify.txt");
        std::getline(paths, header);
        std::getline(paths, header);
        og::PathGeometric path(p.si);
        ob::ScopedState<> s(p.si->getStateSpace());
        for (std::string line; std::getline(paths, line);)
        {
            std::istringstream row(line);
            if (row >> s[0] >> s[1])
                path.append(s.get());
            else if (path.getStateCount() > 0)
            {
                p.givenPaths.push_back(path);
                path = og::PathGeometric(p.si);
            }
        }
        if (path.getStateCount() > 0)
            p.givenPaths.push_back(path);
        return p;
    }

    /** 12 balls of radius 1 to 2 centred near the diagonal of [0, 10]^n; start near 0, goal near (10, ..., 10). */
    UserProblem ballsRn(unsigned int n, ompl::RNG &rng)
    {
        std::vector<Ball> balls;
        for (int i = 0; i < 12; ++i)
        {
            const double t = rng.uniformReal(2.5, 7.5);
            Eigen::VectorXd c(n);
            for (unsigned int k = 0; k < n; ++k)
                c[k] = t + rng.gaussian(0.0, 0.4);
            balls.push_back({c, rng.uniformReal(1.0, 2.0)});
        }
        ob::RealVectorBounds bounds(n);
        bounds.setLow(0.0);
        bounds.setHigh(10.0);
        UserProblem p = ballsProblem("balls_r" + std::to_string(n), balls, bounds, 0.2 / (10.0 * std::sqrt(n)));
        for (int attempt = 0;; ++attempt)
        {
            for (unsigned int k = 0; k < n; ++k)
            {
                p.start[k] = rng.uniformReal(0.0, 1.5);
                p.goal[k] = rng.uniformReal(8.5, 10.0);
            }
            if (p.si->isValid(p.start.get()) && p.si->isValid(p.goal.get()) &&
                !p.si->checkMotion(p.start.get(), p.goal.get()))
                break;
            if (attempt > 10000)
                throw std::runtime_error(p.name + ": no start and goal drawn");
        }
        return p;
    }

    // ---- OMPL's kinematic chain ----

    /** The chain's link segments and the stub OMPL's checker adds at its tip, computed here (not by the demo). */
    std::vector<std::array<Eigen::Vector2d, 2>> chainSegments(const double *q, unsigned int n, double link)
    {
        std::vector<std::array<Eigen::Vector2d, 2>> out;
        Eigen::Vector2d p(0.0, 0.0);
        double theta = 0.0;
        for (unsigned int i = 0; i < n; ++i)
        {
            theta += q[i];
            const Eigen::Vector2d next = p + link * Eigen::Vector2d(std::cos(theta), std::sin(theta));
            out.push_back({p, next});
            p = next;
        }
        out.push_back({p, p + 0.001 * Eigen::Vector2d(std::cos(theta), std::sin(theta))});
        return out;
    }

    double cross(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        return a.x() * b.y() - a.y() * b.x();
    }

    /** Proper crossing of two segments (each endpoint strictly on opposite sides of the other's line). */
    bool segmentsCross(const std::array<Eigen::Vector2d, 2> &s, const std::array<Eigen::Vector2d, 2> &t)
    {
        const double d1 = cross(s[1] - s[0], t[0] - s[0]), d2 = cross(s[1] - s[0], t[1] - s[0]);
        const double d3 = cross(t[1] - t[0], s[0] - t[0]), d4 = cross(t[1] - t[0], s[1] - t[0]);
        return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
    }

    /** Independent chain check: no link crosses a wall or a non-adjacent link. */
    bool chainFree(const double *q, unsigned int n, double link, const ::Environment &walls)
    {
        const auto links = chainSegments(q, n, link);
        for (const auto &l : links)
            for (const Segment &w : walls)
                if (segmentsCross(l, {Eigen::Vector2d(w.x0, w.y0), Eigen::Vector2d(w.x1, w.y1)}))
                    return false;
        for (std::size_t i = 0; i < links.size(); ++i)
            for (std::size_t j = i + 2; j < links.size(); ++j)
                if (segmentsCross(links[i], links[j]))
                    return false;
        return true;
    }

    UserProblem chain(unsigned int n)
    {
        auto walls = std::make_shared<::Environment>(createHornEnvironment(n, std::log(double(n)) / double(n)));
        auto space = std::make_shared<KinematicChainSpace>(n, 1.0 / double(n), walls.get());
        UserProblem p("chain" + std::to_string(n), space);
        p.si->setStateValidityChecker(std::make_shared<KinematicChainValidityChecker>(p.si));
        p.si->setup();
        std::vector<double> startVec(n, M_PI / double(n)), goalVec(n, 0.0);
        startVec[0] = 0.0;
        goalVec[0] = M_PI - 0.001;
        space->copyFromReals(p.start.get(), startVec);
        space->copyFromReals(p.goal.get(), goalVec);
        if (n > 10)
            p.planningSeconds = kHardRawPlanningSeconds;
        const ob::SpaceInformationPtr si = p.si;
        p.cut = [si, n, walls](const og::PathGeometric &path) {
            Cut cut;
            ob::State *x = si->allocState();
            unsigned long samples = 0, invalid = 0;
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            {
                const unsigned int k =
                    kDenseFactor * si->getStateSpace()->validSegmentCount(path.getState(i), path.getState(i + 1));
                for (unsigned int j = 0; j <= k; ++j)
                {
                    si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), double(j) / k, x);
                    ++samples;
                    invalid +=
                        !chainFree(x->as<ob::RealVectorStateSpace::StateType>()->values, n, 1.0 / double(n), *walls);
                }
            }
            si->freeState(x);
            cut.cuts = invalid > 0;
            cut.depth = samples > 0 ? double(invalid) / double(samples) : 0.0;
            return cut;
        };
        return p;
    }

    // ---- a compound space: a disc robot with an arm ----

    /** The benchmarks' R² × SO(2) × R arm among discs (experiments/Problems.h) with its checker at no margin (valid
        where the robot touches a disc at most, as OMPL's Circles2D), OMPL's discrete check at its step. Re-checked
        at kDenseFactor times the check's samples by the exact disc and arm distances; depth: the deepest sample. */
    UserProblem compoundArm(std::uint_fast32_t seed)
    {
        const bm::UserSpaceProblem arm = bm::armAmongDiscs(seed, 0.0);
        UserProblem p("arm_r2_so2_r", arm.si->getStateSpace());
        p.si = arm.si;
        p.start = arm.start;
        p.goal = arm.goal;
        const ob::SpaceInformationPtr si = p.si;
        const auto clearance = arm.clearance;
        p.cut = [si, clearance](const og::PathGeometric &path) {
            Cut cut;
            ob::State *x = si->allocState();
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            {
                const unsigned int k =
                    kDenseFactor * si->getStateSpace()->validSegmentCount(path.getState(i), path.getState(i + 1));
                for (unsigned int j = 0; j <= k; ++j)
                {
                    si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), double(j) / k, x);
                    const double c = clearance(x);
                    if (c < 0.0)
                    {
                        cut.cuts = true;
                        cut.depth = std::max(cut.depth, -c);
                    }
                }
            }
            si->freeState(x);
            return cut;
        };
        return p;
    }

    // ---- OMPL's hypercube ----

    constexpr double kEdgeWidth = 0.1;

    /** OMPL's Hypercube demo's isStateValid, for \e n dimensions: valid if there is a k with s[i] <= w for every
        i > k and s[i] >= 1 - w for every i < k. */
    bool hypercubeValid(const ob::State *state, unsigned int n)
    {
        const auto *s = static_cast<const ob::RealVectorStateSpace::StateType *>(state);
        bool foundMaxDim = false;
        for (int i = static_cast<int>(n) - 1; i >= 0; i--)
            if (!foundMaxDim)
            {
                if ((*s)[i] > kEdgeWidth)
                    foundMaxDim = true;
            }
            else if ((*s)[i] < (1. - kEdgeWidth))
                return false;
        return true;
    }

    /** Penetration below which the hypercube's re-check counts no cut: the rounding of slab clipping at the corner
        where two valid boxes meet (the checker accepts the boundary). */
    constexpr double kCutTolerance = 1e-12;
    /** Samples of each uncovered stretch of a motion, for its depth. */
    constexpr int kGapSamples = 100;

    /** Exact re-check: the valid set is the union over k of the boxes {x_i >= 1 - w (i < k), x_i <= w (i > k)};
        the parameters of the segment a-b inside each box form an interval (slab clipping), and the segment is valid
        iff their union covers [0, 1] (up to kCutTolerance of depth). Depth: the largest distance to the union of
        kGapSamples samples of each stretch no box covers. */
    Cut hypercubeCut(const og::PathGeometric &path, unsigned int n)
    {
        Cut cut;
        auto boxDistance = [n](const Eigen::VectorXd &x) {
            double best = std::numeric_limits<double>::infinity();
            for (unsigned int k = 0; k < n; ++k)
            {
                double d2 = 0.0;
                for (unsigned int i = 0; i < n; ++i)
                {
                    const double excess = i < k ? (1.0 - kEdgeWidth) - x[i] : i > k ? x[i] - kEdgeWidth : 0.0;
                    d2 += excess > 0.0 ? excess * excess : 0.0;
                }
                best = std::min(best, std::sqrt(d2));
            }
            return best;
        };
        for (std::size_t s = 0; s + 1 < path.getStateCount(); ++s)
        {
            const Eigen::VectorXd a = point(path.getState(s), n), b = point(path.getState(s + 1), n), d = b - a;
            std::vector<std::pair<double, double>> intervals;
            for (unsigned int k = 0; k < n; ++k)
            {
                double lo = 0.0, hi = 1.0;
                for (unsigned int i = 0; i < n && lo <= hi; ++i)
                {
                    if (i == k)
                        continue;
                    // i < k: a_i + t d_i >= 1 - w; i > k: a_i + t d_i <= w.
                    const double sign = i < k ? -1.0 : 1.0, bound = i < k ? -(1.0 - kEdgeWidth) : kEdgeWidth;
                    const double ai = sign * a[i], di = sign * d[i];  // ai + t di <= bound
                    if (di == 0.0)
                    {
                        if (ai > bound)
                            hi = -1.0;
                    }
                    else if (di > 0.0)
                        hi = std::min(hi, (bound - ai) / di);
                    else
                        lo = std::max(lo, (bound - ai) / di);
                }
                if (lo <= hi)
                    intervals.emplace_back(lo, hi);
            }
            // The parts of [0, 1] no box covers, each sampled for its depth.
            std::sort(intervals.begin(), intervals.end());
            intervals.emplace_back(1.0, 1.0);
            double covered = 0.0;
            for (const auto &[lo, hi] : intervals)
            {
                if (lo > covered)
                    for (int j = 0; j <= kGapSamples; ++j)
                        cut.depth =
                            std::max(cut.depth, boxDistance(a + (covered + (lo - covered) * j / kGapSamples) * d));
                covered = std::max(covered, hi);
            }
        }
        // A taut path through the corner where two boxes meet can leave them by a rounding error only.
        cut.cuts = cut.depth > kCutTolerance;
        return cut;
    }

    UserProblem hypercube(unsigned int n)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(n);
        space->setBounds(0.0, 1.0);
        UserProblem p("hypercube" + std::to_string(n), space);
        p.si->setStateValidityChecker([n](const ob::State *s) { return hypercubeValid(s, n); });
        p.si->setStateValidityCheckingResolution(0.001);
        p.si->setup();
        for (unsigned int i = 0; i < n; ++i)
        {
            p.start[i] = 0.0;
            p.goal[i] = 1.0;
        }
        p.plannerRange = 0.5 * kEdgeWidth;  // as the demo sets every planner's range
        if (n > 6)
            p.planningSeconds = kHardRawPlanningSeconds;
        p.cut = [n](const og::PathGeometric &path) { return hypercubeCut(path, n); };
        return p;
    }

    // ---- the methods ----

    /** LocalPursuit with the user's checker behind collision::ClearanceMotionValidator (problems whose checker tells
        an exact clearance). */
    const std::string kCertifiedMethod = "LocalPursuit (ClearanceMotionValidator)";

    const std::vector<std::pair<std::string, bm::ShorteningMethod>> &methods()
    {
        static const std::vector<std::pair<std::string, bm::ShorteningMethod>> all = bm::shorteningMethods();
        return all;
    }

    bool planRaw(const UserProblem &p, og::PathGeometric &path)
    {
        og::SimpleSetup ss(p.si);
        ss.setStartAndGoalStates(p.start, p.goal);
        auto planner = std::make_shared<og::RRTConnect>(p.si);
        if (p.plannerRange > 0.0)
            planner->setRange(p.plannerRange);
        ss.setPlanner(planner);
        if (ss.solve(p.planningSeconds) != ob::PlannerStatus::EXACT_SOLUTION)
            return false;
        path = ss.getSolutionPath();
        return true;
    }

    double median(std::vector<double> v)
    {
        if (v.empty())
            return std::nan("");
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"The optimisers on problems set up as OMPL's tests and demos set them up (the user's checker, OMPL's "
                 "discrete motion check, no margin), every output re-checked independently"};
    app.option_defaults()->always_capture_default();
    std::string out = "results/user_checker_comparison.csv", data = "experiments/data";
    unsigned int runs = 10, seed = 1;
    std::vector<std::string> only;
    app.add_option("--out", out, "CSV to write");
    app.add_option("--data", data, "folder of OMPL's test data (circle_obstacles.txt)");
    app.add_option("--runs", runs, "raw RRTConnect paths per problem")->check(CLI::PositiveNumber);
    app.add_option("--seed", seed, "seed of the problems and of OMPL's random numbers");
    app.add_option("--problems", only, "only these problems (default: all)");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(seed);
    ompl::RNG rng(seed);

    std::cerr << "ompl_ext_user_checker: warning: every problem runs OMPL's discrete motion check with no margin, "
                 "which is not sound: a motion it accepts may touch an obstacle between the states it checks (each "
                 "output is re-checked independently)\n";
    // The problems whose raw planning can run into its time limit come last: how far a planner got before its limit
    // depends on the machine, and so would the random numbers every later problem draws.
    std::vector<std::function<UserProblem()>> makers{[&] { return circles(data); },   [&] { return ballsRn(3, rng); },
                                                     [&] { return ballsRn(7, rng); }, [] { return chain(10); },
                                                     [] { return hypercube(6); },     [&] { return compoundArm(seed); },
                                                     [] { return chain(20); },        [] { return hypercube(8); }};
    std::ofstream csv(out);
    if (!csv)
    {
        std::cerr << "ompl_ext_user_checker: cannot write " << out << "\n";
        return 2;
    }
    csv << std::setprecision(10)
        << "problem,run,input,method,initial_length,final_length,seconds,motion_checks,check,cuts,depth,input_cuts\n";
    std::map<std::pair<std::string, std::string>, std::vector<double>> lengths, seconds;
    std::map<std::pair<std::string, std::string>, int> cutCount;
    std::vector<std::string> problemNames;
    for (const auto &make : makers)
    {
        UserProblem p = make();
        if (!only.empty() && std::find(only.begin(), only.end(), p.name) == only.end())
            continue;
        problemNames.push_back(p.name);
        auto counter = std::make_shared<bm::CountingDiscreteMotionValidator>(p.si);
        p.si->setMotionValidator(counter);
        std::vector<std::pair<std::string, og::PathGeometric>> inputs;
        for (std::size_t k = 0; k < p.givenPaths.size(); ++k)
            inputs.emplace_back("ompl_test_path_" + std::to_string(k + 1), p.givenPaths[k]);
        for (unsigned int run = 0; run < runs; ++run)
        {
            og::PathGeometric raw(p.si);
            if (!planRaw(p, raw))
            {
                std::cerr << p.name << ": RRTConnect found no path in run " << run << "\n";
                continue;
            }
            inputs.emplace_back("rrtconnect", raw);
        }
        // The same problem with the user's checker behind ClearanceMotionValidator, installed as a user would.
        ob::SpaceInformationPtr certified;
        if (p.sweepPerDistance > 0.0)
        {
            certified = std::make_shared<ob::SpaceInformation>(p.si->getStateSpace());
            certified->setStateValidityChecker(p.si->getStateValidityChecker());
            certified->setStateValidityCheckingResolution(p.si->getStateValidityCheckingResolution());
            certified->setMotionValidator(
                std::make_shared<ompl_ext::collision::ClearanceMotionValidator>(certified, p.sweepPerDistance));
            certified->setup();
        }
        // One output: its CSV row, and on raw planner inputs its figures for the summary below.
        const auto record = [&](std::size_t run, const std::string &input, const og::PathGeometric &raw,
                                const std::string &method, const og::PathGeometric &path, double elapsed,
                                unsigned long checks, bool check) {
            const Cut cut = p.cut(path);
            csv << p.name << ',' << run << ',' << input << ',' << method << ',' << raw.length() << ',' << path.length()
                << ',' << elapsed << ',' << checks << ',' << check << ',' << cut.cuts << ',' << cut.depth << ','
                << p.cut(raw).cuts << '\n';
            if (input == "rrtconnect")
            {
                lengths[{p.name, method}].push_back(path.length());
                seconds[{p.name, method}].push_back(elapsed);
                cutCount[{p.name, method}] += cut.cuts;
            }
        };
        for (std::size_t run = 0; run < inputs.size(); ++run)
        {
            const auto &[input, raw] = inputs[run];
            if (certified)
            {
                og::PathGeometric path(certified);
                for (std::size_t i = 0; i < raw.getStateCount(); ++i)
                    path.append(raw.getState(i));
                const ob::MotionValidatorPtr &validator = certified->getMotionValidator();
                bm::clearCaches(*certified);
                const unsigned long before = validator->getValidMotionCount() + validator->getInvalidMotionCount();
                const ompl::time::point start = ompl::time::now();
                const auto summary = ompl_ext::LocalPursuit(certified).optimize(path);
                const double elapsed = ompl::time::seconds(ompl::time::now() - start);
                // The optimiser's checks, counted before path.check() adds its own.
                const unsigned long checks =
                    validator->getValidMotionCount() + validator->getInvalidMotionCount() - before;
                // An input the certified check refuses (a motion of the raw path it cannot certify) is kept.
                record(run, input, raw, kCertifiedMethod, path, elapsed, checks,
                       summary.isSolutionUsable() && path.check());
            }
            for (const auto &[method, optimize] : methods())
            {
                og::PathGeometric path = raw;
                bm::clearCaches(*p.si);
                const unsigned long before = counter->count;
                const ompl::time::point start = ompl::time::now();
                optimize(p.si, path);
                const double elapsed = ompl::time::seconds(ompl::time::now() - start);
                const unsigned long checks = counter->count - before;  // before path.check() adds its own
                record(run, input, raw, method, path, elapsed, checks, path.check());
            }
        }
        std::cout << p.name << ": " << inputs.size() << " inputs compared" << std::endl;
    }
    std::cout << "\nproblem, method: paths that cut through an obstacle / paths, median length and time relative to "
                 "simplifyMax's (RRTConnect inputs)\n";
    std::vector<std::string> names;
    for (const auto &[method, optimize] : methods())
        names.push_back(method);
    names.push_back(kCertifiedMethod);
    for (const std::string &name : problemNames)
        for (const std::string &method : names)
        {
            if (lengths.count({name, method}) == 0)
                continue;
            const auto key = std::make_pair(name, method);
            const auto reference = std::make_pair(name, std::string("simplifyMax"));
            std::cout << std::setw(12) << name << "  " << std::setw(26) << method << "  cuts " << cutCount[key] << "/"
                      << lengths[key].size() << "  length " << median(lengths[key]) / median(lengths[reference])
                      << "  time " << median(seconds[key]) / median(seconds[reference]) << "\n";
        }
    bm::RunSettings(app)
        .set("raw_planning_seconds", kRawPlanningSeconds)
        .set("hard_raw_planning_seconds", kHardRawPlanningSeconds)
        .set("dense_factor", kDenseFactor)
        .set("rope_step_fraction", bm::kRopeStepFraction)
        .writeBeside(out);
    return 0;
}
