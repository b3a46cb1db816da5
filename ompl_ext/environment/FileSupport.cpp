#include "FileSupport.h"

#include "ompl_ext/collision/MeshLoader.h"
#include "ompl_ext/environment/Environment.h"

#include <charconv>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace ompl_ext::environment::detail
{
    namespace fs = std::filesystem;

    std::string existingFileNamedIn(const std::string &file, const std::string &name)
    {
        fs::path path(name);
        if (path.is_relative())
            path = fs::path(file).parent_path() / path;
        std::error_code error;
        const bool exists = fs::exists(path, error);
        if (error)
            throw std::runtime_error("file '" + path.string() + "' cannot be looked up: " + error.message());
        if (!exists)
            throw std::runtime_error("file '" + path.string() + "' does not exist");
        return path.string();
    }

    collision::TriangleMesh meshNamedIn(const std::string &file, const std::string &name)
    {
        return collision::loadMesh(existingFileNamedIn(file, name));
    }

    std::optional<double> parseNumber(const std::string &text)
    {
        const char *begin = text.data();
        const char *end = begin + text.size();
        if (begin != end && *begin == '+' && end - begin > 1 && begin[1] != '-' && begin[1] != '+')
            ++begin;  // from_chars takes no '+'
        double value = 0.0;
        const auto [stop, error] = std::from_chars(begin, end, value);
        if (error != std::errc() || stop != end || begin == end)
            return std::nullopt;
        return value;
    }

    std::string formatNumber(double value)
    {
        std::ostringstream out;
        out << value;
        return out.str();
    }

    std::optional<std::string> resolutionProblem(double resolution)
    {
        if (resolution >= kMinResolution && resolution < 1.0)
            return std::nullopt;
        return "must be in [" + formatNumber(kMinResolution) + ", 1) (OMPL's longest valid segment fraction), got " +
               formatNumber(resolution);
    }

    std::string trim(const std::string &text)
    {
        const auto first = text.find_first_not_of(" \t\r");
        const auto last = text.find_last_not_of(" \t\r");
        return first == std::string::npos ? "" : text.substr(first, last - first + 1);
    }
}  // namespace ompl_ext::environment::detail
