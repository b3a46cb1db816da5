#include "ompl_ext/arm/MotionBenchMakerProblem.h"

#include "YamlKeys.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace ompl_ext::arm
{
    using environment::EnvironmentError;

    std::optional<std::string> MotionBenchMakerProblem::requestNumber(const std::string &file)
    {
        const std::string name = std::filesystem::path(file).filename().string();
        const std::string prefix = "request", suffix = ".yaml";
        if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
            return std::nullopt;
        const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
        if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
            return std::nullopt;
        return digits;
    }

    MotionBenchMakerProblem MotionBenchMakerProblem::load(const std::string &requestFile, const SphereArm &arm)
    {
        namespace fs = std::filesystem;
        MotionBenchMakerProblem problem;
        problem.requestFile = requestFile;
        const std::optional<std::string> number = requestNumber(requestFile);
        if (!number)
            throw EnvironmentError(requestFile, 0, "file", "a MotionBenchMaker request is named requestNNNN.yaml");
        problem.sceneFile = (fs::path(requestFile).parent_path() / ("scene" + *number + ".yaml")).string();

        const detail::YamlKeys keys(requestFile);
        const YAML::Node root = keys.load();
        const YAML::Node jointState =
            keys.child(keys.child(root, "start_state", "start_state"), "joint_state", "start_state.joint_state");
        const YAML::Node names = keys.child(jointState, "name", "start_state.joint_state.name");
        const YAML::Node positions = keys.child(jointState, "position", "start_state.joint_state.position");
        if (!names.IsSequence() || !positions.IsSequence() || names.size() != positions.size())
            keys.fail(jointState, "start_state.joint_state", "name and position must be lists of the same length");
        const YAML::Node goals = keys.child(root, "goal_constraints", "goal_constraints");
        if (!goals.IsSequence() || goals.size() == 0)
            keys.fail(goals, "goal_constraints", "must be a non-empty list");
        const YAML::Node constraints =
            keys.child(goals[0], "joint_constraints", "goal_constraints[0].joint_constraints");
        if (!constraints.IsSequence())
            keys.fail(constraints, "goal_constraints[0].joint_constraints", "must be a list");

        for (const SphereArm::Joint &joint : arm.joints())
        {
            bool inStart = false;
            for (std::size_t i = 0; i < names.size() && !inStart; ++i)
                if (names[i].IsScalar() && names[i].Scalar() == joint.name)
                {
                    problem.start.push_back(
                        keys.number(positions[i], "start_state.joint_state.position[" + std::to_string(i) + "]"));
                    inStart = true;
                }
            if (!inStart)
                keys.fail(names, "start_state.joint_state.name", "joint '" + joint.name + "' is missing");
            bool inGoal = false;
            for (std::size_t i = 0; i < constraints.size() && !inGoal; ++i)
            {
                const std::string key = "goal_constraints[0].joint_constraints[" + std::to_string(i) + "]";
                const YAML::Node jointName = keys.child(constraints[i], "joint_name", key + ".joint_name");
                if (jointName.IsScalar() && jointName.Scalar() == joint.name)
                {
                    problem.goal.push_back(
                        keys.number(keys.child(constraints[i], "position", key + ".position"), key + ".position"));
                    inGoal = true;
                }
            }
            if (!inGoal)
                keys.fail(constraints, "goal_constraints[0].joint_constraints",
                          "joint '" + joint.name + "' is missing");
        }
        problem.scene = ArmScene::fromMoveItScene(problem.sceneFile);
        return problem;
    }
}  // namespace ompl_ext::arm
