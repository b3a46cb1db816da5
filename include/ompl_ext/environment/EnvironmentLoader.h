#ifndef OMPL_EXT_ENVIRONMENT_ENVIRONMENT_LOADER_
#define OMPL_EXT_ENVIRONMENT_ENVIRONMENT_LOADER_

#include "ompl_ext/environment/Environment.h"

#include <string>

namespace ompl_ext::environment
{
    /** \brief Load a problem: `.yaml`/`.yml` with loadYamlEnvironment, `.cfg` with loadOmplAppConfig. Throws
        EnvironmentError naming file, line and key on any problem. */
    Environment loadEnvironment(const std::string &file);

    /** \brief The YAML format of DESIGN §4 (see environments/README.md). Unknown keys, wrong types, missing
        fields and unreadable meshes are errors naming file, line and key. Paths in the file are relative to
        its directory. */
    Environment loadYamlEnvironment(const std::string &file);

    /** \brief An OMPL.app planar benchmark file (`[problem]` with world, robot, start.x/y/theta,
        goal.x/y/theta, volume.min/max.x/y; `[benchmark]` and `[planner]` are accepted and ignored). The meshes
        (e.g. the .dae files of OMPL.app resources/2D) are read with Assimp. SE(2), certified motion checking. 3D
        problems (start.z, start.axis.*) are rejected. */
    Environment loadOmplAppConfig(const std::string &file);

    /** \brief Write \e environment as YAML that loadYamlEnvironment reads back. Mesh robots and obstacles are
        written as their source file (relative to \e file's directory when below it). */
    void saveYamlEnvironment(const Environment &environment, const std::string &file);
}  // namespace ompl_ext::environment

#endif
