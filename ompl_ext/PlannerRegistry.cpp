#include "ompl_ext/PlannerRegistry.h"

#include "ompl_ext/AORRTC.h"
#include "ompl_ext/LocalPursuitPlanner.h"

#include "detail/JoinNames.h"

#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <stdexcept>

namespace ompl_ext
{
    namespace
    {
        template <typename Planner>
        RegisteredPlanner entry(const std::string &name, const std::string &displayName, bool asymptoticallyOptimal)
        {
            return {name, displayName, asymptoticallyOptimal,
                    [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<Planner>(si); }};
        }
    }  // namespace

    const std::vector<RegisteredPlanner> &registeredPlanners()
    {
        namespace og = ompl::geometric;
        static const std::vector<RegisteredPlanner> planners{
            entry<og::RRTConnect>("rrtconnect", "RRTConnect", false),
            entry<og::RRT>("rrt", "RRT", false),
            entry<og::RRTstar>("rrtstar", "RRTstar", true),
            entry<og::InformedRRTstar>("informedrrtstar", "InformedRRTstar", true),
            entry<og::BITstar>("bitstar", "BITstar", true),
            entry<og::ABITstar>("abitstar", "ABITstar", true),
            entry<og::AITstar>("aitstar", "AITstar", true),
            entry<AORRTC>("aorrtc", "AORRTC", true),
            entry<og::PRM>("prm", "PRM", false),
            entry<og::LazyPRM>("lazyprm", "LazyPRM", false),
            entry<og::EST>("est", "EST", false),
            entry<og::KPIECE1>("kpiece", "KPIECE1", false),
            entry<LocalPursuitPlanner>("localpursuit", "LocalPursuitPlanner", false)};
        return planners;
    }

    const RegisteredPlanner &registeredPlanner(const std::string &name)
    {
        for (const RegisteredPlanner &planner : registeredPlanners())
            if (planner.name == name)
                return planner;
        throw std::invalid_argument("unknown planner '" + name + "' (known: " + detail::joinNames(plannerNames()) +
                                    ")");
    }

    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si)
    {
        return registeredPlanner(name).make(si);
    }

    std::vector<std::string> plannerNames(const std::function<bool(const RegisteredPlanner &)> &include)
    {
        std::vector<std::string> names;
        for (const RegisteredPlanner &planner : registeredPlanners())
            if (!include || include(planner))
                names.push_back(planner.name);
        return names;
    }
}  // namespace ompl_ext
