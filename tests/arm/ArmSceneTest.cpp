// MoveIt scenes and MotionBenchMaker problems for the sphere-model Panda: exact primitive distances against closed
// forms built into the test points, the checker's pruned clearance against a brute-force one, certified motions
// against dense sampling, the readers' errors, and every bundled problem's start and goal.
#include "ompl_ext/arm/ArmScene.h"
#include "ompl_ext/arm/ArmSetup.h"
#include "ompl_ext/arm/ArmValidityChecker.h"
#include "ompl_ext/arm/MotionBenchMakerProblem.h"
#include "ompl_ext/environment/Environment.h"

#include "ArmReference.h"
#include "ScratchDirectory.h"
#include "TestScale.h"

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace
{
    namespace oa = ompl_ext::arm;
    namespace ob = ompl::base;
    namespace fs = std::filesystem;

    const fs::path kPanda = fs::path(OMPL_EXT_SOURCE_DIR) / "environments/motionbenchmaker/panda";
    const std::vector<std::string> kScenes{"bookshelf_small", "bookshelf_tall", "box", "table_pick",
                                           "table_under_pick"};

    std::shared_ptr<oa::SphereArm> panda()
    {
        return oa::SphereArm::fromUrdf((kPanda / "panda_spherized.urdf").string(), (kPanda / "panda.srdf").string());
    }

    Eigen::Isometry3d randomPose(ompl::RNG &rng)
    {
        double q[4];
        rng.quaternion(q);
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
        pose.translation() = Eigen::Vector3d(rng.uniformReal(-1, 1), rng.uniformReal(-1, 1), rng.uniformReal(-1, 1));
        return pose;
    }

    double *values(ob::State *state)
    {
        return state->as<ob::RealVectorStateSpace::StateType>()->values;
    }

    /** The error \e load throws, as "FILE:LINE: KEY: problem" with the file's folder left out. */
    template <typename Load>
    std::string errorOf(const fs::path &folder, Load load)
    {
        try
        {
            load();
        }
        catch (const ompl_ext::environment::EnvironmentError &e)
        {
            const std::string what = e.what();
            const std::string prefix = folder.string() + "/";
            return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
        }
        return "no error";
    }

    // Problems whose start or goal the sphere model puts in collision (VAMP's loader marks such problems invalid
    // and leaves them out): table_pick request 0041's goal has a sphere of the hand 3.6 mm inside Object3.
    const std::set<std::pair<std::string, int>> kInvalidUnderSpheres{{"table_pick", 41}};
}  // namespace

TEST(ArmScene, PrimitiveDistancesAreExactNearContact)
{
    // Points built at a known signed distance from a primitive at a random pose: off a face, an edge or a corner
    // of a box, the side, cap or rim of a cylinder, and inside; 10^5 per shape, 0 overestimates (the clearance
    // of a sphere is this distance minus its radius, so an overestimate would let a sphere into an obstacle).
    ompl::RNG rng(11);
    const int samples = ompl_ext::test::scaledForSanitizers(100000);
    int overestimates = 0;
    double worst = 0.0;
    const auto expect = [&](const oa::ScenePrimitive &p, const Eigen::Vector3d &local, double truth) {
        const double d = p.signedDistance(p.pose * local);
        overestimates += d > truth + 1e-12;
        worst = std::max(worst, std::abs(d - truth));
    };
    for (int k = 0; k < samples; ++k)
    {
        oa::ScenePrimitive box;
        box.pose = randomPose(rng);
        box.halfExtents =
            Eigen::Vector3d(rng.uniformReal(0.01, 0.5), rng.uniformReal(0.01, 0.5), rng.uniformReal(0.01, 0.5));
        const double gap = std::pow(10.0, rng.uniformReal(-6, -1));
        const int axis = rng.uniformInt(0, 2);
        const double sign = rng.uniformBool() ? 1.0 : -1.0;
        Eigen::Vector3d face;
        for (int i = 0; i < 3; ++i)
            face(i) = rng.uniformReal(-box.halfExtents(i), box.halfExtents(i));
        face(axis) = sign * box.halfExtents(axis);
        Eigen::Vector3d off = face;
        off(axis) += sign * gap;
        expect(box, off, gap);  // off a face
        // Inside, nearest to that face, less deep than the box's half extents allow.
        Eigen::Vector3d in = face;
        const double depth = std::min(gap, 0.5 * box.halfExtents.minCoeff());
        for (int i = 0; i < 3; ++i)
            if (i != axis)
                in(i) = std::clamp(in(i), -box.halfExtents(i) + depth, box.halfExtents(i) - depth);
        in(axis) -= sign * depth;
        expect(box, in, -depth);
        // Off a corner, along a direction in the corner's outward octant.
        Eigen::Vector3d corner, direction;
        for (int i = 0; i < 3; ++i)
        {
            const double s = rng.uniformBool() ? 1.0 : -1.0;
            corner(i) = s * box.halfExtents(i);
            direction(i) = s * rng.uniformReal(0.01, 1.0);
        }
        expect(box, corner + gap * direction.normalized(), gap);

        oa::ScenePrimitive cylinder;
        cylinder.shape = oa::ScenePrimitive::Shape::CYLINDER;
        cylinder.pose = randomPose(rng);
        cylinder.radius = rng.uniformReal(0.01, 0.3);
        cylinder.halfHeight = rng.uniformReal(0.01, 0.3);
        const double angle = rng.uniformReal(-M_PI, M_PI);
        const Eigen::Vector3d radial(std::cos(angle), std::sin(angle), 0.0);
        const double z = rng.uniformReal(-cylinder.halfHeight, cylinder.halfHeight);
        expect(cylinder, (cylinder.radius + gap) * radial + Eigen::Vector3d(0, 0, z), gap);  // side
        const double r = rng.uniformReal(0.0, cylinder.radius);
        expect(cylinder, r * radial + Eigen::Vector3d(0, 0, sign * (cylinder.halfHeight + gap)), gap);  // cap
        const double a = rng.uniformReal(0.0, 1.0);  // rim: outward in the (radial, axial) quarter plane
        expect(cylinder,
               (cylinder.radius + gap * a) * radial +
                   Eigen::Vector3d(0, 0, sign * (cylinder.halfHeight + gap * std::sqrt(1 - a * a))),
               gap);
        const double inside = std::min(gap, 0.5 * std::min(cylinder.radius, cylinder.halfHeight));
        expect(cylinder, (cylinder.radius - inside) * radial + Eigen::Vector3d(0, 0, 0.0), -inside);

        oa::ScenePrimitive sphere;
        sphere.shape = oa::ScenePrimitive::Shape::SPHERE;
        sphere.pose = randomPose(rng);
        sphere.radius = rng.uniformReal(0.01, 0.3);
        Eigen::Vector3d u(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
        expect(sphere, (sphere.radius + gap) * u.normalized(), gap);
    }
    EXPECT_EQ(overestimates, 0);
    EXPECT_LT(worst, 1e-9);
}

TEST(ArmValidityChecker, PrunedClearanceEqualsTheBruteForceOne)
{
    // The checker skips links whose enclosing sphere is too far to matter; over every sphere and every
    // self-collision pair, brute force must give the same number (random states in every bundled scene, 2 seeds).
    const auto arm = panda();
    for (std::uint_fast32_t seed : {1u, 2u})
    {
        ompl::RNG rng(seed);
        for (const std::string &scene : kScenes)
        {
            const auto problem =
                oa::MotionBenchMakerProblem::load((kPanda / scene / "request0001.yaml").string(), *arm);
            const auto si = oa::makeArmSpaceInformation(arm, problem.scene);
            const auto checker = std::static_pointer_cast<oa::ArmValidityChecker>(si->getStateValidityChecker());
            for (int k = 0; k < ompl_ext::test::scaledForSanitizers(2000); ++k)
            {
                double q[7];
                for (unsigned int j = 0; j < 7; ++j)
                    q[j] = rng.uniformReal(arm->joints()[j].lower, arm->joints()[j].upper);
                oa::SphereCenters c;
                arm->sphereCenters(q, c);
                Eigen::ArrayXd fromScene;
                problem.scene->sphereClearances(c, arm->radii(), fromScene);
                double brute = fromScene.minCoeff();
                for (const auto &[s, t] : arm->selfCollisionPairs())
                    brute = std::min(brute, 0.5 * (std::hypot(c.x(s) - c.x(t), c.y(s) - c.y(t), c.z(s) - c.z(t)) -
                                                   arm->radii()(s) - arm->radii()(t)));
                const double pruned = checker->sphereClearance(q);
                // Exact, except that once a penetration is found the search may stop at a shallower one.
                if (brute > 0.0)
                    ASSERT_NEAR(pruned, brute, 1e-12) << scene << " seed " << seed;
                else
                    ASSERT_LE(pruned, 0.0) << scene << " seed " << seed;
            }
        }
    }
}

TEST(ArmValidityChecker, CertifiedArmMotionsNeverCollideUnderDenseSampling)
{
    // 10^5 random motions from valid states near obstacles (contact distance below 3 cm; 50 such states in each of
    // 10 problems of the bundled scenes), each joint moved by a Gaussian of 0.1 rad, certified by
    // CertifiedMotionValidator with the arm's sweep bound at two margins. Every accepted motion is sampled densely
    // (each joint at most 2 mrad apart) and must keep every sphere out of every primitive and every checked pair
    // apart. (On the Panda the bound is loose, the largest sweep of any sphere against the smallest clearance of
    // any: the single-link test below is where a wrong bound shows.)
    const auto arm = panda();
    const int total = ompl_ext::test::scaledForSanitizers(100000);
    const int problems = 10;
    int accepted = 0, colliding = 0;
    ompl::RNG rng(3);
    for (int index = 0; index < problems; ++index)
    {
        const std::string &scene = kScenes[static_cast<std::size_t>(index) % kScenes.size()];
        const auto problem = oa::MotionBenchMakerProblem::load(
            (kPanda / scene / ("request000" + std::to_string(1 + index / 5) + ".yaml")).string(), *arm);
        oa::ArmSetupOptions options;
        options.margin = index % 2 == 0 ? 0.002 : 0.0005;
        const auto si = oa::makeArmSpaceInformation(arm, problem.scene, options);
        const auto checker = std::static_pointer_cast<oa::ArmValidityChecker>(si->getStateValidityChecker());
        const auto sampler = si->allocStateSampler();
        std::vector<ob::State *> near;
        while (near.size() < 50)
        {
            ob::State *s = si->allocState();
            sampler->sampleUniform(s);
            if (checker->isValid(s) && checker->contactDistance(s) < 0.03)
                near.push_back(s);
            else
                si->freeState(s);
        }
        ob::State *b = si->allocState();
        for (int k = 0; k < total / problems; ++k)
        {
            const double *a =
                near[static_cast<std::size_t>(k) % near.size()]->as<ob::RealVectorStateSpace::StateType>()->values;
            double length = 0.0;
            for (unsigned int j = 0; j < 7; ++j)
            {
                values(b)[j] = a[j] + rng.gaussian(0.0, 0.1);
                length = std::max(length, std::abs(values(b)[j] - a[j]));
            }
            if (!si->checkMotion(near[static_cast<std::size_t>(k) % near.size()], b))
                continue;
            ++accepted;
            const int steps = static_cast<int>(std::ceil(length / 2e-3));
            double q[7];
            for (int s = 0; s <= steps; ++s)
            {
                for (unsigned int j = 0; j < 7; ++j)
                    q[j] = a[j] + (values(b)[j] - a[j]) * s / steps;
                if (checker->sphereClearance(q) <= 0.0)
                {
                    ++colliding;
                    break;
                }
            }
        }
        si->freeState(b);
        for (ob::State *s : near)
            si->freeState(s);
    }
    EXPECT_EQ(colliding, 0) << "of " << accepted << " accepted motions";
    EXPECT_GT(accepted, total / 10) << "of " << total;
}

TEST(ArmValidityChecker, CertifiedMotionsOfOneLinkGrazeButNeverCross)
{
    // One revolute joint swinging a single sphere (radius 5 mm, 0.5 from the axis) through a plate 1 mm thick: here
    // the sweep bound is exact for the one sphere, so a bound too small by a fixed factor certifies motions through
    // the plate. 10^4 motions whose dense minimum clearance is below 1 mm (most of them through the plate), at two
    // margins.
    ompl_ext::test::ScratchDirectory dir("one_link");
    const std::string urdf = (dir.path() / "one_link.urdf").string();
    std::ofstream(urdf) << R"(<robot name="swing">
  <link name="base"/>
  <link name="arm"><collision><origin xyz="0.5 0 0"/><geometry><sphere radius="0.005"/></geometry></collision></link>
  <joint name="swing" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/><limit lower="-3.1" upper="3.1"/>
  </joint>
</robot>
)";
    const auto arm = oa::SphereArm::fromUrdf(urdf);
    oa::ScenePrimitive box;
    box.halfExtents = Eigen::Vector3d(0.05, 0.0005, 0.05);
    box.pose.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);  // the sphere's circle crosses the plate at q = 0
    const auto scene = std::make_shared<oa::ArmScene>(std::vector<oa::ScenePrimitive>{box});
    ompl::RNG rng(7);
    int accepted = 0, crossing = 0, acceptedCrossing = 0;
    const int total = ompl_ext::test::scaledForSanitizers(10000);
    for (double margin : {0.001, 0.0001})
    {
        oa::ArmSetupOptions options;
        options.margin = margin;
        const auto si = oa::makeArmSpaceInformation(arm, scene, options);
        const auto checker = std::static_pointer_cast<oa::ArmValidityChecker>(si->getStateValidityChecker());
        ob::State *a = si->allocState(), *b = si->allocState();
        for (int kept = 0; kept < total / 2;)
        {
            // Ends on either side of the box or beside it, at most 0.6 apart.
            values(a)[0] = rng.uniformReal(-0.6, 0.6);
            values(b)[0] = values(a)[0] + rng.uniformReal(-0.6, 0.6);
            if (!si->isValid(a) || !si->isValid(b))
                continue;
            double closest = std::numeric_limits<double>::infinity();
            for (int s = 0; s <= 600; ++s)  // the sphere's centre at most 0.5 mm apart
            {
                const double q = values(a)[0] + (values(b)[0] - values(a)[0]) * s / 600;
                closest = std::min(closest, checker->sphereClearance(&q));
            }
            if (closest > 0.001)
                continue;
            ++kept;
            crossing += closest <= 0.0;
            if (si->checkMotion(a, b))
            {
                ++accepted;
                acceptedCrossing += closest <= 0.0;
            }
        }
        si->freeState(a);
        si->freeState(b);
    }
    EXPECT_EQ(acceptedCrossing, 0) << "of " << accepted << " accepted";
    EXPECT_GT(accepted, total / 200);  // grazing motions are certified too
    EXPECT_GT(crossing, total / 5);
}

TEST(MotionBenchMakerProblem, EveryBundledStartAndGoalIsValid)
{
    // All 500 bundled problems, at no margin; the one the sphere model puts in collision stays invalid (its goal
    // penetrates the table), so that the list above cannot go stale.
    const auto arm = panda();
    int problems = 0;
    for (const std::string &scene : kScenes)
        for (int index = 1; index <= 100; ++index)
        {
            char name[32];
            std::snprintf(name, sizeof(name), "request%04d.yaml", index);
            const auto problem = oa::MotionBenchMakerProblem::load((kPanda / scene / name).string(), *arm);
            const auto si = oa::makeArmSpaceInformation(arm, problem.scene);
            ob::State *start = si->allocState(), *goal = si->allocState();
            std::copy(problem.start.begin(), problem.start.end(), values(start));
            std::copy(problem.goal.begin(), problem.goal.end(), values(goal));
            const bool valid = si->isValid(start) && si->isValid(goal);
            EXPECT_EQ(valid, kInvalidUnderSpheres.count({scene, index}) == 0) << scene << " " << name;
            si->freeState(start);
            si->freeState(goal);
            ++problems;
        }
    EXPECT_EQ(problems, 500);
}

TEST(MotionBenchMakerProblem, MalformedFilesNameTheFileLineAndKey)
{
    const auto arm = panda();
    ompl_ext::test::ScratchDirectory dir("mbm");
    const fs::path original = kPanda / "box";
    const auto write = [&](const std::string &name, const std::string &text) {
        std::ofstream(dir.path() / name) << text;
    };
    const auto read = [](const fs::path &file) {
        std::ifstream in(file);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string request = read(original / "request0001.yaml");
    const std::string scene = read(original / "scene0001.yaml");
    const auto load = [&] { oa::MotionBenchMakerProblem::load((dir.path() / "request0001.yaml").string(), *arm); };

    write("request0001.yaml", request);
    write("scene0001.yaml", scene);
    EXPECT_EQ(errorOf(dir.path(), load), "no error");

    std::string text = request;
    const std::string names = "panda_joint4, panda_joint5";
    text.replace(text.find(names), names.size(), "panda_joint5");
    write("request0001.yaml", text);
    EXPECT_NE(
        errorOf(dir.path(), load)
            .find("request0001.yaml:30: start_state.joint_state: name and position must be lists of the same length"),
        std::string::npos)
        << errorOf(dir.path(), load);
    text = request;
    const std::string first = "- joint_name: panda_joint1";
    text.replace(text.find(first), first.size(), "- joint_name: panda_joint9");
    write("request0001.yaml", text);
    EXPECT_NE(errorOf(dir.path(), load)
                  .find("request0001.yaml:14: goal_constraints[0].joint_constraints: joint 'panda_joint1' is missing"),
              std::string::npos)
        << errorOf(dir.path(), load);
    text = request;
    const std::string position = "position: 1.7628";
    text.replace(text.find(position), position.size(), "position: high");
    write("request0001.yaml", text);
    EXPECT_NE(
        errorOf(dir.path(), load)
            .find("request0001.yaml:17: goal_constraints[0].joint_constraints[1].position: must be a finite number"),
        std::string::npos)
        << errorOf(dir.path(), load);
    write("request0001.yaml", request);

    text = scene;
    const std::string type = "type: cylinder";
    text.replace(text.find(type), type.size(), "type: cone");
    write("scene0001.yaml", text);
    EXPECT_NE(errorOf(dir.path(), load)
                  .find("scene0001.yaml:38: world.collision_objects[0].primitives[0].type: 'cone' is not box, "
                        "cylinder or sphere"),
              std::string::npos)
        << errorOf(dir.path(), load);
    text = scene;
    const std::string dimensions = "dimensions: [0.7, 0.7, 0.04]";
    text.replace(text.find(dimensions), dimensions.size(), "dimensions: [0.7, 0.04]");
    write("scene0001.yaml", text);
    EXPECT_NE(errorOf(dir.path(), load)
                  .find("scene0001.yaml:46: world.collision_objects[1].primitives[0].dimensions: must be a list of 3 "
                        "numbers"),
              std::string::npos)
        << errorOf(dir.path(), load);
    text = scene;
    const std::string orientation = "orientation: [0, 0, 0.07406844364750122, 0.9972531602635496]";
    text.replace(text.find(orientation), orientation.size(), "orientation: [0, 0, 0.5, 0.5]");
    write("scene0001.yaml", text);
    EXPECT_NE(errorOf(dir.path(), load)
                  .find("scene0001.yaml:36: world.collision_objects[0].primitive_poses[0].orientation: must be a unit "
                        "quaternion"),
              std::string::npos)
        << errorOf(dir.path(), load);
    write("scene0001.yaml", "world: {collision_objects: [{id: a, primitives: [], primitive_poses: [{}]}]}\n");
    EXPECT_NE(errorOf(dir.path(), load)
                  .find("scene0001.yaml:1: world.collision_objects[0].primitive_poses: needs one pose per primitive"),
              std::string::npos)
        << errorOf(dir.path(), load);
    write("scene0001.yaml", "world: [\n");
    EXPECT_NE(errorOf(dir.path(), load).find("scene0001.yaml:2: yaml:"), std::string::npos)
        << errorOf(dir.path(), load);
    fs::remove(dir.path() / "scene0001.yaml");
    EXPECT_NE(errorOf(dir.path(), load).find("scene0001.yaml:0: file: cannot be read"), std::string::npos)
        << errorOf(dir.path(), load);
    EXPECT_NE(
        errorOf(dir.path(), [&] { oa::MotionBenchMakerProblem::load((dir.path() / "problem.yaml").string(), *arm); })
            .find("problem.yaml:0: file: a MotionBenchMaker request is named requestNNNN.yaml"),
        std::string::npos);
}

TEST(ArmReference, AgreesWithTheCheckerAwayFromContact)
{
    // The experiments' independent re-check (urdfdom, its own kinematics, FCL) and the checker must call the same
    // states colliding wherever the exact clearance is not within 1e-6 of contact: random states in every bundled
    // scene, both kinds present.
    const auto arm = panda();
    ompl::RNG rng(9);
    int colliding = 0, free = 0, disagreements = 0;
    for (const std::string &scene : kScenes)
    {
        const auto problem = oa::MotionBenchMakerProblem::load((kPanda / scene / "request0002.yaml").string(), *arm);
        std::vector<std::string> joints;
        for (const auto &joint : arm->joints())
            joints.push_back(joint.name);
        const ompl_ext::reference::ArmReference reference((kPanda / "panda_spherized.urdf").string(),
                                                          (kPanda / "panda.srdf").string(), problem.sceneFile, joints);
        const auto si = oa::makeArmSpaceInformation(arm, problem.scene);
        const auto checker = std::static_pointer_cast<oa::ArmValidityChecker>(si->getStateValidityChecker());
        for (int k = 0; k < ompl_ext::test::scaledForSanitizers(1000); ++k)
        {
            double q[7];
            for (unsigned int j = 0; j < 7; ++j)
                q[j] = rng.uniformReal(arm->joints()[j].lower, arm->joints()[j].upper);
            const double clearance = checker->sphereClearance(q);
            if (std::abs(clearance) < 1e-6)
                continue;
            const bool collides = reference.collides(q);
            disagreements += collides != (clearance < 0.0);
            colliding += collides;
            free += !collides;
        }
    }
    EXPECT_EQ(disagreements, 0);
    const int states = 5 * ompl_ext::test::scaledForSanitizers(1000);
    EXPECT_GT(colliding, states / 10);
    EXPECT_GT(free, states / 10);
}
