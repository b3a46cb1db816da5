#ifndef OMPL_EXT_EXTRAPOLATED_GAIN_
#define OMPL_EXT_EXTRAPOLATED_GAIN_

#include <limits>

/* What LocalPursuit's schedule and LocalPursuitPlanner's seed abandoning share; not installed. */
namespace ompl_ext::detail
{
    /** What two successive pursuit iterations that shortened a path by the fractions \e previousGain and then
        \e lastGain predict all later ones will, if the gains went on as a geometric series: lastGain² /
        (previousGain − lastGain). Infinity if the gains do not shrink (no prediction). */
    inline double extrapolatedRemainingGain(double previousGain, double lastGain)
    {
        if (!(previousGain > lastGain && lastGain >= 0.0))
            return std::numeric_limits<double>::infinity();
        return lastGain * lastGain / (previousGain - lastGain);
    }
}  // namespace ompl_ext::detail

#endif
