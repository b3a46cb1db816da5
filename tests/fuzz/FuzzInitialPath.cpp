// libFuzzer target: an initial-path file (OMPL printAsMatrix rows) of a fixed SE(2) problem.
#include "FuzzSupport.h"

#include "ompl_ext/environment/EnvironmentLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const std::string problem = [] {
        const std::string text = "space: {type: se2, bounds: {low: [0, 0], high: [10, 10]}}\n"
                                 "robot: {type: box, size: [1, 0.5]}\n"
                                 "obstacles:\n  - {type: box, center: [5, 5], size: [2, 2]}\n"
                                 "start: [1, 1, 0]\ngoal: [9, 9, 0]\ninitial_path: input.path\n";
        return ompl_ext::fuzz::writeInput(reinterpret_cast<const std::uint8_t *>(text.data()), text.size(),
                                          "path_problem.yaml");
    }();
    ompl_ext::fuzz::writeInput(data, size, "input.path");
    static const ompl_ext::environment::Environment env = ompl_ext::environment::loadEnvironment(problem);
    static const auto setup = env.makeSimpleSetup();
    ompl_ext::fuzz::expectNamedErrors(problem, [&] { env.loadInitialPath(setup->getSpaceInformation()); });
    return 0;
}
