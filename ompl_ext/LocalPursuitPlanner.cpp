#include "ompl_ext/LocalPursuitPlanner.h"

#include "ExtrapolatedGain.h"
#include "detail/JoinNames.h"

#include "ompl_ext/PlannerRegistry.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace ompl_ext
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        /** True if OMPL's informed sampler (PathLengthDirectInfSampler, which Informed RRT*, BIT*, ABIT* and AIT*
            use) handles \e space: R^n, SE(2) (Dubins and Reeds-Shepp included) and SE(3). On other spaces it can
            fail an assertion and abort the process. */
        bool informedSamplingSupported(const ob::StateSpacePtr &space)
        {
            if (dynamic_cast<const ob::SE2StateSpace *>(space.get()) != nullptr ||
                dynamic_cast<const ob::SE3StateSpace *>(space.get()) != nullptr)
                return true;
            std::vector<double> reals;
            ob::State *state = space->allocState();
            space->copyToReals(reals, state);
            space->freeState(state);
            return !space->isCompound() && dynamic_cast<const ob::RealVectorStateSpace *>(space.get()) != nullptr &&
                   reals.size() == space->getDimension();
        }

        /** The seed planners: every registered planner but this one. */
        bool isSeedPlanner(const RegisteredPlanner &planner)
        {
            return planner.name != "localpursuit";
        }
    }  // namespace

    LocalPursuitPlanner::LocalPursuitPlanner(const ob::SpaceInformationPtr &si)
      : ob::Planner(si, "LocalPursuitPlanner")
      , pursuit_(si)
      , bestCost_(std::numeric_limits<double>::infinity())
      , seedCost_(std::numeric_limits<double>::infinity())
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
        params_.declareParam<double>(
            "seed_slice", [this](double seconds) { setSeedSlice(seconds); }, [this] { return seedSlice_; });
        params_["seed_slice"].setRangeSuggestion("0.01:0.01:10.");
        params_.declareParam<bool>(
            "quick_first_seed", [this](bool v) { setQuickFirstSeed(v); }, [this] { return quickFirstSeed_; });
        params_["quick_first_seed"].setRangeSuggestion("0,1");
        params_.declareParam<bool>(
            "abandon_hopeless_seeds", [this](bool v) { setAbandonHopelessSeeds(v); },
            [this] { return abandonHopelessSeeds_; });
        params_["abandon_hopeless_seeds"].setRangeSuggestion("0,1");
        params_.declareParam<bool>(
            "simplify_seed", [this](bool v) { setSimplifySeed(v); }, [this] { return simplifySeed_; });
        for (const auto &[name, param] : pursuit_.params().getParams())
            if (name != "alternate_direction")
                params_.add(param);

        addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(bestCost_.load()); });
        addPlannerProgressProperty("seed cost REAL", [this] { return std::to_string(seedCost_.load()); });
        addPlannerProgressProperty("abandoned seeds INTEGER",
                                   [this] { return std::to_string(abandonedSeeds_.load()); });
        addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
    }

    LocalPursuitPlanner::~LocalPursuitPlanner() = default;

    void LocalPursuitPlanner::setSeedPlanner(const std::string &name)
    {
        const std::vector<std::string> seeds = plannerNames(isSeedPlanner);
        if (std::find(seeds.begin(), seeds.end(), name) == seeds.end())
            throw std::invalid_argument("LocalPursuitPlanner: unknown seed planner '" + name + "' (" +
                                        detail::joinNames(seeds) + ")");
        seedPlanner_ = name;
        globalSeed_.reset();
        globalSeedProblem_.reset();
    }

    void LocalPursuitPlanner::setSeedSlice(double seconds)
    {
        if (!(std::isfinite(seconds) && seconds > 0.0))
            throw std::invalid_argument("LocalPursuitPlanner: seed_slice must be a finite number of seconds > 0, got " +
                                        std::to_string(seconds));
        seedSlice_ = seconds;
    }

    bool LocalPursuitPlanner::globalSeeds() const
    {
        return registeredPlanner(seedPlanner_).asymptoticallyOptimal;
    }

    void LocalPursuitPlanner::clear()
    {
        ob::Planner::clear();
        best_.reset();
        bestCost_ = std::numeric_limits<double>::infinity();
        seedCost_ = std::numeric_limits<double>::infinity();
        iterations_ = 0;
        abandonedSeeds_ = 0;
        globalSeed_.reset();
        globalSeedProblem_.reset();
    }

    struct LocalPursuitPlanner::SolveContext
    {
        const ob::PlannerTerminationCondition &ptc;
        ob::OptimizationObjectivePtr objective;
        ob::ProblemDefinitionPtr seedProblem;  ///< the seed planners' own, so that only this planner's paths reach
                                               ///< pdef_
        std::optional<LocalPursuit> pursuit;   ///< pursuit_'s options, its iteration callback offering each path
        bool satisfied{false};                 ///< the objective is satisfied (set by the iteration callback)
    };

    ob::PlannerStatus LocalPursuitPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        SolveContext context{ptc,
                             pdef_->hasOptimizationObjective() ?
                                 pdef_->getOptimizationObjective() :
                                 std::make_shared<ob::PathLengthOptimizationObjective>(si_),
                             std::make_shared<ob::ProblemDefinition>(si_), std::nullopt, false};
        for (unsigned int i = 0; i < pdef_->getStartStateCount(); ++i)
            context.seedProblem->addStartState(pdef_->getStartState(i));
        context.seedProblem->setGoal(pdef_->getGoal());
        context.seedProblem->setOptimizationObjective(context.objective);
        // Every accepted pursuit iteration is reported as it comes; pursuit stops once the objective is met.
        LocalPursuit::Options options = pursuit_.options();
        const bool lengthObjective =
            dynamic_cast<const ob::PathLengthOptimizationObjective *>(context.objective.get()) != nullptr;
        options.iterationCallback = [this, &context, lengthObjective](const og::PathGeometric &path) {
            context.satisfied = offer(path, context.objective);
            const bool hopeless = abandonHopelessSeeds_ && lengthObjective && seedIsHopeless(path.length());
            return context.satisfied || hopeless ? CallbackReturn::STOP : CallbackReturn::CONTINUE;
        };
        context.pursuit.emplace(si_, options);
        const bool informed = seedPlanner_ != "rrtstar";
        if (globalSeeds() && informed && !informedSamplingSupported(si_->getStateSpace()))
        {
            OMPL_WARN("%s: the seed planner %s samples informed sets, which OMPL supports only on R^n, SE(2) and "
                      "SE(3), not on space '%s'; seeding with RRTConnect instead",
                      getName().c_str(), seedPlanner_.c_str(), si_->getStateSpace()->getName().c_str());
            solveWithFreshSeeds(context, "rrtconnect");
        }
        else if (globalSeeds())
        {
            try
            {
                solveWithGlobalSeeds(context);
            }
            catch (const ompl::Exception &e)
            {
                // E.g. Informed RRT*'s sampler supports only R^n, SE(2) and SE(3).
                OMPL_WARN("%s: the seed planner %s failed on this problem (%s); seeding with RRTConnect instead",
                          getName().c_str(), seedPlanner_.c_str(), e.what());
                globalSeed_.reset();
                globalSeedProblem_.reset();
                if (!context.satisfied)
                    solveWithFreshSeeds(context, "rrtconnect");
            }
        }
        else
            solveWithFreshSeeds(context, seedPlanner_);
        if (!best_)
            return ob::PlannerStatus::TIMEOUT;
        OMPL_INFORM("%s: best cost %f after %u seed paths", getName().c_str(), bestCost_.load(), iterations_.load());
        return ob::PlannerStatus::EXACT_SOLUTION;
    }

    bool LocalPursuitPlanner::pursueSeed(og::PathGeometric path, SolveContext &context)
    {
        seedCost_ = std::min(seedCost_.load(), path.cost(context.objective).value());
        bestBeforeSeed_ = bestCost_;
        // The seed is a solution already: report it at once, then the pursued path when it is better.
        if (offer(path, context.objective))
            return true;
        if (simplifySeed_)
            og::PathSimplifier(si_, pdef_->getGoal()).simplifyMax(path);
        seedLengths_ = {path.length()};
        const LocalPursuit::Summary summary = context.pursuit->optimize(path, context.ptc);
        ++iterations_;
        if (summary.termination == LocalPursuit::Termination::CALLBACK_STOP && !context.satisfied)
            ++abandonedSeeds_;
        return context.satisfied || offer(path, context.objective);
    }

    bool LocalPursuitPlanner::seedIsHopeless(double length)
    {
        seedLengths_.push_back(length);
        const std::size_t k = seedLengths_.size() - 1;  // accepted iterations on this seed
        if (k < 3)  // the first iteration's gain comes from reshaping the seed: it predicts nothing
            return false;
        const double previousGain = 1.0 - seedLengths_[k - 1] / seedLengths_[k - 2];
        const double lastGain = 1.0 - seedLengths_[k] / seedLengths_[k - 1];
        return length * (1.0 - detail::extrapolatedRemainingGain(previousGain, lastGain)) >= bestBeforeSeed_;
    }

    void LocalPursuitPlanner::solveWithFreshSeeds(SolveContext &context, const std::string &seedPlanner)
    {
        while (!context.ptc)
            if (pursueFreshSeed(seedPlanner, context) != FreshSeed::PURSUED)
                break;
    }

    LocalPursuitPlanner::FreshSeed LocalPursuitPlanner::pursueFreshSeed(const std::string &seedPlanner,
                                                                        SolveContext &context)
    {
        ob::PlannerPtr seed = makePlanner(seedPlanner, si_);
        seed->setProblemDefinition(context.seedProblem);
        seed->setup();
        context.seedProblem->clearSolutionPaths();
        if (seed->solve(context.ptc) != ob::PlannerStatus::EXACT_SOLUTION)
            return FreshSeed::NOT_FOUND;
        return pursueSeed(*context.seedProblem->getSolutionPath()->as<og::PathGeometric>(), context) ?
                   FreshSeed::SATISFIED :
                   FreshSeed::PURSUED;
    }

    void LocalPursuitPlanner::solveWithGlobalSeeds(SolveContext &context)
    {
        // The seed planner and its tree live on across solve() calls while the problem is the same.
        bool sameProblem = globalSeed_ && globalSeedProblem_->getGoal() == pdef_->getGoal() &&
                           globalSeedProblem_->getStartStateCount() == pdef_->getStartStateCount();
        for (unsigned int i = 0; sameProblem && i < pdef_->getStartStateCount(); ++i)
            sameProblem = si_->equalStates(globalSeedProblem_->getStartState(i), pdef_->getStartState(i));
        if (!sameProblem)
        {
            globalSeedCost_ = std::numeric_limits<double>::infinity();
            globalSeedProblem_ = context.seedProblem;
            globalSeed_ = makePlanner(seedPlanner_, si_);
            globalSeed_->setProblemDefinition(globalSeedProblem_);
            globalSeed_->setup();
        }
        globalSeedProblem_->setOptimizationObjective(context.objective);
        // A first path as fast as RRTConnect finds one, pursued at once, then the global search.
        if (quickFirstSeed_ && !best_ && pursueFreshSeed("rrtconnect", context) == FreshSeed::SATISFIED)
            return;
        while (!context.ptc)
        {
            globalSeedProblem_->clearSolutionPaths();
            const ob::PlannerStatus status = globalSeed_->solve(
                ob::plannerOrTerminationCondition(context.ptc, ob::timedPlannerTerminationCondition(seedSlice_)));
            if (status != ob::PlannerStatus::EXACT_SOLUTION && status != ob::PlannerStatus::APPROXIMATE_SOLUTION &&
                status != ob::PlannerStatus::TIMEOUT)
            {
                OMPL_ERROR("%s: the seed planner %s stopped: %s", getName().c_str(), globalSeed_->getName().c_str(),
                           status.asString().c_str());
                break;
            }
            if (!globalSeedProblem_->hasExactSolution())
                continue;
            const og::PathGeometric &found = *globalSeedProblem_->getSolutionPath()->as<og::PathGeometric>();
            // Only a better solution is worth pursuing: pursuit of the same one would give the same path.
            const ob::Cost cost = found.cost(context.objective);
            if (!context.objective->isCostBetterThan(cost, ob::Cost(globalSeedCost_)))
                continue;
            globalSeedCost_ = cost.value();
            if (pursueSeed(found, context))
                break;
        }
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
