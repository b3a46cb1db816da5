// The clearance margin: distances that are lower bounds near contact, sound certification within its query
// budget, and discrete Dubins / Reeds-Shepp checks that sample the whole curve.

#include "TestScale.h"
#include "collision/ReferenceGeometry.h"

#include "ompl_ext/collision/CertifiedMotionValidator.h"
#include "ompl_ext/collision/PlanarValidityChecker.h"
#include "ompl_ext/spaces/DubinsStateSpace.h"

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <array>
#include <cmath>
#include <string>

namespace
{
    namespace ob = ompl::base;
    namespace oc = ompl_ext::collision;
    using Eigen::Vector2d;
    using ompl_ext::test::convexPolygonDistance;
    using ompl_ext::test::rectangle;

    const Vector2d kRobotSize(1.0, 0.5);

    /** The robot types as a box outline, so one closed-form reference serves all: a box robot and a mesh robot
        (the same box as an extruded triangle mesh). */
    std::vector<oc::PlanarRobot> boxLikeRobots()
    {
        const auto outline = rectangle(Vector2d::Zero(), kRobotSize, 0.0);
        return {oc::PlanarRobot::box(kRobotSize.x(), kRobotSize.y()),
                oc::PlanarRobot::fromMesh(oc::extrude(oc::Polygon{outline}, -0.5, 0.5))};
    }

    /** A pose near the obstacle outline \e target: a random yaw, and a position a random distance in [0, 0.05]
        beyond a random boundary point of the obstacle, pushed out along the obstacle's outward normal (so
        face-corner, corner-corner and edge-edge contacts all occur). */
    Eigen::Vector3d poseNearContact(ompl::RNG &rng, const std::vector<Vector2d> &target)
    {
        const std::size_t i = static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(target.size()) - 1));
        const Vector2d a = target[i], b = target[(i + 1) % target.size()];
        const Vector2d onEdge = a + rng.uniform01() * (b - a);
        const Vector2d normal = Vector2d((b - a).y(), -(b - a).x()).normalized();  // outward for CCW
        const double yaw = rng.uniformInt(0, 3) == 0 ? M_PI / 2 * rng.uniformInt(0, 3) : rng.uniformReal(-M_PI, M_PI);
        // Place the robot so that its reach along the normal ends near the edge.
        const auto body = rectangle(Vector2d::Zero(), kRobotSize, yaw);
        double reach = 0.0;
        for (const Vector2d &c : body)
            reach = std::max(reach, -normal.dot(c));
        const Vector2d p = onEdge + normal * (reach + rng.uniformReal(-0.01, 0.05)) +
                           rng.uniformReal(-0.3, 0.3) * Vector2d(-normal.y(), normal.x());
        return {p.x(), p.y(), yaw};
    }
}  // namespace

// 10⁵ configurations near contact (box and mesh robots against a box and a convex polygon, edge-on and at random
// angles): the world's distance is never above the exact one, and is within 1e-9 of it.
TEST(PlanarWorldDistance, NeverAboveTheExactDistanceNearContact)
{
    const oc::Box box{{5.0, 5.0}, {2.0, 1.0}, 0.6};
    const oc::Polygon polygon{{{4.0, 4.0}, {6.2, 4.3}, {6.0, 6.0}, {4.5, 6.4}}};
    unsigned int overestimates = 0, compared = 0, touching = 0;
    double worstUnderestimate = 0.0;
    for (const oc::PlanarObstacle &obstacle : {oc::PlanarObstacle(box), oc::PlanarObstacle(polygon)})
    {
        oc::PlanarWorld world;
        world.add(obstacle);
        const std::vector<Vector2d> target = oc::outline(obstacle);
        for (const oc::PlanarRobot &robot : boxLikeRobots())
        {
            const oc::PlanarBody body = oc::PlanarWorld::body(robot);
            for (unsigned int seed : {1u, 2u, 3u})
            {
                ompl::RNG rng(seed);
                for (int k = 0; k < 25000 / 3 + 1; ++k)
                {
                    const Eigen::Vector3d pose = poseNearContact(rng, target);
                    const double exact = convexPolygonDistance(rectangle(pose.head<2>(), kRobotSize, pose.z()), target);
                    const double d = world.distance(body, pose.x(), pose.y(), pose.z());
                    ++compared;
                    touching += exact == 0.0;
                    overestimates += d > exact;
                    worstUnderestimate = std::max(worstUnderestimate, exact - d);
                }
            }
        }
    }
    EXPECT_GE(compared, 100000u);
    EXPECT_EQ(overestimates, 0u) << compared << " compared";
    EXPECT_LT(worstUnderestimate, 1e-9);
    EXPECT_GT(touching, compared / 20) << "samples must include contact";
}

// A mesh obstacle (FCL's triangle-triangle distances) near contact: never above the exact distance either.
TEST(PlanarWorldDistance, MeshObstaclesNeverAboveTheExactDistance)
{
    const oc::Box box{{5.0, 5.0}, {2.0, 1.0}, 0.6};
    const std::vector<Vector2d> target = oc::outline(box);
    oc::PlanarWorld world;
    world.add(oc::extrude(oc::Polygon{target}, -1.0, 1.0));
    unsigned int overestimates = 0, compared = 0;
    double worstUnderestimate = 0.0;
    for (const oc::PlanarRobot &robot : boxLikeRobots())
    {
        const oc::PlanarBody body = oc::PlanarWorld::body(robot);
        for (unsigned int seed : {4u, 5u, 6u})
        {
            ompl::RNG rng(seed);
            for (int k = 0; k < 2000; ++k)
            {
                const Eigen::Vector3d pose = poseNearContact(rng, target);
                const double exact = convexPolygonDistance(rectangle(pose.head<2>(), kRobotSize, pose.z()), target);
                const double d = world.distance(body, pose.x(), pose.y(), pose.z());
                ++compared;
                overestimates += d > exact + 1e-12;
                worstUnderestimate = std::max(worstUnderestimate, exact - d);
            }
        }
    }
    EXPECT_EQ(overestimates, 0u) << compared << " compared";
    EXPECT_LT(worstUnderestimate, 1e-6);
}

// Exactly constructed contacts: parallel edges, a corner on a face and corner to corner, at gaps down to 1e-9.
TEST(PlanarWorldDistance, ParallelEdgesCornerOnFaceAndCornerToCorner)
{
    oc::PlanarWorld world;
    world.add(oc::Box{{0.0, 0.0}, {2.0, 2.0}, 0.0});
    const oc::PlanarBody body = oc::PlanarWorld::body(oc::PlanarRobot::box(1.0, 0.5));
    for (double gap : {1.0, 1e-3, 1e-6, 1e-9})
    {
        // Parallel edges: the robot's back face 'gap' beyond the box's right face.
        EXPECT_LE(world.distance(body, 1.0 + 0.5 + gap, 0.3, 0.0), gap);
        EXPECT_GT(world.distance(body, 1.0 + 0.5 + gap, 0.3, 0.0), gap - 1e-9);
        // A robot corner on the face: rotated 45°, its leftmost corner at x = 1 + gap.
        const double reach = 0.5 * (1.0 + 0.5) / std::sqrt(2.0);
        EXPECT_LE(world.distance(body, 1.0 + reach + gap, 0.0, M_PI / 4), gap);
        EXPECT_GT(world.distance(body, 1.0 + reach + gap, 0.0, M_PI / 4), gap - 1e-9);
        // Corner to corner, along the diagonal.
        const Vector2d corner(1.0 + 0.5, 1.0 + 0.25);
        const Vector2d p = corner + gap / std::sqrt(2.0) * Vector2d(1.0, 1.0);
        EXPECT_LE(world.distance(body, p.x(), p.y(), 0.0), gap + 1e-15);
        EXPECT_GT(world.distance(body, p.x(), p.y(), 0.0), gap - 1e-9);
    }
    EXPECT_EQ(world.distance(body, 1.5, 0.3, 0.0), 0.0) << "touching is contact";
    EXPECT_TRUE(world.collides(body, 1.5, 0.3, 0.0));
}

namespace
{
    struct CertifiedWorld
    {
        ob::SpaceInformationPtr si;
        std::shared_ptr<oc::CertifiedMotionValidator> validator;
        std::shared_ptr<oc::PlanarValidityChecker> checker;
    };

    const double kMargin = 0.02;

    CertifiedWorld certifiedWorld(const oc::PlanarRobot &robot, bool dubins)
    {
        ob::RealVectorBounds bounds(2);
        bounds.setLow(-20.0);
        bounds.setHigh(30.0);
        std::shared_ptr<ob::SE2StateSpace> space =
            dubins ? std::make_shared<ompl_ext::spaces::DubinsStateSpace>(0.8) : std::make_shared<ob::SE2StateSpace>();
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        auto world = std::make_shared<oc::PlanarWorld>();
        world->add(oc::Box{{5.0, 5.0}, {2.0, 1.0}, 0.6});
        world->add(oc::Box{{8.0, 5.0}, {0.3, 6.0}, 0.0});
        world->add(oc::Polygon{{{1.0, 7.0}, {3.0, 7.0}, {3.0, 9.0}, {2.0, 8.0}, {1.0, 9.0}}});
        auto checker = std::make_shared<oc::PlanarValidityChecker>(si, world, robot, kMargin);
        si->setStateValidityChecker(checker);
        auto validator = std::make_shared<oc::CertifiedMotionValidator>(
            si, oc::CertifiedMotionValidator::planarSweepBound(si, robot.boundingRadius()));
        si->setMotionValidator(validator);
        si->setup();
        return {si, validator, checker};
    }

    /** The exact distance of a box-outlined robot at \e pose to the world of certifiedWorld(). */
    double referenceDistance(const Eigen::Vector3d &pose, const Vector2d &size)
    {
        const auto body = rectangle(pose.head<2>(), size, pose.z());
        return std::min({convexPolygonDistance(body, rectangle({5.0, 5.0}, {2.0, 1.0}, 0.6)),
                         convexPolygonDistance(body, rectangle({8.0, 5.0}, {0.3, 6.0}, 0.0)),
                         convexPolygonDistance(body, {{1.0, 7.0}, {3.0, 7.0}, {3.0, 8.0}}),
                         convexPolygonDistance(body, {{1.0, 7.0}, {2.0, 8.0}, {1.0, 9.0}}),
                         convexPolygonDistance(body, {{3.0, 7.0}, {3.0, 9.0}, {2.0, 8.0}})});
    }

    Eigen::Vector3d poseOf(const ob::State *s)
    {
        const auto *se2 = s->as<ob::SE2StateSpace::StateType>();
        return {se2->getX(), se2->getY(), se2->getYaw()};
    }
}  // namespace

class CertifiedSoundness : public ::testing::TestWithParam<std::tuple<bool, std::size_t>>
{
};

// 10⁴ random motions per robot type (half on SE(2), half on Dubins), many ending near contact: a certified motion
// never has a state in contact under dense exact sampling (1000 samples), and every motion that dense sampling
// finds at least 1.05·δ from obstacles (ends included) is certified within budget(B) queries; no motion, certified
// or not, takes more than 2⌈B/δ⌉ + 3 queries (the split rule keeps samples δ/(2B) apart). Under sanitizers,
// which look for memory and undefined-behaviour errors rather than rare geometry, a tenth of them.
TEST_P(CertifiedSoundness, SoundAndCompleteAtTheMarginWithinItsBudget)
{
    const bool dubins = std::get<0>(GetParam());
    const oc::PlanarRobot robot = boxLikeRobots()[std::get<1>(GetParam())];
    {
        {
            const CertifiedWorld w = certifiedWorld(robot, dubins);
            ompl::RNG rng(dubins ? 21 : 22);
            ob::ScopedState<ob::SE2StateSpace> a(w.si->getStateSpace()), b(w.si->getStateSpace()),
                x(w.si->getStateSpace());
            unsigned int certified = 0, farMotions = 0, unsoundMotions = 0, missed = 0, overBudget = 0,
                         overSampleBound = 0;
            const int motions = ompl_ext::test::scaledForSanitizers(5000);
            for (int k = 0; k < motions; ++k)
            {
                do
                {
                    a->setXY(rng.uniformReal(0.0, 10.0), rng.uniformReal(2.0, 10.0));
                    a->setYaw(rng.uniformReal(-M_PI, M_PI));
                } while (!w.si->isValid(a.get()));
                const double reach = rng.uniformReal(0.05, 3.0);
                b->setXY(a->getX() + rng.uniformReal(-reach, reach), a->getY() + rng.uniformReal(-reach, reach));
                b->setYaw(a->getYaw() + rng.uniformReal(-1.0, 1.0));
                w.si->enforceBounds(b.get());
                if (!w.si->isValid(b.get()))
                    continue;
                const oc::MotionCertificate result = w.validator->certify(a.get(), b.get());
                double closest = std::numeric_limits<double>::infinity();
                for (int j = 0; j <= 1000; ++j)
                {
                    w.si->getStateSpace()->interpolate(a.get(), b.get(), j / 1000.0, x.get());
                    closest = std::min(closest, referenceDistance(poseOf(x.get()), kRobotSize));
                }
                certified += result.certified();
                if (result.certified() && closest <= 0.0)
                    ++unsoundMotions;
                if (closest >= 1.05 * kMargin)
                {
                    ++farMotions;
                    missed += !result.certified();
                }
                const double sweep =
                    oc::CertifiedMotionValidator::planarSweepBound(w.si, robot.boundingRadius())(a.get(), b.get())
                        .total();
                overBudget += result.queries > w.validator->budget(sweep);
                // Every sample lies at least δ/2 (in sweep) from the others, so no motion needs more than this.
                overSampleBound += result.queries > 2.0 * std::ceil(sweep / kMargin) + 3.0;
            }
            EXPECT_EQ(unsoundMotions, 0u) << (dubins ? "dubins" : "se2");
            EXPECT_EQ(missed, 0u) << farMotions << " motions at least 1.05 δ from obstacles";
            EXPECT_EQ(overBudget, 0u);
            EXPECT_EQ(overSampleBound, 0u);
            EXPECT_GT(certified, static_cast<unsigned int>(motions / 10));
            EXPECT_GT(farMotions, static_cast<unsigned int>(motions / 10));
        }
    }
}

INSTANTIATE_TEST_SUITE_P(SpacesAndRobots, CertifiedSoundness,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(0u, 1u)));

// Tight cases, where any slack in the certificate shows: a point on R² crossing a wall 10⁻⁴ thick head-on, and a
// plate 5·10⁻⁵ thick (a box robot) crossing a wall 5·10⁻⁵ thick on SE(2) (yaw 0, translating) and on Dubins (driving
// straight), from and to states outside the margin on either side. Along these motions the sweep bound is exact and
// the contact distance falls and rises at the rate the robot moves, while robot and wall overlap over 10⁻⁴ of the
// motion: a contact distance too high by more than 5·10⁻⁵ at the two ends would certify a motion through the wall.
// 0 of them may be certified.
TEST(CertifiedMotionValidator, NeverCertifiesCrossingAThinWallHeadOn)
{
    constexpr double kOverlap = 1e-4;  // robot thickness + wall thickness, along the motion
    constexpr double kPlate = 5e-5;
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-20.0);
    bounds.setHigh(30.0);
    struct Case
    {
        const char *name;
        oc::PlanarRobot robot;
        double thickness;  // of the robot, along x
    };
    for (const Case &c :
         {Case{"r2 point", oc::PlanarRobot::point(), 0.0}, Case{"se2 plate", oc::PlanarRobot::box(kPlate, 0.5), kPlate},
          Case{"dubins plate", oc::PlanarRobot::box(kPlate, 0.5), kPlate}})
    {
        const std::string name = c.name;
        const double wall = kOverlap - c.thickness, halfLength = 0.5 * c.thickness;
        auto world = std::make_shared<oc::PlanarWorld>();
        world->add(oc::Box{{5.0, 5.0}, {wall, 4.0}, 0.0});
        ob::StateSpacePtr space;
        if (name == "r2 point")
        {
            auto r2 = std::make_shared<ob::RealVectorStateSpace>(2);
            r2->setBounds(bounds);
            space = r2;
        }
        else
        {
            std::shared_ptr<ob::SE2StateSpace> se2 = name == "dubins plate" ?
                                                         std::make_shared<ompl_ext::spaces::DubinsStateSpace>(0.8) :
                                                         std::make_shared<ob::SE2StateSpace>();
            se2->setBounds(bounds);
            space = se2;
        }
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(std::make_shared<oc::PlanarValidityChecker>(si, world, c.robot, kMargin));
        const auto validator = std::make_shared<oc::CertifiedMotionValidator>(
            si, oc::CertifiedMotionValidator::planarSweepBound(si, c.robot.boundingRadius()));
        si->setMotionValidator(validator);
        si->setup();
        ob::ScopedState<> a(space), b(space);
        ompl::RNG rng(31);
        unsigned int certified = 0, tried = 0;
        const int motions = ompl_ext::test::scaledForSanitizers(3000);
        for (int k = 0; k < motions; ++k)
        {
            // Front face from 0.02–2 before the wall to 0.02–2 past it (ends valid at the margin δ = 0.02).
            const double y = rng.uniformReal(3.5, 6.5);
            const double before = 5.0 - 0.5 * wall - halfLength - rng.uniformReal(1.0001 * kMargin, 2.0);
            const double after = 5.0 + 0.5 * wall + halfLength + rng.uniformReal(1.0001 * kMargin, 2.0);
            a[0] = before;
            a[1] = y;
            b[0] = after;
            b[1] = y;
            if (name != "r2 point")
                a[2] = b[2] = 0.0;
            ASSERT_TRUE(si->isValid(a.get()) && si->isValid(b.get())) << name;
            ++tried;
            certified += validator->certify(a.get(), b.get()).certified() ? 1 : 0;
            // Back again, certified from its start: a car heads the other way (facing +x it would loop round).
            if (name != "r2 point")
                a[2] = b[2] = M_PI;
            certified += validator->certify(b.get(), a.get(), true).certified() ? 1 : 0;
        }
        EXPECT_EQ(certified, 0u) << name << ": motions through a wall " << wall << " thick, of " << 2 * tried;
    }
}

// The Dubins sweep profile is a true bound, piece by piece: between consecutive samples along the curve no corner
// of a 1 × 0.5 box moves farther than the profile allows. It is tighter than the uniform bound L·(1 + r/ρ) wherever
// the curve drives straight, and equals L on a straight line.
TEST(CertifiedMotionValidator, DubinsSweepProfileBoundsHowFarTheBodyMoves)
{
    const oc::PlanarRobot robot = oc::PlanarRobot::box(1.0, 0.5);
    const CertifiedWorld w = certifiedWorld(robot, true);
    const auto sweepBound = oc::CertifiedMotionValidator::planarSweepBound(w.si, robot.boundingRadius());
    const double rho = w.si->getStateSpace()->as<ompl_ext::spaces::DubinsStateSpace>()->getTurningRadius();
    const std::array<Eigen::Vector2d, 4> corners{{{0.5, 0.25}, {0.5, -0.25}, {-0.5, 0.25}, {-0.5, -0.25}}};
    auto corner = [&](const ob::State *s, const Eigen::Vector2d &c) {
        const Eigen::Vector3d pose = poseOf(s);
        return Eigen::Vector2d(pose.x() + std::cos(pose.z()) * c.x() - std::sin(pose.z()) * c.y(),
                               pose.y() + std::sin(pose.z()) * c.x() + std::cos(pose.z()) * c.y());
    };
    ompl::RNG rng(17);
    ob::ScopedState<ob::SE2StateSpace> a(w.si->getStateSpace()), b(w.si->getStateSpace()), x(w.si->getStateSpace()),
        y(w.si->getStateSpace());
    unsigned int exceeded = 0, tighter = 0;
    const int motions = 500, samples = 400;
    for (int k = 0; k < motions; ++k)
    {
        a->setXY(rng.uniformReal(0.0, 10.0), rng.uniformReal(0.0, 10.0));
        a->setYaw(rng.uniformReal(-M_PI, M_PI));
        b->setXY(rng.uniformReal(0.0, 10.0), rng.uniformReal(0.0, 10.0));
        b->setYaw(rng.uniformReal(-M_PI, M_PI));
        const oc::SweepProfile profile = sweepBound(a.get(), b.get());
        const double length = w.si->distance(a.get(), b.get());
        ASSERT_NEAR(profile.t[0], 0.0, 0.0);
        ASSERT_NEAR(profile.t[profile.knots - 1], 1.0, 0.0);
        EXPECT_GE(profile.total(), length * (1.0 - 1e-12));
        EXPECT_LE(profile.total(), length * (1.0 + robot.boundingRadius() / rho) * (1.0 + 1e-12));
        tighter += profile.total() < 0.99 * length * (1.0 + robot.boundingRadius() / rho);
        // s(t) at the samples: the inverse of parameterAt on a fine grid of sweeps.
        w.si->copyState(x.get(), a.get());
        double previousSweep = 0.0;
        for (int j = 1; j <= samples; ++j)
        {
            const double sweep = profile.total() * j / samples;
            w.si->getStateSpace()->interpolate(a.get(), b.get(), profile.parameterAt(sweep), y.get());
            for (const Eigen::Vector2d &c : corners)
                exceeded += (corner(y.get(), c) - corner(x.get(), c)).norm() > sweep - previousSweep + 1e-9;
            w.si->copyState(x.get(), y.get());
            previousSweep = sweep;
        }
    }
    EXPECT_EQ(exceeded, 0u);
    EXPECT_GT(tighter, static_cast<unsigned int>(motions / 2)) << "most curves drive straight part of the way";
    a->setXY(1.0, 1.0);
    a->setYaw(0.3);
    b->setXY(1.0 + 4.0 * std::cos(0.3), 1.0 + 4.0 * std::sin(0.3));
    b->setYaw(0.3);
    EXPECT_NEAR(sweepBound(a.get(), b.get()).total(), 4.0, 1e-9);
}

TEST(CertifiedMotionValidator, ReportsWhyAMotionIsRejected)
{
    const CertifiedWorld w = certifiedWorld(oc::PlanarRobot::box(1.0, 0.5), false);
    ob::ScopedState<ob::SE2StateSpace> a(w.si->getStateSpace()), b(w.si->getStateSpace());
    a->setXY(6.5, 2.0);
    a->setYaw(0.0);
    b->setXY(9.5, 5.0);  // across the thin wall at x = 8
    b->setYaw(0.0);
    oc::MotionCertificate through = w.validator->certify(a.get(), b.get());
    EXPECT_EQ(through.status, oc::MotionCertificate::Status::CONTACT);
    b->setXY(8.0, 5.0);  // inside the wall
    EXPECT_EQ(w.validator->certify(a.get(), b.get()).status, oc::MotionCertificate::Status::END_INVALID);
    // The lastValid overload returns a certified prefix.
    b->setXY(9.5, 5.0);
    std::pair<ob::State *, double> lastValid{w.si->allocState(), -1.0};
    EXPECT_FALSE(w.si->getMotionValidator()->checkMotion(a.get(), b.get(), lastValid));
    EXPECT_GE(lastValid.second, 0.0);
    EXPECT_LT(lastValid.second, 1.0);
    EXPECT_GT(referenceDistance(poseOf(lastValid.first), kRobotSize), 0.0);
    w.si->freeState(lastValid.first);
}

// The validator remembers the contact distances of recent motion ends; answers must be those of a validator that
// has seen nothing: motions among a small pool of states (so ends repeat, as when a follower checks many motions
// from where it stands), compared with a fresh validator per motion. Forgetting them now and then (clearCache(), as
// the benchmarks do before each timed run) changes no answer either.
TEST(CertifiedMotionValidator, RememberedContactDistancesNeverChangeAnAnswer)
{
    const CertifiedWorld w = certifiedWorld(oc::PlanarRobot::box(1.0, 0.5), false);
    const auto sweep =
        oc::CertifiedMotionValidator::planarSweepBound(w.si, oc::PlanarRobot::box(1.0, 0.5).boundingRadius());
    ompl::RNG rng(5);
    std::vector<ob::ScopedState<ob::SE2StateSpace>> pool;
    while (pool.size() < 8)
    {
        ob::ScopedState<ob::SE2StateSpace> s(w.si->getStateSpace());
        s->setXY(rng.uniformReal(3.0, 9.0), rng.uniformReal(3.0, 9.0));
        s->setYaw(rng.uniformReal(-M_PI, M_PI));
        pool.push_back(s);  // valid or not: invalid ends must stay END_INVALID
    }
    unsigned int differences = 0, certified = 0;
    for (int k = 0; k < 2000; ++k)
    {
        const auto &a = pool[rng.uniformInt(0, 7)];
        const auto &b = pool[rng.uniformInt(0, 7)];
        const bool fromStart = rng.uniformBool();
        if (k % 7 == 0)
            w.validator->clearCache();
        const oc::MotionCertificate remembered = w.validator->certify(a.get(), b.get(), fromStart);
        const oc::MotionCertificate fresh =
            oc::CertifiedMotionValidator(w.si, sweep).certify(a.get(), b.get(), fromStart);
        differences += remembered.status != fresh.status || remembered.certifiedFraction != fresh.certifiedFraction ||
                       remembered.queries != fresh.queries;
        certified += remembered.certified();
    }
    EXPECT_EQ(differences, 0u);
    EXPECT_GT(certified, 0u);
}

// An end state that isValid() accepts is never END_INVALID, even where its contact distance (which includes the
// distance of its origin to the bounds) is below the margin.
TEST(CertifiedMotionValidator, EndStatesNearTheBoundsAreValidAsIsValidSays)
{
    const CertifiedWorld w = certifiedWorld(oc::PlanarRobot::box(1.0, 0.5), false);
    ob::ScopedState<ob::SE2StateSpace> a(w.si->getStateSpace()), b(w.si->getStateSpace());
    a->setXY(29.0, 0.0);
    a->setYaw(0.0);
    b->setXY(29.995, 0.0);
    b->setYaw(0.0);
    ASSERT_TRUE(w.si->isValid(b.get()));
    ASSERT_LT(w.checker->contactDistance(b.get()), kMargin);
    EXPECT_NE(w.validator->certify(a.get(), b.get()).status, oc::MotionCertificate::Status::END_INVALID);
}

TEST(MarginValidityChecker, ValidIffTheDistanceIsAtLeastTheMargin)
{
    const CertifiedWorld w = certifiedWorld(oc::PlanarRobot::box(1.0, 0.5), false);
    ob::ScopedState<ob::SE2StateSpace> s(w.si->getStateSpace());
    ompl::RNG rng(5);
    unsigned int near = 0;
    for (int k = 0; k < 20000; ++k)
    {
        s->setXY(rng.uniformReal(0.0, 10.0), rng.uniformReal(0.0, 10.0));
        s->setYaw(rng.uniformReal(-M_PI, M_PI));
        const double exact = referenceDistance(poseOf(s.get()), kRobotSize);
        if (std::abs(exact - kMargin) < 1e-9)
            continue;
        near += exact > 0.0 && exact < kMargin;
        ASSERT_EQ(w.si->isValid(s.get()), exact > kMargin) << "exact distance " << exact;
        ASSERT_LE(w.checker->clearance(s.get()), std::max(0.0, exact - kMargin));
    }
    EXPECT_GT(near, 10u) << "some states must be in contact-free but inside the margin";
    auto si = w.si;
    EXPECT_THROW(oc::PlanarValidityChecker(si, w.checker->world(), oc::PlanarRobot::point(), -0.1),
                 std::invalid_argument);
    EXPECT_THROW(oc::PlanarValidityChecker(si, w.checker->world(), oc::PlanarRobot::point(), std::nan("")),
                 std::invalid_argument);
}

// OMPL 1.5.2 gives a Dubins loop between two nearby poses one segment (issue #811); here a discrete check
// samples the whole curve at the space's resolution.
TEST(DubinsAndReedsSheppDiscreteChecks, SampleTheWholeCurve)
{
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(10.0);
    for (bool reedsShepp : {false, true})
    {
        std::shared_ptr<ob::SE2StateSpace> space;
        if (reedsShepp)
            space = std::make_shared<ompl_ext::spaces::ReedsSheppStateSpace>(1.0);
        else
            space = std::make_shared<ompl_ext::spaces::DubinsStateSpace>(1.0);
        space->setBounds(bounds);
        space->setLongestValidSegmentFraction(0.01);
        space->setup();
        ob::ScopedState<ob::SE2StateSpace> a(space), b(space);
        a->setXY(5.0, 5.0);
        a->setYaw(0.0);
        b->setXY(reedsShepp ? 7.0 : 4.99, 5.0);
        b->setYaw(reedsShepp ? M_PI : 0.0);
        const double length = space->distance(a.get(), b.get());
        EXPECT_GT(length, 2.0);
        EXPECT_GE(space->validSegmentCount(a.get(), b.get()),
                  static_cast<unsigned int>(length / space->getLongestValidSegmentLength()));
    }
}
