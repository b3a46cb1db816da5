#include "ompl_ext/collision/ClearanceMotionValidator.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_ext::collision
{
    namespace ob = ompl::base;

    namespace
    {
        const char *toString(ob::StateValidityCheckerSpecs::ClearanceComputationType type)
        {
            switch (type)
            {
                case ob::StateValidityCheckerSpecs::NONE:
                    return "NONE";
                case ob::StateValidityCheckerSpecs::APPROXIMATE:
                    return "APPROXIMATE";
                case ob::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE:
                    return "BOUNDED_APPROXIMATE";
                case ob::StateValidityCheckerSpecs::EXACT:
                    return "EXACT";
            }
            return "UNKNOWN";
        }

        /** The user's checker seen as a MarginValidityChecker: its clearance is the contact distance of its valid
            states (0 for invalid ones), and a state is valid iff the user's checker says so and its clearance is at
            least the margin (and positive). */
        class UserClearanceChecker : public MarginValidityChecker
        {
        public:
            UserClearanceChecker(const ob::SpaceInformationPtr &si, ob::StateValidityCheckerPtr user, double margin)
              : MarginValidityChecker(si, margin), user_(std::move(user))
            {
                specs_ = user_->getSpecs();
            }

            bool isValid(const ob::State *state) const override
            {
                double clearance = 0.0;
                return user_->isValid(state, clearance) && clearance > 0.0 && clearance >= margin();
            }

            double contactDistance(const ob::State *state) const override
            {
                double clearance = 0.0;
                return user_->isValid(state, clearance) && clearance > 0.0 ? clearance : 0.0;
            }

        private:
            ob::StateValidityCheckerPtr user_;
        };

        MarginValidityCheckerPtr userClearance(const ob::SpaceInformationPtr &si, double sweepPerDistance,
                                               double margin)
        {
            const ob::StateValidityCheckerPtr &user = si->getStateValidityChecker();
            if (!user)
                throw std::invalid_argument("ClearanceMotionValidator: the space information has no validity checker "
                                            "(set it before the motion validator)");
            const auto type = user->getSpecs().clearanceComputationType;
            if (type != ob::StateValidityCheckerSpecs::EXACT &&
                type != ob::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE)
                throw std::invalid_argument(
                    std::string("ClearanceMotionValidator needs a validity checker whose clearance() is a lower bound "
                                "on the distance to collision (getSpecs().clearanceComputationType EXACT or "
                                "BOUNDED_APPROXIMATE); this one's is ") +
                    toString(type));
            if (!(std::isfinite(sweepPerDistance) && sweepPerDistance > 0.0))
                throw std::invalid_argument("ClearanceMotionValidator: the sweep bound per unit of distance must be "
                                            "finite and > 0, got " +
                                            std::to_string(sweepPerDistance));
            if (!(std::isfinite(margin) && margin >= 0.0))
                throw std::invalid_argument("ClearanceMotionValidator: the margin must be finite and >= 0, got " +
                                            std::to_string(margin));
            return std::make_shared<UserClearanceChecker>(si, user, margin);
        }
    }  // namespace

    ClearanceMotionValidator::ClearanceMotionValidator(const ob::SpaceInformationPtr &si, double sweepPerDistance,
                                                       double margin)
      : CertifiedMotionValidator(
            si, userClearance(si, sweepPerDistance, margin),
            [space = si->getStateSpace(), sweepPerDistance](const ob::State *a, const ob::State *b) {
                return SweepProfile::uniform(sweepPerDistance * space->distance(a, b));
            })
      , sweepPerDistance_(sweepPerDistance)
    {
    }
}  // namespace ompl_ext::collision
