// Links ompl_ext::arm: a bundled MotionBenchMaker request loads and its start is valid under the certified check.
#include <ompl_ext/arm/MotionBenchMakerSetup.h>

#include <iostream>

int main(int argc, char **argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: consumer requestNNNN.yaml\n";
        return 2;
    }
    const auto setup = ompl_ext::arm::makeMotionBenchMakerSetup(argv[1]).makeSimpleSetup();
    const auto si = setup->getSpaceInformation();
    const bool valid = si->isValid(setup->getProblemDefinition()->getStartState(0));
    std::cout << argv[1] << ": start valid " << valid << "\n";
    return valid ? 0 : 1;
}
