#ifndef OMPL_EXT_LOCAL_PURSUIT_PLANNER_
#define OMPL_EXT_LOCAL_PURSUIT_PLANNER_

#include "ompl_ext/LocalPursuit.h"

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <atomic>
#include <string>

namespace ompl_ext
{
    OMPL_CLASS_FORWARD(LocalPursuitPlanner);

    /** \brief An anytime planner: a seed planner (RRTConnect by default) finds a path, LocalPursuit shortens it,
        and until the termination condition fires a fresh seed planner looks for another path (often in another
        homotopy class), which is pursued too; the best path is kept and reported to the ProblemDefinition as it
        improves (each seed path is reported as soon as it is found, then every accepted pursuit iteration on
        it). Cost is the ProblemDefinition's optimisation objective (path length if none), and the run stops
        early when that objective is satisfied.

        Progress properties, as OMPL's anytime planners: "best cost REAL" and "iterations INTEGER" (seeds
        pursued); both are atomics, safe to read from ompl::tools::Benchmark's progress thread.

        Parameters (params()): "seed_planner" (rrtconnect, rrt, prm, lazyprm, est, kpiece), "simplify_seed"
        (run PathSimplifier::simplifyMax on each seed path before pursuit), and LocalPursuit's own
        ("separation", "step", "min_separation_fraction", "max_iterations", "relative_tolerance"). Pursuit here
        defaults to relative_tolerance 1e-4 and min_separation_fraction 0.01 (looser than LocalPursuit's own), so
        time goes to new seeds rather than to gains below 0.01%.

        Does not support: approximate solutions (it reports only exact ones), multiple threads, and goals a
        seed planner cannot sample or reach (those of the seed planner's own limits). */
    class LocalPursuitPlanner : public ompl::base::Planner
    {
    public:
        explicit LocalPursuitPlanner(const ompl::base::SpaceInformationPtr &si);
        ~LocalPursuitPlanner() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief The planner that proposes paths, by name: rrtconnect (default), rrt, prm, lazyprm, est,
            kpiece. Throws std::invalid_argument for another name. */
        void setSeedPlanner(const std::string &name);
        const std::string &getSeedPlanner() const
        {
            return seedPlanner_;
        }

        /** \brief Run PathSimplifier::simplifyMax on each seed path before pursuit (default false). */
        void setSimplifySeed(bool simplify)
        {
            simplifySeed_ = simplify;
        }
        bool getSimplifySeed() const
        {
            return simplifySeed_;
        }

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

        /** \brief Seed paths pursued since the last clear(). */
        unsigned int iterations() const
        {
            return iterations_;
        }

    private:
        ompl::base::PlannerPtr allocateSeedPlanner() const;

        /** Keeps \e path if it beats the best so far and reports it to the ProblemDefinition; true if the
            objective is then satisfied. */
        bool offer(const ompl::geometric::PathGeometric &path, const ompl::base::OptimizationObjectivePtr &objective);

        std::string seedPlanner_{"rrtconnect"};
        bool simplifySeed_{false};
        LocalPursuit pursuit_;
        std::atomic<double> bestCost_;
        std::atomic<unsigned int> iterations_{0};
        std::shared_ptr<ompl::geometric::PathGeometric> best_;
    };
}  // namespace ompl_ext

#endif
