#ifndef OMPL_EXT_DETAIL_PURSUIT_CONSTANTS_
#define OMPL_EXT_DETAIL_PURSUIT_CONSTANTS_

#include <cstddef>

/* LocalPursuit's tuning constants; private to LocalPursuit.cpp, not installed. */
namespace ompl_ext::detail
{
    /** The pursuit's tuning constants, in one place as ompl::magic keeps OMPL's. None is in Options: they set
        how finely one step is resolved (Options::searchResolution scales the three search tolerances) and when
        a stuck trip gives up, not what a run converges to or what it may spend (Options::step, separation,
        relativeTolerance, maxIterations and the termination condition do that), and no measured case has
        needed another value. */
    namespace magic
    {
        /** The search for the farthest trail point in sight stops at this fraction of a step: it sets where the
            follower heads, and a bisection to it costs about log2 of the inverse in probes. */
        constexpr double kSightSearchFraction = 1.0 / 128;
        /** The search for the corner, where the trail beyond the target comes into view, stops at this fraction
            of a step: it places the path's bends, so it sets how close to taut the path gets. */
        constexpr double kCornerSearchFraction = 1.0 / 1024;
        /** The corner search stops sooner once the length at stake, the most a bend anywhere in its bracket can
            add over the bend at the corner itself, is at most this fraction of the trail's length. A gentle bend
            is placed in a few probes; a sharp one needs the full precision above. */
        constexpr double kCornerLengthFraction = 1e-4;
        /** How far beyond the target (a fraction of a step) the corner search looks for the trail. */
        constexpr double kCornerLookAheadFraction = 0.01;
        /** A step cut short at a corner still moves at least this fraction of what it could. */
        constexpr double kMinCornerFraction = 0.25;
        /** A trip gives up (NO_PROGRESS) after kStepCapPerStep·⌈L/ε⌉ + kStepCapPerState·(trail states) +
            kStepCapBase steps: a follower moving forward needs about L/ε plus one per corner. */
        constexpr std::size_t kStepCapPerStep = 4;
        constexpr std::size_t kStepCapPerState = 4;
        constexpr std::size_t kStepCapBase = 16;
        /** The termination condition is polled every this many steps (it may be costly to evaluate). */
        constexpr std::size_t kTerminationPollSteps = 8;
        /** A vertex is on the motion between its neighbours if the detour through it is longer by at most this
            fraction. */
        constexpr double kCollinearTolerance = 1e-12;
        /** Under a refined discrete check, the automatic schedule's smallest separation in the check's steps. */
        constexpr double kDiscreteFloorSteps = 2.0;
        /** The automatic schedule keeps a separation while an iteration shortens the path by this fraction. */
        constexpr double kKeepSeparationImprovement = 1e-3;
        /** The automatic schedule also ends a run once two corner-placing trips in a row at one separation gain
            less in turn and the geometric series they start (the gains to come, if each keeps that ratio) sums
            to less than this fraction of the relative tolerance, so that the trip that would only show a small
            gain is not run (a prediction: where gains do not fall geometrically it can stop early). */
        constexpr double kPredictedGainFraction = 0.25;
        /** The input motions whose midpoint detour is measured (LocalPursuit::kMaxInterpolationExcess). */
        constexpr std::size_t kExcessProbes = 4;
        /** Under a refined discrete check, the accepted paths (besides the input) the final recheck may fall
            back on. */
        constexpr std::size_t kEarlierPathsKept = 4;
    }  // namespace magic
}  // namespace ompl_ext::detail

#endif
