#ifndef OMPL_EXT_COLLISION_CERTIFIED_MOTION_VALIDATOR_
#define OMPL_EXT_COLLISION_CERTIFIED_MOTION_VALIDATOR_

#include "ompl_ext/collision/MarginValidityChecker.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/util/ClassForward.h>

#include <array>
#include <functional>
#include <mutex>

namespace ompl_ext::collision
{
    /** \brief The outcome of certifying one motion, in the style of FCL's result structs. */
    struct MotionCertificate
    {
        /** \brief How certification ended. */
        enum class Status
        {
            CERTIFIED,    ///< collision-free over the whole motion, and its end state is valid
            END_INVALID,  ///< the end state is invalid (closer than the margin, in contact or out of bounds)
            CONTACT,      ///< a sample along the motion is in contact or closer than δ/2
            BUDGET        ///< not certified within the query budget (the motion passes very close to contact)
        };
        Status status{Status::BUDGET};  ///< how it ended
        double certifiedFraction{0.0};  ///< the motion is certified collision-free on [0, certifiedFraction]
        unsigned int queries{0};        ///< contact distances used (the budget counts these; cached ends included)

        /** \brief True if the motion is certified collision-free. */
        bool certified() const
        {
            return status == Status::CERTIFIED;
        }
    };

    /** \brief Name of a certificate status, e.g. "CONTACT". */
    const char *toString(MotionCertificate::Status status);

    /** \brief A bound on how far the robot's points move along a motion, piecewise linear in the motion's parameter
        t: knots (t_k, s_k) with t from 0 to 1 and s non-decreasing from 0 to total(). Between t and t' > t no point
        of the robot moves more than s(t') − s(t). One piece is a uniform bound B·t; a Dubins curve has one per arc
        and straight line, as a body turning on an arc sweeps more than one driving straight. */
    struct SweepProfile
    {
        /** \brief The profile B·t. */
        static SweepProfile uniform(double total);

        /** \brief Appends the knot (t, s): t and s at least the last knot's, t at most 1. */
        void append(double t, double s);

        /** \brief s(1), the sweep of the whole motion. */
        double total() const
        {
            return s[knots - 1];
        }

        /** \brief The smallest t with s(t) = \e sweep (in [0, total()]). */
        double parameterAt(double sweep) const;

        static constexpr std::size_t kMaxKnots = 4;  ///< a Dubins curve's three pieces need four knots
        std::array<double, kMaxKnots> t{};           ///< the knots' motion parameters, from 0 to 1
        std::array<double, kMaxKnots> s{};           ///< the knots' sweeps, from 0 to total()
        std::size_t knots{0};                        ///< knots in use
    };

    OMPL_CLASS_FORWARD(CertifiedMotionValidator);

    /** \brief Sound continuous collision checking by the endpoint-clearance bisection rule of Schwarzer, Saha and
        Latombe (IEEE T-RO 2005). With c(t) the contact distance along the space's own interpolation curve and s(t)
        the sweep bound (no point of the robot moves more than s(t₁) − s(t₀) from t₀ to t₁; B·t for a uniform
        bound B), a sub-motion [t₀, t₁] is free when c(t₀) + c(t₁) > s(t₁) − s(t₀); otherwise it is split in the
        middle of the part neither end certifies, where s runs over [s(t₀) + c(t₀), s(t₁) − c(t₁)]. The validity
        checker must be a MarginValidityChecker whose contactDistance() is a lower bound on the true distance to
        contact.

        An accepted motion is collision-free (its end state valid at the margin δ); interior states are only guaranteed
        free of contact, not δ away. A sample closer than δ/2 rejects the motion (CONTACT), so every motion whose
        contact distance stays above δ/2 is certified, with B = s(1) the total sweep, within 2⌈B/δ⌉ + 3 queries
        (samples stay δ/2 apart in s) and a budget of budgetFactor·⌈B/δ⌉ + 16 (δ > 0; 1024 when δ = 0,
        where a motion that passes too close is rejected as BUDGET). The contact distance includes the distance to the
        bounds, so motions within δ/2 of the edge of the bounds are rejected too. checkMotion() searches breadth-first
        (midpoints first, so contact is found early); the lastValid overload certifies from the start, so its fraction
        is a certified prefix.

        The contact distances of the last few motion ends are remembered (a planner or optimiser checks many
        motions from one state), so a repeated start or end state costs no query. The cache is guarded by a
        mutex: an instance may be shared between threads. */
    class CertifiedMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /** \brief Upper bound on how far any point of the robot moves along the motion s1 → s2. */
        using SweepBound = std::function<SweepProfile(const ompl::base::State *s1, const ompl::base::State *s2)>;

        /** \brief Throws std::invalid_argument if the validity checker is not a MarginValidityChecker, no sweep bound
           is given, or budgetFactor is 0. */
        CertifiedMotionValidator(const ompl::base::SpaceInformationPtr &si, SweepBound sweepBound,
                                 unsigned int budgetFactor = 4);

        /** \brief Certifies with \e checker's contact distances and validity instead of the space information's
            validity checker (ClearanceMotionValidator's view of a user's checker). Throws std::invalid_argument if
            \e checker is null, no sweep bound is given, or budgetFactor is 0. */
        CertifiedMotionValidator(const ompl::base::SpaceInformationPtr &si, MarginValidityCheckerPtr checker,
                                 SweepBound sweepBound, unsigned int budgetFactor = 4);

        /** \brief True if certify(s1, s2) certifies the motion. */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /** \brief As above, certifying from the start: on failure \e lastValid gets the end of the certified prefix
            (its fraction and, if the pointer is not null, its state). */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** \brief Certify the motion s1 → s2; \e fromStart certifies left to right (for a certified prefix),
            otherwise midpoints come first. */
        MotionCertificate certify(const ompl::base::State *s1, const ompl::base::State *s2,
                                  bool fromStart = false) const;

        /** \brief The query budget of a motion whose total sweep is \e sweep. */
        unsigned int budget(double sweep) const;

        /** \brief The sweep bound for a planar robot whose points lie within \e boundingRadius of its origin: on
            R² |Δp|; on SE(2) |Δp| + r·|Δθ|, both uniform; on ompl_ext::spaces::DubinsStateSpace, per piece of the
            curve, its length L on a straight line and L·(1 + r/ρ) on an arc of radius ρ.
            Throws std::invalid_argument for other spaces (Reeds-Shepp: OMPL 1.5.2's distance is not always the length
            of its own curves, so no bound is known). */
        static SweepBound planarSweepBound(const ompl::base::SpaceInformationPtr &si, double boundingRadius);

        /** \brief The sweep bound for a rigid body on ompl::base::SE3StateSpace whose points lie within
            \e boundingRadius of its origin: |Δp| + r·θ, with θ = 2·acos|q₁·q₂| the rotation angle of the space's own
            interpolation (linear in position, slerp in rotation, at constant rates). Throws std::invalid_argument
            for other spaces. */
        static SweepBound spatialSweepBound(const ompl::base::SpaceInformationPtr &si, double boundingRadius);

        /** \brief The sweep bound on ompl_ext::spaces::SphereStateSpace: the great-circle angle (clearance in radians).
         */
        static SweepBound sphereSweepBound(const ompl::base::SpaceInformationPtr &si);

        /** \brief Forgets the cached contact distances: a benchmark that times methods one after another calls it so
            that none starts with the end states the one before it checked. */
        void clearCache() const;

        ~CertifiedMotionValidator() override;

    private:
        /** The contact distance of \e state, from the cache if it holds an equal state. */
        double cachedContactDistance(const ompl::base::State *state) const;

        /** True if a state with contact distance \e contact is valid; asks checker_ only when the
            contact distance alone does not decide (it is below the margin, or the state is out of bounds). */
        bool isValidEnd(const ompl::base::State *state, double contact) const;

        struct CacheEntry
        {
            ompl::base::State *state{nullptr};
            double contactDistance{0.0};
        };

        SweepBound sweepBound_;
        MarginValidityCheckerPtr checker_;
        unsigned int budgetFactor_;
        mutable std::mutex cacheMutex_;
        mutable std::array<CacheEntry, 4> cache_;
        mutable std::size_t cacheNext_{0};
    };
}  // namespace ompl_ext::collision

#endif
