#include "ompl_ext/PlannerRegistry.h"
#include "ompl_ext/LocalPursuitPlanner.h"

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <set>

namespace
{
    namespace ob = ompl::base;

    ob::SpaceInformationPtr plane()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 1.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    std::string errorOf(const std::function<void()> &call)
    {
        try
        {
            call();
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

// Every name builds the planner it says (OMPL's own name for it), names are unique, and the asymptotically
// optimal ones are those OMPL specifies as optimising.
TEST(PlannerRegistry, EveryNameBuildsThePlannerItNames)
{
    const ob::SpaceInformationPtr si = plane();
    std::set<std::string> names;
    for (const ompl_ext::RegisteredPlanner &entry : ompl_ext::registeredPlanners())
    {
        SCOPED_TRACE(entry.name);
        EXPECT_TRUE(names.insert(entry.name).second) << "duplicate name";
        const ob::PlannerPtr planner = ompl_ext::makePlanner(entry.name, si);
        ASSERT_NE(planner, nullptr);
        EXPECT_EQ(planner->getName(), entry.displayName);
        if (entry.asymptoticallyOptimal)
        {
            EXPECT_TRUE(planner->getSpecs().optimizingPaths);
        }
    }
    EXPECT_GE(names.size(), 12u);
}

// An unknown name is an error that lists the known ones; the seed planner accepts every registered planner but
// LocalPursuitPlanner itself and says which they are.
TEST(PlannerRegistry, UnknownNamesAreErrorsListingTheKnownOnes)
{
    const ob::SpaceInformationPtr si = plane();
    const std::string unknown = errorOf([&] { ompl_ext::makePlanner("astar", si); });
    EXPECT_NE(unknown.find("unknown planner 'astar'"), std::string::npos) << unknown;
    for (const std::string &name : ompl_ext::plannerNames())
        EXPECT_NE(unknown.find(name), std::string::npos) << unknown;

    ompl_ext::LocalPursuitPlanner planner(si);
    for (const ompl_ext::RegisteredPlanner &entry : ompl_ext::registeredPlanners())
    {
        const bool seed = entry.name != "localpursuit";
        const std::string error = errorOf([&] { planner.setSeedPlanner(entry.name); });
        EXPECT_EQ(error.empty(), seed) << entry.name << ": " << error;
        if (!seed)
        {
            EXPECT_NE(
                error.find(
                    "rrtconnect, rrt, rrtstar, informedrrtstar, bitstar, abitstar, aitstar, aorrtc, prm, lazyprm, "
                    "est, kpiece"),
                std::string::npos)
                << error;
        }
    }
}
