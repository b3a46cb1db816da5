#ifndef OMPL_EXT_COLLISION_EXACT_PLANAR_MOTION_VALIDATOR_
#define OMPL_EXT_COLLISION_EXACT_PLANAR_MOTION_VALIDATOR_

#include "ompl_ext/collision/PlanarValidityChecker.h"

#include <ompl/base/MotionValidator.h>

namespace ompl_ext::collision
{
    OMPL_CLASS_FORWARD(ExactPlanarMotionValidator);

    /** \brief Exact motion test for a point or disc robot among boxes, circles and polygons, on R² or SE(2) (whose
        interpolation moves the position along the straight segment; a disc's orientation does not matter). A motion is
        valid iff its end state is valid and the robot keeps at least the checker's margin δ (and more than 0) from
        every obstacle all along the segment — touching a corner is a collision. No resolution is involved, so paths
        cannot cut corners. Throws std::invalid_argument on other spaces, robots or mesh obstacles. */
    class ExactPlanarMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /** \brief Checks motions exactly against \e checker's world, robot and margin. */
        ExactPlanarMotionValidator(const ompl::base::SpaceInformationPtr &si, PlanarValidityCheckerPtr checker);

        /** \brief True if the end state is valid and the robot keeps the margin all along the segment. */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /** \brief As above; on failure \e lastValid gets the last valid fraction (to 1e-9) and its state. */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

    private:
        /** True if the straight motion of the position from s1 to s2 keeps clear of every obstacle. */
        bool segmentIsFree(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const;

        PlanarValidityCheckerPtr checker_;
        double radius_;
    };
}  // namespace ompl_ext::collision

#endif
