#ifndef OMPL_EXT_ARM_MOTION_BENCH_MAKER_PROBLEM_
#define OMPL_EXT_ARM_MOTION_BENCH_MAKER_PROBLEM_

#include "ompl_ext/arm/ArmScene.h"
#include "ompl_ext/arm/SphereArm.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ompl_ext::arm
{
    /** \brief One MotionBenchMaker problem: a MoveIt motion plan request (requestNNNN.yaml) and the planning scene
        beside it (sceneNNNN.yaml, same number, same folder), read as VAMP reads them: the start is the request's
        `start_state.joint_state` and the goal its first goal constraint's `joint_constraints`, each taken by joint
        name in the arm's joint order. */
    struct MotionBenchMakerProblem
    {
        std::string requestFile;          ///< requestNNNN.yaml
        std::string sceneFile;            ///< sceneNNNN.yaml beside it
        std::vector<double> start;        ///< joint angles in the arm's joint order
        std::vector<double> goal;         ///< joint angles in the arm's joint order
        std::shared_ptr<ArmScene> scene;  ///< the scene's obstacles

        /** \brief Reads \e requestFile and its scene for \e arm. Throws environment::EnvironmentError naming the file,
            the line and the key for a file that cannot be read or parsed, a request file not named requestNNNN.yaml,
            a missing key, or an arm joint the start or goal does not give. */
        static MotionBenchMakerProblem load(const std::string &requestFile, const SphereArm &arm);

        /** \brief NNNN if \e file (a path) is named requestNNNN.yaml (one or more digits), else nothing. */
        static std::optional<std::string> requestNumber(const std::string &file);
    };
}  // namespace ompl_ext::arm

#endif
