#ifndef OMPL_EXT_LOCAL_PURSUIT_
#define OMPL_EXT_LOCAL_PURSUIT_

#include <ompl/base/GenericParam.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/ClassForward.h>

#include <functional>
#include <string>
#include <vector>

namespace ompl_ext
{
    OMPL_CLASS_FORWARD(LocalPursuit);

    /** \brief What an iteration callback asks for, as ceres::CallbackReturnType. */
    enum class CallbackReturn
    {
        CONTINUE,  ///< go on
        STOP       ///< stop after this iteration (Termination::CALLBACK_STOP); the path passed is the result
    };

    /** \brief Path optimiser by discrete local pursuit (Hristu-Varsakelis, "Robot formations: learning
        minimum-length paths on uneven terrain"; Bruckstein, "Why the ant trails look so straight and nice").

        One iteration replays the current path as the trail of a leader moving at unit speed. A follower departs
        when the leader is \e separation (Δ) along the trail, and at every \e step (ε) the leader advances ε and
        the follower moves ε along the space's own interpolation curve toward the leader's new position. If
        that motion is invalid, the follower pursues the farthest point of the leader's trail that it can reach
        by a valid motion (once the leader is hidden, the follower looks along the trail first and checks the
        leader only if the trail vertices it probed are in sight). The follower's trail is the next path. By the
        triangle inequality the new path is never longer (Theorem 1 of the paper); this holds for quasi-metrics
        too, so Dubins and Reeds-Shepp spaces work through the same code. Only SpaceInformation is used: distance,
        interpolate, checkMotion, state allocation.

        Guarantees: the result starts and ends at the input's states, every segment passes checkMotion, and
        it is never longer than the input. An iteration that would lengthen the path is rejected. Invalid input
        leaves the path unchanged and is reported in the Summary (and by OMPL_ERROR). */
    class LocalPursuit
    {
    public:
        /** \brief Options::discreteRecheckFactor's automatic value under a DiscreteMotionValidator. */
        static constexpr unsigned int kDefaultDiscreteRecheckFactor = 4;

        /** \brief Under a refined discrete check, the returned path's motions are checked once more at this many
            times the refined resolution (16 times the space's by default). */
        static constexpr unsigned int kFinalRecheckMultiple = 4;

        /** \brief A run whose path found is less valid than its input under the final recheck runs again with the
            refined check twice as fine, up to this factor. */
        static constexpr unsigned int kMaxDiscreteRecheckFactor = 16;

        /** \brief Where one of the input's first four motions detours through its midpoint by more than this fraction
            (distance(a, m) + distance(m, b) > (1 + k)·distance(a, b), m = interpolate(a, b, ½)), the space's distance
            is not the length of its interpolation curves (a workspace metric over joint interpolation, say). There a
            trip at a smaller separation places more states and so lengthens the path: the automatic schedule keeps
            Δ = L (Summary::interpolationExcess). */
        static constexpr double kMaxInterpolationExcess = 1e-3;

        /** \brief Parameters of a run. Lengths are in the units of the space's distance(). */
        struct Options
        {
            /** \brief Separation Δ between leader and follower at departure. 0 (default) selects the automatic
                schedule: Δ starts at the input path's length, so where the goal is reachable by one valid motion
                the follower heads straight for it, and Δ (with ε) is halved whenever a trip is blocked, rejected
                or shortens the path by less than 0.1%, down to minSeparationFraction of the initial length (a trip
                that gains less than relativeTolerance ends the run instead). The schedule's first trip follows a raw
                path, whose bends the next trip places anew: its follower moves to the farthest trail point in sight,
                as a shortcut does, without stopping at corners, and the run goes on to a trip that does. A positive
                value is used for every iteration (the paper's setting). Must be >= 0. */
            double separation{0.0};

            /** \brief Step ε of leader and follower. 0 (default) means ε = Δ. Must be >= 0. */
            double step{0.0};

            /** \brief Smallest Δ of the automatic schedule, as a fraction of the input length. In (0, 1]. */
            double minSeparationFraction{1e-3};

            /** \brief Maximum number of iterations (trips of a follower). Must be >= 1. */
            unsigned int maxIterations{100};

            /** \brief Stop when an accepted iteration shortens the path by less than this fraction of its length.
                The automatic schedule also stops when two clean trips in a row at one separation gain less in turn
                and the geometric series they start (the gains to come, if each keeps that ratio) sums to less than
                a quarter of it: a prediction, which saves the trips that would show it but can stop early where
                gains do not fall geometrically (docs/algorithm.md). The default
                stops once an iteration gains less than 0.1%: among obstacles the first iterations gain tens of
                percent and later ones cost as much for a few hundredths; set it lower to converge further. In
                [0, 1). */
            double relativeTolerance{1e-3};

            /** \brief Scales how finely a trip's searches resolve: the farthest trail point in sight (to 1/128 of
                a step), the corner (to 1/1024 of a step) and the length at stake in a bend (to 10⁻⁴ of the path's
                length). With Δ = ε = L the sight search cannot resolve a view that opens just past a vertex, so the
                vertex stays put trip after trip and a lower relativeTolerance alone cannot move it: to converge
                further, lower both (the report's LocalPursuit(tight) row sets 10⁻² with relativeTolerance 10⁻⁵).
                Each halving costs about one more motion check per search. In (0, 1]. */
            double searchResolution{1.0};

            /** \brief Shuttle: pursue the reversed path every other iteration, as the paper's robots drive back
                and forth. Only for spaces with a symmetric distance. The result is returned in the input's
                direction. */
            bool alternateDirection{false};

            /** \brief Check every motion of the input before the first iteration. By default (false) the input's
                states are checked up front and its motions only where the run relies on one: a follower standing on
                a vertex that looks along the trail, a trail spliced onto the input, or the input returned as it is.
                Motions that the result replaces are not checked, as PathSimplifier checks none. Either way every
                motion of the result has passed checkMotion, and an invalid input motion found ends the run with
                Termination::INVALID_INPUT and the path unchanged. */
            bool checkAllInputMotions{false};

            /** \brief Under OMPL's discrete motion check, which tests samples only, a taut path lies against the
                obstacles and can cut into them between the samples: so every motion that becomes part of the result
                (a follower's move, a shortcut of the cleanup) must also pass a check of its states at this many
                times the space's resolution. Searches keep the plain check, so the cost is a few percent. 0
                (default) = automatic: kDefaultDiscreteRecheckFactor when the motion validator checks samples
                (ompl::base::DiscreteMotionValidator, what SpaceInformation installs by default, or OMPL's Dubins
                and Reeds-Shepp validators), else 1 (off: sound validators need none). Where the input's own motions
                fail the refined check (a check far too coarse for the obstacles), it is off for that run. Under
                it, a bend also keeps one resolution step from where the view is just blocked, and the automatic
                schedule's separation stays above two resolution steps. Before a path is returned, its states are
                checked once more at F = kFinalRecheckMultiple times the refined resolution; if one fails and the
                path is less valid than the input (the input passes at a finer one of F, F/2, ... than the path),
                the newest of the last few accepted paths that is as valid as the input, else the input, replaces it
                (Summary::finalRecheck), and the run starts again from there with this factor doubled, up to
                kMaxDiscreteRecheckFactor. This narrows what slips between samples; it does not make a discrete check
                sound. */
            unsigned int discreteRecheckFactor{0};

            /** \brief Called after each accepted iteration with the new, shorter path (in the input's
                direction), as ceres::IterationCallback is: lets an anytime planner report progress, and stop the
                run once a path is good enough. Optional. */
            std::function<CallbackReturn(const ompl::geometric::PathGeometric &path)> iterationCallback;

            /** \brief True if every field is in its documented range; otherwise false and, if \e why is not
                null, a message naming the field, its value and the constraint. */
            bool isValid(std::string *why) const;
        };

        /** \brief Why a run stopped. */
        enum class Termination
        {
            CONVERGED,              ///< relative improvement below tolerance (or the path is one motion)
            MAX_ITERATIONS,         ///< Options::maxIterations reached
            TERMINATION_CONDITION,  ///< the PlannerTerminationCondition fired
            CALLBACK_STOP,          ///< Options::iterationCallback returned CallbackReturn::STOP
            INVALID_INPUT,          ///< the path (a state, or a motion checked) or the options were rejected; the
                                    ///< path is unchanged
            VALIDATION_INTERRUPTED  ///< the PlannerTerminationCondition fired before the input was validated where
                                    ///< the result relies on it: the path is returned unchanged, not fully checked
        };

        /** \brief One iteration's record. */
        struct IterationSummary
        {
            unsigned int iteration{0};  ///< 1-based
            double separation{0.0};     ///< Δ used
            double step{0.0};           ///< ε used
            double length{0.0};         ///< length of the follower's trail (whether accepted or not)
            std::size_t states{0};      ///< states of the follower's trail
            bool accepted{false};       ///< false if the trail was longer than its leader's or got stuck
            bool placedCorners{true};   ///< false for the automatic schedule's first trip (see Options::separation)
            double seconds{0.0};        ///< wall time of the iteration
        };

        /** \brief Motion checks by the step of the pursuit that asked for them (their sum is Summary::motionChecks). */
        struct MotionCheckCounts
        {
            unsigned long input{0};         ///< validating the input's motions (up front or where relied on)
            unsigned long leader{0};        ///< is the leader in sight?
            unsigned long sightSearch{0};   ///< the search for the farthest trail point in sight
            unsigned long cornerSearch{0};  ///< the search for the corner where the trail beyond comes into view
            unsigned long move{0};          ///< the follower's moves
            unsigned long walk{0};          ///< walking along the trail, and stepping back, when nothing is in sight
            unsigned long cleanup{0};       ///< dropping redundant states from each new trail

            /** \brief All of them: Summary::motionChecks. */
            unsigned long total() const
            {
                return input + leader + sightSearch + cornerSearch + move + walk + cleanup;
            }

            /** \brief Adds \e other's counts, step by step (two runs of one optimisation). */
            MotionCheckCounts &operator+=(const MotionCheckCounts &other)
            {
                input += other.input;
                leader += other.leader;
                sightSearch += other.sightSearch;
                cornerSearch += other.cornerSearch;
                move += other.move;
                walk += other.walk;
                cleanup += other.cleanup;
                return *this;
            }
        };

        /** \brief The final recheck of a refined discrete check (Options::discreteRecheckFactor). */
        struct FinalRecheck
        {
            unsigned int factor{0};   ///< its samples per resolution step of the space (0: not run, as when the
                                      ///< termination condition ended the run: it stops at the deadline)
            unsigned long states{0};  ///< states it checked (SpaceInformation::isValid, not checkMotion)
            bool fellBack{false};     ///< the path found was less valid than the input: an earlier one is returned
            bool passed{false};       ///< the path returned passes it
        };

        /** \brief What a run did, in the spirit of ceres::Solver::Summary. */
        struct Summary
        {
            Termination termination{Termination::INVALID_INPUT};  ///< why the run stopped
            std::string message;                                  ///< human-readable reason for termination
            double initialLength{0.0};     ///< NaN after VALIDATION_INTERRUPTED: past the deadline the path is not
                                           ///< measured
            double finalLength{0.0};       ///< NaN after VALIDATION_INTERRUPTED (the path is the input, unchanged)
            std::size_t initialStates{0};  ///< states of the input
            std::size_t finalStates{0};    ///< states of the result
            std::vector<IterationSummary> iterations;  ///< one per iteration, accepted or not
            unsigned long motionChecks{0};             ///< calls to SpaceInformation::checkMotion
            MotionCheckCounts motionChecksByStep;      ///< the same calls, by the step that made them
            FinalRecheck finalRecheck;                 ///< under a refined discrete check: the returned path's recheck
            double interpolationExcess{0.0};  ///< the largest midpoint detour of the input's first four motions
                                              ///< (kMaxInterpolationExcess)
            double inputCheckSeconds{0.0};    ///< time spent validating the input up front (its states, and its
                                              ///< motions with Options::checkAllInputMotions)
            double totalSeconds{0.0};         ///< wall time of the whole run

            /** \brief One paragraph: termination, lengths, iterations, checks, time. */
            std::string briefReport() const;
            /** \brief The brief report, the motion checks by step and a table of the iterations. */
            std::string fullReport() const;
            /** \brief True unless the input was rejected. The path is valid in every case, except that after
                VALIDATION_INTERRUPTED it is the input, unchanged, with motions not checked. */
            bool isSolutionUsable() const;
        };

        /** \brief Optimiser for paths of \e si with default Options. */
        explicit LocalPursuit(const ompl::base::SpaceInformationPtr &si);

        /** \brief Optimiser for paths of \e si. Throws std::invalid_argument if \e options is not valid. */
        LocalPursuit(const ompl::base::SpaceInformationPtr &si, const Options &options);

        /** \brief Shorten \e path in place until convergence, Options::maxIterations or \e ptc. */
        Summary optimize(ompl::geometric::PathGeometric &path,
                         const ompl::base::PlannerTerminationCondition &ptc) const;

        /** \brief Shorten \e path in place with no time limit. */
        Summary optimize(ompl::geometric::PathGeometric &path) const;

        /** \brief The options it runs with. */
        const Options &options() const
        {
            return options_;
        }

        /** \brief Throws std::invalid_argument if \e options is not valid. */
        void setOptions(const Options &options);

        /** \brief The Options as named parameters ("separation", "step", "min_separation_fraction",
            "max_iterations", "relative_tolerance", "search_resolution", "alternate_direction",
           "check_all_input_motions", "discrete_recheck_factor"), as OMPL planners expose theirs. */
        ompl::base::ParamSet &params()
        {
            return params_;
        }

        /** \brief The space information whose distance, interpolate and checkMotion it uses. */
        const ompl::base::SpaceInformationPtr &getSpaceInformation() const
        {
            return si_;
        }

    private:
        void declareParams();

        /** One run of optimize() with the refined discrete check at \e discreteRecheckFactor (1: off). */
        Summary run(ompl::geometric::PathGeometric &path, const ompl::base::PlannerTerminationCondition &ptc,
                    unsigned int discreteRecheckFactor) const;

        ompl::base::SpaceInformationPtr si_;
        Options options_;
        ompl::base::ParamSet params_;
    };

    /** \brief Name of a termination type, e.g. "CONVERGED". */
    const char *toString(LocalPursuit::Termination termination);
}  // namespace ompl_ext

#endif
