#ifndef OMPL_EXT_SPACES_CURVE_BOUNDS_MOTION_VALIDATOR_
#define OMPL_EXT_SPACES_CURVE_BOUNDS_MOTION_VALIDATOR_

#include <ompl/base/MotionValidator.h>
#include <ompl/util/ClassForward.h>

#include <functional>

namespace ompl_ext
{
    namespace ob = ompl::base;

    OMPL_CLASS_FORWARD(CurveBoundsMotionValidator);

    /** \brief A motion check for the Dubins and Reeds-Shepp spaces of this library: \e inner's check (discrete or
        certified) and, in closed form, that the curve keeps its position in the space's bounds between the states
        \e inner looks at. A car's curve is made of arcs, and an arc between two poses in the bounds can leave them:
        OMPL's DubinsMotionValidator and ReedsSheppMotionValidator test samples only. */
    class CurveBoundsMotionValidator : public ob::MotionValidator
    {
    public:
        /** \brief Throws std::invalid_argument if \e si's space is not ompl_ext::DubinsStateSpace or
            ompl_ext::ReedsSheppStateSpace, or \e inner is null. */
        CurveBoundsMotionValidator(const ob::SpaceInformationPtr &si, ob::MotionValidatorPtr inner);

        bool checkMotion(const ob::State *s1, const ob::State *s2) const override;

        /** \brief On a motion \e inner accepts whose curve leaves the bounds, \e lastValid is the last point before
            that where the curve's position is extreme (the curve stays in the bounds up to it). */
        bool checkMotion(const ob::State *s1, const ob::State *s2,
                         std::pair<ob::State *, double> &lastValid) const override;

        /** \brief The wrapped check. */
        const ob::MotionValidatorPtr &inner() const
        {
            return inner_;
        }

    private:
        ob::MotionValidatorPtr inner_;
        std::function<bool(const ob::State *, const ob::State *, double *)> curveSatisfiesBounds_;
    };
}  // namespace ompl_ext

#endif
