#include "ompl_ext/environment/EnvironmentLoader.h"

#include "ScratchDirectory.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace
{
    namespace fs = std::filesystem;
    namespace oe = ompl_ext::environment;
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    const fs::path kSource(OMPL_EXT_SOURCE_DIR);

    /** A temporary directory of this process, removed when the process ends (each test runs in its own). */
    const fs::path &scratchDirectory()
    {
        static const ompl_ext::test::ScratchDirectory scratch("ompl_ext_env_test_");
        return scratch.path();
    }

    /** Writes \e text to a fresh file in the scratch directory and returns its path. */
    std::string writeFile(const std::string &name, const std::string &text)
    {
        const fs::path file = scratchDirectory() / name;
        std::ofstream(file) << text;
        return file.string();
    }

    /** The message of the EnvironmentError that loading and setting up \e file throws ("" if none). */
    std::string loadError(const std::string &file)
    {
        try
        {
            oe::loadEnvironment(file).makeSimpleSetup();
        }
        catch (const oe::EnvironmentError &e)
        {
            return e.what();
        }
        return "";
    }

    const std::string kValidHeader = "name: t\n"
                                     "space: {type: r2, bounds: {low: [0, 0], high: [10, 10]}}\n"
                                     "robot: {type: point}\n";

    std::vector<fs::path> bundledEnvironments()
    {
        std::vector<fs::path> files;
        for (const auto &entry : fs::directory_iterator(kSource / "environments"))
            if (entry.path().extension() == ".yaml")
                files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        return files;
    }
}  // namespace

TEST(EnvironmentLoader, EveryBundledEnvironmentLoadsAndRoundTrips)
{
    const auto files = bundledEnvironments();
    ASSERT_GE(files.size(), 9u);
    for (const fs::path &file : files)
    {
        SCOPED_TRACE(file.string());
        const oe::Environment env = oe::loadEnvironment(file.string());
        auto setup = env.makeSimpleSetup();
        ASSERT_TRUE(setup->getSpaceInformation()->isValid(setup->getProblemDefinition()->getStartState(0)));
        // Saved elsewhere, mesh and path files are written as absolute paths.
        const std::string copy = writeFile(file.filename().string(), "");
        oe::saveYamlEnvironment(env, copy);
        const oe::Environment reloaded = oe::loadEnvironment(copy);
        EXPECT_EQ(reloaded.spaceType, env.spaceType);
        EXPECT_EQ(reloaded.obstacles.size(), env.obstacles.size());
        EXPECT_EQ(reloaded.caps.size(), env.caps.size());
        EXPECT_EQ(reloaded.start, env.start);
        EXPECT_EQ(reloaded.goal, env.goal);
        EXPECT_EQ(reloaded.motionCheck, env.motionCheck);
        EXPECT_EQ(reloaded.optimum.has_value(), env.optimum.has_value());
        if (!env.initialPath.empty())
        {
            EXPECT_GE(env.loadInitialPath(setup->getSpaceInformation()).getStateCount(), 2u);
        }
    }
}

TEST(EnvironmentLoader, PaperInitialPathHasThePapersLength)
{
    const oe::Environment env = oe::loadEnvironment((kSource / "environments/paper_r2.yaml").string());
    auto setup = env.makeSimpleSetup();
    const auto path = env.loadInitialPath(setup->getSpaceInformation());
    EXPECT_EQ(path.getStateCount(), 6u);
    EXPECT_NEAR(path.length(), 6.2942, 1e-4);
    EXPECT_NEAR(*env.optimum, 3.824265, 1e-6);
}

TEST(EnvironmentLoader, OmplAppConfigWithMeshesLoadsAndSolves)
{
    const oe::Environment env = oe::loadEnvironment((kSource / "tests/data/tiny.cfg").string());
    EXPECT_EQ(env.spaceType, ompl_ext::environment::SpaceType::SE2);
    EXPECT_EQ(env.robot.type, ompl_ext::collision::PlanarRobot::Type::MESH);
    ASSERT_EQ(env.obstacles.size(), 1u);
    // Sound by default: the certified check at 1% of the robot's narrowest extent, or at half the start's or goal's
    // clearance where that is less; OMPL.app's own discrete check only by name.
    EXPECT_EQ(env.motionCheck, oe::MotionCheck::CERTIFIED);
    EXPECT_TRUE(env.defaultMargin);
    EXPECT_GT(env.clearance, 0.0);
    EXPECT_LE(env.clearance, oe::kOmplAppMarginFraction * env.robot.narrowestExtent());
    EXPECT_TRUE(oe::motionCheckIsSound(env));
    oe::Environment omplApps = env;
    oe::chooseMotionCheck(omplApps, "omplapp");
    EXPECT_EQ(omplApps.motionCheck, oe::MotionCheck::DISCRETE);
    EXPECT_EQ(omplApps.resolution, oe::kOmplAppResolution);
    EXPECT_EQ(omplApps.clearance, 0.0);
    EXPECT_FALSE(oe::motionCheckIsSound(omplApps));
    auto setup = env.makeSimpleSetup();
    setup->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup->getSpaceInformation()));
    ASSERT_TRUE(setup->solve(10.0));
    EXPECT_TRUE(setup->getSolutionPath().check());
    // The walls at x in [3, 4] (y < 4) and [6, 7] (y < 1) force a detour: longer than the straight 9 m.
    EXPECT_GT(setup->getSolutionPath().length(), 9.5);
}

namespace
{
    /** Bounding box (low, high) of a mesh's vertices. */
    std::pair<Eigen::Vector3d, Eigen::Vector3d> boundingBox(const ompl_ext::collision::TriangleMesh &mesh)
    {
        Eigen::Vector3d low = mesh.vertices.front(), high = low;
        for (const Eigen::Vector3d &v : mesh.vertices)
            low = low.cwiseMin(v), high = high.cwiseMax(v);
        return {low, high};
    }

    /** x y theta rows (OMPL.app's .path files, PathGeometric::printAsMatrix) as a path of \e si. */
    og::PathGeometric readPath(const ob::SpaceInformationPtr &si, const std::string &file)
    {
        og::PathGeometric path(si);
        std::ifstream in(file);
        ob::ScopedState<> s(si->getStateSpace());
        if (si->getStateSpace()->getType() == ob::STATE_SPACE_SE3)
        {
            // OMPL prints SE(3) states as x y z qx qy qz qw; some shipped files print 6 digits, so the quaternion
            // is normalised (OMPL's SO(3) bounds allow a norm error of 1e-9 only).
            std::vector<double> v(7);
            while (in >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6])
            {
                const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
                for (int i = 3; i < 7; ++i)
                    v[i] /= norm;
                s = v;
                path.append(s.get());
            }
            return path;
        }
        double x, y, theta;
        while (in >> x >> y >> theta)
        {
            auto *se2 = s->as<ob::SE2StateSpace::StateType>();
            se2->setXY(x, y);
            se2->setYaw(theta);  // OMPL's SO(2) is [-π, π): a file's +π becomes -π, as OMPL.app's states do
            si->getStateSpace()->as<ob::SE2StateSpace>()->getSubspace(1)->enforceBounds(
                se2->as<ob::SO2StateSpace::StateType>(1));
            path.append(s.get());
        }
        return path;
    }

    /** The first invalid state or motion of \e path, or -1. */
    int firstInvalid(const ob::SpaceInformationPtr &si, const og::PathGeometric &path)
    {
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            if (!si->isValid(path.getState(i)) || (i > 0 && !si->checkMotion(path.getState(i - 1), path.getState(i))))
                return static_cast<int>(i);
        return -1;
    }
}  // namespace

// Fixtures made like OMPL.app's SketchUp exports (tests/data/make_sketchup_fixtures.py): Z_UP Collada with the
// height along the file's -y, node matrices that scale by 0.5 and 10 and shift, and a robot off-centre in its
// file. Read as OMPL.app reads them, the robot is centred in x and y, its height is along z, and the file's poses
// place it between the walls.
TEST(EnvironmentLoader, SketchUpStyleColladaIsReadAsOmplAppReadsIt)
{
    const oe::Environment env = oe::loadEnvironment((kSource / "tests/data/sketchup.cfg").string());
    EXPECT_EQ(env.name, "SketchUpFixture");
    EXPECT_EQ(env.benchmark.timeLimit.value_or(0.0), 20.0);
    EXPECT_EQ(env.benchmark.memoryLimit.value_or(0.0), 1000.0);
    EXPECT_EQ(env.benchmark.runCount.value_or(0u), 30u);
    const auto [robotLow, robotHigh] = boundingBox(env.robot.mesh);
    EXPECT_TRUE(robotLow.isApprox(Eigen::Vector3d(-1.0, -0.5, 0.0), 1e-6)) << robotLow.transpose();
    EXPECT_TRUE(robotHigh.isApprox(Eigen::Vector3d(1.0, 0.5, 1.0), 1e-6)) << robotHigh.transpose();
    const auto [worldLow, worldHigh] = boundingBox(std::get<ompl_ext::collision::TriangleMesh>(env.obstacles.at(0)));
    EXPECT_TRUE(worldLow.isApprox(Eigen::Vector3d(-6.0, -10.0, 0.0), 1e-6)) << worldLow.transpose();
    EXPECT_TRUE(worldHigh.isApprox(Eigen::Vector3d(1.0, 10.0, 10.0), 1e-6)) << worldHigh.transpose();

    auto setup = env.makeSimpleSetup();
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
    og::PathGeometric straight(si, setup->getProblemDefinition()->getStartState(0),
                               setup->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState());
    EXPECT_EQ(firstInvalid(si, straight), 1) << "the straight motion crosses both walls";
    og::PathGeometric around(si);
    ob::ScopedState<ob::SE2StateSpace> s(si->getStateSpace());
    for (const auto &[x, y] :
         std::vector<std::pair<double, double>>{{-8, 0}, {-8, 7}, {-2.5, 7}, {-2.5, -7}, {4, -7}, {4, 0}})
    {
        s->setXY(x, y);
        s->setYaw(0.0);
        around.append(s.get());
    }
    EXPECT_EQ(firstInvalid(si, around), -1) << "the way around the walls is free";
    s->setXY(-5.0, -5.0);  // on the first wall
    EXPECT_FALSE(si->isValid(s.get()));
}

// The same fixtures as a 3D problem: the robot is centred in x, y and z (OMPL.app shifts 3D robots by their vertex
// mean in all three), the start's axis-angle pose is normalised as SO3StateSpace::setAxisAngle does, and the walls
// block the straight motion but not the way around them.
TEST(EnvironmentLoader, ThreeDimensionalConfigIsReadAsOmplAppReadsIt)
{
    const oe::Environment env = oe::loadEnvironment((kSource / "tests/data/sketchup_3d.cfg").string());
    EXPECT_EQ(env.spaceType, oe::SpaceType::SE3);
    EXPECT_EQ(env.name, "SketchUpFixture3D");
    const auto [robotLow, robotHigh] = boundingBox(env.spatial.robot.mesh);
    EXPECT_TRUE(robotLow.isApprox(Eigen::Vector3d(-1.0, -0.5, -0.5), 1e-6)) << robotLow.transpose();
    EXPECT_TRUE(robotHigh.isApprox(Eigen::Vector3d(1.0, 0.5, 0.5), 1e-6)) << robotHigh.transpose();
    EXPECT_TRUE(env.spatial.low.isApprox(Eigen::Vector3d(-10.0, -10.0, 0.0)));
    EXPECT_TRUE(env.spatial.high.isApprox(Eigen::Vector3d(10.0, 10.0, 10.0)));
    ASSERT_EQ(env.start.size(), 7u);
    const double half = std::sqrt(0.5);
    EXPECT_NEAR(env.start[5], half, 1e-12);
    EXPECT_NEAR(env.start[6], half, 1e-12);
    EXPECT_NEAR(env.start[3], 0.0, 1e-12);
    EXPECT_NEAR(env.goal[6], 1.0, 1e-12);

    auto setup = env.makeSimpleSetup();
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
    og::PathGeometric straight(si, setup->getProblemDefinition()->getStartState(0),
                               setup->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState());
    EXPECT_EQ(firstInvalid(si, straight), 1) << "the straight motion crosses both walls";
    og::PathGeometric around(si);
    ob::ScopedState<> s(si->getStateSpace());
    for (const auto &[x, y] :
         std::vector<std::pair<double, double>>{{-8, 0}, {-8, 7}, {-2.5, 7}, {-2.5, -7}, {4, -7}, {4, 0}})
    {
        s = std::vector<double>{x, y, 5.0, 0.0, 0.0, 0.0, 1.0};
        around.append(s.get());
    }
    EXPECT_EQ(firstInvalid(si, around), -1) << "the way around the walls is free";
    s = std::vector<double>{-5.0, -5.0, 5.0, 0.0, 0.0, 0.0, 1.0};  // in the first wall
    EXPECT_FALSE(si->isValid(s.get()));
}

// With OMPL_APP_RESOURCES pointing at an OMPL.app resources folder, every geometric problem there (2D and 3D) loads,
// its shipped .path solution is valid under the project's checker, and the straight start-goal motion is not.
TEST(EnvironmentLoader, OmplAppsOwnProblems)
{
    const char *resources = std::getenv("OMPL_APP_RESOURCES");
    if (resources == nullptr)
        GTEST_SKIP() << "set OMPL_APP_RESOURCES to an OMPL.app resources folder to run this test";
    unsigned int problems = 0, threeD = 0;
    for (const char *folder : {"2D", "3D"})
        for (const auto &entry : fs::directory_iterator(fs::path(resources) / folder))
        {
            if (entry.path().extension() != ".cfg")
                continue;
            std::ifstream cfg(entry.path());
            const std::string text((std::istreambuf_iterator<char>(cfg)), std::istreambuf_iterator<char>());
            if (text.find("control") != std::string::npos)
            {
                EXPECT_NE(loadError(entry.path().string()).find("problem.control: control problems"),
                          std::string::npos);
                continue;
            }
            SCOPED_TRACE(entry.path().string());
            if (entry.path().filename() == "escape.cfg")
            {
                // As written, its goal (x = -53.04, turned π about x) is in collision: the robot overlaps the world
                // mesh. The shipped escape.path ends elsewhere (x = -53.058, turned about a slightly different axis),
                // where the robot is free.
                EXPECT_NE(loadError(entry.path().string()).find("goal: in collision"), std::string::npos);
                continue;
            }
            if (const std::string error = loadError(entry.path().string());
                error.find("does not exist") != std::string::npos)
            {
                std::cout << "skipped (a mesh is not in this resources folder): " << error << "\n";
                continue;
            }
            oe::Environment env = oe::loadEnvironment(entry.path().string());
            EXPECT_EQ(env.spaceType, std::string(folder) == "3D" ? oe::SpaceType::SE3 : oe::SpaceType::SE2);
            fs::path solution = entry.path();
            solution.replace_extension(".path");
            if (fs::exists(solution))
            {
                // The default margin, lowered where the shipped solution (checked by OMPL.app at δ = 0) needs it.
                // Barriers' and UniqueSolutionMaze's shipped solutions collide (tests/tools/test_omplapp_solutions.py
                // confirms it independently); a motion of spirelli's is too close for the certified check at δ = 0.
                env.initialPath = solution.string();
                const std::string name = entry.path().filename().string();
                if (name == "Barriers.cfg" || name == "UniqueSolutionMaze.cfg" || name == "spirelli.cfg")
                {
                    EXPECT_THROW(oe::fitMarginToInitialPath(env), oe::EnvironmentError);
                    env.initialPath.clear();
                    env.setClearance(0.0);
                    oe::chooseMotionCheck(env, "omplapp");
                }
                else
                    oe::fitMarginToInitialPath(env);
            }
            auto setup = env.makeSimpleSetup();
            const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
            og::PathGeometric straight(si, setup->getProblemDefinition()->getStartState(0),
                                       setup->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState());
            EXPECT_EQ(firstInvalid(si, straight), 1);
            if (fs::exists(solution))
            {
                const og::PathGeometric shipped = readPath(si, solution.string());
                EXPECT_GT(shipped.getStateCount(), 2u);
                EXPECT_EQ(firstInvalid(si, shipped), -1) << solution;
            }
            ++problems;
            threeD += env.spaceType == oe::SpaceType::SE3;
        }
    EXPECT_GT(problems, 0u);
    EXPECT_GT(threeD, 0u);
}

struct BadFile
{
    const char *name;
    std::string text;
    std::string expected;  ///< substring of the error: "file:line: key: ..."
};

void PrintTo(const BadFile &bad, std::ostream *out)
{
    *out << bad.name;
}

class EnvironmentLoaderErrors : public ::testing::TestWithParam<BadFile>
{
};

TEST_P(EnvironmentLoaderErrors, NameFileLineAndKey)
{
    const std::string file =
        writeFile(std::string(GetParam().name) + (GetParam().text.rfind("[problem]", 0) == 0 ? ".cfg" : ".yaml"),
                  GetParam().text);
    const std::string message = loadError(file);
    ASSERT_FALSE(message.empty()) << "no error for " << GetParam().name;
    EXPECT_NE(message.find(file + ":" + GetParam().expected), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, EnvironmentLoaderErrors,
    ::testing::Values(
        BadFile{"bad_yaml", "name: t\nspace: {type: r2\nstart: [1, 1]\n", "3: yaml:"},
        BadFile{"unknown_key", kValidHeader + "colour: red\nstart: [1, 1]\ngoal: [2, 2]\n", "4: colour: unknown key"},
        BadFile{"unknown_robot_key",
                "name: t\nspace: {type: r2, bounds: {low: [0, 0], high: [10, 10]}}\n"
                "robot: {type: point, radius: 1}\nstart: [1, 1]\ngoal: [2, 2]\n",
                "3: robot.radius: not a parameter"},
        BadFile{"wrong_type", kValidHeader + "start: [1, one]\ngoal: [2, 2]\n", "4: start[1]: expected a number"},
        BadFile{"wrong_size", kValidHeader + "start: [1, 1, 1]\ngoal: [2, 2]\n", "4: start: expected 2 numbers"},
        BadFile{"missing_goal", kValidHeader + "start: [1, 1]\n", "1: goal: missing"},
        BadFile{"missing_mesh",
                kValidHeader + "obstacles:\n  - {type: mesh, file: nowhere.dae}\nstart: [1, 1]\ngoal: [2, 2]\n",
                "5: obstacles[0].file: file"},
        BadFile{"unknown_obstacle", kValidHeader + "obstacles:\n  - {type: blob}\nstart: [1, 1]\ngoal: [2, 2]\n",
                "5: obstacles[0].type: unknown obstacle"},
        BadFile{
            "degenerate_polygon",
            kValidHeader +
                "obstacles:\n  - {type: polygon, vertices: [[1, 1], [2, 2], [3, 3]]}\nstart: [5, 1]\ngoal: [2, 4]\n",
            "5: obstacles[0].vertices: polygon has zero area"},
        BadFile{"start_in_collision",
                kValidHeader +
                    "obstacles:\n  - {type: box, center: [1, 1], size: [1, 1]}\nstart: [1, 1]\ngoal: [5, 5]\n",
                "6: start: in collision"},
        BadFile{"goal_out_of_bounds", kValidHeader + "start: [1, 1]\ngoal: [12, 5]\n",
                "5: goal: out of the space's bounds"},
        BadFile{"unknown_space", "name: t\nspace: {type: torus}\nstart: [1, 1]\ngoal: [2, 2]\n",
                "2: space.type: unknown space"},
        BadFile{"bad_motion_validation", kValidHeader + "start: [1, 1]\ngoal: [2, 2]\nmotion_validation: magic\n",
                "6: motion_validation: unknown value"},
        BadFile{"exact_on_dubins",
                "space: {type: dubins, bounds: {low: [0, 0], high: [10, 10]}, turning_radius: 1}\n"
                "start: [1, 1, 0]\ngoal: [5, 5, 0]\nmotion_validation: exact\n",
                "4: motion_validation: ExactPlanarMotionValidator needs R"},
        // Keys that are lists or mappings (from mutated files): yaml-cpp's own "bad conversion" named no key.
        BadFile{"list_as_key", kValidHeader + "[a, b]: 1\nstart: [1, 1]\ngoal: [2, 2]\n",
                "4: key: a key must be a plain string"},
        BadFile{"map_as_robot_key",
                "name: t\nspace: {type: r2, bounds: {low: [0, 0], high: [10, 10]}}\n"
                "robot: {type: point, {x: 1}: 2}\nstart: [1, 1]\ngoal: [2, 2]\n",
                "3: robot: a key must be a plain string"},
        BadFile{"map_as_space_key",
                "name: t\nspace: {type: r2, [1]: 2, bounds: {low: [0, 0], high: [10, 10]}}\n"
                "start: [1, 1]\ngoal: [2, 2]\n",
                "2: space: a key must be a plain string"},
        BadFile{"clearance_negative", kValidHeader + "start: [1, 1]\ngoal: [2, 2]\nclearance: -0.1\n",
                "6: clearance: must be finite and >= 0"},
        BadFile{"clearance_nan", kValidHeader + "start: [1, 1]\ngoal: [2, 2]\nclearance: .nan\n", "6: clearance:"},
        BadFile{"clearance_too_large",
                kValidHeader +
                    "obstacles:\n  - {type: box, center: [3, 1], size: [1, 1]}\nstart: [1, 1]\ngoal: [5, 5]\n"
                    "clearance: 2\n",
                "6: start: in collision or closer than the clearance margin"},
        // OMPL needs its longest valid segment fraction in (ε, 1 − ε) and threw an exception naming no file.
        BadFile{"resolution_one", kValidHeader + "start: [1, 1]\ngoal: [2, 2]\nresolution: 1\n",
                "6: resolution: must be in [1e-05, 1)"},
        BadFile{"resolution_tiny", kValidHeader + "start: [1, 1]\ngoal: [2, 2]\nresolution: 1e-9\n",
                "6: resolution: must be in [1e-05, 1)"},
        BadFile{"clearance_tiny",
                kValidHeader +
                    "obstacles:\n  - {type: box, center: [3, 1], size: [1, 1]}\nstart: [1, 1]\ngoal: [5, 5]\n"
                    "clearance: 1e-9\nmotion_validation: discrete\n",
                "8: clearance: a margin of 1e-09 needs an automatic resolution below 1e-05"},
        BadFile{"obstacle_too_thin",
                kValidHeader +
                    "obstacles:\n  - {type: box, center: [3, 1], size: [1e-9, 1]}\nstart: [1, 1]\ngoal: [5, 5]\n",
                "4: obstacles: the thinnest obstacle (1e-09 wide) needs an automatic resolution below 1e-05"},
        BadFile{"bounds_overflow",
                "name: t\nspace: {type: r2, bounds: {low: [-1e308, 0], high: [1e308, 10]}}\n"
                "start: [1, 1]\ngoal: [2, 2]\n",
                "2: space.bounds: the space's extent is not finite (inf)"},
        BadFile{"cfg_control", "[problem]\nworld = w.dae\nrobot = r.dae\ncontrol = kinematic_car\n",
                "4: problem.control: control problems ('kinematic_car'"},
        BadFile{"cfg_objective", "[problem]\nworld = w.dae\nrobot = r.dae\nobjective = max_min_clearance\n",
                "4: problem.objective: 'max_min_clearance' is not supported"},
        BadFile{"cfg_benchmark_key", "[problem]\nworld = w.dae\n[benchmark]\ntime = 3\n",
                "4: benchmark.time: unknown key"},
        BadFile{"cfg_unknown_key", "[problem]\nworld = w.dae\nrobot = r.dae\ncolour = red\n",
                "4: problem.colour: unknown key"},
        BadFile{"cfg_3d_incomplete", "[problem]\nworld = w.dae\nrobot = r.dae\nstart.z = 1\n",
                "4: problem.start.axis.x: missing: a 3D problem needs"},
        BadFile{"cfg_statespace", "[problem]\nworld = w.dae\nrobot = r.dae\nstatespace = dubinssymmetric\n",
                "4: problem.statespace: 'dubinssymmetric' is not supported"},
        BadFile{"cfg_sampler", "[problem]\nworld = w.dae\nrobot = r.dae\nsampler = magic\n",
                "4: problem.sampler: unknown sampler 'magic'"},
        BadFile{"cfg_threshold", "[problem]\nworld = w.dae\nrobot = r.dae\nthreshold = small\n",
                "4: problem.threshold: expected a finite number"},
        BadFile{"se3_quaternion",
                "space: {type: se3, bounds: {low: [0, 0, 0], high: [10, 10, 10]}}\nrobot: {type: sphere, radius: 1}\n"
                "start: [1, 1, 1, 0, 0, 0, 2]\ngoal: [5, 5, 5, 0, 0, 0, 1]\n",
                "3: start: [x, y, z, qx, qy, qz, qw]: the quaternion's norm is 2"},
        BadFile{"se3_disc_robot",
                "space: {type: se3, bounds: {low: [0, 0, 0], high: [10, 10, 10]}}\nrobot: {type: disc, radius: 1}\n"
                "start: [1, 1, 1, 0, 0, 0, 1]\ngoal: [5, 5, 5, 0, 0, 0, 1]\n",
                "2: robot.type: unknown robot 'disc' on se3 (point, sphere, box, mesh)"},
        BadFile{"se3_planar_bounds",
                "space: {type: se3, bounds: {low: [0, 0], high: [10, 10, 10]}}\n"
                "start: [1, 1, 1, 0, 0, 0, 1]\ngoal: [5, 5, 5, 0, 0, 0, 1]\n",
                "1: space.bounds.low: expected 3 numbers"},
        BadFile{"se3_circle",
                "space: {type: se3, bounds: {low: [0, 0, 0], high: [10, 10, 10]}}\n"
                "obstacles:\n  - {type: circle, center: [1, 1], radius: 1}\n"
                "start: [1, 1, 1, 0, 0, 0, 1]\ngoal: [5, 5, 5, 0, 0, 0, 1]\n",
                "3: obstacles[0].type: unknown obstacle 'circle' on se3 (box, sphere, mesh)"},
        BadFile{
            "se3_start_in_box",
            "space: {type: se3, bounds: {low: [0, 0, 0], high: [10, 10, 10]}}\nrobot: {type: box, size: [1, 1, 1]}\n"
            "obstacles:\n  - {type: box, center: [1, 1, 1], size: [3, 3, 3]}\n"
            "start: [1, 1, 1, 0, 0, 0, 1]\ngoal: [8, 8, 8, 0, 0, 0, 1]\n",
            "5: start: in collision"},
        BadFile{"cfg_missing_mesh", "[problem]\nworld = nowhere.dae\nrobot = nowhere.dae\n", "3: problem.robot: file"},
        BadFile{"cfg_bad_section", "[problem]\nworld = w.dae\n[extras]\nx = 1\n", "3: [extras]: unknown section"},
        // Found by fuzzing (tests/fuzz): an empty section name, an empty or scalar document named no key.
        BadFile{"cfg_empty_section", "[problem]\nworld = w.dae\n[]\n", "3: []: unknown section"},
        BadFile{"empty_yaml", "", "1: document: expected a mapping"},
        BadFile{"file_name_too_long",
                kValidHeader + "start: [1, 1]\ngoal: [2, 2]\ninitial_path: " + std::string(5000, 'p') + "\n",
                "6: initial_path: file"},
        BadFile{"scalar_yaml", "hello\n", "1: document: expected a mapping"},
        BadFile{"terrain_without_surface",
                "space: {type: terrain, bounds: {low: [0, 0], high: [10, 10]}}\n"
                "start: [1, 1]\ngoal: [5, 5]\n",
                "1: space.surface: missing"},
        BadFile{"terrain_unknown_surface",
                "space:\n  type: terrain\n  bounds: {low: [0, 0], high: [10, 10]}\n  surface: {type: volcano}\n"
                "start: [1, 1]\ngoal: [5, 5]\n",
                "4: space.surface.type: unknown surface 'volcano'"},
        BadFile{"terrain_bad_sigma",
                "space:\n  type: terrain\n  bounds: {low: [0, 0], high: [10, 10]}\n"
                "  surface: {type: gaussians, hills: [{center: [1, 1], sigma: -1, height: 1}]}\n"
                "start: [1, 1]\ngoal: [5, 5]\n",
                "4: space.surface.hills[0].sigma: must be"},
        BadFile{"terrain_missing_map",
                "space:\n  type: terrain\n  bounds: {low: [0, 0], high: [10, 10]}\n"
                "  surface: {type: heightmap, file: nowhere.csv, metres_per_pixel: 0.1}\n"
                "start: [1, 1]\ngoal: [5, 5]\n",
                "4: space.surface.file: file"},
        BadFile{"terrain_exact",
                "space:\n  type: terrain\n  bounds: {low: [0, 0], high: [10, 10]}\n"
                "  surface: {type: corrugated, amplitude: 1, frequency: 2}\n"
                "start: [1, 1]\ngoal: [5, 5]\nmotion_validation: exact\n",
                "7: motion_validation: terrain motions"},
        BadFile{"surface_on_r2",
                "space: {type: r2, bounds: {low: [0, 0], high: [10, 10]}, surface: {type: corrugated}}\n"
                "start: [1, 1]\ngoal: [5, 5]\n",
                "1: space.surface: only terrain"}),
    [](const ::testing::TestParamInfo<BadFile> &info) { return std::string(info.param.name); });

// With the automatic resolution, discrete motion checks cannot tunnel through a wall of 2% of the world's
// width; at OMPL's default 1% they can (which is why the resolution follows the thinnest obstacle).
TEST(EnvironmentLoader, ThinWallIsNotTunnelledThroughAtTheDefaultResolution)
{
    const std::string text = kValidHeader + "obstacles:\n  - {type: box, center: [5, 5], size: [0.02, 10]}\n"
                                            "start: [1, 1]\ngoal: [9, 9]\nmotion_validation: discrete\n";
    for (const auto &[resolution, expectTunnel] :
         {std::pair{std::string(), false}, {std::string("resolution: 0.01\n"), true}})
    {
        const oe::Environment env = oe::loadEnvironment(writeFile("thin_wall.yaml", text + resolution));
        auto setup = env.makeSimpleSetup();
        const auto si = setup->getSpaceInformation();
        ompl::base::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
        unsigned int tunnels = 0;
        for (unsigned int seed : {1u, 2u, 3u})
        {
            ompl::RNG rng(seed);
            for (int i = 0; i < 1000; ++i)
            {
                a[0] = rng.uniformReal(0.0, 4.9), a[1] = rng.uniformReal(0.0, 10.0);
                b[0] = rng.uniformReal(5.1, 10.0), b[1] = rng.uniformReal(0.0, 10.0);
                tunnels += si->checkMotion(a.get(), b.get());
            }
        }
        if (expectTunnel)
            EXPECT_GT(tunnels, 0u) << "at 1% resolution some crossings should slip through";
        else
            EXPECT_EQ(tunnels, 0u);
    }
}
