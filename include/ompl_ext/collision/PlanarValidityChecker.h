#ifndef OMPL_EXT_COLLISION_PLANAR_VALIDITY_CHECKER_
#define OMPL_EXT_COLLISION_PLANAR_VALIDITY_CHECKER_

#include "ompl_ext/collision/PlanarWorld.h"

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorBounds.h>

namespace ompl_ext::collision
{
    namespace ob = ompl::base;

    OMPL_CLASS_FORWARD(PlanarValidityChecker);

    /** \brief A state is valid if it is inside the space's bounds and the robot does not touch an obstacle of the
        world (FCL). Works on R² (a RealVectorStateSpace of dimension 2; the robot keeps yaw 0) and on SE(2) and
        the spaces derived from it (Dubins, Reeds-Shepp, ompl_ext::DubinsStateSpace). clearance() is the smaller
        of the FCL distance to the nearest obstacle and the distance of the position to the edge of the bounds
        (how far the state is from becoming invalid), so OMPL's clearance-based objectives and tools and the
        CertifiedMotionValidator work. */
    class PlanarValidityChecker : public ob::StateValidityChecker
    {
    public:
        /** \brief Throws ompl::Exception if the space is neither R² nor SE(2)-like. */
        PlanarValidityChecker(const ob::SpaceInformationPtr &si, PlanarWorldPtr world, PlanarRobot robot);

        bool isValid(const ob::State *state) const override;

        double clearance(const ob::State *state) const override;

        /** \brief (x, y, yaw) of \e state (yaw 0 on R²). */
        Eigen::Vector3d pose(const ob::State *state) const;

        const PlanarWorldPtr &world() const
        {
            return world_;
        }

        const PlanarRobot &robot() const
        {
            return robot_;
        }

    private:
        PlanarWorldPtr world_;
        PlanarRobot robot_;
        std::shared_ptr<fcl::CollisionGeometryd> geometry_;
        bool isSE2_;
        ob::RealVectorBounds bounds_{2};
    };
}  // namespace ompl_ext::collision

#endif
