// The path-shortening methods the comparison programs run on the same inputs: simplifyMax, rope shortcutting,
// LocalPursuit and simplifyMax + LocalPursuit.
#ifndef OMPL_EXT_BENCHMARKS_SHORTENING_METHODS_
#define OMPL_EXT_BENCHMARKS_SHORTENING_METHODS_

#include "RopeShortcut.h"
#include "ompl_ext/LocalPursuit.h"

#include <ompl/geometric/PathSimplifier.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_ext::benchmarks
{
    /** A method: shortens the path in place under the space information's checks. */
    using ShorteningMethod =
        std::function<void(const ompl::base::SpaceInformationPtr &, ompl::geometric::PathGeometric &)>;

    /** Rope shortcutting's resampling step, as a fraction of the input's length. */
    constexpr double kRopeStepFraction = 0.01;

    /** The four methods by name, in this order: simplifyMax, rope, LocalPursuit, simplifyMax+LocalPursuit. */
    inline std::vector<std::pair<std::string, ShorteningMethod>> shorteningMethods()
    {
        namespace ob = ompl::base;
        namespace og = ompl::geometric;
        return {
            {"simplifyMax",
             [](const ob::SpaceInformationPtr &si, og::PathGeometric &p) { og::PathSimplifier(si).simplifyMax(p); }},
            {"rope", [](const ob::SpaceInformationPtr &si,
                        og::PathGeometric &p) { ropeShortcut(si, p, kRopeStepFraction * p.length()); }},
            {"LocalPursuit",
             [](const ob::SpaceInformationPtr &si, og::PathGeometric &p) { ompl_ext::LocalPursuit(si).optimize(p); }},
            {"simplifyMax+LocalPursuit",
             [](const ob::SpaceInformationPtr &si, og::PathGeometric &p) {
                 og::PathSimplifier(si).simplifyMax(p);
                 ompl_ext::LocalPursuit(si).optimize(p);
             }},
        };
    }
}  // namespace ompl_ext::benchmarks

#endif
