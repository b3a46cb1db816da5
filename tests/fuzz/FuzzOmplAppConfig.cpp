// libFuzzer target: an OMPL.app .cfg problem (its meshes: those of tests/data), loaded and turned into a
// SimpleSetup.
#include "FuzzSupport.h"

#include "ompl_ext/environment/EnvironmentLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string file = ompl_ext::fuzz::writeInput(data, size, "input.cfg");
    ompl_ext::fuzz::expectNamedErrors(file, [&] { ompl_ext::environment::loadEnvironment(file).makeSimpleSetup(); });
    return 0;
}
