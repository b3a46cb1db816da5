#ifndef OMPL_EXT_BENCHMARKS_PROBLEMS_
#define OMPL_EXT_BENCHMARKS_PROBLEMS_

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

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
}  // namespace ompl_ext::benchmarks

#endif
