#include "ompl_ext/environment/EnvironmentLoader.h"

#include <filesystem>

namespace ompl_ext::environment
{
    Environment loadEnvironment(const std::string &file)
    {
        const std::string extension = std::filesystem::path(file).extension().string();
        if (extension == ".yaml" || extension == ".yml")
            return loadYamlEnvironment(file);
        if (extension == ".cfg")
            return loadOmplAppConfig(file);
        throw EnvironmentError(file, 0, "file", "unknown extension '" + extension + "' (expected .yaml, .yml or .cfg)");
    }
}  // namespace ompl_ext::environment
