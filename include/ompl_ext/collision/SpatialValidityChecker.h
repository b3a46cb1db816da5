#ifndef OMPL_EXT_COLLISION_SPATIAL_VALIDITY_CHECKER_
#define OMPL_EXT_COLLISION_SPATIAL_VALIDITY_CHECKER_

#include "ompl_ext/collision/MarginValidityChecker.h"
#include "ompl_ext/collision/SpatialWorld.h"

#include <ompl/base/spaces/RealVectorBounds.h>

namespace ompl_ext::collision
{
    OMPL_CLASS_FORWARD(SpatialValidityChecker);

    /** \brief A state of an SE(3) space (ompl::base::SE3StateSpace) is valid if its position is inside the space's
        bounds and the rigid body is at least the margin δ from every obstacle of the world (touching counts as
        contact even at δ = 0). contactDistance() is the smaller of SpatialWorld's distance (a lower bound on the
        true one) and the distance of the position to the edge of the bounds. */
    class SpatialValidityChecker : public MarginValidityChecker
    {
    public:
        /** \brief Throws std::invalid_argument if the space is not SE(3), no world is given or the margin is negative.
         */
        SpatialValidityChecker(const ompl::base::SpaceInformationPtr &si, SpatialWorldPtr world, SpatialRobot robot,
                               double margin = 0.0);

        /** \brief True if the state is in the bounds and the robot is out of contact and at least the margin from every
            obstacle. */
        bool isValid(const ompl::base::State *state) const override;

        double contactDistance(const ompl::base::State *state) const override;

        /** \brief The rigid-body transform of \e state (its quaternion normalised). */
        static Eigen::Isometry3d pose(const ompl::base::State *state);

        /** \brief The obstacles. */
        const SpatialWorldPtr &world() const
        {
            return world_;
        }

        /** \brief The robot's body. */
        const SpatialRobot &robot() const
        {
            return robot_;
        }

    private:
        SpatialWorldPtr world_;
        SpatialRobot robot_;
        SpatialBody body_;
        ompl::base::RealVectorBounds bounds_{3};
    };
}  // namespace ompl_ext::collision

#endif
