#include "ompl_ext/arm/MotionBenchMakerSetup.h"

#include "ompl_ext/environment/Environment.h"

#include <ompl/base/ScopedState.h>

#include <filesystem>
#include <stdexcept>

namespace ompl_ext::arm
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace fs = std::filesystem;

    bool isMotionBenchMakerRequest(const std::string &file)
    {
        return MotionBenchMakerProblem::requestNumber(file).has_value();
    }

    ArmMotionCheck armMotionCheckNamed(const std::string &name)
    {
        if (name == "certified" || name == "strict" || name == "file")
            return ArmMotionCheck::CERTIFIED;
        if (name == "discrete")
            return ArmMotionCheck::DISCRETE;
        throw std::invalid_argument("motion check '" + name + "': an arm is checked 'certified' or 'discrete'");
    }

    const char *toString(ArmMotionCheck check)
    {
        return check == ArmMotionCheck::CERTIFIED ? "certified" : "discrete";
    }

    std::string unsoundCheckWarning(ArmMotionCheck check)
    {
        if (check == ArmMotionCheck::CERTIFIED)
            return "";
        return "warning: the discrete check (" + std::to_string(static_cast<int>(ArmSetupOptions{}.samplesPerUnit)) +
               " samples per unit of joint-space distance) is not sound: a motion it accepts may collide between its "
               "samples";
    }

    MotionBenchMakerSetup makeMotionBenchMakerSetup(const std::string &request,
                                                    const MotionBenchMakerSetupOptions &options)
    {
        const fs::path folder = fs::path(request).parent_path();
        MotionBenchMakerSetup out;
        out.arm = SphereArm::fromUrdf(
            options.urdf.empty() ? (folder.parent_path() / "panda_spherized.urdf").string() : options.urdf,
            options.srdf.empty() ? (folder.parent_path() / "panda.srdf").string() : options.srdf);
        out.problem = MotionBenchMakerProblem::load(request, *out.arm);
        const double closest = armEndpointClearance(out.arm, out.problem.scene, out.problem.start, out.problem.goal);
        if (!(closest > 0.0))
            throw environment::EnvironmentError(request, 0, "start_state",
                                                "the start or the goal is in collision under the arm's spheres");
        out.margin = options.margin ?
                         *options.margin :
                         *armProblemMargin(out.arm, out.problem.scene, out.problem.start, out.problem.goal);
        if (out.margin > closest)
            throw environment::EnvironmentError(request, 0, "start_state",
                                                "the start or the goal is closer than the margin to a collision");
        out.motionCheck = options.motionCheck;
        out.name =
            folder.filename().string() + "_" + fs::path(request).stem().string().substr(std::string("request").size());
        return out;
    }

    og::SimpleSetupPtr MotionBenchMakerSetup::makeSimpleSetup() const
    {
        ArmSetupOptions options;
        options.margin = margin;
        options.motionCheck = motionCheck;
        auto setup = std::make_shared<og::SimpleSetup>(makeArmSpaceInformation(arm, problem.scene, options));
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        ob::ScopedState<> start(si), goal(si);
        for (unsigned int j = 0; j < si->getStateDimension(); ++j)
        {
            start[j] = problem.start[j];
            goal[j] = problem.goal[j];
        }
        setup->setStartAndGoalStates(start, goal);
        setup->setup();
        return setup;
    }
}  // namespace ompl_ext::arm
