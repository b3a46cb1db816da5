#include "ompl_ext/collision/ExactPlanarMotionValidator.h"

#include "../detail/CountMotion.h"

#include "ompl_ext/collision/Geometry2D.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <stdexcept>
#include <typeinfo>

namespace ompl_ext::collision
{
    namespace ob = ompl::base;

    ExactPlanarMotionValidator::ExactPlanarMotionValidator(const ob::SpaceInformationPtr &si,
                                                           PlanarValidityCheckerPtr checker)
      : ob::MotionValidator(si), checker_(std::move(checker))
    {
        const ob::StateSpace *space = si->getStateSpace().get();
        const bool straight = typeid(*space) == typeid(ob::SE2StateSpace) ||
                              (space->getType() == ob::STATE_SPACE_REAL_VECTOR && space->getDimension() == 2);
        if (!straight)
            throw std::invalid_argument("ExactPlanarMotionValidator needs R² or plain SE(2) (straight-line position "
                                        "interpolation), got '" +
                                        space->getName() + "'; use CertifiedMotionValidator");
        const PlanarRobot &robot = checker_->robot();
        if (robot.type != PlanarRobot::Type::POINT && robot.type != PlanarRobot::Type::DISC)
            throw std::invalid_argument("ExactPlanarMotionValidator needs a point or disc robot; use "
                                        "CertifiedMotionValidator for rigid bodies");
        if (!checker_->world()->hasOnlyPrimitiveObstacles())
            throw std::invalid_argument(
                "ExactPlanarMotionValidator needs box, circle and polygon obstacles (no meshes)");
        radius_ = robot.type == PlanarRobot::Type::DISC ? robot.radius : 0.0;
    }

    bool ExactPlanarMotionValidator::segmentIsFree(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const
    {
        for (const PlanarObstacle &obstacle : checker_->world()->obstacles())
        {
            const double distance = segmentObstacleDistance(obstacle, a, b) - radius_;
            if (!(distance > 0.0) || distance < checker_->margin())
                return false;
        }
        return true;
    }

    bool ExactPlanarMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        const bool valid =
            si_->isValid(s2) && segmentIsFree(checker_->pose(s1).head<2>(), checker_->pose(s2).head<2>());
        if (valid)
            detail::countMotion(valid_);
        else
            detail::countMotion(invalid_);
        return valid;
    }

    bool ExactPlanarMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                                 std::pair<ob::State *, double> &lastValid) const
    {
        if (checkMotion(s1, s2))
            return true;
        const Eigen::Vector2d a = checker_->pose(s1).head<2>(), b = checker_->pose(s2).head<2>();
        double lo = 0.0, hi = 1.0;
        while (hi - lo > 1e-9)
        {
            const double mid = 0.5 * (lo + hi);
            if (segmentIsFree(a, a + mid * (b - a)))
                lo = mid;
            else
                hi = mid;
        }
        lastValid.second = lo;
        if (lastValid.first != nullptr)
            si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
        return false;
    }
}  // namespace ompl_ext::collision
