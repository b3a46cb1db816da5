#ifndef OMPL_EXT_LOCAL_PURSUIT_PLANNER_
#define OMPL_EXT_LOCAL_PURSUIT_PLANNER_

#include "ompl_ext/LocalPursuit.h"

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <atomic>
#include <limits>
#include <string>
#include <vector>

namespace ompl_ext
{
    OMPL_CLASS_FORWARD(LocalPursuitPlanner);

    /** \brief An anytime planner: a seed planner finds paths and LocalPursuit shortens each; the best path is kept
        and reported to the ProblemDefinition as it improves (each seed path as soon as it is found, then every
        accepted pursuit iteration on it). Cost is the ProblemDefinition's optimisation objective (path length if
        none), and the run stops early when that objective is satisfied. Two kinds of seed planner:
        - asymptotically optimal planners (informedrrtstar, the default, rrtstar, bitstar, abitstar, aitstar): one
          instance searches globally and is resumed in slices of "seed_slice" seconds (OMPL planners go on where
          they stopped); after each slice in which its best solution improved, a copy of that solution is pursued.
          Its tree is kept across slices and solve() calls until clear(), so every cost reported is at most the
          seed planner's own best at the end of the slice. With "quick_first_seed" (default on) the first path
          comes from RRTConnect, pursued at once, before the global search starts. The informed planners (all but
          rrtstar) need a space OMPL's informed sampler supports (R^n, SE(2), SE(3)); elsewhere the planner warns
          and uses fresh RRTConnect seeds;
        - first-solution planners (rrtconnect, rrt, prm, lazyprm, est, kpiece): until the termination condition
          fires, a fresh seed planner looks for another path (often in another homotopy class).

        Progress properties, as OMPL's anytime planners: "best cost REAL", "seed cost REAL" (the best seed path's
        cost before pursuit), "iterations INTEGER" (seeds pursued) and "abandoned seeds INTEGER" (seeds whose
        pursuit stopped when predicted not to beat the best path); all are atomics, safe to read from
        ompl::tools::Benchmark's progress thread.

        Parameters (params()): "seed_planner", "seed_slice" (seconds, > 0), "quick_first_seed",
        "abandon_hopeless_seeds", "simplify_seed" (run PathSimplifier::simplifyMax on each seed path before
        pursuit), and LocalPursuit's own ("separation", "step", "min_separation_fraction", "max_iterations",
        "relative_tolerance"). Pursuit here defaults to
        relative_tolerance 1e-4 and min_separation_fraction 0.01 (looser than LocalPursuit's own), so time goes to
        new seeds rather than to gains below 0.01%.

        Does not support: approximate solutions (it reports only exact ones), multiple threads, and goals a
        seed planner cannot sample or reach (those of the seed planner's own limits). */
    class LocalPursuitPlanner : public ompl::base::Planner
    {
    public:
        /** \brief The planner on \e si, with its parameters declared (ompl::base::ParamSet). */
        explicit LocalPursuitPlanner(const ompl::base::SpaceInformationPtr &si);
        ~LocalPursuitPlanner() override;

        /** \brief Seeds and pursues until \e ptc (above); an exact solution once a path is found. */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /** \brief Forgets the seed planner's search and the best path. */
        void clear() override;
        /** \brief The best path's states, as a chain of vertices from the start. */
        void getPlannerData(ompl::base::PlannerData &data) const override;

        ///@{
        /** \brief The planner that proposes paths, by name: rrtconnect, rrt, prm, lazyprm, est, kpiece, or one of the
            asymptotically optimal informedrrtstar (default), rrtstar, bitstar, abitstar, aitstar. Throws
            std::invalid_argument, naming the valid values, for another name. */
        void setSeedPlanner(const std::string &name);
        const std::string &getSeedPlanner() const
        {
            return seedPlanner_;
        }
        ///@}

        ///@{
        /** \brief Seconds an asymptotically optimal seed planner runs between pursuits (default 0.1). Throws
            std::invalid_argument unless finite and positive. */
        void setSeedSlice(double seconds);
        double getSeedSlice() const
        {
            return seedSlice_;
        }
        ///@}

        ///@{
        /** \brief With an asymptotically optimal seed planner: take the first path from RRTConnect, pursued at once,
            before the global search starts (default true), so a first solution comes as soon as RRTConnect's. */
        void setQuickFirstSeed(bool quick)
        {
            quickFirstSeed_ = quick;
        }
        bool getQuickFirstSeed() const
        {
            return quickFirstSeed_;
        }
        ///@}

        ///@{
        /** \brief Stop pursuing a seed predicted not to beat the best path (default true): when the path length is
            the objective and, from the seed's third accepted pursuit iteration on, its length less the gains its
            last two iterations predict (continued as a geometric series) is still no shorter than the best path of
            the seeds before it, the seed is taken to converge to a worse homotopy class, and its time goes to the
            next seed. A heuristic: pursuit's gains are not geometric, and a seed abandoned might have won. */
        void setAbandonHopelessSeeds(bool abandon)
        {
            abandonHopelessSeeds_ = abandon;
        }
        bool getAbandonHopelessSeeds() const
        {
            return abandonHopelessSeeds_;
        }
        ///@}

        ///@{
        /** \brief Run PathSimplifier::simplifyMax on each seed path before pursuit (default false). */
        void setSimplifySeed(bool simplify)
        {
            simplifySeed_ = simplify;
        }
        bool getSimplifySeed() const
        {
            return simplifySeed_;
        }
        ///@}

        /** \brief The optimiser used on every seed path. */
        LocalPursuit &pursuit()
        {
            return pursuit_;
        }

        /** \brief Cost of the best path so far (infinity before the first). */
        double bestCost() const
        {
            return bestCost_;
        }

        /** \brief Cost of the best seed path before pursuit (infinity before the first). */
        double seedCost() const
        {
            return seedCost_;
        }

        /** \brief Seeds whose pursuit was stopped early since the last clear() (setAbandonHopelessSeeds()). */
        unsigned int abandonedSeeds() const
        {
            return abandonedSeeds_;
        }

        /** \brief Seed paths pursued since the last clear(). */
        unsigned int iterations() const
        {
            return iterations_;
        }

    private:
        /** True if the seed planner is asymptotically optimal (resumed in slices, not replaced). */
        bool globalSeeds() const;

        /** What one solve() call's seeds share: its termination condition, the objective, the seed planners' problem,
            the pursuit that offers each accepted iteration, and whether the objective is satisfied. */
        struct SolveContext;

        /** Simplifies \e path if asked, pursues it and offers the result; true if the objective is then satisfied. */
        bool pursueSeed(ompl::geometric::PathGeometric path, SolveContext &context);

        /** What pursueFreshSeed() did. */
        enum class FreshSeed
        {
            NOT_FOUND,  ///< the planner found no exact solution before ptc
            PURSUED,    ///< pursued; the search goes on
            SATISFIED   ///< pursued, and the objective is satisfied
        };

        /** Plans one path with a fresh \e seedPlanner on the seed problem and pursues it (pursueSeed()). */
        FreshSeed pursueFreshSeed(const std::string &seedPlanner, SolveContext &context);

        /** Records an accepted pursuit iteration of \e length on the current seed; true if the seed is predicted
            not to beat the best path of the seeds before it (setAbandonHopelessSeeds()). */
        bool seedIsHopeless(double length);

        /** The first kind of seed planner: a fresh \e seedPlanner per seed path. */
        void solveWithFreshSeeds(SolveContext &context, const std::string &seedPlanner);

        /** The second kind: one seed planner resumed in slices, its improved solutions pursued. */
        void solveWithGlobalSeeds(SolveContext &context);

        /** Keeps \e path if it beats the best so far and reports it to the ProblemDefinition; true if the
            objective is then satisfied. */
        bool offer(const ompl::geometric::PathGeometric &path, const ompl::base::OptimizationObjectivePtr &objective);

        std::string seedPlanner_{"informedrrtstar"};
        double seedSlice_{0.1};
        bool quickFirstSeed_{true};
        bool abandonHopelessSeeds_{true};
        bool simplifySeed_{false};
        LocalPursuit pursuit_;
        std::atomic<double> bestCost_;
        std::atomic<double> seedCost_;
        std::atomic<unsigned int> iterations_{0};
        std::atomic<unsigned int> abandonedSeeds_{0};
        /** The current seed's length before pursuit and after each accepted iteration, and the best cost before it. */
        std::vector<double> seedLengths_;
        double bestBeforeSeed_{std::numeric_limits<double>::infinity()};
        std::shared_ptr<ompl::geometric::PathGeometric> best_;
        /** The asymptotically optimal seed planner and its problem, kept until clear(). */
        ompl::base::PlannerPtr globalSeed_;
        ompl::base::ProblemDefinitionPtr globalSeedProblem_;
        double globalSeedCost_{std::numeric_limits<double>::infinity()};  ///< its best solution last pursued
    };
}  // namespace ompl_ext

#endif
