// Links ompl_ext::core only: local pursuit shortens a detour in an empty square to the straight segment.
#include <ompl_ext/LocalPursuit.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <iostream>

int main()
{
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
    space->setBounds(0.0, 10.0);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker([](const ompl::base::State *) { return true; });
    si->setup();
    ompl::geometric::PathGeometric path(si);
    for (const auto &[x, y] : {std::pair{1.0, 1.0}, {5.0, 9.0}, {9.0, 1.0}})
    {
        ompl::base::ScopedState<ompl::base::RealVectorStateSpace> state(space);
        state[0] = x;
        state[1] = y;
        path.append(state.get());
    }
    const auto summary = ompl_ext::LocalPursuit(si).optimize(path);
    std::cout << summary.briefReport() << "\n";
    return std::abs(path.length() - 8.0) < 1e-6 ? 0 : 1;
}
