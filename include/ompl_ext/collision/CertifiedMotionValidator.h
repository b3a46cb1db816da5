#ifndef OMPL_EXT_COLLISION_CERTIFIED_MOTION_VALIDATOR_
#define OMPL_EXT_COLLISION_CERTIFIED_MOTION_VALIDATOR_

#include <ompl/base/MotionValidator.h>
#include <ompl/util/ClassForward.h>

#include <functional>

namespace ompl_ext::collision
{
    namespace ob = ompl::base;

    OMPL_CLASS_FORWARD(CertifiedMotionValidator);

    /** \brief Conservative advancement along the space's own interpolation curve: at parameter t the validity
        checker's clearance c bounds how far the robot may move without contact; the sweep bound B (the most any
        point of the robot moves per unit of t over the motion) turns it into a safe step Δt = (c − margin) / B.
        A motion is reported valid only if every such step was certified, so it is collision-free (up to the
        clearance computation's own accuracy, e.g. FCL's distance tolerance) whatever its resolution. It is
        conservative: a motion that comes within 2·\e margin of an obstacle counts as a collision, and so does
        one not certified within \e maxSteps steps (sliding along a wall at a tiny angle needs ~log(1/margin)/angle
        steps).

        The clearance comes from `si->getStateValidityChecker()->clearance(state)` and must be a lower bound on
        the distance to contact (PlanarValidityChecker and SphereCapValidityChecker give that). */
    class CertifiedMotionValidator : public ob::MotionValidator
    {
    public:
        /** \brief Upper bound on how far any point of the robot moves per unit of t on the motion s1 → s2. */
        using SweepBound = std::function<double(const ob::State *s1, const ob::State *s2)>;

        CertifiedMotionValidator(const ob::SpaceInformationPtr &si, SweepBound sweepBound, double margin = 1e-6,
                                 unsigned int maxSteps = 64);

        bool checkMotion(const ob::State *s1, const ob::State *s2) const override;

        bool checkMotion(const ob::State *s1, const ob::State *s2,
                         std::pair<ob::State *, double> &lastValid) const override;

        /** \brief The sweep bound for a planar robot whose points lie within \e boundingRadius of its origin: on
            R² |Δp|; on SE(2) |Δp| + r·|Δθ|; on Dubins spaces (OMPL's or ompl_ext's) L·(1 + r/ρ) with L the curve
            length. Throws ompl::Exception for other spaces (Reeds-Shepp: OMPL 1.5.2's curves are not
            parametrised by arc length, so no bound is known). */
        static SweepBound planarSweepBound(const ob::SpaceInformationPtr &si, double boundingRadius);

        /** \brief The sweep bound on ompl_ext::SphereStateSpace: the great-circle angle (clearance in radians). */
        static SweepBound sphereSweepBound(const ob::SpaceInformationPtr &si);

    private:
        /** Largest certified t in [0, 1] (1 if the whole motion is certified). */
        double certifiedFraction(const ob::State *s1, const ob::State *s2, ob::State *work) const;

        SweepBound sweepBound_;
        double margin_;
        unsigned int maxSteps_;
    };
}  // namespace ompl_ext::collision

#endif
