#include "ompl_ext/LocalPursuit.h"

#include "ompl_ext/Trail.h"
#include "ompl_ext/spaces/CurveBoundsMotionValidator.h"
#include "ompl_ext/spaces/PoseBounds.h"

#include "ExtrapolatedGain.h"
#include "detail/MotionChecker.h"
#include "detail/Pursuit.h"
#include "detail/PursuitConstants.h"
#include "detail/SeparationSchedule.h"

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
        using namespace detail;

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

        /** What the iterations of one run share: the path pursued and its arc lengths (Trail::arcLengths), which
            of its motions have passed checkMotion, the motion checker, and the follower's trail and its arc lengths.
         */
        struct RunState
        {
            RunState(const ob::SpaceInformationPtr &si, og::PathGeometric &path, unsigned int recheckFactor)
              : si(si), path(path), checkMotion(si, recheckFactor), leader(si), follower(si)
            {
            }
            const ob::SpaceInformationPtr &si;
            og::PathGeometric &path;
            std::vector<double> arcs;          ///< per state of path: its arc length
            std::vector<char> motionChecked;   ///< per motion of path: has it passed checkMotion?
            MotionChecker checkMotion;         ///< counts every check of the run
            og::PathGeometric leader;          ///< scratch: the path reversed
            og::PathGeometric follower;        ///< the follower's trail of the last iteration
            std::vector<double> followerArcs;  ///< its arc lengths
            std::size_t invalidMotion{0};      ///< after INVALID_TRAIL_MOTION: the path's motion that failed
        };

        /** One iteration: a follower's trip behind run.path (behind it reversed when \e reversed, the follower's
            trail then reversed back), its redundant states dropped, into run.follower and run.followerArcs;
            \e record gets its figures, accepted if no longer than the path. run.motionChecked is updated with the
            motions the trip checks. */
        PursuitOutcome runIteration(RunState &run, bool reversed, const SeparationSchedule &schedule,
                                    const ob::PlannerTerminationCondition &ptc, LocalPursuit::IterationSummary &record)
        {
            const ob::SpaceInformationPtr &si = run.si;
            const og::PathGeometric &path = run.path;
            const std::vector<double> &arcs = run.arcs;
            MotionChecker &checkMotion = run.checkMotion;
            std::vector<char> &motionChecked = run.motionChecked;
            og::PathGeometric &leader = run.leader;
            og::PathGeometric &follower = run.follower;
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
                run.invalidMotion =
                    reversed ? path.getStateCount() - 2 - pursuit.invalidTrailMotion() : pursuit.invalidTrailMotion();
            if (outcome == PursuitOutcome::REACHED_GOAL || outcome == PursuitOutcome::SPLICED)
            {
                const StepScope scope(checkMotion, &Counts::cleanup);
                dropRedundantStates(
                    si, follower, checkMotion, schedule.automatic(),
                    [&pursuit](std::size_t from, const ob::State *to) { return pursuit.knownHidden(from, to); }, ptc);
                if (reversed)
                    follower.reverse();
                run.followerArcs = Trail::arcLengths(*si, follower);
                record.length = run.followerArcs.back();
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
        RunState run(si_, path, discreteRecheckFactor);
        MotionChecker &checkMotion = run.checkMotion;
        std::vector<char> &motionChecked = run.motionChecked;
        std::vector<double> &arcs = run.arcs;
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
        og::PathGeometric &follower = run.follower;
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
            const PursuitOutcome outcome = runIteration(run, reversed, schedule, ptc, record);
            if (outcome == PursuitOutcome::INVALID_TRAIL_MOTION)
                return finish(Termination::INVALID_INPUT, invalidMotionMessage(run.invalidMotion));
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
                arcs.swap(run.followerArcs);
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
