#ifndef OMPL_EXT_ENVIRONMENT_ENVIRONMENT_LOADER_
#define OMPL_EXT_ENVIRONMENT_ENVIRONMENT_LOADER_

#include "ompl_ext/environment/Environment.h"

#include <string>

namespace ompl_ext::environment
{
    /** \brief Load a problem: `.yaml`/`.yml` with loadYamlEnvironment, `.cfg` with loadOmplAppConfig. Throws
        EnvironmentError naming file, line and key on any problem. */
    Environment loadEnvironment(const std::string &file);

    /** \brief The YAML format of docs/environments.md. Unknown keys, wrong types, missing
        fields and unreadable meshes are errors naming file, line and key. Paths in the file are relative to
        its directory. */
    Environment loadYamlEnvironment(const std::string &file);

    /** \brief An OMPL.app problem file (planar or 3D), read as OMPL.app reads it (docs/environments.md lists the
        keys). Meshes are imported as OMPL.app does (collision::loadMesh) and the robot is shifted by the mean of its
        vertices (in x and y for planar problems), so the file's poses mean what they mean there. Checked soundly by
        default: the strictest motion check (strictestMotionCheck(), certified for mesh robots) at the margin
        omplAppDefaultMargin(), with the automatic resolution; OMPL.app's own check (OMPL's discrete check at 1%,
        δ = 0, not sound) is chooseMotionCheck()'s "omplapp". Kinematic and dynamic car problems (`control = ...`)
        are rejected with an error naming the key, as are a start or goal in collision. */
    Environment loadOmplAppConfig(const std::string &file);

    /** \brief Write \e environment as YAML that loadYamlEnvironment reads back. Mesh robots and obstacles are
        written as their source file (relative to \e file's directory when below it). */
    void saveYamlEnvironment(const Environment &environment, const std::string &file);
}  // namespace ompl_ext::environment

#endif
