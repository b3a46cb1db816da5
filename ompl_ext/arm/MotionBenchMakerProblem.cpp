#include "ompl_ext/arm/MotionBenchMakerProblem.h"

#include "ompl_ext/environment/Environment.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>

namespace ompl_ext::arm
{
    using environment::EnvironmentError;

    namespace
    {
        [[noreturn]] void fail(const std::string &file, const YAML::Node &node, const std::string &key,
                               const std::string &problem)
        {
            throw EnvironmentError(file, std::max(1, node.Mark().line + 1), key, problem);
        }

        YAML::Node child(const std::string &file, const YAML::Node &parent, const std::string &name,
                         const std::string &key)
        {
            if (!parent.IsMap() || !parent[name])
                fail(file, parent, key, "missing");
            return parent[name];
        }

        double angle(const std::string &file, const YAML::Node &node, const std::string &key)
        {
            double value = 0.0;
            if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
                fail(file, node, key, "must be a finite number");
            return value;
        }
    }  // namespace

    MotionBenchMakerProblem MotionBenchMakerProblem::load(const std::string &requestFile, const SphereArm &arm)
    {
        namespace fs = std::filesystem;
        MotionBenchMakerProblem problem;
        problem.requestFile = requestFile;
        std::smatch number;
        const std::string name = fs::path(requestFile).filename().string();
        if (!std::regex_match(name, number, std::regex("request([0-9]+)\\.yaml")))
            throw EnvironmentError(requestFile, 0, "file", "a MotionBenchMaker request is named requestNNNN.yaml");
        problem.sceneFile = (fs::path(requestFile).parent_path() / ("scene" + number[1].str() + ".yaml")).string();

        YAML::Node root;
        try
        {
            root = YAML::LoadFile(requestFile);
        }
        catch (const YAML::BadFile &)
        {
            throw EnvironmentError(requestFile, 0, "file", "cannot be read");
        }
        catch (const YAML::Exception &e)
        {
            throw EnvironmentError(requestFile, e.mark.line + 1, "yaml", e.msg);
        }
        const YAML::Node jointState = child(requestFile, child(requestFile, root, "start_state", "start_state"),
                                            "joint_state", "start_state.joint_state");
        const YAML::Node names = child(requestFile, jointState, "name", "start_state.joint_state.name");
        const YAML::Node positions = child(requestFile, jointState, "position", "start_state.joint_state.position");
        if (!names.IsSequence() || !positions.IsSequence() || names.size() != positions.size())
            fail(requestFile, jointState, "start_state.joint_state",
                 "name and position must be lists of the same length");
        const YAML::Node goals = child(requestFile, root, "goal_constraints", "goal_constraints");
        if (!goals.IsSequence() || goals.size() == 0)
            fail(requestFile, goals, "goal_constraints", "must be a non-empty list");
        const YAML::Node constraints =
            child(requestFile, goals[0], "joint_constraints", "goal_constraints[0].joint_constraints");
        if (!constraints.IsSequence())
            fail(requestFile, constraints, "goal_constraints[0].joint_constraints", "must be a list");

        for (const SphereArm::Joint &joint : arm.joints())
        {
            bool inStart = false;
            for (std::size_t i = 0; i < names.size() && !inStart; ++i)
                if (names[i].IsScalar() && names[i].Scalar() == joint.name)
                {
                    problem.start.push_back(angle(requestFile, positions[i],
                                                  "start_state.joint_state.position[" + std::to_string(i) + "]"));
                    inStart = true;
                }
            if (!inStart)
                fail(requestFile, names, "start_state.joint_state.name", "joint '" + joint.name + "' is missing");
            bool inGoal = false;
            for (std::size_t i = 0; i < constraints.size() && !inGoal; ++i)
            {
                const std::string key = "goal_constraints[0].joint_constraints[" + std::to_string(i) + "]";
                const YAML::Node jointName = child(requestFile, constraints[i], "joint_name", key + ".joint_name");
                if (jointName.IsScalar() && jointName.Scalar() == joint.name)
                {
                    problem.goal.push_back(angle(requestFile,
                                                 child(requestFile, constraints[i], "position", key + ".position"),
                                                 key + ".position"));
                    inGoal = true;
                }
            }
            if (!inGoal)
                fail(requestFile, constraints, "goal_constraints[0].joint_constraints",
                     "joint '" + joint.name + "' is missing");
        }
        problem.scene = ArmScene::fromMoveItScene(problem.sceneFile);
        return problem;
    }
}  // namespace ompl_ext::arm
