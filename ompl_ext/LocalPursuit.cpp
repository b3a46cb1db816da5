#include "ompl_ext/LocalPursuit.h"

#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace ompl_ext
{
    namespace
    {
        /** A path seen as a leader's trail: states with cumulative arc length, queried by arc length. */
        class Trail
        {
        public:
            Trail(const ob::SpaceInformationPtr &si, const og::PathGeometric &path)
              : si_(si), states_(path.getStateCount()), arc_(states_.size(), 0.0)
            {
                for (std::size_t i = 0; i < states_.size(); ++i)
                    states_[i] = path.getState(i);
                for (std::size_t i = 1; i < states_.size(); ++i)
                    arc_[i] = arc_[i - 1] + si_->distance(states_[i - 1], states_[i]);
            }

            double length() const
            {
                return arc_.back();
            }

            /** Writes the point at arc length \e s into \e out; the first and last states are returned exactly. */
            void pointAt(double s, ob::State *out) const
            {
                if (s <= 0.0)
                    return si_->copyState(out, states_.front());
                if (s >= length())
                    return si_->copyState(out, states_.back());
                const auto upper = std::upper_bound(arc_.begin(), arc_.end(), s);
                const std::size_t i = static_cast<std::size_t>(upper - arc_.begin()) - 1;
                const double segment = arc_[i + 1] - arc_[i];
                if (segment <= 0.0)
                    return si_->copyState(out, states_[i]);
                si_->getStateSpace()->interpolate(states_[i], states_[i + 1], (s - arc_[i]) / segment, out);
            }

            /** Index of the trail vertex at arc length exactly \e s, or the number of vertices if none is there. */
            std::size_t vertexAt(double s) const
            {
                const auto at = std::lower_bound(arc_.begin(), arc_.end(), s);
                return at != arc_.end() && *at == s ? static_cast<std::size_t>(at - arc_.begin()) : arc_.size();
            }

            std::size_t vertexCount() const
            {
                return states_.size();
            }

            /** Arc length of the first trail vertex strictly beyond \e s (the length if none). */
            double nextVertexArc(double s) const
            {
                const auto upper = std::upper_bound(arc_.begin(), arc_.end(), s);
                return upper == arc_.end() ? length() : *upper;
            }

        private:
            const ob::SpaceInformationPtr &si_;
            std::vector<const ob::State *> states_;
            std::vector<double> arc_;
        };

        /** Counts the motion checks of one run. */
        struct MotionChecker
        {
            const ob::SpaceInformationPtr &si;
            unsigned long count{0};

            bool operator()(const ob::State *a, const ob::State *b)
            {
                ++count;
                return si->checkMotion(a, b);
            }
        };

        enum class PursuitOutcome
        {
            REACHED_GOAL,
            SPLICED,  ///< blocked, and the follower's trail was ended on the leader's from the last vertex it stood on
            BLOCKED,
            NO_PROGRESS,
            INTERRUPTED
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

        /** One trip of a follower behind a leader that replays \e leaderPath. On REACHED_GOAL \e follower holds
            the follower's trail, from the leader's first state to exactly its last one. */
        PursuitOutcome pursue(const ob::SpaceInformationPtr &si, const og::PathGeometric &leaderPath,
                              double separation, double step, const ob::PlannerTerminationCondition &ptc,
                              MotionChecker &checkMotion, og::PathGeometric &follower)
        {
            const Trail trail(si, leaderPath);
            const double length = trail.length();
            const double searchTolerance = step * 1e-3;
            const std::size_t maxSteps =
                4 * static_cast<std::size_t>(std::ceil(length / step)) + 4 * leaderPath.getStateCount() + 16;

            follower = og::PathGeometric(si);
            follower.append(leaderPath.getState(0));
            ob::State *q = si->cloneState(leaderPath.getState(0));     // follower
            ob::State *leader = si->allocState();
            ob::State *target = si->cloneState(leaderPath.getState(0));  // point of the trail pursued
            ob::State *probe = si->allocState();
            auto release = [&] {
                for (ob::State *s : {q, leader, target, probe})
                    si->freeState(s);
            };

            double leaderArc = std::min(separation, length);
            double targetArc = 0.0;
            bool targetIsCheckedFromQ = false;  // checkMotion(q, target) already passed
            bool followerAtTarget = true;
            // The last time the follower stood on a trail vertex: its trail's size then, and the vertex.
            std::size_t spliceStates = 1, spliceVertex = 0;
            const auto spliceWhenBlocked = [&] {
                release();
                spliceOntoTrail(si, leaderPath, spliceStates, spliceVertex, follower);
                return spliceVertex > 0 ? PursuitOutcome::SPLICED : PursuitOutcome::BLOCKED;
            };
            bool targetBehindCorner = false;  // target is the farthest trail point in sight, the leader is not
            for (std::size_t stepCount = 0;; ++stepCount)
            {
                if (stepCount > maxSteps)
                {
                    release();
                    return PursuitOutcome::NO_PROGRESS;
                }
                if (stepCount % 8 == 7 && ptc)
                {
                    release();
                    return PursuitOutcome::INTERRUPTED;
                }

                const bool leaderMoved = leaderArc < length;
                leaderArc = std::min(leaderArc + step, length);

                // Retarget: the leader if visible, else the farthest reachable point of its trail.
                if (stepCount == 0 || leaderMoved || targetArc < leaderArc)
                {
                    trail.pointAt(leaderArc, leader);
                    targetBehindCorner = false;
                    if (checkMotion(q, leader))
                    {
                        si->copyState(target, leader);
                        targetArc = leaderArc;
                        targetIsCheckedFromQ = true;
                    }
                    else
                    {
                        double reachable = targetArc;
                        double blocked = leaderArc;
                        while (blocked - reachable > searchTolerance)
                        {
                            const double mid = 0.5 * (reachable + blocked);
                            trail.pointAt(mid, probe);
                            if (checkMotion(q, probe))
                                reachable = mid;
                            else
                                blocked = mid;
                        }
                        if (reachable <= targetArc && followerAtTarget)
                        {
                            // Standing on the trail with nothing farther in sight: walk the trail itself.
                            reachable = std::min({leaderArc, targetArc + step, trail.nextVertexArc(targetArc)});
                            trail.pointAt(reachable, probe);
                            if (!checkMotion(q, probe))
                            {
                                // Points inside a valid motion need not be valid states (with a clearance margin
                                // only the motion's samples keep it), but the trail's vertices are: head for
                                // the next one.
                                reachable = trail.nextVertexArc(targetArc);
                                trail.pointAt(reachable, probe);
                                if (!checkMotion(q, probe))
                                    return spliceWhenBlocked();
                            }
                        }
                        if (reachable > targetArc)
                        {
                            trail.pointAt(reachable, target);
                            targetArc = reachable;
                            targetIsCheckedFromQ = true;
                            targetBehindCorner = true;
                        }
                    }
                }

                // Move at most one step toward the target.
                const double d = si->distance(q, target);
                // When the target is the farthest trail point in sight, the motion toward it grazes the obstacle
                // that hides the rest of the trail. Stop where the trail beyond the target comes into view (the
                // corner), so the next motion bends there: a shorter step keeps the length bound (each step
                // lowers D by its own length). Returns the fraction of q→target to move: at most maxFraction and
                // at least a quarter of it, so a follower whose view widens gradually (a rotating body) does not
                // crawl.
                const auto cornerFraction = [&](double maxFraction) {
                    if (!targetBehindCorner || targetArc >= length)
                        return maxFraction;
                    trail.pointAt(std::min(length, targetArc + 0.01 * step), leader);
                    si->getStateSpace()->interpolate(q, target, maxFraction, probe);
                    if (!checkMotion(probe, leader))
                        return maxFraction;  // nothing more in sight within this step
                    double hidden = 0.0, visible = maxFraction;
                    while ((visible - hidden) * d > searchTolerance)
                    {
                        const double mid = 0.5 * (hidden + visible);
                        si->getStateSpace()->interpolate(q, target, mid, probe);
                        if (checkMotion(probe, leader))
                            visible = mid;
                        else
                            hidden = mid;
                    }
                    return std::max(visible, 0.25 * maxFraction);
                };
                ob::State *next = si->allocState();
                follower.getStates().push_back(next);
                bool valid = true;
                const double fraction = d <= step ? cornerFraction(1.0) : 1.0;
                if (d <= step && fraction >= 1.0)
                {
                    si->copyState(next, target);
                    valid = targetIsCheckedFromQ || checkMotion(q, next);
                    followerAtTarget = true;
                }
                else if (d <= step)
                {
                    si->getStateSpace()->interpolate(q, target, fraction, next);
                    valid = checkMotion(q, next);
                    followerAtTarget = false;
                }
                else
                {
                    si->getStateSpace()->interpolate(q, target, cornerFraction(step / d), next);
                    valid = checkMotion(q, next);
                    followerAtTarget = false;
                    if (!valid && (targetIsCheckedFromQ || checkMotion(q, target)))
                    {
                        // A discrete motion check can pass q→target and fail part of it (a grazed corner), and
                        // with a clearance margin the states inside a valid motion need not keep the margin.
                        // Going the whole way along the geodesic lowers D by as much as it lengthens the
                        // follower's trail, so the length bound still holds.
                        si->copyState(next, target);
                        valid = true;
                        followerAtTarget = true;
                    }
                }
                if (!valid)
                {
                    si->freeState(follower.getStates().back());
                    follower.getStates().pop_back();
                    return spliceWhenBlocked();
                }
                si->copyState(q, next);
                if (const std::size_t vertex = trail.vertexAt(targetArc); followerAtTarget && vertex < trail.vertexCount())
                {
                    spliceStates = follower.getStateCount();
                    spliceVertex = vertex;
                }
                targetIsCheckedFromQ = false;
                if (followerAtTarget && targetArc >= length)
                {
                    release();
                    return PursuitOutcome::REACHED_GOAL;
                }
            }
        }

        /** Drops vertices made redundant by a valid motion between their neighbours: with \e anyDetour only
            those on (within 1e-12 of) that motion — the follower's repeated steps toward one target — otherwise
            every vertex whose neighbours are joined by a valid motion (a greedy shortcut pass). By the triangle
            inequality neither lengthens the path. */
        void dropRedundantStates(const ob::SpaceInformationPtr &si, og::PathGeometric &path,
                                 MotionChecker &checkMotion, bool anyDetour)
        {
            std::vector<ob::State *> &states = path.getStates();
            if (states.size() < 3)
                return;
            std::vector<ob::State *> kept{states.front()};
            for (std::size_t i = 1; i + 1 < states.size(); ++i)
            {
                const double viaState = si->distance(kept.back(), states[i]) + si->distance(states[i], states[i + 1]);
                const double direct = si->distance(kept.back(), states[i + 1]);
                const bool redundant = anyDetour ? direct <= viaState : viaState - direct <= 1e-12 * viaState;
                if (redundant && checkMotion(kept.back(), states[i + 1]))
                    si->freeState(states[i]);
                else
                    kept.push_back(states[i]);
            }
            kept.push_back(states.back());
            states.swap(kept);
        }

        bool allFinite(const ob::StateSpacePtr &space, const ob::State *state)
        {
            std::vector<double> reals;
            space->copyToReals(reals, state);
            return std::all_of(reals.begin(), reals.end(), [](double v) { return std::isfinite(v); });
        }

        /** Empty string if \e path can be optimised, else the reason. */
        std::string checkInput(const ob::SpaceInformationPtr &si, const og::PathGeometric &path,
                               MotionChecker &checkMotion)
        {
            std::ostringstream why;
            if (path.getStateCount() < 2)
            {
                why << "the path has " << path.getStateCount() << " state(s); at least 2 are needed";
                return why.str();
            }
            const ob::StateSpacePtr &space = si->getStateSpace();
            if (path.getSpaceInformation()->getStateSpace() != space)
            {
                why << "the path's states belong to space '" << path.getSpaceInformation()->getStateSpace()->getName()
                    << "', the optimiser's space is '" << space->getName() << "'";
                return why.str();
            }
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
            {
                const ob::State *state = path.getState(i);
                if (!allFinite(space, state))
                    why << "state " << i << " has a NaN or infinite coordinate";
                else if (!si->satisfiesBounds(state))
                    why << "state " << i << " is out of the space's bounds";
                else if (!si->isValid(state))
                    why << "state " << i << " is invalid (rejected by the state validity checker)";
                if (!why.str().empty())
                    return why.str();
            }
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
                if (!checkMotion(path.getState(i), path.getState(i + 1)))
                {
                    why << "the motion from state " << i << " to state " << i + 1 << " is invalid";
                    return why.str();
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
            case LocalPursuit::Termination::INVALID_INPUT:
                return "INVALID_INPUT";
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
            out << std::setprecision(7) << "Length " << initialLength << " -> " << finalLength << " ("
                << std::setprecision(4) << (initialLength > 0 ? 100.0 * (1.0 - finalLength / initialLength) : 0.0)
                << "% shorter), states " << initialStates << " -> " << finalStates << ", " << iterations.size()
                << " iterations (" << accepted << " accepted), " << motionChecks << " motion checks, "
                << std::setprecision(3) << totalSeconds << " s (" << inputCheckSeconds << " s validating the input).";
        }
        return out.str();
    }

    std::string LocalPursuit::Summary::fullReport() const
    {
        std::ostringstream out;
        out << briefReport() << "\n";
        out << "  iter  separation        step          length  states  accepted     seconds\n";
        for (const auto &it : iterations)
            out << std::setw(6) << it.iteration << std::setw(12) << std::setprecision(5) << it.separation
                << std::setw(12) << it.step << std::setw(16) << std::setprecision(10) << it.length << std::setw(8)
                << it.states << std::setw(10) << (it.accepted ? "yes" : "no") << std::setw(12)
                << std::setprecision(4) << it.seconds << "\n";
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
        params_.declareParam<bool>("alternate_direction", setter(&Options::alternateDirection),
                                   [this] { return options_.alternateDirection; });
        params_["alternate_direction"].setRangeSuggestion("0,1");
    }

    LocalPursuit::Summary LocalPursuit::optimize(og::PathGeometric &path) const
    {
        return optimize(path, ob::plannerNonTerminatingCondition());
    }

    LocalPursuit::Summary LocalPursuit::optimize(og::PathGeometric &path,
                                                 const ob::PlannerTerminationCondition &ptc) const
    {
        const ompl::time::point start = ompl::time::now();
        Summary summary;
        summary.initialStates = path.getStateCount();
        if (!si_->isSetup())
            si_->setup();
        MotionChecker checkMotion{si_};
        auto finish = [&](Termination termination, std::string message) {
            summary.termination = termination;
            summary.message = std::move(message);
            if (termination == Termination::INVALID_INPUT)
                OMPL_ERROR("LocalPursuit: %s; the path is left unchanged", summary.message.c_str());
            summary.finalLength = termination == Termination::INVALID_INPUT ? summary.initialLength : path.length();
            summary.finalStates = path.getStateCount();
            summary.motionChecks = checkMotion.count;
            summary.totalSeconds = ompl::time::seconds(ompl::time::now() - start);
            return summary;
        };

        std::string why;
        if (!options_.isValid(&why))
            return finish(Termination::INVALID_INPUT, why);
        if (options_.alternateDirection && !si_->getStateSpace()->hasSymmetricDistance())
            return finish(Termination::INVALID_INPUT, "alternateDirection needs a symmetric distance; space '" +
                                                          si_->getStateSpace()->getName() + "' has none");
        why = checkInput(si_, path, checkMotion);
        summary.inputCheckSeconds = ompl::time::seconds(ompl::time::now() - start);
        if (!why.empty())
            return finish(Termination::INVALID_INPUT, why);

        summary.initialLength = path.length();
        const bool automatic = options_.separation <= 0.0;
        const double minSeparation = options_.minSeparationFraction * summary.initialLength;
        double separation = automatic ? summary.initialLength : options_.separation;
        auto stepFor = [&](double sep) { return options_.step > 0.0 ? std::min(options_.step, sep) : sep; };
        double length = summary.initialLength;

        og::PathGeometric leader(si_);
        og::PathGeometric follower(si_);
        for (unsigned int iteration = 1; iteration <= options_.maxIterations; ++iteration)
        {
            if (path.getStateCount() == 2)
                return finish(Termination::CONVERGED, "the path is a single valid motion, no path is shorter");
            if (length <= 0.0)
                return finish(Termination::CONVERGED, "the path has zero length");
            if (ptc)
                return finish(Termination::TERMINATION_CONDITION, "the termination condition fired");

            const ompl::time::point iterationStart = ompl::time::now();
            const bool reversed = options_.alternateDirection && iteration % 2 == 0;
            if (reversed)
            {
                leader = path;
                leader.reverse();
            }
            IterationSummary record;
            record.iteration = iteration;
            record.separation = separation;
            record.step = stepFor(separation);
            const PursuitOutcome outcome = pursue(si_, reversed ? leader : path, separation, record.step, ptc,
                                                   checkMotion, follower);
            if (outcome == PursuitOutcome::INTERRUPTED)
                return finish(Termination::TERMINATION_CONDITION,
                              "the termination condition fired during iteration " + std::to_string(iteration));
            if (outcome == PursuitOutcome::REACHED_GOAL || outcome == PursuitOutcome::SPLICED)
            {
                dropRedundantStates(si_, follower, checkMotion, automatic);
                if (reversed)
                    follower.reverse();
                record.length = follower.length();
                record.states = follower.getStateCount();
                record.accepted = record.length <= length;
            }
            record.seconds = ompl::time::seconds(ompl::time::now() - iterationStart);
            summary.iterations.push_back(record);

            double improvement = 0.0;
            if (record.accepted)
            {
                improvement = (length - record.length) / length;
                path = follower;
                length = record.length;
                if (options_.iterationCallback)
                    options_.iterationCallback(path);
            }
            // The automatic schedule keeps a separation while it pays (0.1% per iteration), halves it while
            // iterations still improve, and stops once one improves by less than the tolerance or Δ reaches its
            // floor; a fixed separation runs to tolerance. A spliced trail was blocked on the way: it is kept if
            // shorter, but like a rejected one it asks for a smaller separation.
            const bool clean = record.accepted && outcome == PursuitOutcome::REACHED_GOAL;
            const double keepSeparationAbove =
                automatic && separation > minSeparation ? std::max(options_.relativeTolerance, 1e-3)
                                                        : options_.relativeTolerance;
            if (clean && improvement >= keepSeparationAbove)
                continue;
            if (automatic && separation > minSeparation && !(clean && improvement < options_.relativeTolerance))
            {
                separation = std::max(0.5 * separation, minSeparation);
                continue;
            }
            return finish(Termination::CONVERGED,
                          record.accepted ? "relative improvement below tolerance"
                                          : "the last iteration was rejected (its follower was blocked or its trail "
                                            "was longer) and the separation cannot shrink further");
        }
        return finish(Termination::MAX_ITERATIONS, "reached maxIterations = " + std::to_string(options_.maxIterations));
    }
}  // namespace ompl_ext
