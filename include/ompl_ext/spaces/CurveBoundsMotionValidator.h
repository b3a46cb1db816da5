#ifndef OMPL_EXT_SPACES_CURVE_BOUNDS_MOTION_VALIDATOR_
#define OMPL_EXT_SPACES_CURVE_BOUNDS_MOTION_VALIDATOR_

#include <ompl/base/MotionValidator.h>
#include <ompl/util/ClassForward.h>

#include <functional>

namespace ompl_ext::spaces
{
    OMPL_CLASS_FORWARD(CurveBoundsMotionValidator);

    /** \brief A motion check for the Dubins and Reeds-Shepp spaces of this library: \e inner's check (discrete or
        certified) and, in closed form, that the curve keeps its position in the space's bounds between the states
        \e inner looks at. A car's curve is made of arcs, and an arc between two poses in the bounds can leave them:
        OMPL's DubinsMotionValidator and ReedsSheppMotionValidator test samples only. */
    class CurveBoundsMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /** \brief Throws std::invalid_argument if \e si's space is not ompl_ext::spaces::DubinsStateSpace or
            ompl_ext::spaces::ReedsSheppStateSpace, or \e inner is null. */
        CurveBoundsMotionValidator(const ompl::base::SpaceInformationPtr &si, ompl::base::MotionValidatorPtr inner);

        /** \brief True if \e inner accepts the motion and its curve stays in the bounds. */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /** \brief On a motion \e inner accepts whose curve leaves the bounds, \e lastValid is the last point before
            that where the curve's position is extreme (the curve stays in the bounds up to it). */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** \brief The wrapped check. */
        const ompl::base::MotionValidatorPtr &inner() const
        {
            return inner_;
        }

    private:
        ompl::base::MotionValidatorPtr inner_;
        std::function<bool(const ompl::base::State *, const ompl::base::State *, double *)> curveSatisfiesBounds_;
    };
}  // namespace ompl_ext::spaces

#endif
