#include "ompl_ext/collision/SphereCapValidityChecker.h"

#include "ompl_ext/spaces/SphereStateSpace.h"
#include "ompl_ext/spaces/PoseBounds.h"

#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_ext::collision
{
    namespace ob = ompl::base;

    SphereCapValidityChecker::SphereCapValidityChecker(const ob::SpaceInformationPtr &si,
                                                       std::vector<SphericalCap> caps)
      : SphereCapValidityChecker(si, std::move(caps), Options())
    {
    }

    SphereCapValidityChecker::SphereCapValidityChecker(const ob::SpaceInformationPtr &si,
                                                       std::vector<SphericalCap> caps, Options options)
      : MarginValidityChecker(si, options.margin)
      , caps_(std::move(caps))
      , bodyRadius_(options.bodyRadius)
      , fclObstacles_(std::move(options.fclObstacles))
    {
        if (dynamic_cast<const spaces::SphereStateSpace *>(si->getStateSpace().get()) == nullptr)
            throw std::invalid_argument("SphereCapValidityChecker needs ompl_ext::spaces::SphereStateSpace");
        if (!(bodyRadius_ >= 0.0) || !std::isfinite(bodyRadius_))
            throw std::invalid_argument("SphereCapValidityChecker: body radius must be finite and >= 0");
        for (SphericalCap &cap : caps_)
        {
            if (!cap.center.allFinite() || cap.center.norm() == 0.0 || !(cap.angularRadius > 0.0) ||
                !(cap.angularRadius < M_PI))
                throw std::invalid_argument(
                    "SphereCapValidityChecker: a cap needs a non-zero finite centre and an angular "
                    "radius in (0, π)");
            cap.center.normalize();
        }
    }

    double SphereCapValidityChecker::contactDistance(const ob::State *state) const
    {
        const auto *s = state->as<spaces::SphereStateSpace::StateType>();
        const Eigen::Vector3d p(s->x(), s->y(), s->z());
        if (!p.allFinite())
            return 0.0;
        double best = std::numeric_limits<double>::infinity();
        for (const SphericalCap &cap : caps_)
        {
            const double angle = std::atan2(p.cross(cap.center).norm(), p.dot(cap.center));
            best = std::min(best, angle - cap.angularRadius - bodyRadius_);
        }
        if (!fclObstacles_.empty())
        {
            auto body = std::make_shared<fcl::Sphered>(2.0 * std::sin(0.5 * bodyRadius_));
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.translation() = p;
            fcl::CollisionObjectd object(body, tf);
            for (const auto &obstacle : fclObstacles_)
            {
                fcl::DistanceRequestd request;
                fcl::DistanceResultd result;
                best = std::min(best, fcl::distance(&object, obstacle.get(), request, result));
            }
        }
        return std::max(0.0, best);
    }

    bool SphereCapValidityChecker::isValid(const ob::State *state) const
    {
        if (!spaces::satisfiesPoseBounds(*si_->getStateSpace(), state))
            return false;
        const double distance = contactDistance(state);
        return distance > 0.0 && distance >= margin();
    }
}  // namespace ompl_ext::collision
