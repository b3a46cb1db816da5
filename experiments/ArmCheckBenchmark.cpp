// Google Benchmark: one state check of the sphere-model Panda (59 spheres) in each bundled MotionBenchMaker scene,
// beside the forward kinematics it includes and the independent FCL re-check of the same states. States are drawn
// uniformly in the joint limits (seed 1), so some collide. Run: ompl_ext_arm_checks [--benchmark_format=json].
#include "ompl_ext/arm/ArmSetup.h"
#include "ompl_ext/arm/ArmValidityChecker.h"
#include "ompl_ext/arm/MotionBenchMakerProblem.h"

#include "ArmReference.h"

#include <benchmark/benchmark.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <string>
#include <vector>

namespace oa = ompl_ext::arm;
namespace ob = ompl::base;

namespace
{
    const std::string kPanda = std::string(OMPL_EXT_SOURCE_DIR) + "/environments/motionbenchmaker/panda/";
    const std::vector<std::string> kScenes{"bookshelf_small", "bookshelf_tall", "box", "table_pick",
                                           "table_under_pick"};
    constexpr std::size_t kStates = 1024;

    struct Setup
    {
        std::shared_ptr<oa::SphereArm> arm;
        oa::MotionBenchMakerProblem problem;
        ob::SpaceInformationPtr si;
        std::vector<ob::State *> states;
    };

    Setup setup(const std::string &scene)
    {
        Setup s;
        s.arm = oa::SphereArm::fromUrdf(kPanda + "panda_spherized.urdf", kPanda + "panda.srdf");
        s.problem = oa::MotionBenchMakerProblem::load(kPanda + scene + "/request0001.yaml", *s.arm);
        s.si = oa::makeArmSpaceInformation(s.arm, s.problem.scene);
        ompl::RNG rng(1);
        for (std::size_t i = 0; i < kStates; ++i)
        {
            ob::State *state = s.si->allocState();
            for (unsigned int j = 0; j < s.arm->dimension(); ++j)
                state->as<ob::RealVectorStateSpace::StateType>()->values[j] =
                    rng.uniformReal(s.arm->joints()[j].lower, s.arm->joints()[j].upper);
            s.states.push_back(state);
        }
        return s;
    }

    void isValid(benchmark::State &state, const std::string &scene)
    {
        const Setup s = setup(scene);
        const ob::StateValidityCheckerPtr checker = s.si->getStateValidityChecker();
        std::size_t i = 0, valid = 0;
        for (auto _ : state)
            valid += checker->isValid(s.states[i++ % kStates]);
        state.counters["valid_fraction"] = static_cast<double>(valid) / static_cast<double>(i);
    }

    void contactDistance(benchmark::State &state, const std::string &scene)
    {
        const Setup s = setup(scene);
        const auto checker = std::static_pointer_cast<oa::ArmValidityChecker>(s.si->getStateValidityChecker());
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(checker->contactDistance(s.states[i++ % kStates]));
    }

    void forwardKinematics(benchmark::State &state)
    {
        const Setup s = setup("box");
        std::vector<Eigen::Isometry3d> poses;
        oa::SphereCenters spheres, links;
        std::size_t i = 0;
        for (auto _ : state)
        {
            s.arm->linkPoses(s.states[i++ % kStates]->as<ob::RealVectorStateSpace::StateType>()->values, poses);
            s.arm->sphereCenters(poses, spheres, links);
            benchmark::DoNotOptimize(spheres.x.data());
        }
    }

    void referenceCheck(benchmark::State &state, const std::string &scene)
    {
        const Setup s = setup(scene);
        std::vector<std::string> joints;
        for (const auto &joint : s.arm->joints())
            joints.push_back(joint.name);
        const ompl_ext::reference::ArmReference reference(kPanda + "panda_spherized.urdf", kPanda + "panda.srdf",
                                                          s.problem.sceneFile, joints);
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(
                reference.collides(s.states[i++ % kStates]->as<ob::RealVectorStateSpace::StateType>()->values));
    }
}  // namespace

int main(int argc, char **argv)
{
    for (const std::string &scene : kScenes)
    {
        benchmark::RegisterBenchmark(("isValid/" + scene).c_str(), isValid, scene)->Unit(benchmark::kMicrosecond);
        benchmark::RegisterBenchmark(("contactDistance/" + scene).c_str(), contactDistance, scene)
            ->Unit(benchmark::kMicrosecond);
        benchmark::RegisterBenchmark(("fclReferenceCheck/" + scene).c_str(), referenceCheck, scene)
            ->Unit(benchmark::kMicrosecond);
    }
    benchmark::RegisterBenchmark("forwardKinematics", forwardKinematics)->Unit(benchmark::kMicrosecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    return 0;
}
