// libFuzzer target: an environment YAML file, loaded, turned into a SimpleSetup, its initial path read.
#include "FuzzSupport.h"

#include "ompl_ext/environment/EnvironmentLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string file = ompl_ext::fuzz::writeInput(data, size, "input.yaml");
    ompl_ext::fuzz::expectNamedErrors(file, [&] {
        const ompl_ext::environment::Environment env = ompl_ext::environment::loadEnvironment(file);
        const auto setup = env.makeSimpleSetup();
        if (!env.initialPath.empty())
            env.loadInitialPath(setup->getSpaceInformation());
    });
    return 0;
}
