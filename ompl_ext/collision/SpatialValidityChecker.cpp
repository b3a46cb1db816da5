#include "ompl_ext/collision/SpatialValidityChecker.h"

#include "ompl_ext/spaces/PoseBounds.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <algorithm>
#include <stdexcept>

namespace ompl_ext::collision
{
    namespace ob = ompl::base;

    SpatialValidityChecker::SpatialValidityChecker(const ob::SpaceInformationPtr &si, SpatialWorldPtr world,
                                                   SpatialRobot robot, double margin)
      : MarginValidityChecker(si, margin)
      , world_(std::move(world))
      , robot_(std::move(robot))
      , body_(SpatialWorld::body(robot_))
    {
        const auto *se3 = dynamic_cast<const ob::SE3StateSpace *>(si->getStateSpace().get());
        if (se3 == nullptr)
            throw std::invalid_argument("SpatialValidityChecker needs an SE(3) state space, got '" +
                                        si->getStateSpace()->getName() + "'");
        if (!world_)
            throw std::invalid_argument("SpatialValidityChecker: no world given");
        bounds_ = se3->getBounds();
    }

    Eigen::Isometry3d SpatialValidityChecker::pose(const ob::State *state)
    {
        const auto *s = state->as<ob::SE3StateSpace::StateType>();
        const ob::SO3StateSpace::StateType &q = s->rotation();
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
        pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
        return pose;
    }

    bool SpatialValidityChecker::isValid(const ob::State *state) const
    {
        if (!spaces::satisfiesPoseBounds(*si_->getStateSpace(), state))
            return false;
        const Eigen::Isometry3d p = pose(state);
        if (!p.matrix().allFinite())
            return false;
        const double distance = world_->distance(body_, p, margin());
        return distance > 0.0 && distance >= margin();
    }

    double SpatialValidityChecker::contactDistance(const ob::State *state) const
    {
        const Eigen::Isometry3d p = pose(state);
        if (!p.matrix().allFinite() || !spaces::satisfiesPoseBounds(*si_->getStateSpace(), state))
            return 0.0;
        double toBounds = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 3; ++i)
            toBounds = std::min({toBounds, p.translation()[i] - bounds_.low[i], bounds_.high[i] - p.translation()[i]});
        return std::min(toBounds, world_->distance(body_, p, toBounds));
    }
}  // namespace ompl_ext::collision
