#include "ompl_ext/LocalPursuit.h"

#include "ompl_ext/Trail.h"
#include "ompl_ext/spaces/CurveBoundsMotionValidator.h"
#include "ompl_ext/spaces/PoseBounds.h"

#include "ExtrapolatedGain.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ompl_ext
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        /** The pursuit's tuning constants, in one place as ompl::magic keeps OMPL's. None is in Options: they set
            how finely one step is resolved (Options::searchResolution scales the three search tolerances) and when
            a stuck trip gives up, not what a run converges to or what it may spend (Options::step, separation,
            relativeTolerance, maxIterations and the termination condition do that), and no measured case has
            needed another value. */
        namespace magic
        {
            /** The search for the farthest trail point in sight stops at this fraction of a step: it sets where the
                follower heads, and a bisection to it costs about log2 of the inverse in probes. */
            constexpr double kSightSearchFraction = 1.0 / 128;
            /** The search for the corner, where the trail beyond the target comes into view, stops at this fraction
                of a step: it places the path's bends, so it sets how close to taut the path gets. */
            constexpr double kCornerSearchFraction = 1.0 / 1024;
            /** The corner search stops sooner once the length at stake, the most a bend anywhere in its bracket can
                add over the bend at the corner itself, is at most this fraction of the trail's length. A gentle bend
                is placed in a few probes; a sharp one needs the full precision above. */
            constexpr double kCornerLengthFraction = 1e-4;
            /** How far beyond the target (a fraction of a step) the corner search looks for the trail. */
            constexpr double kCornerLookAheadFraction = 0.01;
            /** A step cut short at a corner still moves at least this fraction of what it could. */
            constexpr double kMinCornerFraction = 0.25;
            /** A trip gives up (NO_PROGRESS) after kStepCapPerStep·⌈L/ε⌉ + kStepCapPerState·(trail states) +
                kStepCapBase steps: a follower moving forward needs about L/ε plus one per corner. */
            constexpr std::size_t kStepCapPerStep = 4;
            constexpr std::size_t kStepCapPerState = 4;
            constexpr std::size_t kStepCapBase = 16;
            /** The termination condition is polled every this many steps (it may be costly to evaluate). */
            constexpr std::size_t kTerminationPollSteps = 8;
            /** A vertex is on the motion between its neighbours if the detour through it is longer by at most this
                fraction. */
            constexpr double kCollinearTolerance = 1e-12;
            /** Under a refined discrete check, the automatic schedule's smallest separation in the check's steps. */
            constexpr double kDiscreteFloorSteps = 2.0;
            /** The automatic schedule keeps a separation while an iteration shortens the path by this fraction. */
            constexpr double kKeepSeparationImprovement = 1e-3;
            /** The automatic schedule also ends a run once two corner-placing trips in a row at one separation gain
                less in turn and the geometric series they start (the gains to come, if each keeps that ratio) sums
                to less than this fraction of the relative tolerance, so that the trip that would only show a small
                gain is not run (a prediction: where gains do not fall geometrically it can stop early). */
            constexpr double kPredictedGainFraction = 0.25;
            /** The input motions whose midpoint detour is measured (LocalPursuit::kMaxInterpolationExcess). */
            constexpr std::size_t kExcessProbes = 4;
            /** Under a refined discrete check, the accepted paths (besides the input) the final recheck may fall
                back on. */
            constexpr std::size_t kEarlierPathsKept = 4;
        }  // namespace magic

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

        /** True for OMPL's checks of samples along a motion: DiscreteMotionValidator and the Dubins and Reeds-Shepp
            validators, also inside this library's CurveBoundsMotionValidator. */
        bool checksSamples(const ob::MotionValidator *validator)
        {
            if (const auto *bounds = dynamic_cast<const spaces::CurveBoundsMotionValidator *>(validator))
                validator = bounds->inner().get();
            return dynamic_cast<const ob::DiscreteMotionValidator *>(validator) != nullptr ||
                   dynamic_cast<const ob::DubinsMotionValidator *>(validator) != nullptr ||
                   dynamic_cast<const ob::ReedsSheppMotionValidator *>(validator) != nullptr;
        }

        /** The final recheck (LocalPursuit::FinalRecheck). A path's level is the finest of the factors F, F/2, ...
            (above the refined check's) at which its states pass, else the refined check's own (which every path of
            the run passes). If \e path fails at F and its level is below the input's (\e original), the newest of
            \e earlier at the input's level or above, else the input, replaces it (with its arc lengths in \e arcs,
            and a note in \e message): the path returned is never less valid than the input at these resolutions. */
        void finalRecheck(og::PathGeometric &path, const og::PathGeometric &original,
                          const std::deque<og::PathGeometric> &earlier, MotionChecker &checkMotion,
                          LocalPursuit::FinalRecheck &record, std::string &message, std::vector<double> &arcs)
        {
            const auto level = [&](const og::PathGeometric &p, unsigned int from) {
                for (unsigned int factor = from; factor > checkMotion.recheckFactor; factor /= 2)
                    if (checkMotion.pathPasses(p, factor, record.states))
                        return factor;
                return checkMotion.recheckFactor;
            };
            record.passed = checkMotion.pathPasses(path, record.factor, record.states);
            if (record.passed)
                return;
            const unsigned int found = level(path, record.factor / 2), input = level(original, record.factor);
            const std::string at = " at " + std::to_string(record.factor) + " times the resolution";
            if (found >= input)
            {
                message += "; the path found fails the final recheck" + at + ", as the input does";
                OMPL_WARN("LocalPursuit: %s", message.c_str());
                return;
            }
            // Here input > the refined check's factor (every path passes that, so found >= input otherwise): a path is
            // as valid as the input if it passes at the input's level.
            const og::PathGeometric *chosen = &original;
            for (auto it = earlier.rbegin(); it != earlier.rend() && chosen == &original; ++it)
                if (checkMotion.pathPasses(*it, input, record.states))
                    chosen = &*it;
            path = *chosen;
            arcs = Trail::arcLengths(*path.getSpaceInformation(), path);
            record.fellBack = true;
            record.passed = input == record.factor;
            message += "; the path found fails the final recheck" + at + " where the input passes at " +
                       std::to_string(input) + " times, so " +
                       (chosen == &original ? std::string("the input") : std::string("an earlier path")) +
                       " that does is returned";
            OMPL_WARN("LocalPursuit: %s", message.c_str());
        }

        /** Options::discreteRecheckFactor as it applies to \e si. */
        unsigned int recheckFactor(const LocalPursuit::Options &options, const ob::SpaceInformation &si)
        {
            if (options.discreteRecheckFactor > 0)
                return options.discreteRecheckFactor;
            return checksSamples(si.getMotionValidator().get()) ? LocalPursuit::kDefaultDiscreteRecheckFactor : 1;
        }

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

        enum class PursuitOutcome
        {
            REACHED_GOAL,
            SPLICED,  ///< blocked, and the follower's trail was ended on the leader's from the last vertex it stood on
            BLOCKED,
            NO_PROGRESS,
            INTERRUPTED,
            INVALID_TRAIL_MOTION  ///< a motion of the leader's trail, checked where the trip relied on it, failed
        };

        /** Ends a blocked follower's trail on the leader's: keeps the follower's first \e followerStates states (the
            last of them at trail vertex \e vertex) and appends the leader's vertices after it. No longer than the
            leader's path: when the follower stands on the trail, its trail so far plus the leader's trail from
            there is at most the leader's, and the leader's motions from a vertex on are valid. */
        void spliceOntoTrail(const ob::SpaceInformationPtr &si, const og::PathGeometric &leaderPath,
                             std::size_t followerStates, std::size_t vertex, og::PathGeometric &follower)
        {
            std::vector<ob::State *> &states = follower.getStates();
            for (std::size_t i = followerStates; i < states.size(); ++i)
                si->freeState(states[i]);
            states.resize(followerStates);
            for (std::size_t i = vertex + 1; i < leaderPath.getStateCount(); ++i)
                states.push_back(si->cloneState(leaderPath.getState(i)));
        }

        /** One trip of a follower behind a leader that replays a path, as named steps: retarget (the leader if
            visible, else the farthest trail point in sight, else a walk along the trail), then one move toward
            the target, stopping at the corner where the trail beyond comes into view if \e placeCorners. The
            follower's trail is built in \e follower; its scratch states are owned here. \e trailMotionChecked
            says, per motion of the leader's path, whether it has passed checkMotion; a motion not yet checked is
            checked where the trip relies on it (trailMotionValid()). */
        class Pursuit
        {
        public:
            Pursuit(const ob::SpaceInformationPtr &si, const og::PathGeometric &leaderPath,
                    std::vector<double> leaderArcs, double separation, double step, double searchResolution,
                    bool placeCorners, MotionChecker &checkMotion, std::vector<char> &trailMotionChecked,
                    og::PathGeometric &follower)
              : si_(si)
              , leaderPath_(leaderPath)
              , trail_(si, leaderPath, std::move(leaderArcs))
              , length_(trail_.length())
              , step_(step)
              , searchTolerance_(step * magic::kSightSearchFraction * searchResolution)
              , cornerTolerance_(step * magic::kCornerSearchFraction * searchResolution)
              , cornerLengthTolerance_(length_ * magic::kCornerLengthFraction * searchResolution)
              , placeCorners_(placeCorners)
              , slack_(checkMotion.refinedStep())
              , checkMotion_(checkMotion)
              , trailMotionChecked_(trailMotionChecked)
              , follower_(follower)
              , q_(si)
              , leader_(si)
              , target_(si)
              , probe_(si)
              , leaderArc_(std::min(separation, length_))
            {
                follower_ = og::PathGeometric(si_);
                follower_.append(leaderPath_.getState(0));
                si_->copyState(q_.get(), leaderPath_.getState(0));
                si_->copyState(target_.get(), leaderPath_.getState(0));
            }

            /** True if checkMotion has rejected the motion from the follower's state \e from to \e to (a trail vertex
                found hidden in the search for the farthest point in sight), so that it need not be checked again. */
            bool knownHidden(std::size_t from, const ob::State *to) const
            {
                return from < hiddenVertex_.size() && hiddenVertex_[from] != Trail::kNoVertex &&
                       si_->equalStates(to, trail_.vertex(hiddenVertex_[from]));
            }

            /** The motion of the leader's path (from its vertex of this index) that failed where the trip relied on it,
                after PursuitOutcome::INVALID_TRAIL_MOTION. */
            std::size_t invalidTrailMotion() const
            {
                return invalidTrailMotion_;
            }

            /** Runs the trip. On REACHED_GOAL the follower's trail goes from the leader's first state
                to exactly its last one; on SPLICED it ends on the leader's trail. */
            PursuitOutcome run(const ob::PlannerTerminationCondition &ptc)
            {
                const std::size_t maxSteps =
                    magic::kStepCapPerStep * static_cast<std::size_t>(std::ceil(length_ / step_)) +
                    magic::kStepCapPerState * leaderPath_.getStateCount() + magic::kStepCapBase;
                for (std::size_t stepCount = 0;; ++stepCount)
                {
                    if (stepCount > maxSteps)
                        return PursuitOutcome::NO_PROGRESS;
                    if (stepCount % magic::kTerminationPollSteps == magic::kTerminationPollSteps - 1 && ptc)
                        return PursuitOutcome::INTERRUPTED;
                    const bool leaderMoved = leaderArc_ < length_;
                    leaderArc_ = std::min(leaderArc_ + step_, length_);
                    const bool retargeted = !(stepCount == 0 || leaderMoved || targetArc_ < leaderArc_) || retarget();
                    const bool moved = retargeted && invalidTrailMotion_ == Trail::kNoVertex && moveTowardTarget();
                    if (invalidTrailMotion_ != Trail::kNoVertex)
                        return PursuitOutcome::INVALID_TRAIL_MOTION;
                    if (!moved)
                        return splice();
                    if (followerAtTarget_ && targetArc_ >= length_)
                        return PursuitOutcome::REACHED_GOAL;
                }
            }

        private:
            /** True if the leader path's own motion from vertex \e k to k + 1 passes checkMotion: known, or checked
                now (charged to the input, whose motion it is until the path is replaced). False records \e k as the
                invalid trail motion, which ends the trip. */
            bool trailMotionValid(std::size_t k)
            {
                if (trailMotionChecked_[k] != 0)
                    return true;
                const StepScope scope(checkMotion_, &Counts::input);
                if (!checkMotion_(leaderPath_.getState(k), leaderPath_.getState(k + 1)))
                {
                    invalidTrailMotion_ = k;
                    return false;
                }
                trailMotionChecked_[k] = 1;
                return true;
            }

            /** Index of the follower's current state. */
            std::size_t current() const
            {
                return follower_.getStateCount() - 1;
            }

            /** The index of the trail vertex the follower stands on (it moved to a target at that vertex), or
                Trail::kNoVertex. */
            std::size_t vertexUnderFollower() const
            {
                if (!followerAtTarget_)
                    return Trail::kNoVertex;
                const std::size_t vertex = trail_.vertexAt(targetArc_);
                return vertex != Trail::kNoVertex && si_->equalStates(q_.get(), trail_.vertex(vertex)) ?
                           vertex :
                           Trail::kNoVertex;
            }

            /** Pursue the trail point at \e arc, which checkMotion has just passed from the follower's state. */
            void aimAt(double arc, bool behindCorner)
            {
                trail_.pointAt(arc, target_.get());
                targetArc_ = arc;
                targetCheckedFrom_ = current();
                targetBehindCorner_ = behindCorner;
            }

            /** The leader if visible, else the farthest trail point in sight, else (standing on the trail with
                nothing farther in sight) a walk along the trail. False if the follower can go nowhere. The follower
                looks for the leader first while it saw it at its last look (in open space, always). Once the leader
                is hidden (behind obstacles), it gallops along the trail first and looks for the leader only if no
                trail vertex it probed on the way is hidden: a leader hidden behind a hidden vertex is the rule
                there, and one in sight past it an exception this passes over for a shorter step. */
            bool retarget()
            {
                targetBehindCorner_ = false;
                trail_.pointAt(leaderArc_, leader_.get());
                const bool leaderFirst = leaderInSight_;
                if (leaderFirst)
                    leaderInSight_ = leaderVisible();
                const double reachable = leaderInSight_ ? leaderArc_ : farthestVisibleArc(!leaderFirst);
                if (leaderInSight_)
                {
                    aimAt(leaderArc_, false);
                    return true;
                }
                if (reachable > targetArc_)
                    aimAt(reachable, true);
                else if (followerAtTarget_)
                    return walkTrail();
                return true;
            }

            /** True if checkMotion passes the motion from the follower to the leader (in leader_). */
            bool leaderVisible()
            {
                const StepScope scope(checkMotion_, &Counts::leader);
                return checkMotion_(q_.get(), leader_.get());
            }

            /** True if checkMotion passes the motion from the follower to the trail point at \e arc. */
            bool inSight(double arc)
            {
                trail_.pointAt(arc, probe_.get());
                return checkMotion_(q_.get(), probe_.get());
            }

            /** The farthest trail point in [target, leader) that checkMotion passes from the follower, to within the
                search tolerance; the target's arc if none beyond it. With \e lookForLeader (the leader not checked
                yet), the leader itself if every trail vertex probed before it is in sight and it is too (then
                leaderInSight_ is set). Gallops forward from the target, then bisects: the next trail vertex, then
                every 2nd, 4th, ... one after it while in sight;
                from the last point in sight, strides doubling from the tolerance while in sight; then bisection
                between the last point in sight and the first one not. Behind a taut leader the farthest point in
                sight lies just beyond the next vertex, which this finds in three probes. */
            double farthestVisibleArc(bool lookForLeader)
            {
                const StepScope scope(checkMotion_, &Counts::sightSearch);
                double reachable = targetArc_;
                double blocked = leaderArc_;
                const std::size_t standingOn = vertexUnderFollower();
                for (std::size_t k = trail_.nextVertexIndex(reachable), stride = 1; k < trail_.vertexCount();
                     k += stride, stride *= 2)
                {
                    const double arc = trail_.vertexArc(k);
                    if (arc >= blocked)
                        break;
                    // From a trail vertex, the next one is in sight by the trail's own motion.
                    const bool alongOwnMotion = standingOn != Trail::kNoVertex && k == standingOn + 1;
                    if (alongOwnMotion ? !trailMotionValid(standingOn) : !inSight(arc))
                    {
                        blocked = arc;
                        hiddenVertex_.resize(follower_.getStateCount(), Trail::kNoVertex);
                        hiddenVertex_[current()] = k;
                        break;
                    }
                    reachable = arc;
                }
                if (lookForLeader && blocked == leaderArc_ && leaderVisible())
                {
                    leaderInSight_ = true;
                    return leaderArc_;
                }
                for (double stride = searchTolerance_; blocked - reachable > searchTolerance_; stride *= 2)
                {
                    const double arc = std::min(reachable + stride, 0.5 * (reachable + blocked));
                    if (!inSight(arc))
                    {
                        blocked = arc;
                        break;
                    }
                    reachable = arc;
                }
                while (blocked - reachable > searchTolerance_)
                {
                    const double mid = 0.5 * (reachable + blocked);
                    if (inSight(mid))
                        reachable = mid;
                    else
                        blocked = mid;
                }
                if (slack_ > 0.0 && blocked < leaderArc_ && reachable - slack_ > targetArc_ &&
                    inSight(reachable - slack_))
                    return reachable - slack_;
                return reachable;
            }

            /** Standing on the trail at the target with nothing farther in sight: walk the trail itself, a step
                or to its next vertex. Points inside a valid motion need not be valid states, nor motions from them
                valid (with a clearance margin only the motion's samples keep it), but the trail's vertices are. If
                neither passes, step back: replace the follower's last state by a motion from the one before it
                to a trail vertex (backtrack()). False if that fails too. */
            bool walkTrail()
            {
                const StepScope scope(checkMotion_, &Counts::walk);
                const double nextVertex = trail_.nextVertexArc(targetArc_);
                const double stepArc = std::min({leaderArc_, targetArc_ + step_, nextVertex});
                for (const double arc : {stepArc, nextVertex})
                {
                    trail_.pointAt(arc, probe_.get());
                    if (checkMotion_(q_.get(), probe_.get()))
                    {
                        aimAt(arc, true);
                        return true;
                    }
                    if (arc >= nextVertex)
                        break;
                }
                return backtrack(nextVertex);
            }

            /** The follower stands on the trail at the target, off its vertices, and cannot leave (the motions
                from it are not certifiable so close to an obstacle). Drops its last state and aims from the one before
                at a trail vertex: the end of the target's segment, else its start, whose motion onward is the
                leader's own. Either way the trip goes on; the iteration keeps its result only if it is no longer. */
            bool backtrack(double nextVertexArc)
            {
                const std::size_t last = current();
                if (last == 0 || spliceStates_ == follower_.getStateCount())
                    return false;  // at the start, or standing on the vertex a splice would resume from
                for (const double arc : {nextVertexArc, trail_.previousVertexArc(targetArc_)})
                {
                    trail_.pointAt(arc, probe_.get());
                    if (arc > 0.0 && checkMotion_(follower_.getState(last - 1), probe_.get()))
                    {
                        si_->freeState(follower_.getStates().back());
                        follower_.getStates().pop_back();
                        hiddenVertex_.resize(std::min(hiddenVertex_.size(), last));
                        si_->copyState(q_.get(), follower_.getState(last - 1));
                        aimAt(arc, true);
                        followerAtTarget_ = false;
                        return true;
                    }
                }
                return false;
            }

            /** True if checkMotion passes the motion from \e fraction of the way to the target to the trail point just
                beyond the target (in leader_, set by cornerFraction). */
            bool seesBeyondTarget(double fraction)
            {
                si_->getStateSpace()->interpolate(q_.get(), target_.get(), fraction, probe_.get());
                return checkMotion_(probe_.get(), leader_.get());
            }

            /** The length of the bend from the follower through \e fraction of the way to the target (\e d long) on to
                the trail point just beyond the target (in leader_, set by cornerFraction). */
            double bendLength(double fraction, double d)
            {
                si_->getStateSpace()->interpolate(q_.get(), target_.get(), fraction, probe_.get());
                return fraction * d + si_->distance(probe_.get(), leader_.get());
            }

            /** True once the corner, known to lie between the fractions \e hidden and \e visible of q→target, is
                placed finely enough: the bracket is below the step tolerance, or the length at stake is below the
                length tolerance. By the triangle inequality the bend's length grows with the fraction, so no bend in
                the bracket is more than bendLength(visible) − bendLength(hidden) longer than the one at the corner. */
            bool cornerPlaced(double hidden, double visible, double d)
            {
                return (visible - hidden) * d <= cornerTolerance_ ||
                       bendLength(visible, d) - bendLength(hidden, d) <= cornerLengthTolerance_;
            }

            /** True if the target is a trail vertex and \e arc lies on the trail's own (valid) motion from it, so
               that the point there is in sight from the target. */
            bool onTrailMotionFromTarget(double arc)
            {
                const std::size_t vertex = trail_.vertexAt(targetArc_);
                return vertex != Trail::kNoVertex && trail_.nextVertexIndex(targetArc_) == vertex + 1 &&
                       arc <= trail_.vertexArc(vertex + 1) && trailMotionValid(vertex);
            }

            /** When the target is the farthest trail point in sight, the motion toward it grazes the obstacle that
                hides the rest of the trail. Stop where the trail beyond the target comes into view (the corner),
                so the next motion bends there: a shorter step keeps the length bound (each step lowers D by its own
                length). Returns the fraction of q→target to move (\e d long): at most \e maxFraction and at least
                a quarter of it, so a follower whose view widens gradually (a rotating body) does not crawl. */
            double cornerFraction(double maxFraction, double d)
            {
                const StepScope scope(checkMotion_, &Counts::cornerSearch);
                if (!placeCorners_ || !targetBehindCorner_ || targetArc_ >= length_)
                    return maxFraction;
                const double lookAheadArc = std::min(length_, targetArc_ + magic::kCornerLookAheadFraction * step_);
                trail_.pointAt(lookAheadArc, leader_.get());
                if (!(maxFraction >= 1.0 && onTrailMotionFromTarget(lookAheadArc)) && !seesBeyondTarget(maxFraction))
                    return maxFraction;  // nothing more in sight within this step
                // Gallop back from the step's end (behind a taut leader the corner is near it), then bisect.
                double hidden = 0.0, visible = maxFraction;
                for (double stride = cornerTolerance_ / d; !cornerPlaced(hidden, visible, d); stride *= 2)
                {
                    const double fraction = std::max(visible - stride, 0.5 * (hidden + visible));
                    if (!seesBeyondTarget(fraction))
                    {
                        hidden = fraction;
                        break;
                    }
                    visible = fraction;
                }
                while (!cornerPlaced(hidden, visible, d))
                {
                    const double mid = 0.5 * (hidden + visible);
                    if (seesBeyondTarget(mid))
                        visible = mid;
                    else
                        hidden = mid;
                }
                const double slackFraction = slack_ / d;
                if (slackFraction > 0.0 && visible + slackFraction < maxFraction &&
                    seesBeyondTarget(visible + slackFraction))
                    visible += slackFraction;
                return std::max(visible, magic::kMinCornerFraction * maxFraction);
            }

            /** At most one step toward the target, along the space's interpolation: to the corner if the target is
                behind one, else a full step. A state inside a valid motion need not be valid (with a clearance margin
                only the motion's samples keep it, and a discrete check can pass a motion and fail part of it), so if
                checkMotion rejects that move the follower tries the full step, then the whole way to the target.
                Going the whole way lowers D by as much as it lengthens the trail, so the length bound holds. False
                if no move passes: the follower is blocked and the schedule tries a shorter separation. */
            bool moveTowardTarget()
            {
                const double d = si_->distance(q_.get(), target_.get());
                const double stepFraction = d <= step_ ? 1.0 : step_ / d;
                double tried = -1.0;
                for (const double fraction : {cornerFraction(stepFraction, d), stepFraction, 1.0})
                {
                    if (fraction > tried && moveAlong(fraction))
                        return true;
                    tried = fraction;
                }
                return false;
            }

            /** Moves to \e fraction of the way to the target if checkMotion passes that motion (the whole way was
                checked already if the target was checked from here). */
            bool moveAlong(double fraction)
            {
                const StepScope scope(checkMotion_, &Counts::move);
                const bool reachesTarget = fraction >= 1.0;
                if (reachesTarget)
                    si_->copyState(probe_.get(), target_.get());
                else
                    si_->getStateSpace()->interpolate(q_.get(), target_.get(), fraction, probe_.get());
                const bool checked = reachesTarget && targetCheckedFrom_ == current();
                if (!(checked ? checkMotion_.refine(q_.get(), probe_.get()) :
                                checkMotion_.forResult(q_.get(), probe_.get())))
                    return false;
                follower_.append(probe_.get());
                si_->copyState(q_.get(), probe_.get());
                followerAtTarget_ = reachesTarget;
                if (const std::size_t vertex = trail_.vertexAt(targetArc_);
                    followerAtTarget_ && vertex != Trail::kNoVertex)
                {
                    spliceStates_ = follower_.getStateCount();
                    spliceVertex_ = vertex;
                }
                return true;
            }

            /** Blocked: ends the follower's trail on the leader's from the last trail vertex it stood on, whose motions
                from there on are checked first if they were not. */
            PursuitOutcome splice()
            {
                for (std::size_t k = spliceVertex_; spliceVertex_ > 0 && k + 1 < leaderPath_.getStateCount(); ++k)
                    if (!trailMotionValid(k))
                        return PursuitOutcome::INVALID_TRAIL_MOTION;
                spliceOntoTrail(si_, leaderPath_, spliceStates_, spliceVertex_, follower_);
                hiddenVertex_.resize(std::min(hiddenVertex_.size(), spliceStates_));
                return spliceVertex_ > 0 ? PursuitOutcome::SPLICED : PursuitOutcome::BLOCKED;
            }

            const ob::SpaceInformationPtr &si_;
            const og::PathGeometric &leaderPath_;
            const Trail trail_;
            const double length_;
            const double step_;
            const double searchTolerance_;
            const double cornerTolerance_;
            const double cornerLengthTolerance_;
            const bool placeCorners_;
            /** Under a discrete check, how far a bend keeps from where the view is just blocked: one resolution step
                (0 otherwise). A motion that grazes an obstacle at the edge of sight passes the check's samples yet
                cuts in between them; one that aims a step short of that edge passes the obstacle at a distance. */
            const double slack_;
            MotionChecker &checkMotion_;
            std::vector<char> &trailMotionChecked_;
            og::PathGeometric &follower_;
            ob::ScopedState<> q_;       ///< the follower
            ob::ScopedState<> leader_;  ///< the leader (scratch in cornerFraction)
            ob::ScopedState<> target_;  ///< the trail point pursued
            ob::ScopedState<> probe_;   ///< scratch
            double leaderArc_;
            double targetArc_{0.0};
            std::size_t targetCheckedFrom_{0};  ///< index of the follower state from which checkMotion passed to the
                                                ///< target
            bool followerAtTarget_{true};
            bool leaderInSight_{true};        ///< at the follower's last look for the leader
            bool targetBehindCorner_{false};  ///< the target is the farthest trail point in sight, the leader is not
            // The last time the follower stood on a trail vertex: its trail's size then, and the vertex.
            std::size_t spliceStates_{1};
            std::size_t spliceVertex_{0};
            /** For each follower state (by index), the first trail vertex the search found hidden from it, if any. */
            std::vector<std::size_t> hiddenVertex_;
            std::size_t invalidTrailMotion_{Trail::kNoVertex};
        };

        /** Drops vertices made redundant by a valid motion between their neighbours: with \e anyDetour every vertex
            whose neighbours are joined by a valid motion (a greedy shortcut pass), otherwise only those on (within
            1e-12 of) that motion — the follower's repeated steps toward one target. By the triangle inequality
            neither lengthens the path. A motion \e knownHidden(i, state) says was rejected already (from the path's
            state i) is not checked again. */
        void dropRedundantStates(const ob::SpaceInformationPtr &si, og::PathGeometric &path, MotionChecker &checkMotion,
                                 bool anyDetour, const std::function<bool(std::size_t, const ob::State *)> &knownHidden,
                                 const ob::PlannerTerminationCondition &ptc)
        {
            std::vector<ob::State *> &states = path.getStates();
            if (states.size() < 3)
                return;
            std::vector<ob::State *> kept{states.front()};
            std::size_t keptIndex = 0;  // index in the input of kept.back()
            for (std::size_t i = 1; i + 1 < states.size(); ++i)
            {
                if (ptc)  // the states not looked at yet stay
                {
                    kept.insert(kept.end(), states.begin() + static_cast<std::ptrdiff_t>(i), states.end() - 1);
                    break;
                }
                const double viaState = si->distance(kept.back(), states[i]) + si->distance(states[i], states[i + 1]);
                const double direct = si->distance(kept.back(), states[i + 1]);
                const bool redundant =
                    anyDetour ? direct <= viaState : viaState - direct <= magic::kCollinearTolerance * viaState;
                if (redundant && !knownHidden(keptIndex, states[i + 1]) &&
                    checkMotion.forResult(kept.back(), states[i + 1]))
                    si->freeState(states[i]);
                else
                {
                    kept.push_back(states[i]);
                    keptIndex = i;
                }
            }
            kept.push_back(states.back());
            states.swap(kept);
        }

        /** The separations a run pursues at: a fixed one, or (automatic) the path's length first, halved when a
            trip stops paying, down to a floor. The run ends once an accepted trip shortens the path by less than
            the relative tolerance, or when a trip at the floor (or at the fixed separation) is blocked or
            rejected. */
        class SeparationSchedule
        {
        public:
            /** \e checkStep: the discrete check's step when it is refined (Options::discreteRecheckFactor), else 0.
                Below a few of its steps a separation cannot gain what the check can tell (a motion shorter than
                a step is checked at its ends only), so the automatic schedule's floor is at least
                kDiscreteFloorSteps of them. With \e keepSeparation (a space whose distance is not the length of its
               curves), the automatic schedule's floor is the initial length: it never halves. */
            SeparationSchedule(const LocalPursuit::Options &options, double initialLength, double checkStep,
                               bool keepSeparation)
              : options_(options)
              , automatic_(options.separation <= 0.0)
              , keepSeparation_(keepSeparation)
              , floor_(keepSeparation ? initialLength :
                                        std::min(initialLength, std::max(options.minSeparationFraction * initialLength,
                                                                         magic::kDiscreteFloorSteps * checkStep)))
              , separation_(automatic_ ? initialLength : options.separation)
            {
            }

            bool automatic() const
            {
                return automatic_;
            }

            double separation() const
            {
                return separation_;
            }

            double step() const
            {
                return options_.step > 0.0 ? std::min(options_.step, separation_) : separation_;
            }

            double searchResolution() const
            {
                return options_.searchResolution;
            }

            /** After a trip that shortened the path by the fraction \e improvement (0 if not \e accepted) and was
                \e clean (reached the goal, not blocked): true to go on, perhaps at a halved separation; false to
                stop, with the reason in \e why. A trip keeps its separation while it pays 0.1% (or the tolerance, if
                larger) above the floor, the tolerance at it. The automatic schedule also stops once the gains of two
                clean trips in a row at one separation predict that the ones to come sum to less than
                kPredictedGainFraction of the tolerance. */
            bool next(bool accepted, bool clean, double improvement, std::string &why)
            {
                const bool aboveFloor = automatic_ && separation_ > floor_;
                const double keepAbove = aboveFloor ?
                                             std::max(options_.relativeTolerance, magic::kKeepSeparationImprovement) :
                                             options_.relativeTolerance;
                const bool predictedStalled = automatic_ && clean && previousClean_ &&
                                              previousSeparation_ == separation_ &&
                                              detail::extrapolatedRemainingGain(previousImprovement_, improvement) <
                                                  magic::kPredictedGainFraction * options_.relativeTolerance;
                previousClean_ = clean;
                previousSeparation_ = separation_;
                previousImprovement_ = improvement;
                if (predictedStalled)
                {
                    why = "the gains fall geometrically and those to come sum to less than the tolerance";
                    return false;
                }
                if (clean && improvement >= keepAbove)
                    return true;
                const bool stalled = accepted && improvement < options_.relativeTolerance;
                if (aboveFloor && !stalled)
                {
                    separation_ = std::max(0.5 * separation_, floor_);
                    return true;
                }
                if (stalled)
                    why = "relative improvement below tolerance";
                else
                    why = accepted ? "the last trip was blocked (its trail was spliced) and the separation cannot "
                                     "shrink further" :
                                     "the last iteration was rejected (its follower was blocked or its trail was "
                                     "longer) and the separation cannot shrink further";
                if (!stalled && automatic_ && keepSeparation_)
                    why += " (it stays at the path's length where distance is not the length of interpolate's "
                           "curves)";
                return false;
            }

        private:
            const LocalPursuit::Options &options_;
            const bool automatic_;
            const bool keepSeparation_;
            const double floor_;
            double separation_;
            // The last trip the schedule saw: clean or not, at which separation, and its gain.
            bool previousClean_{false};
            double previousSeparation_{0.0};
            double previousImprovement_{0.0};
        };

        /** One iteration: a follower's trip behind \e path (behind it reversed when \e reversed, the follower's
            trail then reversed back), its redundant states dropped, into \e follower, and its arc lengths
            (Trail::arcLengths) into \e followerArcs; \e record gets its figures, accepted if no longer than \e path,
            whose arc lengths are \e arcs. \e motionChecked says which of \e path's motions have passed checkMotion
            (updated with those the trip checks; on INVALID_TRAIL_MOTION, \e invalidMotion is the path's motion that
            failed). \e leader is scratch for the reversed path. */
        PursuitOutcome runIteration(const ob::SpaceInformationPtr &si, const og::PathGeometric &path,
                                    const std::vector<double> &arcs, bool reversed, const SeparationSchedule &schedule,
                                    MotionChecker &checkMotion, std::vector<char> &motionChecked,
                                    std::size_t &invalidMotion, const ob::PlannerTerminationCondition &ptc,
                                    og::PathGeometric &leader, og::PathGeometric &follower,
                                    std::vector<double> &followerArcs, LocalPursuit::IterationSummary &record)
        {
            const ompl::time::point start = ompl::time::now();
            checkMotion.reversed = reversed;
            if (reversed)
            {
                leader = path;
                leader.reverse();
            }
            record.separation = schedule.separation();
            record.step = schedule.step();
            // The automatic schedule's first trip follows a raw path, whose bends the next trip places anew: it
            // moves to the farthest trail point in sight, as a shortcut does, and places no corners.
            record.placedCorners = !schedule.automatic() || record.iteration > 1;
            if (reversed)
                std::reverse(motionChecked.begin(), motionChecked.end());
            // The reversed path's arcs are summed anew: the space's distance backwards may round differently.
            Pursuit pursuit(si, reversed ? leader : path, reversed ? Trail::arcLengths(*si, leader) : arcs,
                            record.separation, record.step, schedule.searchResolution(), record.placedCorners,
                            checkMotion, motionChecked, follower);
            PursuitOutcome outcome = PursuitOutcome::INTERRUPTED;
            checkMotion.interruptOn = &ptc;
            try
            {
                outcome = pursuit.run(ptc);
            }
            catch (const Interrupted &)  // the follower's trail is left unfinished; the caller keeps the path
            {
            }
            checkMotion.interruptOn = nullptr;
            if (reversed)
                std::reverse(motionChecked.begin(), motionChecked.end());
            if (outcome == PursuitOutcome::INVALID_TRAIL_MOTION)
                invalidMotion =
                    reversed ? path.getStateCount() - 2 - pursuit.invalidTrailMotion() : pursuit.invalidTrailMotion();
            if (outcome == PursuitOutcome::REACHED_GOAL || outcome == PursuitOutcome::SPLICED)
            {
                const StepScope scope(checkMotion, &Counts::cleanup);
                dropRedundantStates(
                    si, follower, checkMotion, schedule.automatic(),
                    [&pursuit](std::size_t from, const ob::State *to) { return pursuit.knownHidden(from, to); }, ptc);
                if (reversed)
                    follower.reverse();
                followerArcs = Trail::arcLengths(*si, follower);
                record.length = followerArcs.back();
                record.states = follower.getStateCount();
                record.accepted = record.length <= arcs.back();
            }
            checkMotion.reversed = false;
            record.seconds = ompl::time::seconds(ompl::time::now() - start);
            return outcome;
        }

        /** True if every coordinate of \e state is finite (\e reals is scratch). */
        bool allFinite(const ob::StateSpacePtr &space, const ob::State *state, std::vector<double> &reals)
        {
            space->copyToReals(reals, state);
            return std::all_of(reals.begin(), reals.end(), [](double v) { return std::isfinite(v); });
        }

        /** The largest midpoint detour of \e path's first kExcessProbes motions
           (LocalPursuit::kMaxInterpolationExcess): a few suffice to tell the space, and distance can be costly (a
           terrain geodesic). */
        double interpolationExcess(const ob::SpaceInformation &si, const og::PathGeometric &path)
        {
            ob::State *middle = si.allocState();
            double excess = 0.0;
            for (std::size_t i = 0; i + 1 < path.getStateCount() && i < magic::kExcessProbes; ++i)
            {
                const ob::State *a = path.getState(i), *b = path.getState(i + 1);
                const double direct = si.distance(a, b);
                if (!(direct > 0.0))
                    continue;
                si.getStateSpace()->interpolate(a, b, 0.5, middle);
                excess = std::max(excess, (si.distance(a, middle) + si.distance(middle, b)) / direct - 1.0);
            }
            si.freeState(middle);
            return excess;
        }

        std::string invalidMotionMessage(std::size_t motion)
        {
            return "the motion from state " + std::to_string(motion) + " to state " + std::to_string(motion + 1) +
                   " is invalid";
        }

        /** Checks the motions of \e path that \e motionChecked does not mark as passed, marking them. Empty string if
            all pass, else the reason naming the first that fails. */
        std::string checkUncheckedMotions(const og::PathGeometric &path, std::vector<char> &motionChecked,
                                          MotionChecker &checkMotion, const ob::PlannerTerminationCondition &ptc,
                                          bool &interrupted)
        {
            for (std::size_t i = 0; i < motionChecked.size(); ++i)
            {
                if (motionChecked[i] != 0)
                    continue;
                if (ptc)
                {
                    interrupted = true;
                    return {};
                }
                if (!checkMotion(path.getState(i), path.getState(i + 1)))
                    return invalidMotionMessage(i);
                motionChecked[i] = 1;
            }
            return {};
        }

        /** Empty string if the states of \e path can be optimised, else the reason; \e interrupted if \e ptc fired
            first. */
        std::string checkInputStates(const ob::SpaceInformationPtr &si, const og::PathGeometric &path,
                                     const ob::PlannerTerminationCondition &ptc, bool &interrupted)
        {
            if (path.getStateCount() < 2)
                return "the path has " + std::to_string(path.getStateCount()) + " state(s); at least 2 are needed";
            const ob::StateSpacePtr &space = si->getStateSpace();
            if (path.getSpaceInformation()->getStateSpace() != space)
                return "the path's states belong to space '" + path.getSpaceInformation()->getStateSpace()->getName() +
                       "', the optimiser's space is '" + space->getName() + "'";
            std::vector<double> reals;
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
            {
                if (ptc)
                {
                    interrupted = true;
                    return {};
                }
                const ob::State *state = path.getState(i);
                if (!allFinite(space, state, reals))
                    return "state " + std::to_string(i) + " has a NaN or infinite coordinate";
                // The validity checker is the judge, as in OMPL's simplifier: a state outside the bounds that it
                // accepts is optimised, except on a space that has no geometry there.
                if (!si->isValid(state))
                    return "state " + std::to_string(i) + " is invalid (rejected by the state validity checker)";
                if (spaces::definedOnlyWithinBounds(*space) && !si->satisfiesBounds(state))
                    return "state " + std::to_string(i) + " is out of the bounds of space '" + space->getName() +
                           "', which is defined only within them";
            }
            return {};
        }
    }  // namespace

    bool LocalPursuit::Options::isValid(std::string *why) const
    {
        std::ostringstream error;
        if (!(std::isfinite(separation) && separation >= 0.0))
            error << "separation must be finite and >= 0 (0 = automatic), got " << separation;
        else if (!(std::isfinite(step) && step >= 0.0))
            error << "step must be finite and >= 0 (0 = equal to the separation), got " << step;
        else if (!(minSeparationFraction > 0.0 && minSeparationFraction <= 1.0))
            error << "minSeparationFraction must be in (0, 1], got " << minSeparationFraction;
        else if (maxIterations < 1)
            error << "maxIterations must be >= 1, got " << maxIterations;
        else if (!(relativeTolerance >= 0.0 && relativeTolerance < 1.0))
            error << "relativeTolerance must be in [0, 1), got " << relativeTolerance;
        else if (!(searchResolution > 0.0 && searchResolution <= 1.0))
            error << "searchResolution must be in (0, 1], got " << searchResolution;
        if (why != nullptr)
            *why = error.str();
        return error.str().empty();
    }

    const char *toString(LocalPursuit::Termination termination)
    {
        switch (termination)
        {
            case LocalPursuit::Termination::CONVERGED:
                return "CONVERGED";
            case LocalPursuit::Termination::MAX_ITERATIONS:
                return "MAX_ITERATIONS";
            case LocalPursuit::Termination::TERMINATION_CONDITION:
                return "TERMINATION_CONDITION";
            case LocalPursuit::Termination::CALLBACK_STOP:
                return "CALLBACK_STOP";
            case LocalPursuit::Termination::INVALID_INPUT:
                return "INVALID_INPUT";
            case LocalPursuit::Termination::VALIDATION_INTERRUPTED:
                return "VALIDATION_INTERRUPTED";
        }
        return "UNKNOWN";
    }

    std::string LocalPursuit::Summary::briefReport() const
    {
        std::ostringstream out;
        out << "LocalPursuit: " << toString(termination) << " (" << message << "). ";
        if (isSolutionUsable())
        {
            std::size_t accepted = 0;
            for (const auto &it : iterations)
                accepted += it.accepted ? 1 : 0;
            if (std::isnan(initialLength))
                out << "Length not measured (past the deadline), states ";
            else
                out << std::setprecision(7) << "Length " << initialLength << " -> " << finalLength << " ("
                    << std::setprecision(4) << (initialLength > 0 ? 100.0 * (1.0 - finalLength / initialLength) : 0.0)
                    << "% shorter), states ";
            out << initialStates << " -> " << finalStates << ", " << iterations.size() << " iterations (" << accepted
                << " accepted), " << motionChecks << " motion checks, " << std::setprecision(3) << totalSeconds
                << " s (" << inputCheckSeconds << " s validating the input).";
            if (finalRecheck.factor > 0)
                out << " Final recheck at " << finalRecheck.factor << " times the resolution: "
                    << (finalRecheck.fellBack ? "fell back" :
                        finalRecheck.passed   ? "passed" :
                                                "failed")
                    << ", " << finalRecheck.states << " states.";
            if (interpolationExcess > kMaxInterpolationExcess)
                out << " The space's distance is not the length of its curves (a midpoint detour of "
                    << std::setprecision(3) << 100.0 * interpolationExcess << "%): the separation stays at L.";
        }
        return out.str();
    }

    std::string LocalPursuit::Summary::fullReport() const
    {
        std::ostringstream out;
        out << briefReport() << "\n";
        const MotionCheckCounts &c = motionChecksByStep;
        out << "  motion checks by step: input " << c.input << ", leader " << c.leader << ", sight search "
            << c.sightSearch << ", corner search " << c.cornerSearch << ", move " << c.move << ", walk " << c.walk
            << ", cleanup " << c.cleanup << "\n";
        out << "  iter  separation        step          length  states  accepted     seconds\n";
        for (const auto &it : iterations)
            out << std::setw(6) << it.iteration << std::setw(12) << std::setprecision(5) << it.separation
                << std::setw(12) << it.step << std::setw(16) << std::setprecision(10) << it.length << std::setw(8)
                << it.states << std::setw(10) << (it.accepted ? "yes" : "no") << std::setw(12) << std::setprecision(4)
                << it.seconds << "\n";
        return out.str();
    }

    bool LocalPursuit::Summary::isSolutionUsable() const
    {
        return termination != Termination::INVALID_INPUT;
    }

    LocalPursuit::LocalPursuit(const ob::SpaceInformationPtr &si) : LocalPursuit(si, Options())
    {
    }

    LocalPursuit::LocalPursuit(const ob::SpaceInformationPtr &si, const Options &options) : si_(si)
    {
        if (!si_)
            throw std::invalid_argument("LocalPursuit: the SpaceInformation is null");
        setOptions(options);
        declareParams();
    }

    void LocalPursuit::setOptions(const Options &options)
    {
        std::string why;
        if (!options.isValid(&why))
            throw std::invalid_argument("LocalPursuit: " + why);
        options_ = options;
    }

    void LocalPursuit::declareParams()
    {
        // Setters validate: ParamSet::setParam() then reports the error and returns false.
        auto setter = [this](auto field) {
            return [this, field](auto value) {
                Options changed = options_;
                changed.*field = value;
                setOptions(changed);
            };
        };
        params_.declareParam<double>("separation", setter(&Options::separation),
                                     [this] { return options_.separation; });
        params_["separation"].setRangeSuggestion("0.:1.:10000.");
        params_.declareParam<double>("step", setter(&Options::step), [this] { return options_.step; });
        params_["step"].setRangeSuggestion("0.:1.:10000.");
        params_.declareParam<double>("min_separation_fraction", setter(&Options::minSeparationFraction),
                                     [this] { return options_.minSeparationFraction; });
        params_["min_separation_fraction"].setRangeSuggestion("0.:0.001:1.");
        params_.declareParam<unsigned int>("max_iterations", setter(&Options::maxIterations),
                                           [this] { return options_.maxIterations; });
        params_["max_iterations"].setRangeSuggestion("1:1:100000");
        params_.declareParam<double>("relative_tolerance", setter(&Options::relativeTolerance),
                                     [this] { return options_.relativeTolerance; });
        params_["relative_tolerance"].setRangeSuggestion("0.:0.000001:0.1");
        params_.declareParam<double>("search_resolution", setter(&Options::searchResolution),
                                     [this] { return options_.searchResolution; });
        params_["search_resolution"].setRangeSuggestion("0.001:0.001:1.");
        params_.declareParam<bool>("alternate_direction", setter(&Options::alternateDirection),
                                   [this] { return options_.alternateDirection; });
        params_["alternate_direction"].setRangeSuggestion("0,1");
        params_.declareParam<bool>("check_all_input_motions", setter(&Options::checkAllInputMotions),
                                   [this] { return options_.checkAllInputMotions; });
        params_["check_all_input_motions"].setRangeSuggestion("0,1");
        params_.declareParam<unsigned int>("discrete_recheck_factor", setter(&Options::discreteRecheckFactor),
                                           [this] { return options_.discreteRecheckFactor; });
        params_["discrete_recheck_factor"].setRangeSuggestion("0:1:64");
    }

    LocalPursuit::Summary LocalPursuit::optimize(og::PathGeometric &path) const
    {
        return optimize(path, ob::plannerNonTerminatingCondition());
    }

    LocalPursuit::Summary LocalPursuit::optimize(og::PathGeometric &path,
                                                 const ob::PlannerTerminationCondition &ptc) const
    {
        if (!si_->isSetup())
            si_->setup();
        unsigned int factor = recheckFactor(options_, *si_);
        Summary summary = run(path, ptc, factor);
        // A path less valid than the input under the final recheck was replaced by an earlier one: run again from
        // there with a finer refined check, which keeps the moves as valid as that path.
        while (summary.finalRecheck.fellBack && 2 * factor <= kMaxDiscreteRecheckFactor && !ptc)
        {
            factor *= 2;
            Summary again = run(path, ptc, factor);
            again.message +=
                "; run again at discreteRecheckFactor " + std::to_string(factor) + " after: " + summary.message;
            again.initialLength = summary.initialLength;
            again.initialStates = summary.initialStates;
            again.iterations.insert(again.iterations.begin(), summary.iterations.begin(), summary.iterations.end());
            again.motionChecks += summary.motionChecks;
            again.motionChecksByStep += summary.motionChecksByStep;
            again.finalRecheck.states += summary.finalRecheck.states;
            again.inputCheckSeconds += summary.inputCheckSeconds;
            again.totalSeconds += summary.totalSeconds;
            summary = std::move(again);
        }
        return summary;
    }

    LocalPursuit::Summary LocalPursuit::run(og::PathGeometric &path, const ob::PlannerTerminationCondition &ptc,
                                            unsigned int discreteRecheckFactor) const
    {
        const ompl::time::point start = ompl::time::now();
        Summary summary;
        summary.initialStates = path.getStateCount();
        MotionChecker checkMotion(si_, discreteRecheckFactor);
        std::vector<char> motionChecked;  // per motion of path: has it passed checkMotion?
        std::vector<double> arcs;         // per state of path: its arc length (Trail::arcLengths)
        // Under a refined discrete check: the input, and the last few accepted paths before the current one, for the
        // final recheck to fall back on.
        og::PathGeometric original(si_);
        std::deque<og::PathGeometric> earlier;
        bool pathIsInput = true;
        bool interrupted = false;  // the termination condition fired before the input was validated
        auto finish = [&](Termination termination, std::string message) {
            // The path returned is valid: the input's motions not checked yet (no trip was accepted) are checked now,
            // unless the termination condition has fired: then the input is returned as it came.
            if (termination != Termination::INVALID_INPUT)
                if (std::string why = checkUncheckedMotions(path, motionChecked, checkMotion, ptc, interrupted);
                    !why.empty())
                {
                    termination = Termination::INVALID_INPUT;
                    message = std::move(why);
                }
            if (interrupted && termination != Termination::INVALID_INPUT)
            {
                termination = Termination::VALIDATION_INTERRUPTED;
                message += "; the input is returned unchanged, before all its motions were checked";
            }
            const bool measured = !arcs.empty() || termination != Termination::VALIDATION_INTERRUPTED;
            if (arcs.empty() && measured)  // the run ended before the input's arc lengths were summed
            {
                arcs = Trail::arcLengths(*si_, path);
                if (termination != Termination::INVALID_INPUT)
                    summary.initialLength = arcs.back();
            }
            if (termination == Termination::TERMINATION_CONDITION && summary.finalRecheck.factor > 0)
            {
                // Past the deadline: the result passed the refined check motion by motion; the finer one is not run.
                summary.finalRecheck.factor = 0;
                message += "; the final recheck was not run";
            }
            if (termination != Termination::INVALID_INPUT && termination != Termination::VALIDATION_INTERRUPTED &&
                summary.finalRecheck.factor > 0)
                finalRecheck(path, original, earlier, checkMotion, summary.finalRecheck, message, arcs);
            summary.termination = termination;
            summary.message = std::move(message);
            if (termination == Termination::INVALID_INPUT)
                OMPL_ERROR("LocalPursuit: %s; the path is left unchanged", summary.message.c_str());
            // Past the deadline the input is not measured either (a distance can be costly: a terrain geodesic).
            if (!measured)
                summary.initialLength = std::numeric_limits<double>::quiet_NaN();
            summary.finalLength =
                termination == Termination::INVALID_INPUT || !measured ? summary.initialLength : arcs.back();
            summary.finalStates = path.getStateCount();
            summary.motionChecks = checkMotion.count;
            summary.motionChecksByStep = checkMotion.byStep;
            summary.totalSeconds = ompl::time::seconds(ompl::time::now() - start);
            return summary;
        };

        // The options were validated when set (setOptions).
        if (options_.alternateDirection && !si_->getStateSpace()->hasSymmetricDistance())
            return finish(Termination::INVALID_INPUT, "alternateDirection needs a symmetric distance; space '" +
                                                          si_->getStateSpace()->getName() + "' has none");
        std::string why = checkInputStates(si_, path, ptc, interrupted);
        if (why.empty() && !interrupted)
        {
            motionChecked.assign(path.getStateCount() - 1, 0);
            if (options_.checkAllInputMotions)
                why = checkUncheckedMotions(path, motionChecked, checkMotion, ptc, interrupted);
        }
        summary.inputCheckSeconds = ompl::time::seconds(ompl::time::now() - start);
        if (!why.empty())
            return finish(Termination::INVALID_INPUT, why);
        const std::string whileValidating = "the termination condition fired while the input was validated";
        if (interrupted)
            return finish(Termination::VALIDATION_INTERRUPTED, whileValidating);

        // The refined check keeps the result at least as valid as the input at the finer resolution; an input that
        // fails it already (a check far too coarse for the obstacles) would only block every follower.
        for (std::size_t i = 0; checkMotion.recheckFactor > 1 && i + 1 < path.getStateCount(); ++i)
        {
            if (ptc)
            {
                interrupted = true;
                return finish(Termination::VALIDATION_INTERRUPTED, whileValidating);
            }
            if (!checkMotion.refine(path.getState(i), path.getState(i + 1)))
                checkMotion.recheckFactor = 1;
        }
        if (checkMotion.recheckFactor > 1)
        {
            summary.finalRecheck.factor = kFinalRecheckMultiple * checkMotion.recheckFactor;
            original = path;
        }
        arcs = Trail::arcLengths(*si_, path, ptc);
        if (arcs.empty())
        {
            interrupted = true;
            return finish(Termination::VALIDATION_INTERRUPTED,
                          "the termination condition fired while the input's length was measured");
        }
        summary.initialLength = arcs.back();
        summary.interpolationExcess = interpolationExcess(*si_, path);
        SeparationSchedule schedule(options_, summary.initialLength, checkMotion.refinedStep(),
                                    summary.interpolationExcess > kMaxInterpolationExcess);
        og::PathGeometric leader(si_);
        og::PathGeometric follower(si_);
        std::vector<double> followerArcs;
        for (unsigned int iteration = 1; iteration <= options_.maxIterations; ++iteration)
        {
            if (path.getStateCount() == 2)
                return finish(Termination::CONVERGED, "the path is a single valid motion, no path is shorter");
            const double length = arcs.back();
            if (length <= 0.0)
                return finish(Termination::CONVERGED, "the path has zero length");
            if (ptc)
                return finish(Termination::TERMINATION_CONDITION, "the termination condition fired");

            IterationSummary record;
            record.iteration = iteration;
            const bool reversed = options_.alternateDirection && iteration % 2 == 0;
            std::size_t invalidMotion = 0;
            const PursuitOutcome outcome = runIteration(si_, path, arcs, reversed, schedule, checkMotion, motionChecked,
                                                        invalidMotion, ptc, leader, follower, followerArcs, record);
            if (outcome == PursuitOutcome::INVALID_TRAIL_MOTION)
                return finish(Termination::INVALID_INPUT, invalidMotionMessage(invalidMotion));
            if (outcome == PursuitOutcome::INTERRUPTED)
                return finish(Termination::TERMINATION_CONDITION,
                              "the termination condition fired during iteration " + std::to_string(iteration));
            summary.iterations.push_back(record);

            double improvement = 0.0;
            if (record.accepted)
            {
                improvement = (length - record.length) / length;
                if (summary.finalRecheck.factor > 0 && !pathIsInput)  // the input is kept as original
                {
                    // The path's states move there: the follower that takes them next would free them.
                    earlier.emplace_back(si_);
                    earlier.back().getStates().swap(path.getStates());
                    if (earlier.size() > magic::kEarlierPathsKept)
                        earlier.pop_front();
                }
                pathIsInput = false;
                path.getStates().swap(follower.getStates());  // the follower's states become the path (no copies)
                arcs.swap(followerArcs);
                motionChecked.assign(path.getStateCount() - 1, 1);  // the follower's motions, and those spliced on
                if (options_.iterationCallback && options_.iterationCallback(path) == CallbackReturn::STOP)
                    return finish(Termination::CALLBACK_STOP, "the iteration callback asked to stop");
            }
            const bool clean = record.accepted && outcome == PursuitOutcome::REACHED_GOAL;
            if (clean && !record.placedCorners)
                continue;  // a trip that placed no corners shows no convergence: the next one places them
            std::string why;
            if (!schedule.next(record.accepted, clean, improvement, why))
                return finish(Termination::CONVERGED, why);
        }
        return finish(Termination::MAX_ITERATIONS, "reached maxIterations = " + std::to_string(options_.maxIterations));
    }
}  // namespace ompl_ext
