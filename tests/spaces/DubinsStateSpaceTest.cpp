#include "ompl_ext/spaces/DubinsStateSpace.h"

#include "ompl_ext/spaces/CurveBoundsMotionValidator.h"

#include "StateSpaceInvariants.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    namespace ob = ompl::base;
    using Pose = std::array<double, 3>;

    void setPose(ob::State *state, const Pose &pose)
    {
        auto *se2 = state->as<ob::SE2StateSpace::StateType>();
        se2->setXY(pose[0], pose[1]);
        se2->setYaw(pose[2]);
    }

    /** Pairs of nearby poses (about 1e-6 apart, heading change about 5e-7, turning radius 0.5) on which
        Debian's OMPL 1.5.2 fails `assert(... < DUBINS_EPS)` and aborts. Found by fuzzing short motions in a
        child process, as local pursuit makes them. */
    const std::array<std::array<Pose, 2>, 4> kAbortingPairs{{
        {{{-2.9465543453576366, 1.2575361501284634, 0.075111882146087439},
          {-2.9465537268657078, 1.2575361966721192, 0.075111302941307162}}},
        {{{3.9888924584630878, 5.91595120699772, -1.5297204887256117},
          {3.9888924825553604, 5.9159506207961368, -1.5297210150917195}}},
        {{{11.710371082899389, 0.11031570923504042, 2.0319441939443941},
          {11.710370733749322, 0.11031641192103432, 2.0319436826625332}}},
        {{{-2.1512644868170909, -0.375785397123793, -2.0943972664309536},
          {-2.1512648840804118, -0.37578608520060963, -2.0943977843394803}}},
    }};

    std::shared_ptr<ompl_ext::spaces::DubinsStateSpace> makeSpace(double radius)
    {
        auto space = std::make_shared<ompl_ext::spaces::DubinsStateSpace>(radius);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(-20.0);
        bounds.setHigh(20.0);
        space->setBounds(bounds);
        return space;
    }
}  // namespace

class DubinsAgreement : public ::testing::TestWithParam<unsigned int>
{
};

// Same lengths as OMPL's solver on a million random pairs (in three scales: far apart, about one turning
// radius, and short motions like pursuit's), for both the plain and the symmetrised distance.
TEST_P(DubinsAgreement, EqualsOmplLengthOnRandomPairs)
{
    ompl::RNG rng(GetParam());
    const double radius = 0.5 + GetParam() % 3;
    auto ours = makeSpace(radius);
    auto ompls = std::make_shared<ob::DubinsStateSpace>(radius);
    auto oursSymmetric = std::make_shared<ompl_ext::spaces::DubinsStateSpace>(radius, true);
    auto omplsSymmetric = std::make_shared<ob::DubinsStateSpace>(radius, true);
    ob::ScopedState<> a(ours), b(ours);
    const unsigned int pairs = 350000;
    unsigned int disagreements = 0;
    for (unsigned int i = 0; i < pairs; ++i)
    {
        const double scale = std::array<double, 3>{10.0, radius, 1e-2 * radius}[i % 3];
        const Pose p{rng.uniformReal(-10, 10), rng.uniformReal(-10, 10), rng.uniformReal(-M_PI, M_PI)};
        const Pose q{p[0] + scale * rng.uniformReal(-1, 1), p[1] + scale * rng.uniformReal(-1, 1),
                     rng.uniformReal(-M_PI, M_PI)};
        setPose(a.get(), p);
        setPose(b.get(), q);
        const double expected = ompls->distance(a.get(), b.get());
        const double got = ours->distance(a.get(), b.get());
        const double expectedSymmetric = omplsSymmetric->distance(a.get(), b.get());
        const double gotSymmetric = oursSymmetric->distance(a.get(), b.get());
        if (std::abs(got - expected) > 1e-9 * std::max(1.0, expected) ||
            std::abs(gotSymmetric - expectedSymmetric) > 1e-9 * std::max(1.0, expectedSymmetric))
            ++disagreements;
    }
    EXPECT_EQ(disagreements, 0u) << "of " << pairs << " pairs";
}

INSTANTIATE_TEST_SUITE_P(Seeds, DubinsAgreement, ::testing::Values(1u, 2u, 3u));

TEST(DubinsStateSpace, InterpolationMatchesOmplAndSatisfiesInvariants)
{
    auto ours = makeSpace(1.0);
    auto ompls = std::make_shared<ob::DubinsStateSpace>(1.0);
    ompl::RNG rng(7);
    ob::ScopedState<> a(ours), b(ours), x(ours), y(ours);
    for (int i = 0; i < 2000; ++i)
    {
        setPose(a.get(), {rng.uniformReal(-5, 5), rng.uniformReal(-5, 5), rng.uniformReal(-M_PI, M_PI)});
        setPose(b.get(), {rng.uniformReal(-5, 5), rng.uniformReal(-5, 5), rng.uniformReal(-M_PI, M_PI)});
        const double t = rng.uniform01();
        ours->interpolate(a.get(), b.get(), t, x.get());
        ompls->interpolate(a.get(), b.get(), t, y.get());
        ASSERT_LT(ours->distance(x.get(), y.get()), 1e-9);
    }
    auto si = std::make_shared<ob::SpaceInformation>(ours);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    ompl_ext::test::expectStateSpaceInvariants(
        si,
        [&](ob::State *s) {
            setPose(s, {rng.uniformReal(-5, 5), rng.uniformReal(-5, 5), rng.uniformReal(-M_PI, M_PI)});
        },
        300, 1e-6);
}

// The regression inputs abort OMPL 1.5.2's own solver (if the installed OMPL is built with assertions), while
// ours returns a Dubins curve that ends at the goal and whose sampled length matches distance().
TEST(DubinsStateSpaceDeathTest, RegressionInputsThatAbortOmpl)
{
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    auto ours = makeSpace(0.5);
    auto ompls = std::make_shared<ob::DubinsStateSpace>(0.5);
    ob::ScopedState<> a(ours), b(ours), x(ours), previous(ours);
    for (const auto &pair : kAbortingPairs)
    {
        setPose(a.get(), pair[0]);
        setPose(b.get(), pair[1]);
        EXPECT_DEATH(ompls->distance(a.get(), b.get()), "DUBINS_EPS") << "OMPL no longer aborts on this input";
        const double length = ours->distance(a.get(), b.get());
        ASSERT_TRUE(std::isfinite(length));
        double sampled = 0.0;
        ours->copyState(previous.get(), a.get());
        for (int k = 1; k <= 2000; ++k)
        {
            ours->interpolate(a.get(), b.get(), k / 2000.0, x.get());
            const auto *p = previous->as<ob::SE2StateSpace::StateType>();
            const auto *q = x->as<ob::SE2StateSpace::StateType>();
            sampled += std::hypot(q->getX() - p->getX(), q->getY() - p->getY());
            ours->copyState(previous.get(), x.get());
        }
        EXPECT_NEAR(sampled, length, 1e-6 * length);
        ours->interpolate(a.get(), b.get(), 1.0 - 1e-12, x.get());
        EXPECT_LT(ours->getSubspace(0)->distance(x->as<ob::CompoundState>()->components[0],
                                                 b->as<ob::CompoundState>()->components[0]),
                  1e-8);
    }
}

// OMPL's DubinsMotionValidator calls the virtual interpolate, so with this space it no longer aborts.
TEST(DubinsStateSpace, OmplMotionValidatorIsSafeWithThisSpace)
{
    auto si = std::make_shared<ob::SpaceInformation>(makeSpace(0.5));
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setMotionValidator(std::make_shared<ob::DubinsMotionValidator>(si));
    si->setup();
    ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
    for (const auto &pair : kAbortingPairs)
    {
        setPose(a.get(), pair[0]);
        setPose(b.get(), pair[1]);
        EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
    }
}

// The space remembers its last curves (per thread); a remembered curve must be the one a fresh solve gives, for
// every space and direction asked, whatever was asked in between, and whether or not the curves were forgotten
// (clearCurveCache(), as the benchmarks do before each timed run).
TEST(DubinsStateSpace, RememberedCurvesEqualFreshSolves)
{
    for (const bool symmetric : {false, true})
    {
        auto narrow = std::make_shared<ompl_ext::spaces::DubinsStateSpace>(0.5, symmetric);
        auto wide = std::make_shared<ompl_ext::spaces::DubinsStateSpace>(2.0, symmetric);
        ompl::RNG rng(5);
        ob::ScopedState<> a(narrow), b(narrow), mid(narrow), fresh(narrow);
        for (int i = 0; i < 200; ++i)
        {
            setPose(a.get(), {rng.uniformReal(-5, 5), rng.uniformReal(-5, 5), rng.uniformReal(-M_PI, M_PI)});
            setPose(b.get(), {rng.uniformReal(-5, 5), rng.uniformReal(-5, 5), rng.uniformReal(-M_PI, M_PI)});
            for (int repeat = 0; repeat < 3; ++repeat)  // the second call hits the cache, the third follows a clear
                for (const auto &space : {narrow, wide})
                {
                    if (repeat == 2 && space == narrow)
                        ompl_ext::spaces::DubinsStateSpace::clearCurveCache();
                    const double ab = space->dubins(a.get(), b.get()).length();
                    const double ba = space->dubins(b.get(), a.get()).length();
                    const double expected = space->getTurningRadius() * (symmetric ? std::min(ab, ba) : ab);
                    EXPECT_DOUBLE_EQ(space->distance(a.get(), b.get()), expected);
                    EXPECT_DOUBLE_EQ(space->distance(b.get(), a.get()),
                                     space->getTurningRadius() * (symmetric ? std::min(ab, ba) : ba));
                    const double t = 0.25 * (repeat + 1);
                    space->interpolate(a.get(), b.get(), t, mid.get());
                    bool firstTime = true;
                    ob::DubinsStateSpace::DubinsPath path;
                    space->ompl::base::DubinsStateSpace::interpolate(a.get(), b.get(), t, firstTime, path, fresh.get());
                    EXPECT_LT(space->ompl::base::SE2StateSpace::distance(mid.get(), fresh.get()), 1e-9);
                }
        }
    }
}

TEST(DubinsStateSpace, RejectsBadTurningRadius)
{
    EXPECT_THROW(ompl_ext::spaces::DubinsStateSpace(0.0), std::invalid_argument);
    EXPECT_THROW(ompl_ext::spaces::DubinsStateSpace(-1.0), std::invalid_argument);
    EXPECT_THROW(ompl_ext::spaces::DubinsStateSpace(std::nan("")), std::invalid_argument);
}

namespace
{
    /** Position of \e space's curve from \e a to \e b, most outside its bounds over \e samples samples (> 0:
        outside), and whether every sample up to fraction \e upTo is inside. */
    template <typename Path, typename Space>
    double worstExcursion(const Space &space, const ob::State *a, const ob::State *b, double upTo, bool &insideUpTo,
                          unsigned int samples = 2000)
    {
        bool firstTime = true;
        Path path;
        const ob::RealVectorBounds &bounds = space.getBounds();
        ob::State *s = space.allocState();
        double worst = -std::numeric_limits<double>::infinity();
        insideUpTo = true;
        for (unsigned int k = 0; k <= samples; ++k)
        {
            const double t = static_cast<double>(k) / samples;
            space.interpolate(a, b, t, firstTime, path, s);
            const auto *se2 = s->as<ob::SE2StateSpace::StateType>();
            const double out = std::max({bounds.low[0] - se2->getX(), se2->getX() - bounds.high[0],
                                         bounds.low[1] - se2->getY(), se2->getY() - bounds.high[1]});
            worst = std::max(worst, out);
            if (t <= upTo && out > 0.0)
                insideUpTo = false;
        }
        space.freeState(s);
        return worst;
    }

    /** Random motions between poses near the bounds [0, 4]²: the closed-form check agrees with dense sampling
        (to 1e-4, above the sampling gap), and the curve stays inside up to the fraction it reports. Returns how
        many motions leave the bounds. */
    template <typename Path, typename Space>
    unsigned int expectCurveBoundsAgreeWithSampling(const std::shared_ptr<Space> &space, std::uint_fast32_t seed)
    {
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0.0);
        bounds.setHigh(4.0);
        space->setBounds(bounds);
        ompl::RNG rng(seed);
        ob::ScopedState<> a(space), b(space);
        unsigned int leaving = 0;
        for (int run = 0; run < 300; ++run)
        {
            for (ob::ScopedState<> *q : {&a, &b})
            {
                const double near = rng.uniformReal(0.0, 0.3);
                (*q)[0] = rng.uniformBool() ? near : rng.uniformReal(0.0, 4.0);
                (*q)[1] = rng.uniformBool() ? near : 4.0 - near;
                (*q)[2] = rng.uniformReal(-M_PI, M_PI);
            }
            double lastInside = -1.0;
            const bool inside = space->curveSatisfiesBounds(a.get(), b.get(), &lastInside);
            bool sampledInsideUpTo = true;
            const double worst = worstExcursion<Path>(*space, a.get(), b.get(), lastInside, sampledInsideUpTo);
            if (worst > 1e-4)
            {
                EXPECT_FALSE(inside) << "run " << run << ": leaves the bounds by " << worst;
            }
            if (worst < -1e-4)
            {
                EXPECT_TRUE(inside) << "run " << run << ": inside by " << -worst;
            }
            EXPECT_EQ(inside, lastInside == 1.0);
            EXPECT_TRUE(sampledInsideUpTo) << "run " << run << ": outside before fraction " << lastInside;
            leaving += worst > 1e-4 ? 1 : 0;
        }
        return leaving;
    }
}  // namespace

// A car's curve between two poses inside the bounds can leave them in mid-arc: found so by the stress campaign,
// where OMPL's sampled checks accepted such motions.
TEST(DubinsStateSpace, CurveBoundsAgreeWithDenseSampling)
{
    for (std::uint_fast32_t seed : {1u, 2u, 3u})
    {
        using Path = ob::DubinsStateSpace::DubinsPath;
        EXPECT_GT(
            expectCurveBoundsAgreeWithSampling<Path>(std::make_shared<ompl_ext::spaces::DubinsStateSpace>(0.7), seed),
            20u);
        EXPECT_GT(expectCurveBoundsAgreeWithSampling<Path>(
                      std::make_shared<ompl_ext::spaces::DubinsStateSpace>(0.7, true), seed),
                  20u);
    }
}

TEST(ReedsSheppStateSpace, CurveBoundsAgreeWithDenseSampling)
{
    for (std::uint_fast32_t seed : {1u, 2u, 3u})
        EXPECT_GT(expectCurveBoundsAgreeWithSampling<ob::ReedsSheppStateSpace::ReedsSheppPath>(
                      std::make_shared<ompl_ext::spaces::ReedsSheppStateSpace>(0.7), seed),
                  20u);
}

// OMPL's sampled Dubins check accepts motions whose curve leaves the bounds between samples; wrapped, they are
// rejected, and the last valid state it reports is reached inside the bounds.
TEST(CurveBoundsMotionValidator, RejectsCurvesThatLeaveTheBoundsBetweenSamples)
{
    auto space = std::make_shared<ompl_ext::spaces::DubinsStateSpace>(0.7);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(4.0);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    const ob::SpaceInformation *raw = si.get();
    si->setStateValidityChecker([raw](const ob::State *s) { return raw->satisfiesBounds(s); });
    auto sampled = std::make_shared<ob::DubinsMotionValidator>(si);
    si->setMotionValidator(std::make_shared<ompl_ext::spaces::CurveBoundsMotionValidator>(si, sampled));
    si->setStateValidityCheckingResolution(0.05);
    si->setup();
    EXPECT_THROW(ompl_ext::spaces::CurveBoundsMotionValidator(
                     std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SE2StateSpace>()), sampled),
                 std::invalid_argument);
    ompl::RNG rng(5);
    ob::ScopedState<> a(space), b(space), last(space);
    unsigned int caught = 0;
    for (int run = 0; run < 2000; ++run)
    {
        for (ob::ScopedState<> *q : {&a, &b})
        {
            (*q)[0] = rng.uniformReal(0.0, 4.0);
            (*q)[1] = rng.uniformReal(0.0, 0.05);
            (*q)[2] = rng.uniformReal(-M_PI, M_PI);
        }
        bool insideUpTo = true;
        const double worst =
            worstExcursion<ob::DubinsStateSpace::DubinsPath>(*space, a.get(), b.get(), 1.0, insideUpTo);
        std::pair<ob::State *, double> lastValid{last.get(), -1.0};
        const bool accepted = si->checkMotion(a.get(), b.get(), lastValid);
        if (accepted)
        {
            EXPECT_LE(worst, 1e-4) << "run " << run;
            continue;
        }
        caught += sampled->checkMotion(a.get(), b.get()) ? 1 : 0;
        worstExcursion<ob::DubinsStateSpace::DubinsPath>(*space, a.get(), b.get(), lastValid.second, insideUpTo);
        EXPECT_TRUE(insideUpTo) << "run " << run << ": outside before fraction " << lastValid.second;
        EXPECT_TRUE(si->satisfiesBounds(last.get()));
    }
    EXPECT_GT(caught, 0u);
}
