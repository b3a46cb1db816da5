#include "TestScale.h"
#include "collision/ReferenceGeometry3D.h"

#include "ompl_ext/collision/CertifiedMotionValidator.h"
#include "ompl_ext/collision/SpatialValidityChecker.h"
#include "ompl_ext/collision/SpatialWorld.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

namespace ob = ompl::base;
namespace oc = ompl_ext::collision;
using Eigen::Vector3d;
using ompl_ext::test::boxBoxDistance;
using ompl_ext::test::pointBoxDistance;
using ompl_ext::test::ReferenceBox;

namespace
{
    Eigen::Quaterniond randomRotation(ompl::RNG &rng)
    {
        double q[4];
        rng.quaternion(q);
        return Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
    }

    Eigen::Isometry3d makePose(const Vector3d &p, const Eigen::Quaterniond &q)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = q.toRotationMatrix();
        pose.translation() = p;
        return pose;
    }

    enum class ObstacleKind
    {
        CUBOID,
        SPHERE,
        MESH
    };

    const Vector3d kCenter(1.0, 2.0, 3.0);
    const oc::Cuboid kCuboid{kCenter,
                             {2.0, 1.0, 1.5},
                             Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(1, 1, 0.3).normalized()))};
    const oc::Sphere kSphere{kCenter, 1.0};
    const Vector3d kRobotBox(0.8, 0.4, 0.6);

    std::vector<oc::SpatialRobot> robots()
    {
        oc::TriangleMesh mesh = oc::surfaceMesh(oc::Cuboid{Vector3d::Zero(), kRobotBox});
        mesh.source = "box-shaped mesh";
        return {oc::SpatialRobot::point(), oc::SpatialRobot::sphere(0.3), oc::SpatialRobot::box(kRobotBox),
                oc::SpatialRobot::fromMesh(mesh)};
    }

    /** The exact distance from \e robot at \e pose to the single obstacle of kind \e kind, by closed forms. */
    double referenceDistance(const oc::SpatialRobot &robot, const Eigen::Isometry3d &pose, ObstacleKind kind)
    {
        const ReferenceBox obstacleBox{makePose(kCuboid.center, kCuboid.orientation), kCuboid.size};
        if (robot.type == oc::SpatialRobot::Type::BOX || robot.type == oc::SpatialRobot::Type::MESH)
        {
            const ReferenceBox robotBox{pose, kRobotBox};
            if (kind == ObstacleKind::SPHERE)
                return std::max(0.0, pointBoxDistance(kSphere.center, robotBox) - kSphere.radius);
            return boxBoxDistance(robotBox, obstacleBox);
        }
        const double r = robot.type == oc::SpatialRobot::Type::SPHERE ? robot.radius : 0.0;
        if (kind == ObstacleKind::SPHERE)
            return std::max(0.0, (pose.translation() - kSphere.center).norm() - r - kSphere.radius);
        return std::max(0.0, pointBoxDistance(pose.translation(), obstacleBox) - r);
    }
}  // namespace

class SpatialWorldDistance : public ::testing::TestWithParam<std::tuple<std::size_t, ObstacleKind>>
{
};

// 10⁵ configurations over the 12 robot–obstacle pairs, half of them within 10⁻⁶–10⁻¹ of contact (found by bisection
// along a random direction, with a random orientation: face–corner, edge–edge and corner–corner contacts all occur):
// the world's distance is never above the closed-form distance, and within 10⁻⁶ below it.
TEST_P(SpatialWorldDistance, NeverAboveTheExactDistanceNearContact)
{
    const oc::SpatialRobot robot = robots()[std::get<0>(GetParam())];
    const ObstacleKind kind = std::get<1>(GetParam());
    oc::SpatialWorld world;
    if (kind == ObstacleKind::CUBOID)
        world.add(kCuboid);
    else if (kind == ObstacleKind::SPHERE)
        world.add(kSphere);
    else
        world.add(oc::surfaceMesh(kCuboid));
    const oc::SpatialBody body = oc::SpatialWorld::body(robot);
    ompl::RNG rng(31 + std::get<0>(GetParam()) * 3 + static_cast<int>(kind));
    const ReferenceBox obstacleBox{makePose(kCuboid.center, kCuboid.orientation), kCuboid.size};
    const int samples = ompl_ext::test::scaledForSanitizers(100000 / 12 + 1);
    int overestimates = 0, nearContact = 0, contacts = 0;
    double worstOver = 0.0, worstUnder = 0.0;
    for (int i = 0; i < samples; ++i)
    {
        const Eigen::Quaterniond q = randomRotation(rng);
        Vector3d u(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
        u.normalize();
        double rho = rng.uniformReal(0.0, 3.0);
        if (i % 2 == 0)
        {
            // Bisect for the contact distance along u, then back off by a gap of 10⁻⁶ to 10⁻¹.
            double inside = 0.0, outside = 4.0;
            for (int k = 0; k < 50; ++k)
            {
                const double mid = 0.5 * (inside + outside);
                (referenceDistance(robot, makePose(kCenter + mid * u, q), kind) > 0.0 ? outside : inside) = mid;
            }
            rho = outside + std::pow(10.0, rng.uniformReal(-6.0, -1.0));
        }
        const Eigen::Isometry3d pose = makePose(kCenter + rho * u, q);
        if (kind == ObstacleKind::MESH && pointBoxDistance(pose.translation(), obstacleBox) <= 0.0)
            continue;  // a robot inside a mesh obstacle is free by definition (surface only, as in OMPL.app)
        const double exact = referenceDistance(robot, pose, kind);
        const double d = world.distance(body, pose);
        contacts += exact <= 0.0;
        nearContact += exact > 0.0 && exact < 0.1;
        if (d > exact + 1e-12)
            ++overestimates;
        worstOver = std::max(worstOver, d - exact);
        if (exact > 0.0)
            worstUnder = std::max(worstUnder, exact - d);
        if (exact <= 0.0)
        {
            EXPECT_EQ(d, 0.0);
        }
    }
    EXPECT_EQ(overestimates, 0) << "worst overestimate " << worstOver;
    EXPECT_LT(worstUnder, 1e-6);
    EXPECT_GT(nearContact, samples / 3);
    if (!(kind == ObstacleKind::MESH && robot.type == oc::SpatialRobot::Type::POINT))
    {
        EXPECT_GT(contacts, samples / 20);  // a point is in contact with a surface only on it
    }
}

INSTANTIATE_TEST_SUITE_P(RobotsAndObstacles, SpatialWorldDistance,
                         ::testing::Combine(::testing::Values(0u, 1u, 2u, 3u),
                                            ::testing::Values(ObstacleKind::CUBOID, ObstacleKind::SPHERE,
                                                              ObstacleKind::MESH)));

// Parallel faces, parallel edges and corner to corner, axis-aligned, at gaps from 10⁻⁹ to 1.
TEST(SpatialWorldDistance, ParallelFacesEdgesAndCorners)
{
    oc::SpatialWorld world;
    world.add(oc::Cuboid{Vector3d::Zero(), {2.0, 2.0, 2.0}});
    const oc::SpatialBody body = oc::SpatialWorld::body(oc::SpatialRobot::box({1.0, 1.0, 1.0}));
    for (double gap : {1e-9, 1e-6, 1e-3, 0.1, 1.0})
    {
        const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
        const Eigen::Quaterniond yaw45(Eigen::AngleAxisd(M_PI / 4, Vector3d::UnitZ()));
        // Face to face.
        double d = world.distance(body, makePose({1.5 + gap, 0.0, 0.0}, identity));
        EXPECT_LE(d, gap);
        EXPECT_GT(d, gap - 1e-8);
        // Edge to edge, parallel (both along z).
        const Vector3d diagonal = Vector3d(1.0, 1.0, 0.0).normalized();
        d = world.distance(body, makePose(Vector3d(1.5, 1.5, 0.0) + gap * diagonal, identity));
        EXPECT_LE(d, gap);
        EXPECT_GT(d, gap - 1e-8);
        // Corner to corner.
        d = world.distance(body, makePose(Vector3d(1.5, 1.5, 1.5) + gap * Vector3d::Ones().normalized(), identity));
        EXPECT_LE(d, gap);
        EXPECT_GT(d, gap - 1e-8);
        // An edge of the robot (turned 45° about z) against a face.
        d = world.distance(body, makePose({1.0 + 0.5 * std::sqrt(2.0) + gap, 0.0, 0.0}, yaw45));
        EXPECT_LE(d, gap + 1e-15);
        EXPECT_GT(d, gap - 1e-8);
    }
    EXPECT_TRUE(world.collides(body, makePose({1.5, 0.0, 0.0}, Eigen::Quaterniond::Identity())))
        << "touching is contact";
    EXPECT_TRUE(world.collides(body, makePose({0.1, 0.2, 0.0}, Eigen::Quaterniond::Identity())))
        << "a robot inside a solid box is in contact";
    const oc::SpatialBody big = oc::SpatialWorld::body(oc::SpatialRobot::box({5.0, 5.0, 5.0}));
    EXPECT_TRUE(world.collides(big, makePose({0.2, 0.0, 0.0}, Eigen::Quaterniond::Identity())))
        << "a box enclosing an obstacle is in contact";
}

namespace
{
    constexpr double kMargin = 0.02;

    struct SpatialCertifiedWorld
    {
        ob::SpaceInformationPtr si;
        std::shared_ptr<oc::CertifiedMotionValidator> validator;
        std::vector<ReferenceBox> boxes;
        oc::Sphere sphere{{6.0, 6.0, 6.0}, 1.0};
    };

    SpatialCertifiedWorld spatialCertifiedWorld(const oc::SpatialRobot &robot)
    {
        SpatialCertifiedWorld w;
        ob::RealVectorBounds bounds(3);
        bounds.setLow(-20.0);
        bounds.setHigh(30.0);
        auto space = std::make_shared<ob::SE3StateSpace>();
        space->setBounds(bounds);
        w.si = std::make_shared<ob::SpaceInformation>(space);
        auto world = std::make_shared<oc::SpatialWorld>();
        const std::vector<oc::Cuboid> cuboids{
            {{5.0, 5.0, 3.0}, {2.0, 1.0, 3.0}, Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Vector3d::UnitZ()))},
            {{8.0, 5.0, 5.0}, {0.3, 6.0, 4.0}, Eigen::Quaterniond::Identity()},
            {{3.0, 8.0, 6.0},
             {1.5, 1.5, 1.5},
             Eigen::Quaterniond(Eigen::AngleAxisd(0.9, Vector3d(1, 2, 3).normalized()))}};
        for (const oc::Cuboid &c : cuboids)
        {
            world->add(c);
            w.boxes.push_back({makePose(c.center, c.orientation), c.size});
        }
        world->add(w.sphere);
        w.si->setStateValidityChecker(std::make_shared<oc::SpatialValidityChecker>(w.si, world, robot, kMargin));
        w.validator = std::make_shared<oc::CertifiedMotionValidator>(
            w.si, oc::CertifiedMotionValidator::spatialSweepBound(w.si, robot.boundingRadius()));
        w.si->setMotionValidator(w.validator);
        w.si->setup();
        return w;
    }

    /** Exact distance of a box robot (or a sphere robot if \e size is zero and \e radius positive) to the world. */
    double referenceDistance(const SpatialCertifiedWorld &w, const Eigen::Isometry3d &pose,
                             const oc::SpatialRobot &robot)
    {
        double d = std::numeric_limits<double>::infinity();
        const double reach = robot.boundingRadius();
        for (const ReferenceBox &box : w.boxes)
        {
            if ((pose.translation() - box.pose.translation()).norm() - reach - 0.5 * box.size.norm() > 2.0 * kMargin)
                continue;  // certainly farther than the completeness threshold
            d = std::min(d, robot.type == oc::SpatialRobot::Type::BOX ?
                                boxBoxDistance({pose, robot.size}, box) :
                                std::max(0.0, pointBoxDistance(pose.translation(), box) - robot.radius));
        }
        const double toSphere = robot.type == oc::SpatialRobot::Type::BOX ?
                                    pointBoxDistance(w.sphere.center, {pose, robot.size}) - w.sphere.radius :
                                    (pose.translation() - w.sphere.center).norm() - robot.radius - w.sphere.radius;
        return std::min(d, std::max(0.0, toSphere));
    }
}  // namespace

class SpatialCertifiedSoundness : public ::testing::TestWithParam<std::size_t>
{
};

// 3000 random SE(3) motions per robot (box, sphere), many ending near contact: a certified motion never has a state
// in contact under dense closed-form sampling (one sample per 0.002 of sweep), and every motion whose samples are all
// at least 1.05·δ from obstacles is certified within budget(B) queries, and none takes more than 2⌈B/δ⌉ + 3. A tenth of
// them under sanitizers.
TEST_P(SpatialCertifiedSoundness, SoundAndCompleteAtTheMarginWithinItsBudget)
{
    const oc::SpatialRobot robot =
        GetParam() == 0 ? oc::SpatialRobot::box({1.0, 0.5, 0.3}) : oc::SpatialRobot::sphere(0.4);
    const SpatialCertifiedWorld w = spatialCertifiedWorld(robot);
    const auto sweepBound = oc::CertifiedMotionValidator::spatialSweepBound(w.si, robot.boundingRadius());
    ompl::RNG rng(41 + GetParam());
    ob::ScopedState<ob::SE3StateSpace> a(w.si->getStateSpace()), b(w.si->getStateSpace()), x(w.si->getStateSpace());
    unsigned int certified = 0, farMotions = 0, unsound = 0, missed = 0, overBudget = 0, overSampleBound = 0;
    const int motions = ompl_ext::test::scaledForSanitizers(3000);
    const auto setRotation = [](ob::SE3StateSpace::StateType *s, const Eigen::Quaterniond &q) {
        s->rotation().x = q.x();
        s->rotation().y = q.y();
        s->rotation().z = q.z();
        s->rotation().w = q.w();
    };
    for (int k = 0; k < motions; ++k)
    {
        Eigen::Quaterniond qa;
        do
        {
            a->setXYZ(rng.uniformReal(1.0, 10.0), rng.uniformReal(2.0, 10.0), rng.uniformReal(0.0, 9.0));
            qa = randomRotation(rng);
            setRotation(a.get(), qa);
        } while (!w.si->isValid(a.get()));
        const double reach = rng.uniformReal(0.05, 3.0);
        b->setXYZ(a->getX() + rng.uniformReal(-reach, reach), a->getY() + rng.uniformReal(-reach, reach),
                  a->getZ() + rng.uniformReal(-reach, reach));
        Vector3d axis(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
        setRotation(b.get(), qa * Eigen::Quaterniond(Eigen::AngleAxisd(rng.uniformReal(0.0, 1.0), axis.normalized())));
        if (!w.si->isValid(b.get()))
            continue;
        const oc::MotionCertificate result = w.validator->certify(a.get(), b.get());
        const double sweep = sweepBound(a.get(), b.get()).total();
        const int samples = std::max(2, static_cast<int>(std::ceil(sweep / 0.002)));
        double closest = std::numeric_limits<double>::infinity();
        for (int j = 0; j <= samples; ++j)
        {
            w.si->getStateSpace()->interpolate(a.get(), b.get(), static_cast<double>(j) / samples, x.get());
            closest = std::min(closest, referenceDistance(w, oc::SpatialValidityChecker::pose(x.get()), robot));
        }
        certified += result.certified();
        unsound += result.certified() && closest <= 0.0;
        if (closest >= 1.05 * kMargin)
        {
            ++farMotions;
            missed += !result.certified();
        }
        overBudget += result.queries > w.validator->budget(sweep);
        overSampleBound += result.queries > 2.0 * std::ceil(sweep / kMargin) + 3.0;
    }
    EXPECT_EQ(unsound, 0u);
    EXPECT_EQ(missed, 0u) << farMotions << " motions at least 1.05 δ from obstacles";
    EXPECT_EQ(overBudget, 0u);
    EXPECT_EQ(overSampleBound, 0u);
    EXPECT_GT(certified, static_cast<unsigned int>(motions / 10));
    EXPECT_GT(farMotions, static_cast<unsigned int>(motions / 10));
    EXPECT_LT(farMotions, static_cast<unsigned int>(motions)) << "some motions must come near contact";
}

INSTANTIATE_TEST_SUITE_P(BoxAndSphereRobots, SpatialCertifiedSoundness, ::testing::Values(0u, 1u));

TEST(SpatialValidityChecker, ContactDistanceIncludesTheBoundsAndRejectsOtherSpaces)
{
    const SpatialCertifiedWorld w = spatialCertifiedWorld(oc::SpatialRobot::sphere(0.4));
    ob::ScopedState<ob::SE3StateSpace> s(w.si->getStateSpace());
    s->setXYZ(-19.5, 0.0, 0.0);
    s->rotation().setIdentity();
    const auto &checker = *std::static_pointer_cast<oc::SpatialValidityChecker>(w.si->getStateValidityChecker());
    EXPECT_NEAR(checker.contactDistance(s.get()), 0.5, 1e-12);
    s->setXYZ(-21.0, 0.0, 0.0);
    EXPECT_EQ(checker.contactDistance(s.get()), 0.0);
    EXPECT_FALSE(checker.isValid(s.get()));
    s->setXYZ(6.0, 6.0, 7.0 + 0.4 + kMargin * 0.5);
    EXPECT_FALSE(checker.isValid(s.get())) << "closer than the margin to the sphere";
    s->setXYZ(6.0, 6.0, 7.0 + 0.4 + kMargin * 1.5);
    EXPECT_TRUE(checker.isValid(s.get()));
    auto r2 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(2));
    EXPECT_THROW(oc::SpatialValidityChecker(r2, std::make_shared<oc::SpatialWorld>(), oc::SpatialRobot::point()),
                 std::invalid_argument);
}
