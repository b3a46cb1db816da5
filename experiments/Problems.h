#ifndef OMPL_EXT_BENCHMARKS_PROBLEMS_
#define OMPL_EXT_BENCHMARKS_PROBLEMS_

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ompl_ext::benchmarks
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    /** An obstacle-free benchmark problem: space, start, goal and the known optimal length. */
    struct Problem
    {
        std::string name;
        ob::SpaceInformationPtr si;
        ob::ScopedState<> start;
        ob::ScopedState<> goal;
        double optimum;             ///< shortest length: the geodesic, or the exact Dubins distance
        og::PathGeometric initial;  ///< the paper's initial path (empty where the paper gives none)
    };

    /** The paper's R² experiment (§3): start (0, 0), goal (3.75, 0.75), its initial polyline. */
    Problem paperR2();

    /** The paper's S² simulation (§4): start (λ = π, θ = π/2), goal (λ = 0.55, θ = 2.2), initial great-circle arcs
        through (λ = 4.2, θ = 1.1). */
    Problem paperS2();

    /** SE(2) in open space: (0, 0, 0) to (3.75, 0.75, π/2), OMPL's SE(2) metric. */
    Problem se2Open();

    /** Dubins car (turning radius 0.5) in open space: (0, 0, 0) to (3.75, 0.75, π/2). */
    Problem dubinsOpen();

    /** The four problems above, in that order. */
    std::vector<Problem> openSpaceProblems();

    /** A problem on a space an OMPL user brings, set up as such a user would: a validity checker of their own (a
        margin kept from ball obstacles) and OMPL's DiscreteMotionValidator at a fixed resolution; with an independent
        check of a path by exact geometry at margin 0. */
    struct UserSpaceProblem
    {
        std::string name;
        ob::SpaceInformationPtr si;
        ob::ScopedState<> start;
        ob::ScopedState<> goal;
        std::function<bool(const og::PathGeometric &)> independentlyValid;  ///< false for an empty path
        /** The robot's exact distance to the obstacles at a state (negative inside), by the geometry of
            independentlyValid: how deep a state cuts in. */
        std::function<double(const ob::State *)> clearance;
    };

    /** Margin every user-space problem keeps from its obstacles, and its discrete check's largest step (in the
        space's distance). A chord of that step cannot cross a ball of radius R ≥ 1 inflated by the margin m (its
        sagitta s²/(8(R + m)) is below m), so the discrete check is sound for the point robot of ballsRn. */
    constexpr double kUserSpaceMargin = 0.05;
    constexpr double kUserSpaceCheckStep = 0.2;

    /** R^n, a point robot among 12 balls (radius 1 to 2) near the diagonal of [0, 10]^n, from near the origin to
        near (10, ..., 10); the world, start and goal drawn from \e seed. Independent check: closed-form distance of
        every segment to every ball. */
    UserSpaceProblem ballsRn(unsigned int n, std::uint_fast32_t seed);

    /** R² × SO(2) × R (an ompl::base::CompoundStateSpace, weights 1, 0.5, 1): a disc robot (radius 0.3) at (x, y)
        with an arm from its centre, at angle θ and of length 0.5 + h for h in [0, 1], among 12 discs (radius 1 to 2)
        near the diagonal of [0, 10]²; drawn from \e seed. Independent check: exact disc and arm distances at 16
        samples per discrete-check step of every motion. The user's checker keeps \e margin from the discs. */
    UserSpaceProblem armAmongDiscs(std::uint_fast32_t seed, double margin = kUserSpaceMargin);

    /** ballsRn(3), ballsRn(7) and armAmongDiscs, each from its own seed derived from \e seed. */
    std::vector<UserSpaceProblem> userSpaceProblems(std::uint_fast32_t seed);
}  // namespace ompl_ext::benchmarks

#endif
