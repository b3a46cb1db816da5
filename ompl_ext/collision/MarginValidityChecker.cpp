#include "ompl_ext/collision/MarginValidityChecker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_ext::collision
{
    namespace ob = ompl::base;

    MarginValidityChecker::MarginValidityChecker(const ob::SpaceInformationPtr &si, double margin)
      : ob::StateValidityChecker(si), margin_(margin)
    {
        if (!(std::isfinite(margin) && margin >= 0.0))
            throw std::invalid_argument("clearance margin must be finite and >= 0, got " + std::to_string(margin));
        specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE;
    }

    double MarginValidityChecker::clearance(const ob::State *state) const
    {
        return std::max(0.0, contactDistance(state) - margin_);
    }
}  // namespace ompl_ext::collision
