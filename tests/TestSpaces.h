#ifndef OMPL_EXT_TESTS_TEST_SPACES_
#define OMPL_EXT_TESTS_TEST_SPACES_

#include "ompl_ext/spaces/CurveBoundsMotionValidator.h"
#include "ompl_ext/spaces/DubinsStateSpace.h"
#include "ompl_ext/spaces/SphereStateSpace.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <cstring>
#include <string>
#include <vector>

namespace ompl_ext::test
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    /** True if \e a and \e b hold the same number of states with bit-identical coordinates (NaN equals NaN; 0 and
        −0 differ): "unchanged" and "the same as another run" in the strictest sense. */
    inline bool identicalStates(const ob::SpaceInformationPtr &si, const og::PathGeometric &a,
                                const og::PathGeometric &b)
    {
        if (a.getStateCount() != b.getStateCount())
            return false;
        std::vector<double> x, y;
        for (std::size_t i = 0; i < a.getStateCount(); ++i)
        {
            si->getStateSpace()->copyToReals(x, a.getState(i));
            si->getStateSpace()->copyToReals(y, b.getState(i));
            if (x.size() != y.size() || std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) != 0)
                return false;
        }
        return true;
    }

    /** The obstacle-free spaces every optimiser test runs on. */
    inline const std::vector<std::string> &spaceNames()
    {
        static const std::vector<std::string> names{"r2", "s2", "se2", "dubins", "reedsshepp", "se3"};
        return names;
    }

    /** A state space by name; planar ones have bounds [-5, 15]² (random states are drawn from [0, 10]²), SE(3)
        [-5, 15]³. */
    inline ob::StateSpacePtr makeSpace(const std::string &name)
    {
        ob::RealVectorBounds bounds(2);
        bounds.setLow(-5.0);
        bounds.setHigh(15.0);
        if (name == "r2")
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            space->setBounds(bounds);
            return space;
        }
        if (name == "s2")
            return std::make_shared<spaces::SphereStateSpace>();
        if (name == "se3")
        {
            ob::RealVectorBounds box(3);
            box.setLow(-5.0);
            box.setHigh(15.0);
            auto space = std::make_shared<ob::SE3StateSpace>();
            space->setBounds(box);
            return space;
        }
        std::shared_ptr<ob::SE2StateSpace> space;
        if (name == "se2")
            space = std::make_shared<ob::SE2StateSpace>();
        else if (name == "dubins")
            space = std::make_shared<spaces::DubinsStateSpace>(1.0);
        else if (name == "reedsshepp")
            space = std::make_shared<spaces::ReedsSheppStateSpace>(1.0);
        else
            throw std::invalid_argument("unknown test space " + name);
        space->setBounds(bounds);
        return space;
    }

    /** Space information whose validity is "inside the bounds", with the space's own motion validator. */
    inline ob::SpaceInformationPtr makeSpaceInformation(const std::string &name)
    {
        auto si = std::make_shared<ob::SpaceInformation>(makeSpace(name));
        const ob::SpaceInformation *raw = si.get();
        si->setStateValidityChecker([raw](const ob::State *s) { return raw->satisfiesBounds(s); });
        if (name == "dubins")
            si->setMotionValidator(std::make_shared<spaces::CurveBoundsMotionValidator>(
                si, std::make_shared<ob::DubinsMotionValidator>(si)));
        else if (name == "reedsshepp")
            si->setMotionValidator(std::make_shared<spaces::CurveBoundsMotionValidator>(
                si, std::make_shared<ob::ReedsSheppMotionValidator>(si)));
        si->setup();
        return si;
    }

    /** A random state; planar spaces draw positions from [0, 10]², SE(3) from [0, 10]³ with a uniform rotation. */
    inline void randomState(const ob::SpaceInformationPtr &si, ompl::RNG &rng, ob::State *state)
    {
        const ob::StateSpacePtr &space = si->getStateSpace();
        if (dynamic_cast<spaces::SphereStateSpace *>(space.get()) != nullptr)
        {
            state->as<spaces::SphereStateSpace::StateType>()->setXYZ(rng.gaussian01(), rng.gaussian01(),
                                                                     rng.gaussian01());
            return;
        }
        if (space->getType() == ob::STATE_SPACE_SE3)
        {
            auto *se3 = state->as<ob::SE3StateSpace::StateType>();
            se3->setXYZ(rng.uniformReal(0.0, 10.0), rng.uniformReal(0.0, 10.0), rng.uniformReal(0.0, 10.0));
            double q[4];
            rng.quaternion(q);
            se3->rotation().x = q[0];
            se3->rotation().y = q[1];
            se3->rotation().z = q[2];
            se3->rotation().w = q[3];
            return;
        }
        if (space->getType() == ob::STATE_SPACE_REAL_VECTOR)
        {
            auto *v = state->as<ob::RealVectorStateSpace::StateType>();
            v->values[0] = rng.uniformReal(0.0, 10.0);
            v->values[1] = rng.uniformReal(0.0, 10.0);
            return;
        }
        auto *se2 = state->as<ob::SE2StateSpace::StateType>();
        se2->setXY(rng.uniformReal(0.0, 10.0), rng.uniformReal(0.0, 10.0));
        se2->setYaw(rng.uniformReal(-M_PI, M_PI));
    }

    /** A valid path through \e waypoints random states (redrawn until every motion is valid). */
    inline og::PathGeometric randomPath(const ob::SpaceInformationPtr &si, ompl::RNG &rng, unsigned int waypoints)
    {
        og::PathGeometric path(si);
        ob::State *state = si->allocState();
        while (path.getStateCount() < waypoints)
        {
            randomState(si, rng, state);
            if (path.getStateCount() == 0 || si->checkMotion(path.getStates().back(), state))
                path.append(state);
        }
        si->freeState(state);
        return path;
    }
}  // namespace ompl_ext::test

#endif
