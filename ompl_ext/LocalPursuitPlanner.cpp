#include "ompl_ext/LocalPursuitPlanner.h"

#include "ompl_ext/PlannerRegistry.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathSimplifier.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace ompl_ext
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        /** The seed planners: the registry's that stop at a first solution (not asymptotically optimal). */
        bool isSeedPlanner(const RegisteredPlanner &planner)
        {
            return !planner.asymptoticallyOptimal && planner.name != "localpursuit";
        }
    }  // namespace

    LocalPursuitPlanner::LocalPursuitPlanner(const ob::SpaceInformationPtr &si)
      : ob::Planner(si, "LocalPursuitPlanner"), pursuit_(si), bestCost_(std::numeric_limits<double>::infinity())
    {
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = true;
        specs_.multithreaded = false;
        specs_.canReportIntermediateSolutions = true;
        specs_.directed = !si->getStateSpace()->hasSymmetricDistance();

        // An anytime planner gains more from a new seed (maybe another homotopy class) than from polishing one
        // path below 0.01%: pursuit stops earlier than LocalPursuit's own defaults.
        LocalPursuit::Options options = pursuit_.options();
        options.relativeTolerance = 1e-4;
        options.minSeparationFraction = 1e-2;
        pursuit_.setOptions(options);

        params_.declareParam<std::string>(
            "seed_planner", [this](const std::string &name) { setSeedPlanner(name); }, [this] { return seedPlanner_; });
        params_.declareParam<bool>(
            "simplify_seed", [this](bool v) { setSimplifySeed(v); }, [this] { return simplifySeed_; });
        for (const auto &[name, param] : pursuit_.params().getParams())
            if (name != "alternate_direction")
                params_.add(param);

        addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(bestCost_.load()); });
        addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
    }

    LocalPursuitPlanner::~LocalPursuitPlanner() = default;

    void LocalPursuitPlanner::setSeedPlanner(const std::string &name)
    {
        const std::vector<std::string> seeds = plannerNames(isSeedPlanner);
        if (std::find(seeds.begin(), seeds.end(), name) == seeds.end())
            throw std::invalid_argument("LocalPursuitPlanner: unknown seed planner '" + name + "' (" +
                                        joinNames(seeds) + ")");
        seedPlanner_ = name;
    }

    ob::PlannerPtr LocalPursuitPlanner::allocateSeedPlanner() const
    {
        return makePlanner(seedPlanner_, si_);
    }

    void LocalPursuitPlanner::clear()
    {
        ob::Planner::clear();
        best_.reset();
        bestCost_ = std::numeric_limits<double>::infinity();
        iterations_ = 0;
    }

    ob::PlannerStatus LocalPursuitPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        const ob::OptimizationObjectivePtr objective = pdef_->hasOptimizationObjective() ?
                                                           pdef_->getOptimizationObjective() :
                                                           std::make_shared<ob::PathLengthOptimizationObjective>(si_);
        // The seed planners get a problem of their own, so only pursued paths reach pdef_.
        auto seedProblem = std::make_shared<ob::ProblemDefinition>(si_);
        for (unsigned int i = 0; i < pdef_->getStartStateCount(); ++i)
            seedProblem->addStartState(pdef_->getStartState(i));
        seedProblem->setGoal(pdef_->getGoal());
        og::PathSimplifier simplifier(si_, pdef_->getGoal());
        // Every accepted pursuit iteration is reported as it comes; pursuit stops once the objective is met.
        bool satisfied = false;
        LocalPursuit::Options options = pursuit_.options();
        options.iterationCallback = [&](const og::PathGeometric &path) {
            satisfied = offer(path, objective);
            return satisfied ? CallbackReturn::STOP : CallbackReturn::CONTINUE;
        };
        const LocalPursuit pursuit(si_, options);

        while (!ptc)
        {
            ob::PlannerPtr seed = allocateSeedPlanner();
            seed->setProblemDefinition(seedProblem);
            seed->setup();
            seedProblem->clearSolutionPaths();
            if (seed->solve(ptc) != ob::PlannerStatus::EXACT_SOLUTION)
                break;
            og::PathGeometric path = *seedProblem->getSolutionPath()->as<og::PathGeometric>();
            // The seed is a solution already: report it at once, then the pursued path when it is better.
            if (offer(path, objective))
                break;
            if (simplifySeed_)
                simplifier.simplifyMax(path);
            pursuit.optimize(path, ptc);
            ++iterations_;
            if (satisfied || offer(path, objective))
                break;
        }
        if (!best_)
            return ob::PlannerStatus::TIMEOUT;
        OMPL_INFORM("%s: best cost %f after %u seed paths", getName().c_str(), bestCost_.load(), iterations_.load());
        return ob::PlannerStatus::EXACT_SOLUTION;
    }

    bool LocalPursuitPlanner::offer(const og::PathGeometric &path, const ob::OptimizationObjectivePtr &objective)
    {
        const ob::Cost cost = path.cost(objective);
        if (best_ && !objective->isCostBetterThan(cost, ob::Cost(bestCost_)))
            return false;
        best_ = std::make_shared<og::PathGeometric>(path);
        bestCost_ = cost.value();
        ob::PlannerSolution solution(best_);
        solution.setPlannerName(getName());
        solution.setOptimized(objective, cost, objective->isSatisfied(cost));
        pdef_->addSolutionPath(solution);
        if (const auto &callback = pdef_->getIntermediateSolutionCallback())
        {
            const std::vector<const ob::State *> states(best_->getStates().begin(), best_->getStates().end());
            callback(this, states, cost);
        }
        return objective->isSatisfied(cost);
    }

    void LocalPursuitPlanner::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        if (!best_)
            return;
        for (std::size_t i = 0; i + 1 < best_->getStateCount(); ++i)
            data.addEdge(ob::PlannerDataVertex(best_->getState(i)), ob::PlannerDataVertex(best_->getState(i + 1)));
    }
}  // namespace ompl_ext
