#include "ompl_ext/collision/CertifiedMotionValidator.h"

#include "ompl_ext/spaces/SphereStateSpace.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <typeinfo>

namespace ompl_ext::collision
{
    namespace
    {

        /** Reads OMPL 1.5's protected turning radius (it has no accessor). */
        struct TurningRadius : ob::DubinsStateSpace
        {
            static double of(const ob::DubinsStateSpace &space)
            {
                return space.*(&TurningRadius::rho_);
            }
        };
    }  // namespace

    CertifiedMotionValidator::CertifiedMotionValidator(const ob::SpaceInformationPtr &si, SweepBound sweepBound,
                                                       double margin, unsigned int maxSteps)
      : ob::MotionValidator(si), sweepBound_(std::move(sweepBound)), margin_(margin), maxSteps_(maxSteps)
    {
        if (maxSteps_ == 0)
            throw ompl::Exception("CertifiedMotionValidator: maxSteps must be positive");
        if (!sweepBound_)
            throw ompl::Exception("CertifiedMotionValidator: no sweep bound given");
        if (!(margin_ > 0.0) || !std::isfinite(margin_))
            throw ompl::Exception("CertifiedMotionValidator: margin must be positive and finite");
    }

    double CertifiedMotionValidator::certifiedFraction(const ob::State *s1, const ob::State *s2,
                                                       ob::State *work) const
    {
        const ob::StateValidityCheckerPtr &checker = si_->getStateValidityChecker();
        const double bound = sweepBound_(s1, s2);
        if (!std::isfinite(bound))
            return 0.0;
        double t = 0.0;
        si_->copyState(work, s1);
        for (unsigned int step = 0; step < maxSteps_; ++step)
        {
            // The clearance is 0 in collision or out of bounds. Below 2·margin a step would be shorter than the margin itself: count it as contact.
            const double clearance = checker->clearance(work);
            if (!(clearance > 2.0 * margin_))
                return t;
            if (bound <= 0.0)
                return 1.0;
            const double next = t + (clearance - margin_) / bound;
            if (next >= 1.0)
                return si_->isValid(s2) && checker->clearance(s2) > 2.0 * margin_ ? 1.0 : t;
            t = next;
            si_->getStateSpace()->interpolate(s1, s2, t, work);
        }
        return t;
    }

    bool CertifiedMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        ob::State *work = si_->allocState();
        // Most invalid motions are caught by a cheap collision test at the space's resolution, before the
        // distance queries of the certification.
        bool valid = si_->isValid(s2);
        const unsigned int samples = si_->getStateSpace()->validSegmentCount(s1, s2);
        for (unsigned int j = 1; valid && j < samples; ++j)
        {
            si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(j) / samples, work);
            valid = si_->isValid(work);
        }
        valid = valid && certifiedFraction(s1, s2, work) >= 1.0;
        si_->freeState(work);
        if (valid)
            ++valid_;
        else
            ++invalid_;
        return valid;
    }

    bool CertifiedMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                               std::pair<ob::State *, double> &lastValid) const
    {
        ob::State *work = si_->allocState();
        const double t = certifiedFraction(s1, s2, work);
        si_->freeState(work);
        if (t >= 1.0)
        {
            ++valid_;
            return true;
        }
        ++invalid_;
        lastValid.second = t;
        if (lastValid.first != nullptr)
            si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
        return false;
    }

    CertifiedMotionValidator::SweepBound CertifiedMotionValidator::planarSweepBound(const ob::SpaceInformationPtr &si,
                                                                                   double boundingRadius)
    {
        const ob::StateSpacePtr space = si->getStateSpace();
        const double r = boundingRadius;
        if (const auto *dubins = dynamic_cast<const ob::DubinsStateSpace *>(space.get()))
        {
            // The curve is traversed at constant speed L per unit t and turns at rate L/ρ.
            const double rho = TurningRadius::of(*dubins);
            return [space, r, rho](const ob::State *a, const ob::State *b) {
                return space->distance(a, b) * (1.0 + r / rho);
            };
        }
        if (dynamic_cast<const ob::ReedsSheppStateSpace *>(space.get()) != nullptr)
            throw ompl::Exception("CertifiedMotionValidator: no sweep bound for Reeds-Shepp spaces");
        if (typeid(*space) == typeid(ob::SE2StateSpace))
            return [r](const ob::State *a, const ob::State *b) {
                const auto *p = a->as<ob::SE2StateSpace::StateType>();
                const auto *q = b->as<ob::SE2StateSpace::StateType>();
                const double turn = std::abs(std::remainder(q->getYaw() - p->getYaw(), 2.0 * M_PI));
                return std::hypot(q->getX() - p->getX(), q->getY() - p->getY()) + r * turn;
            };
        if (space->getType() == ob::STATE_SPACE_REAL_VECTOR && space->getDimension() == 2)
            return [space](const ob::State *a, const ob::State *b) { return space->distance(a, b); };
        throw ompl::Exception("CertifiedMotionValidator: no planar sweep bound for space '" + space->getName() + "'");
    }

    CertifiedMotionValidator::SweepBound CertifiedMotionValidator::sphereSweepBound(const ob::SpaceInformationPtr &si)
    {
        const ob::StateSpacePtr space = si->getStateSpace();
        if (dynamic_cast<const SphereStateSpace *>(space.get()) == nullptr)
            throw ompl::Exception("CertifiedMotionValidator: sphereSweepBound needs ompl_ext::SphereStateSpace");
        return [space](const ob::State *a, const ob::State *b) { return space->distance(a, b); };
    }
}  // namespace ompl_ext::collision
