#ifndef OMPL_EXT_COLLISION_PLANAR_VALIDITY_CHECKER_
#define OMPL_EXT_COLLISION_PLANAR_VALIDITY_CHECKER_

#include "ompl_ext/collision/MarginValidityChecker.h"
#include "ompl_ext/collision/PlanarWorld.h"

#include <ompl/base/spaces/RealVectorBounds.h>

namespace ompl_ext::collision
{
    OMPL_CLASS_FORWARD(PlanarValidityChecker);

    /** \brief A state is valid if it is inside the space's bounds and the robot is at least the margin δ away
        from every obstacle of the world (touching counts as contact even at δ = 0). Works on R² (a
        RealVectorStateSpace of dimension 2; the robot keeps yaw 0) and on SE(2) and the spaces derived from it
        (Dubins, Reeds-Shepp, ompl_ext::spaces::DubinsStateSpace). contactDistance() is the smaller of PlanarWorld's
        distance (a lower bound on the true one) and the distance of the position to the edge of the bounds. */
    class PlanarValidityChecker : public MarginValidityChecker
    {
    public:
        /** \brief Throws std::invalid_argument if the space is neither R² nor SE(2)-like, or the margin is negative. */
        PlanarValidityChecker(const ompl::base::SpaceInformationPtr &si, PlanarWorldPtr world, PlanarRobot robot,
                              double margin = 0.0);

        /** \brief True if the state is in the bounds and the robot is out of contact and at least the margin from every
            obstacle. */
        bool isValid(const ompl::base::State *state) const override;

        double contactDistance(const ompl::base::State *state) const override;

        /** \brief (x, y, yaw) of \e state (yaw 0 on R²). */
        Eigen::Vector3d pose(const ompl::base::State *state) const;

        /** \brief The obstacles. */
        const PlanarWorldPtr &world() const
        {
            return world_;
        }

        /** \brief The robot's body. */
        const PlanarRobot &robot() const
        {
            return robot_;
        }

    private:
        PlanarWorldPtr world_;
        PlanarRobot robot_;
        PlanarBody body_;
        bool isSE2_;
        ompl::base::RealVectorBounds bounds_{2};
    };
}  // namespace ompl_ext::collision

#endif
