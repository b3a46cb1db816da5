#ifndef OMPL_EXT_COLLISION_MARGIN_VALIDITY_CHECKER_
#define OMPL_EXT_COLLISION_MARGIN_VALIDITY_CHECKER_

#include <ompl/base/StateValidityChecker.h>
#include <ompl/util/ClassForward.h>

namespace ompl_ext::collision
{
    OMPL_CLASS_FORWARD(MarginValidityChecker);

    /** \brief A state validity checker with a clearance margin δ: a state is valid iff it is in bounds and its
        contact distance is at least δ (and positive), as MoveIt pads obstacles. contactDistance() is a lower
        bound on how far any point of the robot is from touching an obstacle (0 in contact), in the units of the
        sweep bound of CertifiedMotionValidator; OMPL's clearance() is how far the state is from becoming invalid,
        contactDistance() − δ. The margin is what makes certification cheap: a motion whose contact distance stays
        at least δ is certified with O(B·L/δ) distance queries. */
    class MarginValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /** \brief Throws std::invalid_argument unless \e margin is finite and >= 0. */
        MarginValidityChecker(const ompl::base::SpaceInformationPtr &si, double margin);

        /** \brief Lower bound on the distance to contact (0 in contact or out of bounds). */
        virtual double contactDistance(const ompl::base::State *state) const = 0;

        /** \brief contactDistance() − margin(), at least 0. */
        double clearance(const ompl::base::State *state) const override;

        /** \brief The clearance margin δ. */
        double margin() const
        {
            return margin_;
        }

    private:
        double margin_;
    };
}  // namespace ompl_ext::collision

#endif
