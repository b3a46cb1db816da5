#include "ompl_ext/AORRTC.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/tools/config/SelfConfig.h>

#include <algorithm>
#include <limits>

namespace ompl_ext
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    struct AORRTC::Vertex
    {
        ob::State *state{nullptr};
        Vertex *parent{nullptr};
        double cost{0.0};  ///< from the tree's root: cost-to-come in the start tree, cost-to-go in the goal tree
    };

    AORRTC::AORRTC(const ob::SpaceInformationPtr &si)
      : ob::Planner(si, "AORRTC"), bestCost_(std::numeric_limits<double>::infinity())
    {
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = true;
        specs_.directed = true;
        specs_.canReportIntermediateSolutions = true;
        declareParam<double>("range", this, &AORRTC::setRange, &AORRTC::getRange, "0.:1.:10000.");
        addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(bestCost_.load()); });
        addPlannerProgressProperty("searches INTEGER", [this] { return std::to_string(searches_.load()); });
        addPlannerProgressProperty("samples INTEGER", [this] { return std::to_string(samples_.load()); });
    }

    AORRTC::~AORRTC()
    {
        freeTrees();
        freeEnds();
    }

    void AORRTC::freeEnds()
    {
        for (ob::State **end : {&start_, &goal_})
            if (*end != nullptr)
            {
                si_->freeState(*end);
                *end = nullptr;
            }
    }

    void AORRTC::setup()
    {
        ob::Planner::setup();
        ompl::tools::SelfConfig config(si_, getName());
        config.configurePlannerRange(range_);
        if (pdef_ && pdef_->hasOptimizationObjective())
            objective_ = pdef_->getOptimizationObjective();
        else
        {
            // Path length, as OMPL's optimising planners default to; the informed sampler reads it from pdef_.
            objective_ = std::make_shared<ob::PathLengthOptimizationObjective>(si_);
            if (pdef_)
                pdef_->setOptimizationObjective(objective_);
        }
        const auto make = [this] { return Tree(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Vertex *>(this)); };
        startTree_ = make();
        goalTree_ = make();
        const auto distance = [this](const Vertex *a, const Vertex *b) { return si_->distance(a->state, b->state); };
        startTree_->setDistanceFunction(distance);
        goalTree_->setDistanceFunction(distance);
        uniform_ = si_->allocStateSampler();
        informed_.reset();
    }

    void AORRTC::freeTrees()
    {
        for (Vertex *v : vertices_)
        {
            si_->freeState(v->state);
            delete v;
        }
        vertices_.clear();
        if (startTree_)
            startTree_->clear();
        if (goalTree_)
            goalTree_->clear();
    }

    void AORRTC::clear()
    {
        ob::Planner::clear();
        freeTrees();
        freeEnds();
        bestCost_ = std::numeric_limits<double>::infinity();
        searches_ = 0;
        samples_ = 0;
        boundedSearchCosts_.clear();
        informed_.reset();
    }

    std::vector<const ob::State *> AORRTC::search(const ob::State *start, const ob::State *goal, double bound,
                                                  const ob::PlannerTerminationCondition &ptc, double &cost)
    {
        freeTrees();
        ++searches_;
        const bool bounded = std::isfinite(bound);
        const auto addVertex = [this](Tree &tree, const ob::State *state, Vertex *parent, double c) {
            auto *v = new Vertex{si_->cloneState(state), parent, c};
            vertices_.push_back(v);
            tree->add(v);
            return v;
        };
        addVertex(startTree_, start, nullptr, 0.0);
        addVertex(goalTree_, goal, nullptr, 0.0);
        // Extends \e tree toward \e target by at most the range; the new vertex, or null if the motion is invalid
        // or, under a bound, the vertex's cost from its root plus the heuristic to the other root reaches it.
        ob::State *step = si_->allocState();
        Vertex probe;
        const auto extend = [&](Tree &tree, bool fromStart, const ob::State *target, bool &reached) -> Vertex * {
            probe.state = const_cast<ob::State *>(target);
            Vertex *near = tree->nearest(&probe);
            const double d = si_->distance(near->state, target);
            reached = d <= range_;
            if (reached)
                si_->copyState(step, target);
            else
                si_->getStateSpace()->interpolate(near->state, target, range_ / d, step);
            if (!si_->checkMotion(near->state, step))
                return nullptr;
            const double c =
                objective_
                    ->combineCosts(ob::Cost(near->cost), fromStart ? objective_->motionCost(near->state, step) :
                                                                     objective_->motionCost(step, near->state))
                    .value();
            if (bounded)
            {
                const double h = (fromStart ? objective_->motionCostHeuristic(step, goal) :
                                              objective_->motionCostHeuristic(start, step))
                                     .value();
                if (!objective_->isCostBetterThan(objective_->combineCosts(ob::Cost(c), ob::Cost(h)), ob::Cost(bound)))
                    return nullptr;
            }
            return addVertex(tree, step, near, c);
        };

        std::vector<const ob::State *> path;
        ob::State *sample = si_->allocState();
        bool fromStart = true;
        while (!ptc && path.empty())
        {
            ++samples_;
            if (bounded)
            {
                if (!informed_->sampleUniform(sample, ob::Cost(bound)))
                    continue;
            }
            else
                uniform_->sampleUniform(sample);
            Tree &a = fromStart ? startTree_ : goalTree_;
            Tree &b = fromStart ? goalTree_ : startTree_;
            bool reached = false;
            Vertex *added = extend(a, fromStart, sample, reached);
            if (added != nullptr)
            {
                // Connect the other tree to the new vertex: extend it toward the vertex until it reaches it or
                // gets stuck.
                Vertex *other = nullptr;
                bool connected = false;
                while (!ptc)
                {
                    Vertex *next = extend(b, !fromStart, added->state, connected);
                    if (next == nullptr)
                        break;
                    other = next;
                    if (connected)
                        break;
                }
                if (connected && other != nullptr)
                {
                    const double total = objective_->combineCosts(ob::Cost(added->cost), ob::Cost(other->cost)).value();
                    if (!bounded || objective_->isCostBetterThan(ob::Cost(total), ob::Cost(bound)))
                    {
                        Vertex *inStart = fromStart ? added : other;
                        Vertex *inGoal = fromStart ? other : added;
                        for (Vertex *v = inStart; v != nullptr; v = v->parent)
                            path.push_back(v->state);
                        std::reverse(path.begin(), path.end());
                        for (Vertex *v = inGoal->parent; v != nullptr; v = v->parent)
                            path.push_back(v->state);
                        cost = total;
                    }
                }
            }
            fromStart = !fromStart;
        }
        si_->freeState(sample);
        si_->freeState(step);
        return path;
    }

    ob::PlannerStatus AORRTC::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        // The start and goal of the first call are kept: a call that resumes the search finds the planner's input
        // states already read.
        if (const ob::State *next = pis_.nextStart(); next != nullptr && start_ == nullptr)
            start_ = si_->cloneState(next);
        if (start_ == nullptr)
            return ob::PlannerStatus::INVALID_START;
        if (dynamic_cast<const ob::GoalSampleableRegion *>(pdef_->getGoal().get()) == nullptr)
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        if (goal_ == nullptr)
            if (const ob::State *next = pis_.nextGoal(ptc); next != nullptr)
                goal_ = si_->cloneState(next);
        if (goal_ == nullptr)
            return ob::PlannerStatus::INVALID_GOAL;
        const ob::State *start = start_, *goal = goal_;
        if (!informed_)
            informed_ = objective_->allocInformedStateSampler(pdef_, 100);

        og::PathSimplifier simplifier(si_, pdef_->getGoal(), objective_);
        bool solved = false;
        while (!ptc && !(solved && objective_->isSatisfied(ob::Cost(bestCost_.load()))))
        {
            const double bound = bestCost_.load();
            double raw = std::numeric_limits<double>::infinity();
            const std::vector<const ob::State *> states = search(start, goal, bound, ptc, raw);
            if (states.empty())
                break;
            auto path = std::make_shared<og::PathGeometric>(si_);
            for (const ob::State *s : states)
                path->append(s);
            // Every solution passes the path's own check in its own direction. OMPL 1.5's shortcutting can return a
            // path that fails it: the search's path is kept then. The search checks the goal tree's motions from
            // the tree outwards, so where its path grazes an obstacle the reverse check can fail too: it is dropped.
            og::PathGeometric shortcut(*path);
            simplifier.shortcutPath(shortcut);
            if (shortcut.check())
                *path = shortcut;
            else if (!path->check())
                continue;
            const double cost = path->cost(objective_).value();
            if (solved)
                boundedSearchCosts_.emplace_back(raw, bound);
            if (!objective_->isCostBetterThan(ob::Cost(cost), ob::Cost(bound)))
                continue;  // shortcutting cannot make a path costlier, but a rounding tie is not an improvement
            bestCost_ = cost;
            solved = true;
            ob::PlannerSolution solution(path);
            solution.setPlannerName(getName());
            solution.setOptimized(objective_, ob::Cost(cost), objective_->isSatisfied(ob::Cost(cost)));
            pdef_->addSolutionPath(solution);
            if (const auto &report = pdef_->getIntermediateSolutionCallback())
                report(this, std::vector<const ob::State *>(path->getStates().begin(), path->getStates().end()),
                       ob::Cost(cost));
        }
        freeTrees();
        // A call that resumes an earlier one's search (LocalPursuitPlanner resumes its seed planner in slices) and
        // finds nothing better still has that solution.
        return solved || pdef_->hasExactSolution() ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::TIMEOUT;
    }
}  // namespace ompl_ext
