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

    /** \brief An OMPL.app planar problem file, read as OMPL.app reads it. `[problem]`: name, world, robot,
        start.x/y/theta, goal.x/y/theta, volume.min/max.x/y (default: the world's bounding box), objective
        (`length` only) and objective.threshold; `[benchmark]`: time_limit, mem_limit, run_count (kept in
        Environment::benchmark); `[planner]` lines are accepted and ignored. Meshes are imported as OMPL.app does
        (collision::loadMesh) and the robot is shifted by the mean of its vertices in x and y, as OMPL.app does for
        2D problems, so the file's poses mean what they mean there. SE(2), OMPL's discrete motion check at OMPL's
        default resolution, no clearance margin. Kinematic and dynamic car problems (`control = ...`) and 3D
        problems (start.z, start.axis.*, volume.*.z) are rejected with an error naming the key. */
    Environment loadOmplAppConfig(const std::string &file);

    /** \brief Write \e environment as YAML that loadYamlEnvironment reads back. Mesh robots and obstacles are
        written as their source file (relative to \e file's directory when below it). */
    void saveYamlEnvironment(const Environment &environment, const std::string &file);
}  // namespace ompl_ext::environment

#endif
