// Angles at the edge of their range: yaw = ±π (and the doubles beside them), SE(3) quaternions q and −q, S² poles
// and longitude ±π. One pose written two ways must get one answer from every checker and motion validator of the
// bundled environments, under each motion check the environment supports. OMPL 1.5's SO(2) distance asserts its
// argument is in [−π, π), so motions from yaw +π are not asked of any validator: the readers wrap such angles first
// (tested below on a path file), and the checkers, which see states one at a time, accept both.
#include "ompl_ext/environment/EnvironmentLoader.h"
#include "ompl_ext/spaces/PoseBounds.h"
#include "ompl_ext/spaces/SphereStateSpace.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <functional>

#include <unistd.h>

namespace
{
    namespace fs = std::filesystem;
    namespace oe = ompl_ext::environment;
    namespace ob = ompl::base;

    const fs::path kSource(OMPL_EXT_SOURCE_DIR);
    constexpr double kPi = M_PI;

    /** Equal poses for a state: the ways of writing the pose of \e s that this space allows. */
    using Rewrite = std::function<void(const ob::State *s, ob::State *twin)>;

    /** For \e draws random states, each written once by \e prepare and once by \e rewrite, and a nearby state each: the
        two writings must get the same validity, the same clearance and (if \e compareMotions) the same answers to
       motions to and from the nearby state. */
    void expectEqualAnswers(const ob::SpaceInformationPtr &si, const Rewrite &prepare, const Rewrite &rewrite,
                            int draws, bool compareMotions = true)
    {
        const ob::StateSpacePtr &space = si->getStateSpace();
        ob::StateSamplerPtr sampler = si->allocStateSampler();
        ob::ScopedState<> a(space), b(space), random(space), near(space);
        const ob::StateValidityCheckerPtr &checker = si->getStateValidityChecker();
        for (int i = 0; i < draws; ++i)
        {
            sampler->sampleUniform(random.get());
            prepare(random.get(), a.get());
            rewrite(a.get(), b.get());
            EXPECT_TRUE(ompl_ext::spaces::satisfiesPoseBounds(*space, a.get()));
            EXPECT_TRUE(ompl_ext::spaces::satisfiesPoseBounds(*space, b.get()));
            const double clearanceA = checker->clearance(a.get()), clearanceB = checker->clearance(b.get());
            if (std::isinf(clearanceA))  // an open world
                EXPECT_EQ(clearanceA, clearanceB);
            else
                EXPECT_NEAR(clearanceA, clearanceB, 1e-9 * (1.0 + std::abs(clearanceA)));
            EXPECT_EQ(si->isValid(a.get()), si->isValid(b.get())) << "draw " << i;
            if (!compareMotions)
                continue;
            sampler->sampleUniform(near.get());
            space->interpolate(a.get(), near.get(), 0.05, near.get());
            EXPECT_EQ(si->checkMotion(a.get(), near.get()), si->checkMotion(b.get(), near.get())) << "draw " << i;
            EXPECT_EQ(si->checkMotion(near.get(), a.get()), si->checkMotion(near.get(), b.get())) << "draw " << i;
        }
    }

    void setYaw(const ob::State *s, ob::State *twin, const ob::StateSpacePtr &space, double yaw)
    {
        space->copyState(twin, s);
        twin->as<ob::SE2StateSpace::StateType>()->setYaw(yaw);
    }

    /** The bundled environments of \e type, each under every motion check it supports. */
    std::vector<oe::Environment> environmentsOf(std::initializer_list<oe::SpaceType> types)
    {
        std::vector<oe::Environment> out;
        for (const auto &entry : fs::directory_iterator(kSource / "environments"))
        {
            if (entry.path().extension() != ".yaml")
                continue;
            oe::Environment env = oe::loadEnvironment(entry.path().string());
            if (std::find(types.begin(), types.end(), env.spaceType) == types.end())
                continue;
            const oe::MotionCheck strictest = oe::strictestMotionCheck(env);
            for (oe::MotionCheck check :
                 {oe::MotionCheck::DISCRETE, oe::MotionCheck::CERTIFIED, oe::MotionCheck::EXACT})
            {
                if (check == oe::MotionCheck::EXACT && strictest != oe::MotionCheck::EXACT)
                    continue;
                if (check == oe::MotionCheck::CERTIFIED && strictest == oe::MotionCheck::DISCRETE)
                    continue;
                env.motionCheck = check;
                out.push_back(env);
            }
        }
        return out;
    }
}  // namespace

TEST(PoseBounds, AnglesArePeriodicPositionsAreBounded)
{
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(1.0);
    se2->setBounds(bounds);
    ob::ScopedState<ob::SE2StateSpace> s(se2);
    s->setXY(0.5, 0.5);
    for (double yaw : {kPi, std::nextafter(kPi, 0.0), std::nextafter(kPi, 4.0), -kPi, std::nextafter(-kPi, 0.0),
                       std::nextafter(-kPi, -4.0), 0.0, 7.0})
    {
        s->setYaw(yaw);
        EXPECT_TRUE(ompl_ext::spaces::satisfiesPoseBounds(*se2, s.get())) << yaw;
    }
    s->setYaw(std::numeric_limits<double>::quiet_NaN());
    EXPECT_FALSE(ompl_ext::spaces::satisfiesPoseBounds(*se2, s.get()));
    s->setYaw(kPi);
    s->setXY(1.0 + 1e-12, 0.5);
    EXPECT_FALSE(ompl_ext::spaces::satisfiesPoseBounds(*se2, s.get()));

    auto se3 = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds bounds3(3);
    bounds3.setLow(0.0);
    bounds3.setHigh(1.0);
    se3->setBounds(bounds3);
    ob::ScopedState<ob::SE3StateSpace> q(se3);
    q->setXYZ(0.5, 0.5, 0.5);
    q->rotation().setAxisAngle(0.0, 0.0, 1.0, 1.0);
    EXPECT_TRUE(ompl_ext::spaces::satisfiesPoseBounds(*se3, q.get()));
    q->rotation().x *= -1.0;
    q->rotation().y *= -1.0;
    q->rotation().z *= -1.0;
    q->rotation().w *= -1.0;
    EXPECT_TRUE(ompl_ext::spaces::satisfiesPoseBounds(*se3, q.get()));
    q->rotation().w *= 2.0;
    EXPECT_FALSE(ompl_ext::spaces::satisfiesPoseBounds(*se3, q.get())) << "not a rotation";
}

// Yaw +π and −π are one pose, so are the doubles just inside and just outside them (to 1e-15 rad); each pair is
// drawn at random positions of every planar bundled world.
TEST(PoseEdges, PlanarYawPlusAndMinusPiGetOneAnswer)
{
    const auto environments = environmentsOf({oe::SpaceType::SE2, oe::SpaceType::DUBINS, oe::SpaceType::REEDS_SHEPP});
    ASSERT_GE(environments.size(), 6u);
    for (const oe::Environment &env : environments)
    {
        SCOPED_TRACE(env.file + " (" + oe::toString(env.motionCheck) + ")");
        const auto setup = env.makeSimpleSetup();
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        const ob::StateSpacePtr &space = si->getStateSpace();
        const std::vector<std::pair<double, double>> twins = {{kPi, -kPi},
                                                              {std::nextafter(kPi, 4.0), std::nextafter(-kPi, 0.0)},
                                                              {std::nextafter(kPi, 0.0), std::nextafter(-kPi, -4.0)}};
        for (const auto &[first, second] : twins)
            expectEqualAnswers(
                si, [&, first = first](const ob::State *s, ob::State *t) { setYaw(s, t, space, first); },
                [&, second = second](const ob::State *s, ob::State *t) { setYaw(s, t, space, second); }, 60, false);
    }
}

// q and −q are one rotation.
TEST(PoseEdges, SpatialQuaternionAndItsNegativeGetOneAnswer)
{
    const auto environments = environmentsOf({oe::SpaceType::SE3});
    ASSERT_GE(environments.size(), 3u);
    for (const oe::Environment &env : environments)
    {
        SCOPED_TRACE(env.file + " (" + oe::toString(env.motionCheck) + ")");
        const auto setup = env.makeSimpleSetup();
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        const ob::StateSpacePtr &space = si->getStateSpace();
        expectEqualAnswers(
            si, [&](const ob::State *s, ob::State *t) { space->copyState(t, s); },
            [&](const ob::State *s, ob::State *t) {
                space->copyState(t, s);
                auto &q = t->as<ob::SE3StateSpace::StateType>()->rotation();
                q.x = -q.x;
                q.y = -q.y;
                q.z = -q.z;
                q.w = -q.w;
            },
            60);
    }
}

// On S²: longitude +π and −π at one colatitude, and the poles reached from two longitudes.
TEST(PoseEdges, SphereLongitudePlusAndMinusPiAndThePolesGetOneAnswer)
{
    const auto environments = environmentsOf({oe::SpaceType::S2});
    ASSERT_GE(environments.size(), 2u);
    using Sphere = ompl_ext::spaces::SphereStateSpace;
    for (const oe::Environment &env : environments)
    {
        SCOPED_TRACE(env.file + " (" + oe::toString(env.motionCheck) + ")");
        const auto setup = env.makeSimpleSetup();
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        auto atLongitude = [](double longitude) {
            return [longitude](const ob::State *s, ob::State *t) {
                t->as<Sphere::StateType>()->setLongitudeColatitude(longitude, s->as<Sphere::StateType>()->colatitude());
            };
        };
        expectEqualAnswers(si, atLongitude(kPi), atLongitude(-kPi), 60);
        for (double pole : {0.0, kPi})
        {
            auto atPole = [pole](double longitude) {
                return [pole, longitude](const ob::State *, ob::State *t) {
                    t->as<Sphere::StateType>()->setLongitudeColatitude(longitude, pole);
                };
            };
            expectEqualAnswers(si, atPole(kPi), atPole(-kPi), 5);
            expectEqualAnswers(si, atPole(0.3), atPole(-2.0), 5);
        }
    }
}

// A path file written by OMPL (printAsMatrix) with yaw +π, as OMPL.app's Barriers.path ends: it is read, its angles
// wrapped to −π, and it is accepted and optimised.
TEST(PoseEdges, PathFileWithYawPlusPiIsAccepted)
{
    oe::Environment env = oe::loadEnvironment((kSource / "environments/barriers_se2.yaml").string());
    const auto setup = env.makeSimpleSetup();
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
    const auto *start = setup->getProblemDefinition()->getStartState(0)->as<ob::SE2StateSpace::StateType>();
    const fs::path file = fs::temp_directory_path() / ("ompl_ext_yaw_pi_" + std::to_string(::getpid()) + ".path");
    {
        std::ofstream out(file);
        out << std::setprecision(17) << start->getX() << ' ' << start->getY() << ' ' << kPi << '\n'
            << start->getX() << ' ' << start->getY() << ' ' << -kPi << '\n';
    }
    ob::ScopedState<> plus(si->getStateSpace());
    plus = std::vector<double>{start->getX(), start->getY(), kPi};
    ob::ScopedState<> minus(si->getStateSpace());
    minus = std::vector<double>{start->getX(), start->getY(), -kPi};
    if (si->isValid(minus.get()))
    {
        EXPECT_TRUE(si->isValid(plus.get()));
        env.initialPath = file.string();
        const ompl::geometric::PathGeometric path = env.loadInitialPath(si);
        ASSERT_EQ(path.getStateCount(), 2u);
        EXPECT_EQ(path.getState(0)->as<ob::SE2StateSpace::StateType>()->getYaw(), -kPi);
        EXPECT_TRUE(path.check());
    }
    else
        ADD_FAILURE() << "barriers_se2's start turned to yaw -π is not free; pick another pose for this test";
    fs::remove(file);
}
