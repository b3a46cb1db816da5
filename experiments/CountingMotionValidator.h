#ifndef OMPL_EXT_BENCHMARKS_COUNTING_MOTION_VALIDATOR_
#define OMPL_EXT_BENCHMARKS_COUNTING_MOTION_VALIDATOR_

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/MotionValidator.h>

#include <utility>

namespace ompl_ext::benchmarks
{
    /** Counts the motion checks an optimiser makes (PathSimplifier does not report them), passing each on. */
    class CountingMotionValidator : public ompl::base::MotionValidator
    {
    public:
        CountingMotionValidator(const ompl::base::SpaceInformationPtr &si, ompl::base::MotionValidatorPtr inner)
          : ompl::base::MotionValidator(si), inner_(std::move(inner))
        {
        }

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            ++count;
            return inner_->checkMotion(s1, s2);
        }

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &last) const override
        {
            ++count;
            return inner_->checkMotion(s1, s2, last);
        }

        /** The check counted. */
        const ompl::base::MotionValidatorPtr &inner() const
        {
            return inner_;
        }

        mutable unsigned long count{0};

    private:
        ompl::base::MotionValidatorPtr inner_;
    };

    /** OMPL's discrete motion check, counting its calls; a DiscreteMotionValidator still, as the user's is. */
    class CountingDiscreteMotionValidator : public ompl::base::DiscreteMotionValidator
    {
    public:
        using ompl::base::DiscreteMotionValidator::DiscreteMotionValidator;

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            ++count;
            return ompl::base::DiscreteMotionValidator::checkMotion(s1, s2);
        }

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override
        {
            ++count;
            return ompl::base::DiscreteMotionValidator::checkMotion(s1, s2, lastValid);
        }

        mutable unsigned long count{0};
    };
}  // namespace ompl_ext::benchmarks

#endif
