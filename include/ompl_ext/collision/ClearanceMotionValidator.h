#ifndef OMPL_EXT_COLLISION_CLEARANCE_MOTION_VALIDATOR_
#define OMPL_EXT_COLLISION_CLEARANCE_MOTION_VALIDATOR_

#include "ompl_ext/collision/CertifiedMotionValidator.h"

#include <ompl/util/ClassForward.h>

namespace ompl_ext::collision
{
    OMPL_CLASS_FORWARD(ClearanceMotionValidator);

    /** \brief Certified motion checks on the user's own validity checker, installed in one line:

        \code
        si->setStateValidityChecker(myChecker);   // its clearance() is EXACT or BOUNDED_APPROXIMATE
        si->setMotionValidator(std::make_shared<ompl_ext::collision::ClearanceMotionValidator>(si, 1.0));
        \endcode

        OMPL's StateValidityChecker::clearance(state) is a lower bound on the distance to collision when
        getSpecs().clearanceComputationType is EXACT or BOUNDED_APPROXIMATE. With a sweep bound — how far any point
        of the robot moves per unit of the space's distance() along interpolate(), at a constant rate — that is all
        CertifiedMotionValidator's endpoint-clearance bisection needs: an accepted motion is collision-free all along,
        not only at samples. \e sweepPerDistance is 1 for a point robot on R^n with OMPL's Euclidean distance; for a
        rigid body or an arm it is the user's to supply: for SE(2), whose OMPL distance is |Δp| + ½|Δθ|, a body within
        r of its origin gets max(1, 2r), since no point moves more than |Δp| + r·|Δθ|.

        With a margin δ > 0 a motion's end must have clearance at least δ and the query count is O(B/δ); at δ = 0 a
        motion that passes closer than the bisection can resolve in 1024 queries is rejected. The bounds of the space
        are not part of a user's clearance: a motion between states in convex position bounds (R^n, SE(2), SE(3))
        stays in them, and elsewhere only the checker's states are checked against them. The validity checker is the
        one \e si has when this validator is made; set it first. */
    class ClearanceMotionValidator : public CertifiedMotionValidator
    {
    public:
        /** \brief Throws std::invalid_argument if \e si has no validity checker, its clearance is not a lower bound
            (clearanceComputationType NONE or APPROXIMATE), \e sweepPerDistance is not finite and positive, or
            \e margin is not finite and >= 0. */
        ClearanceMotionValidator(const ompl::base::SpaceInformationPtr &si, double sweepPerDistance,
                                 double margin = 0.0);

        /** \brief The sweep bound per unit of distance given to the constructor. */
        double sweepPerDistance() const
        {
            return sweepPerDistance_;
        }

    private:
        double sweepPerDistance_;
    };
}  // namespace ompl_ext::collision

#endif
