#include "collision/ReferenceGeometry.h"

#include "ompl_ext/collision/CertifiedMotionValidator.h"
#include "ompl_ext/collision/ExactPlanarMotionValidator.h"
#include "ompl_ext/collision/PlanarValidityChecker.h"
#include "ompl_ext/spaces/DubinsStateSpace.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/RandomNumbers.h>

namespace
{
    namespace ob = ompl::base;
    namespace oc = ompl_ext::collision;
    using Eigen::Vector2d;
    using ompl_ext::test::rectangle;

    /** Samples closer than this to contact (by the reference) are not compared: FCL's tolerance. */
    constexpr double kAmbiguous = 1e-6;
    constexpr unsigned int kSamples = 10000;

    const oc::Box kBox{{5.0, 5.0}, {2.0, 1.0}, 0.6};
    const oc::Circle kCircle{{5.0, 5.0}, 1.2};
    const oc::Polygon kNonConvex{{{3.5, 3.5}, {6.5, 3.5}, {6.5, 6.5}, {5.0, 4.6}, {3.5, 6.5}}};
    const oc::Polygon kConvex{{{4.0, 4.0}, {6.2, 4.3}, {6.0, 6.0}, {4.5, 6.4}}};

    ob::SpaceInformationPtr planarSpace(bool se2)
    {
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0.0);
        bounds.setHigh(10.0);
        ob::StateSpacePtr space;
        if (se2)
        {
            auto s = std::make_shared<ob::SE2StateSpace>();
            s->setBounds(bounds);
            space = s;
        }
        else
        {
            auto s = std::make_shared<ob::RealVectorStateSpace>(2);
            s->setBounds(bounds);
            space = s;
        }
        return std::make_shared<ob::SpaceInformation>(space);
    }

    std::shared_ptr<oc::PlanarValidityChecker> checker(const ob::SpaceInformationPtr &si, const oc::PlanarObstacle &o,
                                                       const oc::PlanarRobot &robot)
    {
        auto world = std::make_shared<oc::PlanarWorld>();
        world->add(o);
        return std::make_shared<oc::PlanarValidityChecker>(si, world, robot);
    }

    /** Reference signed gap between the robot at (x, y, yaw) and the obstacle (< 0: contact). */
    double referenceGap(const oc::PlanarRobot &robot, const oc::PlanarObstacle &o, const Vector2d &p, double yaw)
    {
        using namespace ompl_ext::test;
        const double r = robot.type == oc::PlanarRobot::Type::DISC ? robot.radius : 0.0;
        if (robot.type == oc::PlanarRobot::Type::BOX)
        {
            const auto body = rectangle(p, robot.size, yaw);
            if (const auto *box = std::get_if<oc::Box>(&o))
                return separatingAxisGap(body, rectangle(box->center, box->size, box->yaw));
            if (const auto *circle = std::get_if<oc::Circle>(&o))
                return signedBoxDistance(circle->center, p, robot.size, yaw) - circle->radius;
            return separatingAxisGap(body, std::get<oc::Polygon>(o).vertices);
        }
        if (const auto *box = std::get_if<oc::Box>(&o))
            return signedBoxDistance(p, box->center, box->size, box->yaw) - r;
        if (const auto *circle = std::get_if<oc::Circle>(&o))
            return (p - circle->center).norm() - circle->radius - r;
        return signedPolygonDistance(p, std::get<oc::Polygon>(o).vertices) - r;
    }

    struct Case
    {
        const char *name;
        oc::PlanarRobot robot;
        oc::PlanarObstacle obstacle;
    };

    std::vector<Case> cases()
    {
        const auto point = oc::PlanarRobot::point(), disc = oc::PlanarRobot::disc(0.4),
                   box = oc::PlanarRobot::box(1.2, 0.5);
        return {{"point_box", point, kBox}, {"point_circle", point, kCircle}, {"point_polygon", point, kNonConvex},
                {"disc_box", disc, kBox},   {"disc_circle", disc, kCircle},   {"disc_polygon", disc, kNonConvex},
                {"box_box", box, kBox},     {"box_circle", box, kCircle},     {"box_polygon", box, kConvex}};
    }
}  // namespace

class PlanarCheckerAgreement : public ::testing::TestWithParam<std::tuple<std::size_t, unsigned int>>
{
};

// The FCL checker and the closed-form reference agree on every sample not within FCL's tolerance of contact.
TEST_P(PlanarCheckerAgreement, ValidityMatchesClosedForm)
{
    const Case c = cases()[std::get<0>(GetParam())];
    ompl::RNG rng(std::get<1>(GetParam()));
    auto si = planarSpace(true);
    auto check = checker(si, c.obstacle, c.robot);
    ob::ScopedState<ob::SE2StateSpace> s(si->getStateSpace());
    unsigned int disagreements = 0, compared = 0, colliding = 0;
    for (unsigned int i = 0; i < kSamples; ++i)
    {
        const Vector2d p(rng.uniformReal(2.0, 8.0), rng.uniformReal(2.0, 8.0));
        const double yaw = rng.uniformReal(-M_PI, M_PI);
        const double gap = referenceGap(c.robot, c.obstacle, p, yaw);
        if (std::abs(gap) < kAmbiguous)
            continue;
        s->setXY(p.x(), p.y());
        s->setYaw(yaw);
        ++compared;
        colliding += gap < 0;
        if (check->isValid(s.get()) != (gap > 0))
            ++disagreements;
    }
    EXPECT_EQ(disagreements, 0u) << c.name << ": " << compared << " compared";
    EXPECT_GT(colliding, compared / 20) << "samples must exercise both outcomes";
    EXPECT_LT(colliding, compared - compared / 20);
}

INSTANTIATE_TEST_SUITE_P(RobotsAndObstacles, PlanarCheckerAgreement,
                         ::testing::Combine(::testing::Range<std::size_t>(0, 9), ::testing::Values(1u, 2u)));

class PlanarClearanceAgreement : public PlanarCheckerAgreement
{
};

// For point and disc robots (the first six cases) the clearance is the exact distance to the obstacle or the
// edge of the bounds, whichever is nearer, to FCL's tolerance.
// Boxes are left out: the separating-axis gap is only a lower bound on their distance.
TEST_P(PlanarClearanceAgreement, ClearanceMatchesClosedForm)
{
    const Case c = cases()[std::get<0>(GetParam())];
    ompl::RNG rng(std::get<1>(GetParam()));
    auto si = planarSpace(false);
    auto check = checker(si, c.obstacle, c.robot);
    ob::ScopedState<> s(si->getStateSpace());
    for (unsigned int i = 0; i < 1000; ++i)
    {
        const Vector2d p(rng.uniformReal(0.0, 10.0), rng.uniformReal(0.0, 10.0));
        const double toBounds = std::min({p.x(), 10.0 - p.x(), p.y(), 10.0 - p.y()});
        const double gap = std::min(toBounds, referenceGap(c.robot, c.obstacle, p, 0.0));
        if (gap <= kAmbiguous)
            continue;
        s[0] = p.x();
        s[1] = p.y();
        ASSERT_NEAR(check->clearance(s.get()), gap, 1e-5 * std::max(1.0, gap)) << c.name << " at " << p.transpose();
    }
}

INSTANTIATE_TEST_SUITE_P(RoundRobots, PlanarClearanceAgreement,
                         ::testing::Combine(::testing::Range<std::size_t>(0, 6), ::testing::Values(1u, 2u)));

namespace
{
    /** Liang–Barsky: does segment [a, b] meet the closed axis-aligned box [lo, hi]? */
    bool segmentMeetsBox(const Vector2d &a, const Vector2d &b, const Vector2d &lo, const Vector2d &hi)
    {
        double t0 = 0.0, t1 = 1.0;
        const Vector2d d = b - a;
        for (int k = 0; k < 2; ++k)
        {
            for (const auto &[p, q] : {std::pair{-d[k], a[k] - lo[k]}, {d[k], hi[k] - a[k]}})
            {
                if (p == 0.0)
                {
                    if (q < 0.0)
                        return false;
                    continue;
                }
                const double t = q / p;
                if (p < 0.0)
                    t0 = std::max(t0, t);
                else
                    t1 = std::min(t1, t);
            }
        }
        return t0 <= t1;
    }
}  // namespace

// The exact validator agrees with an independent segment–box clip on random motions, including ones that graze
// corners (which a discrete check at OMPL's default resolution lets through).
TEST(ExactPlanarMotionValidator, AgreesWithSegmentClipAmongBoxes)
{
    for (unsigned int seed : {1u, 2u, 3u})
    {
        ompl::RNG rng(seed);
        auto si = planarSpace(false);
        auto world = std::make_shared<oc::PlanarWorld>();
        std::vector<std::pair<Vector2d, Vector2d>> boxes;
        for (int i = 0; i < 8; ++i)
        {
            const Vector2d c(rng.uniformReal(1, 9), rng.uniformReal(1, 9)),
                size(rng.uniformReal(0.3, 2), rng.uniformReal(0.3, 2));
            world->add(oc::Box{c, size, 0.0});
            boxes.emplace_back(c - 0.5 * size, c + 0.5 * size);
        }
        auto check = std::make_shared<oc::PlanarValidityChecker>(si, world, oc::PlanarRobot::point());
        si->setStateValidityChecker(check);
        si->setMotionValidator(std::make_shared<oc::ExactPlanarMotionValidator>(si, check));
        si->setup();
        ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
        unsigned int disagreements = 0, valid = 0;
        for (unsigned int i = 0; i < kSamples; ++i)
        {
            do
            {
                a[0] = rng.uniformReal(0, 10), a[1] = rng.uniformReal(0, 10);
            } while (!si->isValid(a.get()));
            do
            {
                b[0] = rng.uniformReal(0, 10), b[1] = rng.uniformReal(0, 10);
            } while (!si->isValid(b.get()));
            if (i % 4 == 0)  // graze a box corner, 1e-6 inside or outside it
            {
                const auto &box = boxes[i % boxes.size()];
                const Vector2d corner = Vector2d(box.first.x(), box.second.y()) +
                                        1e-6 * Vector2d(rng.uniformBool() ? 1 : -1, rng.uniformBool() ? 1 : -1);
                const Vector2d from(a[0], a[1]);
                const Vector2d to = from + 2.0 * (corner - from);
                b[0] = std::clamp(to.x(), 0.0, 10.0), b[1] = std::clamp(to.y(), 0.0, 10.0);
                if (!si->isValid(b.get()))
                    continue;
            }
            bool free = true;
            for (const auto &box : boxes)
                free = free && !segmentMeetsBox({a[0], a[1]}, {b[0], b[1]}, box.first, box.second);
            valid += free;
            if (si->checkMotion(a.get(), b.get()) != free)
            {
                ++disagreements;
            }
        }
        EXPECT_EQ(disagreements, 0u) << "seed " << seed;
        EXPECT_GT(valid, 100u);
    }
}

namespace
{
    void randomPose(ompl::RNG &rng, ob::State *state)
    {
        state->as<ob::SE2StateSpace::StateType>()->setXY(rng.uniformReal(0, 10), rng.uniformReal(0, 10));
        state->as<ob::SE2StateSpace::StateType>()->setYaw(rng.uniformReal(-M_PI, M_PI));
    }

    /** Checks that every motion the certified validator accepts is collision-free at 2000 samples. */
    void expectCertifiedMotionsFree(const ob::SpaceInformationPtr &si, ompl::RNG &rng, unsigned int motions)
    {
        ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace()), x(si->getStateSpace());
        unsigned int accepted = 0, rejected = 0;
        for (unsigned int i = 0; i < motions; ++i)
        {
            do
                randomPose(rng, a.get());
            while (!si->isValid(a.get()));
            do
            {
                randomPose(rng, b.get());
                si->getStateSpace()->interpolate(a.get(), b.get(), 0.3, b.get());
            } while (!si->isValid(b.get()));
            if (!si->checkMotion(a.get(), b.get()))
            {
                ++rejected;
                continue;
            }
            ++accepted;
            for (int k = 1; k < 2000; ++k)
            {
                si->getStateSpace()->interpolate(a.get(), b.get(), k / 2000.0, x.get());
                ASSERT_TRUE(si->isValid(x.get())) << "certified motion collides at t = " << k / 2000.0;
            }
        }
        EXPECT_GT(accepted, motions / 10);
        EXPECT_GT(rejected, motions / 20);
    }
}  // namespace

TEST(CertifiedMotionValidator, AcceptedMotionsAreCollisionFreeOnSE2AndDubins)
{
    for (bool dubins : {false, true})
        for (unsigned int seed : {4u, 5u})
        {
            ompl::RNG rng(seed);
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0.0);
            bounds.setHigh(10.0);
            std::shared_ptr<ob::SE2StateSpace> space = dubins ?
                                                           std::make_shared<ompl_ext::spaces::DubinsStateSpace>(0.8) :
                                                           std::make_shared<ob::SE2StateSpace>();
            space->setBounds(bounds);
            auto si = std::make_shared<ob::SpaceInformation>(space);
            auto world = std::make_shared<oc::PlanarWorld>();
            world->add(kBox);
            world->add(oc::Circle{{2.5, 7.5}, 1.0});
            world->add(oc::Polygon{{{7, 1}, {9, 1}, {9, 3}, {8, 2}, {7, 3}}});
            const oc::PlanarRobot robot = oc::PlanarRobot::box(1.0, 0.4);
            si->setStateValidityChecker(std::make_shared<oc::PlanarValidityChecker>(si, world, robot));
            si->setMotionValidator(std::make_shared<oc::CertifiedMotionValidator>(
                si, oc::CertifiedMotionValidator::planarSweepBound(si, robot.boundingRadius())));
            si->setup();
            expectCertifiedMotionsFree(si, rng, 300);
        }
}

// The certified check is never more permissive than the exact one for a disc robot in R².
TEST(CertifiedMotionValidator, NeverAcceptsWhatTheExactTestRejects)
{
    ompl::RNG rng(8);
    auto si = planarSpace(false);
    auto world = std::make_shared<oc::PlanarWorld>();
    world->add(kBox);
    world->add(oc::Circle{{2.5, 7.5}, 1.0});
    world->add(kNonConvex);
    const oc::PlanarRobot robot = oc::PlanarRobot::disc(0.2);
    auto check = std::make_shared<oc::PlanarValidityChecker>(si, world, robot);
    si->setStateValidityChecker(check);
    si->setup();
    oc::ExactPlanarMotionValidator exact(si, check);
    oc::CertifiedMotionValidator certified(si,
                                           oc::CertifiedMotionValidator::planarSweepBound(si, robot.boundingRadius()));
    ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
    unsigned int both = 0;
    for (int i = 0; i < 3000; ++i)
    {
        do
            a[0] = rng.uniformReal(0, 10), a[1] = rng.uniformReal(0, 10);
        while (!si->isValid(a.get()));
        do
            b[0] = rng.uniformReal(0, 10), b[1] = rng.uniformReal(0, 10);
        while (!si->isValid(b.get()));
        const bool c = certified.checkMotion(a.get(), b.get());
        if (c)
        {
            ASSERT_TRUE(exact.checkMotion(a.get(), b.get()));
        }
        both += c;
    }
    EXPECT_GT(both, 300u);
}

TEST(PlanarValidityChecker, RejectsUnsupportedSpacesAndDegenerateShapes)
{
    auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(3));
    EXPECT_THROW(oc::PlanarValidityChecker(si, std::make_shared<oc::PlanarWorld>(), oc::PlanarRobot::point()),
                 std::invalid_argument);
    oc::PlanarWorld world;
    EXPECT_THROW(world.add(oc::Box{{0, 0}, {0, 1}, 0}), std::invalid_argument);
    EXPECT_THROW(world.add(oc::Circle{{0, 0}, -1}), std::invalid_argument);
    EXPECT_THROW(world.add(oc::Polygon{{{0, 0}, {1, 1}}}), std::invalid_argument);
    EXPECT_THROW(world.add(oc::Polygon{{{0, 0}, {1, 1}, {2, 2}}}), std::invalid_argument);
    EXPECT_THROW(oc::PlanarRobot::disc(0.0), std::invalid_argument);
}
