#ifndef OMPL_EXT_DETAIL_MOTION_CHECKER_
#define OMPL_EXT_DETAIL_MOTION_CHECKER_

#include "ompl_ext/LocalPursuit.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstddef>

/* How LocalPursuit checks and counts motions; private to LocalPursuit.cpp, not installed. */
namespace ompl_ext::detail
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    using Counts = LocalPursuit::MotionCheckCounts;

    /** Thrown by a MotionChecker before a check once the termination condition it watches has fired: a trip
        stops at its next motion check, not at its next step. */
    struct Interrupted
    {
    };

    /** Counts the motion checks of one run. While \e reversed (pursuing the reversed path), it checks each
        motion in the direction the returned path takes it: a symmetric distance does not make the curve
        from b to a the curve from a to b reversed (Reeds-Shepp words tie). */
    struct MotionChecker
    {
        MotionChecker(const ob::SpaceInformationPtr &si, unsigned int recheckFactor)
          : si(si), recheckFactor(recheckFactor), sample(si->allocState())
        {
        }
        ~MotionChecker()
        {
            si->freeState(sample);
        }
        MotionChecker(const MotionChecker &) = delete;
        MotionChecker &operator=(const MotionChecker &) = delete;

        const ob::SpaceInformationPtr &si;
        unsigned int recheckFactor;  ///< Options::discreteRecheckFactor, resolved (1: off)
        ob::State *sample;
        unsigned long count{0};
        bool reversed{false};
        Counts byStep;
        unsigned long Counts::*step{&Counts::input};  ///< the field the next check is charged to

        bool operator()(const ob::State *a, const ob::State *b)
        {
            throwIfInterrupted();
            ++count;
            ++(byStep.*step);
            return reversed ? si->checkMotion(b, a) : si->checkMotion(a, b);
        }

        /** A motion that becomes part of the result: checkMotion, then refine(). */
        bool forResult(const ob::State *a, const ob::State *b)
        {
            return (*this)(a, b) && refine(a, b);
        }

        /** The discrete check's step (the space's longest valid segment) while the refinement is on, else 0:
            how far a bend keeps from the edge of sight, and the unit of the schedule's floor. */
        double refinedStep() const
        {
            return recheckFactor > 1 ? si->getStateSpace()->getLongestValidSegmentLength() : 0.0;
        }

        /** The states of the motion at recheckFactor times the space's resolution (true if off). */
        bool refine(const ob::State *a, const ob::State *b)
        {
            if (recheckFactor <= 1)
                return true;
            unsigned long states = 0;
            return samplesPass(reversed ? b : a, reversed ? a : b, recheckFactor, states);
        }

        /** True if the states of every motion of \e path at \e factor times the space's resolution are valid;
            \e states counts those checked. */
        bool pathPasses(const og::PathGeometric &path, unsigned int factor, unsigned long &states)
        {
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
                if (!samplesPass(path.getState(i), path.getState(i + 1), factor, states))
                    return false;
            return true;
        }

        /** While set, every check first evaluates it and throws Interrupted once it has fired. */
        const ob::PlannerTerminationCondition *interruptOn{nullptr};

    private:
        void throwIfInterrupted() const
        {
            if (interruptOn != nullptr && (*interruptOn)())
                throw Interrupted{};
        }

        bool samplesPass(const ob::State *from, const ob::State *to, unsigned int factor, unsigned long &states)
        {
            throwIfInterrupted();
            const unsigned int samples = factor * si->getStateSpace()->validSegmentCount(from, to);
            // On Reeds-Shepp the curve is solved once for all its samples (OMPL solves it anew per interpolate).
            bool firstTime = true;
            ob::ReedsSheppStateSpace::ReedsSheppPath curve;
            for (unsigned int k = 1; k < samples; ++k)
            {
                const double t = static_cast<double>(k) / samples;
                if (reedsShepp != nullptr)
                    reedsShepp->interpolate(from, to, t, firstTime, curve, sample);
                else
                    si->getStateSpace()->interpolate(from, to, t, sample);
                ++states;
                if (!si->isValid(sample))
                    return false;
            }
            return true;
        }

        const ob::ReedsSheppStateSpace *reedsShepp{
            dynamic_cast<const ob::ReedsSheppStateSpace *>(si->getStateSpace().get())};
    };

    /** Charges the motion checks made while it lives to one step of the pursuit (restores the previous one). */
    class StepScope
    {
    public:
        StepScope(MotionChecker &checker, unsigned long Counts::*step) : checker_(checker), previous_(checker.step)
        {
            checker_.step = step;
        }
        ~StepScope()
        {
            checker_.step = previous_;
        }
        StepScope(const StepScope &) = delete;
        StepScope &operator=(const StepScope &) = delete;

    private:
        MotionChecker &checker_;
        unsigned long Counts::*previous_;
    };
}  // namespace ompl_ext::detail

#endif
