#include "ompl_ext/collision/CertifiedMotionValidator.h"

#include "../detail/CountMotion.h"

#include "ompl_ext/spaces/DubinsStateSpace.h"
#include "ompl_ext/spaces/SphereStateSpace.h"
#include "ompl_ext/spaces/PoseBounds.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <Eigen/Core>

#include <cmath>
#include <deque>
#include <stdexcept>
#include <string>
#include <typeinfo>

namespace ompl_ext::collision
{
    namespace ob = ompl::base;

    namespace
    {
        /** Budget when the margin is 0 (no scale to relate the sweep to). */
        constexpr unsigned int kZeroMarginBudget = 1024;
        /** Budget added to every motion (the endpoints and the first levels of bisection). */
        constexpr unsigned int kBaseBudget = 16;

        /** A sub-motion between the sweeps s0 and s1 along the motion, with the contact distances at its ends. */
        struct Interval
        {
            double s0, c0, s1, c1;
        };
    }  // namespace

    SweepProfile SweepProfile::uniform(double total)
    {
        SweepProfile profile;
        profile.append(0.0, 0.0);
        profile.append(1.0, total);
        return profile;
    }

    void SweepProfile::append(double tk, double sk)
    {
        if (knots == kMaxKnots)
            throw std::length_error("SweepProfile: more than " + std::to_string(kMaxKnots) + " knots");
        t[knots] = tk;
        s[knots] = sk;
        ++knots;
    }

    double SweepProfile::parameterAt(double sweep) const
    {
        for (std::size_t k = 1; k < knots; ++k)
            if (sweep <= s[k])
            {
                const double rise = s[k] - s[k - 1];
                const double fraction = rise > 0.0 ? std::max(0.0, sweep - s[k - 1]) / rise : 0.0;
                return std::min(t[k], t[k - 1] + fraction * (t[k] - t[k - 1]));
            }
        return t[knots - 1];
    }

    const char *toString(MotionCertificate::Status status)
    {
        switch (status)
        {
            case MotionCertificate::Status::CERTIFIED:
                return "CERTIFIED";
            case MotionCertificate::Status::END_INVALID:
                return "END_INVALID";
            case MotionCertificate::Status::CONTACT:
                return "CONTACT";
            case MotionCertificate::Status::BUDGET:
                return "BUDGET";
        }
        return "UNKNOWN";
    }

    CertifiedMotionValidator::CertifiedMotionValidator(const ob::SpaceInformationPtr &si, SweepBound sweepBound,
                                                       unsigned int budgetFactor)
      : CertifiedMotionValidator(si, std::dynamic_pointer_cast<MarginValidityChecker>(si->getStateValidityChecker()),
                                 std::move(sweepBound), budgetFactor)
    {
    }

    CertifiedMotionValidator::CertifiedMotionValidator(const ob::SpaceInformationPtr &si,
                                                       MarginValidityCheckerPtr checker, SweepBound sweepBound,
                                                       unsigned int budgetFactor)
      : ob::MotionValidator(si)
      , sweepBound_(std::move(sweepBound))
      , checker_(std::move(checker))
      , budgetFactor_(budgetFactor)
    {
        if (!checker_)
            throw std::invalid_argument("CertifiedMotionValidator needs a MarginValidityChecker (a lower bound on the "
                                        "contact distance) as the space information's validity checker");
        if (!sweepBound_)
            throw std::invalid_argument("CertifiedMotionValidator: no sweep bound given");
        if (budgetFactor_ == 0)
            throw std::invalid_argument("CertifiedMotionValidator: budgetFactor must be positive");
    }

    CertifiedMotionValidator::~CertifiedMotionValidator()
    {
        for (CacheEntry &entry : cache_)
            if (entry.state != nullptr)
                si_->freeState(entry.state);
    }

    void CertifiedMotionValidator::clearCache() const
    {
        std::lock_guard<std::mutex> lock(cacheMutex_);
        for (CacheEntry &entry : cache_)
            if (entry.state != nullptr)
            {
                si_->freeState(entry.state);
                entry.state = nullptr;
            }
        cacheNext_ = 0;
    }

    double CertifiedMotionValidator::cachedContactDistance(const ob::State *state) const
    {
        {
            std::lock_guard<std::mutex> lock(cacheMutex_);
            for (const CacheEntry &entry : cache_)
                if (entry.state != nullptr && si_->equalStates(entry.state, state))
                    return entry.contactDistance;
        }
        const double contact = checker_->contactDistance(state);
        std::lock_guard<std::mutex> lock(cacheMutex_);
        CacheEntry &entry = cache_[cacheNext_];
        cacheNext_ = (cacheNext_ + 1) % cache_.size();
        if (entry.state == nullptr)
            entry.state = si_->allocState();
        si_->copyState(entry.state, state);
        entry.contactDistance = contact;
        return contact;
    }

    bool CertifiedMotionValidator::isValidEnd(const ob::State *state, double contact) const
    {
        // A MarginValidityChecker's states are valid iff in bounds with contact distance >= δ and > 0.
        if (contact > 0.0 && contact >= checker_->margin() && spaces::satisfiesPoseBounds(*si_->getStateSpace(), state))
            return true;
        return checker_->isValid(state);
    }

    unsigned int CertifiedMotionValidator::budget(double sweep) const
    {
        const double margin = checker_->margin();
        if (!(margin > 0.0))
            return kZeroMarginBudget;
        const double queries = budgetFactor_ * std::ceil(sweep / margin) + kBaseBudget;
        return queries < 1e9 ? static_cast<unsigned int>(queries) : 1000000000u;
    }

    MotionCertificate CertifiedMotionValidator::certify(const ob::State *s1, const ob::State *s2, bool fromStart) const
    {
        MotionCertificate result;
        const double c2 = cachedContactDistance(s2);
        if (!isValidEnd(s2, c2))
        {
            result.status = MotionCertificate::Status::END_INVALID;
            return result;
        }
        const SweepProfile profile = sweepBound_(s1, s2);
        const double sweep = profile.total();
        if (!std::isfinite(sweep))
            return result;  // BUDGET: nothing can be certified without a finite bound
        const unsigned int budget = this->budget(sweep);
        // Samples closer than δ/2 end the search: every remaining interval then has ends at least δ/2 away, so
        // it is certified once its sweep is below δ, which bounds the queries by O(B/δ).
        const double rejectBelow = 0.5 * checker_->margin();
        result.queries = 2;
        std::deque<Interval> open{{0.0, cachedContactDistance(s1), sweep, c2}};
        ob::State *work = si_->allocState();
        double certifiedUpTo = 0.0;  // with fromStart: the sweeps [0, certifiedUpTo] are certified
        result.status = MotionCertificate::Status::CERTIFIED;
        while (!open.empty())
        {
            const Interval i = fromStart ? open.back() : open.front();
            fromStart ? open.pop_back() : open.pop_front();
            if (i.c0 + i.c1 > i.s1 - i.s0)
            {
                certifiedUpTo = std::max(certifiedUpTo, fromStart ? i.s1 : 0.0);
                continue;
            }
            if (!(i.c0 > rejectBelow) || !(i.c1 > rejectBelow))
            {
                result.status = MotionCertificate::Status::CONTACT;
                break;
            }
            if (result.queries >= budget)
            {
                result.status = MotionCertificate::Status::BUDGET;
                break;
            }
            // Split in the middle of the part neither end's clearance certifies, the sweeps [s₀ + c₀, s₁ − c₁] (not
            // empty, as the interval is not certified): the sample then lies at least δ/2 in sweep from every
            // earlier one, which bounds the queries by 2⌈B/δ⌉ + 3, and a sample at the interval's midpoint inside
            // one end's free ball would certify nothing new there.
            const double mid = 0.5 * ((i.s0 + i.c0) + (i.s1 - i.c1));
            si_->getStateSpace()->interpolate(s1, s2, profile.parameterAt(mid), work);
            const double cm = checker_->contactDistance(work);
            ++result.queries;
            if (fromStart)
            {
                open.push_back({mid, cm, i.s1, i.c1});
                open.push_back({i.s0, i.c0, mid, cm});
            }
            else
            {
                open.push_back({i.s0, i.c0, mid, cm});
                open.push_back({mid, cm, i.s1, i.c1});
            }
        }
        si_->freeState(work);
        result.certifiedFraction = result.certified() ? 1.0 : (fromStart ? profile.parameterAt(certifiedUpTo) : 0.0);
        return result;
    }

    bool CertifiedMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        const bool valid = certify(s1, s2).certified();
        detail::countMotion(valid ? valid_ : invalid_);
        return valid;
    }

    bool CertifiedMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                               std::pair<ob::State *, double> &lastValid) const
    {
        const MotionCertificate result = certify(s1, s2, true);
        if (result.certified())
        {
            detail::countMotion(valid_);
            return true;
        }
        detail::countMotion(invalid_);
        lastValid.second = result.certifiedFraction;
        if (lastValid.first != nullptr)
            si_->getStateSpace()->interpolate(s1, s2, result.certifiedFraction, lastValid.first);
        return false;
    }

    CertifiedMotionValidator::SweepBound CertifiedMotionValidator::planarSweepBound(const ob::SpaceInformationPtr &si,
                                                                                    double boundingRadius)
    {
        const ob::StateSpacePtr space = si->getStateSpace();
        const double r = boundingRadius;
        if (const auto *dubins = dynamic_cast<const spaces::DubinsStateSpace *>(space.get()))
        {
            // The curve is traversed at constant speed L per unit t: on a straight piece every point of the body moves
            // as its origin, on an arc it also turns at rate L/ρ, so a point r from the origin moves at most L(1 +
            // r/ρ).
            const double arcFactor = 1.0 + r / dubins->getTurningRadius();
            return [space, dubins, arcFactor](const ob::State *a, const ob::State *b) {
                const auto pieces = dubins->curvePieces(a, b);
                double length = 0.0;
                for (const auto &piece : pieces)
                    length += piece.length;
                if (!(length > 0.0))
                    return SweepProfile::uniform(length);
                SweepProfile profile;
                profile.append(0.0, 0.0);
                double t = 0.0, sweep = 0.0;
                for (const auto &piece : pieces)
                {
                    t = std::min(1.0, t + piece.length / length);
                    sweep += piece.length * (piece.turns ? arcFactor : 1.0);
                    profile.append(t, sweep);
                }
                profile.t[profile.knots - 1] = 1.0;
                return profile;
            };
        }
        if (dynamic_cast<const ob::DubinsStateSpace *>(space.get()) != nullptr)
            throw std::invalid_argument(
                "CertifiedMotionValidator: use ompl_ext::spaces::DubinsStateSpace (OMPL 1.5.2's can abort)");
        if (dynamic_cast<const ob::ReedsSheppStateSpace *>(space.get()) != nullptr)
            throw std::invalid_argument("CertifiedMotionValidator: no sweep bound for Reeds-Shepp spaces");
        if (typeid(*space) == typeid(ob::SE2StateSpace))
            return [r](const ob::State *a, const ob::State *b) {
                const auto *p = a->as<ob::SE2StateSpace::StateType>();
                const auto *q = b->as<ob::SE2StateSpace::StateType>();
                const double turn = std::abs(std::remainder(q->getYaw() - p->getYaw(), 2.0 * M_PI));
                return SweepProfile::uniform(std::hypot(q->getX() - p->getX(), q->getY() - p->getY()) + r * turn);
            };
        if (space->getType() == ob::STATE_SPACE_REAL_VECTOR && space->getDimension() == 2)
            return [space](const ob::State *a, const ob::State *b) {
                return SweepProfile::uniform(space->distance(a, b));
            };
        throw std::invalid_argument("CertifiedMotionValidator: no planar sweep bound for space '" + space->getName() +
                                    "'");
    }

    CertifiedMotionValidator::SweepBound CertifiedMotionValidator::spatialSweepBound(const ob::SpaceInformationPtr &si,
                                                                                     double boundingRadius)
    {
        if (dynamic_cast<const ob::SE3StateSpace *>(si->getStateSpace().get()) == nullptr)
            throw std::invalid_argument("CertifiedMotionValidator: spatialSweepBound needs an SE(3) space, got '" +
                                        si->getStateSpace()->getName() + "'");
        const double r = boundingRadius;
        return [r](const ob::State *a, const ob::State *b) {
            const auto *p = a->as<ob::SE3StateSpace::StateType>();
            const auto *q = b->as<ob::SE3StateSpace::StateType>();
            const ob::SO3StateSpace::StateType &u = p->rotation(), &v = q->rotation();
            const double dot = std::abs(u.x * v.x + u.y * v.y + u.z * v.z + u.w * v.w) /
                               std::sqrt((u.x * u.x + u.y * u.y + u.z * u.z + u.w * u.w) *
                                         (v.x * v.x + v.y * v.y + v.z * v.z + v.w * v.w));
            const double angle = 2.0 * std::acos(std::min(1.0, dot));
            return SweepProfile::uniform(
                Eigen::Vector3d(q->getX() - p->getX(), q->getY() - p->getY(), q->getZ() - p->getZ()).norm() +
                r * angle);
        };
    }

    CertifiedMotionValidator::SweepBound CertifiedMotionValidator::sphereSweepBound(const ob::SpaceInformationPtr &si)
    {
        const ob::StateSpacePtr space = si->getStateSpace();
        if (dynamic_cast<const spaces::SphereStateSpace *>(space.get()) == nullptr)
            throw std::invalid_argument(
                "CertifiedMotionValidator: sphereSweepBound needs ompl_ext::spaces::SphereStateSpace");
        return [space](const ob::State *a, const ob::State *b) { return SweepProfile::uniform(space->distance(a, b)); };
    }
}  // namespace ompl_ext::collision
