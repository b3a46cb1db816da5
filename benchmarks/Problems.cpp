#include "Problems.h"

#include "ompl_ext/spaces/CurveBoundsMotionValidator.h"
#include "ompl_ext/spaces/DubinsStateSpace.h"
#include "ompl_ext/spaces/SphereStateSpace.h"

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>

namespace ompl_ext::benchmarks
{
    namespace
    {
        /** Space information whose only constraint is the space's bounds. */
        ob::SpaceInformationPtr boundedSpaceInformation(const ob::StateSpacePtr &space)
        {
            auto si = std::make_shared<ob::SpaceInformation>(space);
            const ob::SpaceInformation *raw = si.get();
            si->setStateValidityChecker([raw](const ob::State *s) { return raw->satisfiesBounds(s); });
            return si;
        }

        ob::RealVectorBounds planarBounds(double lowX, double highX, double lowY, double highY)
        {
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0, lowX);
            bounds.setHigh(0, highX);
            bounds.setLow(1, lowY);
            bounds.setHigh(1, highY);
            return bounds;
        }

        Problem se2Like(const std::string &name, const std::shared_ptr<ob::SE2StateSpace> &space)
        {
            space->setBounds(planarBounds(-2.0, 6.0, -3.0, 4.0));
            auto si = boundedSpaceInformation(space);
            if (name == "dubins_open")
                si->setMotionValidator(std::make_shared<spaces::CurveBoundsMotionValidator>(
                    si, std::make_shared<ob::DubinsMotionValidator>(si)));
            si->setup();
            ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
            start->setXY(0.0, 0.0);
            start->setYaw(0.0);
            goal->setXY(3.75, 0.75);
            goal->setYaw(M_PI / 2.0);
            const double optimum = si->distance(start.get(), goal.get());
            return {name, si, start, goal, optimum, og::PathGeometric(si)};
        }
    }  // namespace

    Problem paperR2()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(planarBounds(-1.0, 5.0, -2.0, 3.0));
        auto si = boundedSpaceInformation(space);
        si->setup();
        og::PathGeometric initial(si);
        ob::ScopedState<> s(space);
        for (auto [x, y] : {std::pair{0.0, 0.0}, {0.5, 1.2}, {1.5, 1.6}, {2.5, 0.2}, {3.2, -0.4}, {3.75, 0.75}})
        {
            s[0] = x;
            s[1] = y;
            initial.append(s.get());
        }
        ob::ScopedState<> start(space), goal(space);
        start = initial.getState(0);
        goal = initial.getState(initial.getStateCount() - 1);
        return {"paper_r2", si, start, goal, std::hypot(3.75, 0.75), initial};
    }

    Problem paperS2()
    {
        auto space = std::make_shared<spaces::SphereStateSpace>();
        auto si = boundedSpaceInformation(space);
        si->setup();
        ob::ScopedState<spaces::SphereStateSpace> start(space), via(space), goal(space);
        start->setLongitudeColatitude(M_PI, M_PI / 2.0);
        via->setLongitudeColatitude(4.2, 1.1);
        goal->setLongitudeColatitude(0.55, 2.2);
        og::PathGeometric initial(si, start.get(), via.get());
        initial.append(goal.get());
        const double optimum = si->distance(start.get(), goal.get());
        return {"paper_s2", si, ob::ScopedState<>(start), ob::ScopedState<>(goal), optimum, initial};
    }

    Problem se2Open()
    {
        return se2Like("se2_open", std::make_shared<ob::SE2StateSpace>());
    }

    Problem dubinsOpen()
    {
        return se2Like("dubins_open", std::make_shared<ompl_ext::spaces::DubinsStateSpace>(0.5));
    }

    std::vector<Problem> openSpaceProblems()
    {
        return {paperR2(), paperS2(), se2Open(), dubinsOpen()};
    }
}  // namespace ompl_ext::benchmarks
