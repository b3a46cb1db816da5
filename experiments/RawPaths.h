// Raw planner paths for the benchmark programs that optimise given paths.
#ifndef OMPL_EXT_BENCHMARKS_RAW_PATHS_
#define OMPL_EXT_BENCHMARKS_RAW_PATHS_

#include "ompl_ext/PlannerRegistry.h"

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include <vector>

namespace ompl_ext::benchmarks
{
    /** \brief Up to \e count raw (unsimplified) RRTConnect paths of \e setup's problem, each planned afresh within
        \e seconds; attempts that find no exact solution are left out. */
    inline std::vector<ompl::geometric::PathGeometric> rawRrtConnectPaths(ompl::geometric::SimpleSetup &setup,
                                                                          unsigned int count, double seconds)
    {
        std::vector<ompl::geometric::PathGeometric> paths;
        for (unsigned int k = 0; k < count; ++k)
        {
            const ompl::base::PlannerPtr planner = makePlanner("rrtconnect", setup.getSpaceInformation());
            setup.getProblemDefinition()->clearSolutionPaths();
            planner->setProblemDefinition(setup.getProblemDefinition());
            planner->setup();
            if (planner->solve(seconds) == ompl::base::PlannerStatus::EXACT_SOLUTION)
                paths.push_back(*setup.getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>());
        }
        return paths;
    }
}  // namespace ompl_ext::benchmarks

#endif
