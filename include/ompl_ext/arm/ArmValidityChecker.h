#ifndef OMPL_EXT_ARM_ARM_VALIDITY_CHECKER_
#define OMPL_EXT_ARM_ARM_VALIDITY_CHECKER_

#include "ompl_ext/arm/ArmScene.h"
#include "ompl_ext/arm/SphereArm.h"
#include "ompl_ext/collision/MarginValidityChecker.h"

#include <ompl/util/ClassForward.h>

#include <memory>

namespace ompl_ext::arm
{
    OMPL_CLASS_FORWARD(ArmValidityChecker);

    /** \brief Validity of a sphere arm's joint angles among a scene's primitives, with a margin δ: a state is valid
        iff it is within the joint limits and its contact distance is at least δ (and positive).

        The contact distance is the smaller of the spheres' exact clearance from the scene and half their exact
        clearance from each other (on the pairs the arm checks for self-collision): half, because along a motion two
        spheres can approach each other by the sum of their sweeps, so the halved distance is what
        SphereArm::sweep() bounds. With that sweep bound, collision::CertifiedMotionValidator certifies arm motions.
        The distances are computed on a structure of arrays, link by link, and only where the sphere enclosing a
        link's spheres is closer than the smallest distance found so far, so the result is exact. The checker may be
        shared between threads. */
    class ArmValidityChecker : public collision::MarginValidityChecker
    {
    public:
        /** \brief The state space of \e si must be a RealVectorStateSpace of arm->dimension() joints. Throws
            std::invalid_argument otherwise, or for a null arm or scene. */
        ArmValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const SphereArm> arm,
                           std::shared_ptr<const ArmScene> scene, double margin);

        /** \brief True if the state is in the joint limits and its sphere clearance is at least the margin. */
        bool isValid(const ompl::base::State *state) const override;
        double contactDistance(const ompl::base::State *state) const override;

        /** \brief The signed sphere-model clearance at joint angles \e q: min(scene clearance, self clearance / 2),
            negative where spheres penetrate (joint limits not considered). */
        double sphereClearance(const double *q) const;

        /** \brief The arm. */
        const SphereArm &arm() const
        {
            return *arm_;
        }
        /** \brief Its world. */
        const ArmScene &scene() const
        {
            return *scene_;
        }

    private:
        /** The clearance at \e q. With \e stop finite and positive, only whether it is at least \e stop is
            decided: the value is exact if below \e stop, else some value at least \e stop (possibly +infinity).
            Otherwise it is exact, but the search stops once a penetration (a value at most 0) is found. */
        double clearance(const double *q, double stop) const;

        std::shared_ptr<const SphereArm> arm_;
        std::shared_ptr<const ArmScene> scene_;
    };
}  // namespace ompl_ext::arm

#endif
