#ifndef OMPL_EXT_SPACES_DUBINS_STATE_SPACE_
#define OMPL_EXT_SPACES_DUBINS_STATE_SPACE_

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/util/ClassForward.h>

#include <array>

namespace ompl_ext::spaces
{
    OMPL_CLASS_FORWARD(DubinsStateSpace);

    /** \brief OMPL's Dubins car space with a Dubins solver that never aborts.

        Debian's OMPL 1.5.2 is built with assertions, and `ompl::base::DubinsStateSpace` checks each candidate word
        with `assert(residual < 1e-6)`; on near-degenerate inputs (rounding in atan2/acos) that assertion fails
        and aborts the process. This class computes the same six words (LSL, RSR, RSL, LSR, RLR, LRL) with the
        same formulas, so it returns the same lengths wherever OMPL's code does not abort, but it verifies each
        word's end pose and discards a word whose end misses the goal by more than 1e-6 (in turning radii)
        instead of aborting. distance(), both interpolate() overloads and dubins() use this solver, so OMPL's
        `ompl::base::DubinsMotionValidator` (which calls the virtual interpolate) is safe with this space too. */
    class DubinsStateSpace : public ompl::base::DubinsStateSpace
    {
    public:
        /** \brief Turning radius \e turningRadius (> 0); \e isSymmetric as in OMPL (min of both directions). */
        explicit DubinsStateSpace(double turningRadius = 1.0, bool isSymmetric = false);

        /** \brief The length of curve(state1, state2), the shortest Dubins curve: ρ times its length in turning radii.
         */
        double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;

        /** \brief The pose at fraction \e t of the length of curve(from, to). */
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override;

        /** \brief As the overload above; the curve is solved once when \e firstTime is true and kept in \e path. */
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t, bool &firstTime,
                         DubinsPath &path, ompl::base::State *state) const override;

        /** \brief Segments for discrete motion checks: the curve's own length over the longest valid segment
            length (OMPL 1.5.2 counts the SE(2) displacement instead, so a 2π loop between two nearby poses gets one
            segment; OMPL issue #811). */
        unsigned int validSegmentCount(const ompl::base::State *state1, const ompl::base::State *state2) const override;

        /** \brief True if the position stays in the bounds along the whole curve from \e from to \e to, not only
            at samples: checked where it is extreme (on each arc, where the heading is a multiple of π/2) and at
            the joints of its pieces. \e lastInside, if not null, receives the fraction up to which the curve
            is known to stay in the bounds: 1 if it does, else the last of those points before it leaves them. */
        bool curveSatisfiesBounds(const ompl::base::State *from, const ompl::base::State *to,
                                  double *lastInside = nullptr) const;

        /** \brief Shortest Dubins path from \e state1 to \e state2 (lengths in turning radii). Hides the
            non-virtual base version, which can abort. */
        DubinsPath dubins(const ompl::base::State *state1, const ompl::base::State *state2) const;

        /** \brief One piece of a Dubins curve: its length, in the units of distance(), and whether it is an arc. */
        struct CurvePiece
        {
            double length{0.0};  ///< in the units of distance()
            bool turns{false};   ///< true for an arc, false for a straight line
        };

        /** \brief The three pieces of the curve interpolate() follows from \e from to \e to, in the order it follows
            them (a piece may have length 0). */
        std::array<CurvePiece, 3> curvePieces(const ompl::base::State *from, const ompl::base::State *to) const;

        /** \brief Forgets the curves this thread has cached (for every instance): a benchmark that times methods one
            after another on one space calls it so that none reuses the curves the one before it solved. */
        static void clearCurveCache();

        /** \brief The turning radius. */
        double getTurningRadius() const
        {
            return rho_;
        }

    protected:
        using ompl::base::DubinsStateSpace::interpolate;

        /** \brief The curve interpolation follows from \e from to \e to: dubins(from, to), or with \e isSymmetric
            the reversed dubins(to, from) if that is shorter. */
        DubinsPath curve(const ompl::base::State *from, const ompl::base::State *to) const;
    };

    OMPL_CLASS_FORWARD(ReedsSheppStateSpace);

    /** \brief OMPL's Reeds-Shepp space whose discrete motion checks sample the curve along its length (see
        DubinsStateSpace::validSegmentCount). */
    class ReedsSheppStateSpace : public ompl::base::ReedsSheppStateSpace
    {
    public:
        using ompl::base::ReedsSheppStateSpace::ReedsSheppStateSpace;

        /** \brief The curve's own length over the longest valid segment length. */
        unsigned int validSegmentCount(const ompl::base::State *state1, const ompl::base::State *state2) const override;

        /** \brief As DubinsStateSpace::curveSatisfiesBounds. */
        bool curveSatisfiesBounds(const ompl::base::State *from, const ompl::base::State *to,
                                  double *lastInside = nullptr) const;
    };

    /** \brief Segments of a discrete check of a curve of length \e length on \e space: ⌈factor · length /
        longest valid segment⌉, at least 1. */
    unsigned int curveSegmentCount(const ompl::base::StateSpace &space, double length);

    /** \brief The robust solver on normalised input: distance \e d (in turning radii) between the positions and
        the start/goal headings \e alpha, \e beta relative to the line joining them. Words whose end pose misses
        the goal (where OMPL 1.5.2 would abort) are skipped. */
    ompl::base::DubinsStateSpace::DubinsPath dubinsShortestPath(double d, double alpha, double beta);
}  // namespace ompl_ext::spaces

#endif
