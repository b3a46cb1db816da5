#ifndef OMPL_EXT_DETAIL_PURSUIT_
#define OMPL_EXT_DETAIL_PURSUIT_

#include "MotionChecker.h"
#include "PursuitConstants.h"

#include "ompl_ext/Trail.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

/* One trip of a follower behind a leader (LocalPursuit's step); private to LocalPursuit.cpp, not installed. */
namespace ompl_ext::detail
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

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
    inline void spliceOntoTrail(const ob::SpaceInformationPtr &si, const og::PathGeometric &leaderPath,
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
        Pursuit(const ob::SpaceInformationPtr &si, const og::PathGeometric &leaderPath, std::vector<double> leaderArcs,
                double separation, double step, double searchResolution, bool placeCorners, MotionChecker &checkMotion,
                std::vector<char> &trailMotionChecked, og::PathGeometric &follower)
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
            const std::size_t maxSteps = magic::kStepCapPerStep * static_cast<std::size_t>(std::ceil(length_ / step_)) +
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
            return vertex != Trail::kNoVertex && si_->equalStates(q_.get(), trail_.vertex(vertex)) ? vertex :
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
            if (slack_ > 0.0 && blocked < leaderArc_ && reachable - slack_ > targetArc_ && inSight(reachable - slack_))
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
            if (const std::size_t vertex = trail_.vertexAt(targetArc_); followerAtTarget_ && vertex != Trail::kNoVertex)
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
}  // namespace ompl_ext::detail

#endif
