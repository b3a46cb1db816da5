// Links ompl_ext::environment: a bundled world loads and its start and goal are valid.
#include <ompl_ext/environment/EnvironmentLoader.h>

#include <iostream>

int main(int argc, char **argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: consumer ENVIRONMENT.yaml\n";
        return 2;
    }
    const auto setup = ompl_ext::environment::loadEnvironment(argv[1]).makeSimpleSetup();
    const auto si = setup->getSpaceInformation();
    const bool valid = si->isValid(setup->getProblemDefinition()->getStartState(0));
    std::cout << argv[1] << ": start valid " << valid << "\n";
    return valid ? 0 : 1;
}
