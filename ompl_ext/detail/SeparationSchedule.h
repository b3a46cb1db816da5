#ifndef OMPL_EXT_DETAIL_SEPARATION_SCHEDULE_
#define OMPL_EXT_DETAIL_SEPARATION_SCHEDULE_

#include "ompl_ext/LocalPursuit.h"
#include "PursuitConstants.h"

#include "../ExtrapolatedGain.h"

#include <algorithm>
#include <string>

/* The separations a LocalPursuit run pursues at; private to LocalPursuit.cpp, not installed. */
namespace ompl_ext::detail
{
    /** The separations a run pursues at: a fixed one, or (automatic) the path's length first, halved when a
        trip stops paying, down to a floor. The run ends once an accepted trip shortens the path by less than
        the relative tolerance, or when a trip at the floor (or at the fixed separation) is blocked or
        rejected. */
    class SeparationSchedule
    {
    public:
        /** \e checkStep: the discrete check's step when it is refined (Options::discreteRecheckFactor), else 0.
            Below a few of its steps a separation cannot gain what the check can tell (a motion shorter than
            a step is checked at its ends only), so the automatic schedule's floor is at least
            kDiscreteFloorSteps of them. With \e keepSeparation (a space whose distance is not the length of its
           curves), the automatic schedule's floor is the initial length: it never halves. */
        SeparationSchedule(const LocalPursuit::Options &options, double initialLength, double checkStep,
                           bool keepSeparation)
          : options_(options)
          , automatic_(options.separation <= 0.0)
          , keepSeparation_(keepSeparation)
          , floor_(keepSeparation ? initialLength :
                                    std::min(initialLength, std::max(options.minSeparationFraction * initialLength,
                                                                     magic::kDiscreteFloorSteps * checkStep)))
          , separation_(automatic_ ? initialLength : options.separation)
        {
        }

        bool automatic() const
        {
            return automatic_;
        }

        double separation() const
        {
            return separation_;
        }

        double step() const
        {
            return options_.step > 0.0 ? std::min(options_.step, separation_) : separation_;
        }

        double searchResolution() const
        {
            return options_.searchResolution;
        }

        /** After a trip that shortened the path by the fraction \e improvement (0 if not \e accepted) and was
            \e clean (reached the goal, not blocked): true to go on, perhaps at a halved separation; false to
            stop, with the reason in \e why. A trip keeps its separation while it pays 0.1% (or the tolerance, if
            larger) above the floor, the tolerance at it. The automatic schedule also stops once the gains of two
            clean trips in a row at one separation predict that the ones to come sum to less than
            kPredictedGainFraction of the tolerance. */
        bool next(bool accepted, bool clean, double improvement, std::string &why)
        {
            const bool aboveFloor = automatic_ && separation_ > floor_;
            const double keepAbove = aboveFloor ?
                                         std::max(options_.relativeTolerance, magic::kKeepSeparationImprovement) :
                                         options_.relativeTolerance;
            const bool predictedStalled = automatic_ && clean && previousClean_ && previousSeparation_ == separation_ &&
                                          detail::extrapolatedRemainingGain(previousImprovement_, improvement) <
                                              magic::kPredictedGainFraction * options_.relativeTolerance;
            previousClean_ = clean;
            previousSeparation_ = separation_;
            previousImprovement_ = improvement;
            if (predictedStalled)
            {
                why = "the gains fall geometrically and those to come sum to less than the tolerance";
                return false;
            }
            if (clean && improvement >= keepAbove)
                return true;
            const bool stalled = accepted && improvement < options_.relativeTolerance;
            if (aboveFloor && !stalled)
            {
                separation_ = std::max(0.5 * separation_, floor_);
                return true;
            }
            if (stalled)
                why = "relative improvement below tolerance";
            else
                why = accepted ? "the last trip was blocked (its trail was spliced) and the separation cannot "
                                 "shrink further" :
                                 "the last iteration was rejected (its follower was blocked or its trail was "
                                 "longer) and the separation cannot shrink further";
            if (!stalled && automatic_ && keepSeparation_)
                why += " (it stays at the path's length where distance is not the length of interpolate's "
                       "curves)";
            return false;
        }

    private:
        const LocalPursuit::Options &options_;
        const bool automatic_;
        const bool keepSeparation_;
        const double floor_;
        double separation_;
        // The last trip the schedule saw: clean or not, at which separation, and its gain.
        bool previousClean_{false};
        double previousSeparation_{0.0};
        double previousImprovement_{0.0};
    };
}  // namespace ompl_ext::detail

#endif
