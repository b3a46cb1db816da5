#ifndef OMPL_EXT_ENVIRONMENT_FILE_SUPPORT_
#define OMPL_EXT_ENVIRONMENT_FILE_SUPPORT_

#include "ompl_ext/collision/Shapes.h"

#include <optional>
#include <string>

/* What the environment readers (YAML and OMPL.app .cfg) share; not installed. Each throws std::runtime_error with
   a message the reader turns into an EnvironmentError at its own line and key. */
namespace ompl_ext::environment::detail
{
    /** The full path of \e name as written in \e file: relative names are relative to \e file's directory. Throws
        if that file does not exist or cannot be looked up (e.g. a name too long for the file system). */
    std::string existingFileNamedIn(const std::string &file, const std::string &name);

    /** The mesh \e name names in \e file (see existingFileNamedIn), imported as collision::loadMesh does. */
    collision::TriangleMesh meshNamedIn(const std::string &file, const std::string &name);

    /** The number \e text spells out in full: decimal or scientific notation with an optional sign ("inf" and
        "nan" too, which the caller rejects as not finite); nothing if \e text is not such a number. */
    std::optional<double> parseNumber(const std::string &text);

    /** What is wrong with \e resolution as OMPL's longest valid segment fraction (outside [kMinResolution, 1)), or
        nothing. */
    std::optional<std::string> resolutionProblem(double resolution);

    /** \e value as a message prints it: 6 significant digits, in scientific notation when tiny or huge. */
    std::string formatNumber(double value);

    /** \e text without leading and trailing spaces, tabs and carriage returns. */
    std::string trim(const std::string &text);
}  // namespace ompl_ext::environment::detail

#endif
