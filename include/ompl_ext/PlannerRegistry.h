#ifndef OMPL_EXT_PLANNER_REGISTRY_
#define OMPL_EXT_PLANNER_REGISTRY_

#include <ompl/base/Planner.h>

#include <functional>
#include <string>
#include <vector>

namespace ompl_ext
{
    /** \brief A geometric planner known by a short name, as the command-line tools, the benchmark harness and
        LocalPursuitPlanner's seed_planner parameter name it. */
    struct RegisteredPlanner
    {
        std::string name;                   ///< short name, e.g. "rrtconnect"
        std::string displayName;            ///< the planner's own name, as in OMPL's logs, e.g. "RRTConnect"
        bool asymptoticallyOptimal{false};  ///< true for RRT*, BIT*, AORRTC, ...: its cost converges to the optimum
        std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)> make;  ///< a new instance
    };

    /** \brief Every registered planner, in a fixed order: RRTConnect, RRT, RRT*, Informed RRT*, BIT*, ABIT*,
        AIT*, AORRTC, PRM, LazyPRM, EST, KPIECE1 and LocalPursuitPlanner ("localpursuit"). */
    const std::vector<RegisteredPlanner> &registeredPlanners();

    /** \brief The planner named \e name, built on \e si. Throws std::invalid_argument naming the known names. */
    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /** \brief The entry named \e name; throws std::invalid_argument naming the known names. */
    const RegisteredPlanner &registeredPlanner(const std::string &name);

    /** \brief The short names of the registered planners \e include accepts (all by default), in registry order. */
    std::vector<std::string> plannerNames(const std::function<bool(const RegisteredPlanner &)> &include = {});
}  // namespace ompl_ext

#endif
