#ifndef OMPL_EXT_AORRTC_
#define OMPL_EXT_AORRTC_

#include <ompl/base/Planner.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <atomic>
#include <utility>
#include <vector>

namespace ompl_ext
{
    /** \brief Asymptotically optimal RRT-Connect (Wilson, Thomason, Kingston and Gammell, IEEE RA-L 10(12), 2025),
        for OMPL 1.5, written from the paper's description of the AO-x meta-algorithm with RRT-Connect as x.

        RRT-Connect finds a first path, which is shortcut (PathSimplifier::shortcutPath, given the optimisation
        objective; where OMPL 1.5's shortcut fails the path's own check, the unshortcut path is kept, and a path that
       fails it either way is dropped). Then, until the termination condition, a fresh RRT-Connect search runs bounded
       by the best cost c: samples come from the objective's informed sampler below c (a sample whose heuristic cost
       through it, start to sample to goal, reaches c cannot improve the solution), and a new vertex is kept only if its
        cost from its tree's root plus the heuristic to the other tree's root is below c. When the trees connect,
        the path (its cost below c by construction) is shortcut and becomes the new solution, c falls, and the next
        bounded search begins. Each solution is reported through the problem definition's intermediate-solution
        callback and the "best cost REAL" progress property.

        Where this differs from the paper: the goal is the one state sampled from the goal region at the start;
        the heuristics are the objective's motionCostHeuristic (for path length, the space's distance); the range
        is RRTConnect's default (0.2 of the space's maximum extent) unless set. */
    class AORRTC : public ompl::base::Planner
    {
    public:
        /** \brief The planner on \e si, with its parameters and progress properties declared. */
        explicit AORRTC(const ompl::base::SpaceInformationPtr &si);
        ~AORRTC() override;

        /** \brief Searches until \e ptc (above); resumes where the previous call stopped. */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /** \brief Forgets the trees, the best path and its cost. */
        void clear() override;
        /** \brief Sets the default range and the objective (path length unless the problem names one). */
        void setup() override;

        ///@{
        /** \brief The longest motion one extension adds (0 until setup(): then the default). */
        void setRange(double range)
        {
            range_ = range;
        }
        double getRange() const
        {
            return range_;
        }
        ///@}

        /** \brief The best solution cost so far (infinite before the first). */
        double bestCost() const
        {
            return bestCost_.load();
        }
        /** \brief RRT-Connect searches run so far, the first (unbounded) one included. */
        unsigned int searches() const
        {
            return searches_.load();
        }
        /** \brief Samples drawn so far, over all searches. */
        unsigned long samples() const
        {
            return samples_.load();
        }
        /** \brief For each solution after the first: the cost of the path the bounded search returned, before
            shortcutting, and the bound it ran under. */
        const std::vector<std::pair<double, double>> &boundedSearchCosts() const
        {
            return boundedSearchCosts_;
        }

    private:
        struct Vertex;
        using Tree = std::shared_ptr<ompl::NearestNeighbors<Vertex *>>;

        /** One RRT-Connect search from \e start to \e goal with cost bound \e bound (infinite: unbounded). Returns
            the path's states, empty if the termination condition came first. */
        std::vector<const ompl::base::State *> search(const ompl::base::State *start, const ompl::base::State *goal,
                                                      double bound, const ompl::base::PlannerTerminationCondition &ptc,
                                                      double &cost);
        void freeTrees();
        void freeEnds();

        double range_{0.0};
        ompl::base::OptimizationObjectivePtr objective_;
        ompl::base::InformedSamplerPtr informed_;
        ompl::base::StateSamplerPtr uniform_;
        Tree startTree_, goalTree_;
        ompl::base::State *start_{nullptr}, *goal_{nullptr};  ///< of the first call, for calls that resume it
        std::vector<Vertex *> vertices_;
        std::atomic<double> bestCost_;
        std::atomic<unsigned int> searches_{0};
        std::atomic<unsigned long> samples_{0};
        std::vector<std::pair<double, double>> boundedSearchCosts_;
    };
}  // namespace ompl_ext

#endif
