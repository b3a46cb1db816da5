#include "ompl_ext/spaces/CurveBoundsMotionValidator.h"

#include "../detail/CountMotion.h"

#include "ompl_ext/spaces/DubinsStateSpace.h"

#include <ompl/base/SpaceInformation.h>

#include <stdexcept>

namespace ompl_ext::spaces
{
    namespace ob = ompl::base;

    namespace
    {
        std::function<bool(const ob::State *, const ob::State *, double *)> curveCheck(const ob::StateSpace *space)
        {
            if (const auto *dubins = dynamic_cast<const DubinsStateSpace *>(space))
                return [dubins](const ob::State *a, const ob::State *b, double *last) {
                    return dubins->curveSatisfiesBounds(a, b, last);
                };
            if (const auto *reedsShepp = dynamic_cast<const ReedsSheppStateSpace *>(space))
                return [reedsShepp](const ob::State *a, const ob::State *b, double *last) {
                    return reedsShepp->curveSatisfiesBounds(a, b, last);
                };
            throw std::invalid_argument("CurveBoundsMotionValidator needs ompl_ext::spaces::DubinsStateSpace or "
                                        "ompl_ext::spaces::ReedsSheppStateSpace, got '" +
                                        space->getName() + "'");
        }
    }  // namespace

    CurveBoundsMotionValidator::CurveBoundsMotionValidator(const ob::SpaceInformationPtr &si,
                                                           ob::MotionValidatorPtr inner)
      : ob::MotionValidator(si), inner_(std::move(inner)), curveSatisfiesBounds_(curveCheck(si->getStateSpace().get()))
    {
        if (!inner_)
            throw std::invalid_argument("CurveBoundsMotionValidator: no inner motion validator");
    }

    bool CurveBoundsMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        const bool valid = curveSatisfiesBounds_(s1, s2, nullptr) && inner_->checkMotion(s1, s2);
        detail::countMotion(valid ? valid_ : invalid_);
        return valid;
    }

    bool CurveBoundsMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                                 std::pair<ob::State *, double> &lastValid) const
    {
        double inside = 1.0;
        const bool curveInside = curveSatisfiesBounds_(s1, s2, &inside);
        const bool innerValid = inner_->checkMotion(s1, s2, lastValid);
        if (innerValid && curveInside)
        {
            detail::countMotion(valid_);
            return true;
        }
        detail::countMotion(invalid_);
        // The earlier of the two last valid points; inner's state stands if it is the earlier.
        if (innerValid || inside < lastValid.second)
        {
            lastValid.second = inside;
            if (lastValid.first != nullptr)
                si_->getStateSpace()->interpolate(s1, s2, inside, lastValid.first);
        }
        return false;
    }
}  // namespace ompl_ext::spaces
