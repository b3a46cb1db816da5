#include "ompl_ext/collision/PlanarValidityChecker.h"

#include "ompl_ext/spaces/PoseBounds.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <stdexcept>

namespace ompl_ext::collision
{
    namespace ob = ompl::base;

    PlanarValidityChecker::PlanarValidityChecker(const ob::SpaceInformationPtr &si, PlanarWorldPtr world,
                                                 PlanarRobot robot, double margin)
      : MarginValidityChecker(si, margin)
      , world_(std::move(world))
      , robot_(std::move(robot))
      , body_(PlanarWorld::body(robot_))
      , isSE2_(dynamic_cast<const ob::SE2StateSpace *>(si->getStateSpace().get()) != nullptr)
    {
        const ob::StateSpace *space = si->getStateSpace().get();
        if (!isSE2_ && !(space->getType() == ob::STATE_SPACE_REAL_VECTOR && space->getDimension() == 2))
            throw std::invalid_argument("PlanarValidityChecker needs an R² or SE(2)-derived state space, got '" +
                                        space->getName() + "'");
        if (!world_)
            throw std::invalid_argument("PlanarValidityChecker: no world given");
        bounds_ =
            isSE2_ ? space->as<ob::SE2StateSpace>()->getBounds() : space->as<ob::RealVectorStateSpace>()->getBounds();
    }

    Eigen::Vector3d PlanarValidityChecker::pose(const ob::State *state) const
    {
        if (isSE2_)
        {
            const auto *s = state->as<ob::SE2StateSpace::StateType>();
            return {s->getX(), s->getY(), s->getYaw()};
        }
        const auto *s = state->as<ob::RealVectorStateSpace::StateType>();
        return {s->values[0], s->values[1], 0.0};
    }

    bool PlanarValidityChecker::isValid(const ob::State *state) const
    {
        if (!spaces::satisfiesPoseBounds(*si_->getStateSpace(), state))
            return false;
        const Eigen::Vector3d p = pose(state);
        if (!p.allFinite())
            return false;
        const double distance = world_->distance(body_, p.x(), p.y(), p.z(), margin());
        return distance > 0.0 && distance >= margin();
    }

    double PlanarValidityChecker::contactDistance(const ob::State *state) const
    {
        const Eigen::Vector3d p = pose(state);
        if (!p.allFinite() || !spaces::satisfiesPoseBounds(*si_->getStateSpace(), state))
            return 0.0;
        const double toBounds = std::min(
            {p.x() - bounds_.low[0], bounds_.high[0] - p.x(), p.y() - bounds_.low[1], bounds_.high[1] - p.y()});
        return std::min(toBounds, world_->distance(body_, p.x(), p.y(), p.z(), toBounds));
    }
}  // namespace ompl_ext::collision
