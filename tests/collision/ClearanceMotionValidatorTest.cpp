// ClearanceMotionValidator on a user's own checker whose clearance is exact: a point among circles in R² (as OMPL's
// path-simplifier test sets its world up) and among balls in R⁷. Near-contact motions are judged against the closed
// form segment-to-centre distance, which shares nothing with the validator.
#include "ompl_ext/collision/ClearanceMotionValidator.h"

#include "TestScale.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>

#include <cmath>
#include <limits>

namespace
{
    namespace ob = ompl::base;
    namespace oc = ompl_ext::collision;

    struct Ball
    {
        Eigen::VectorXd center;
        double radius;
    };

    Eigen::VectorXd position(const ob::State *s, unsigned int n)
    {
        return Eigen::Map<const Eigen::VectorXd>(s->as<ob::RealVectorStateSpace::StateType>()->values, n);
    }

    /** A user's checker, written as an OMPL user writes one: valid outside every ball, clearance exact. */
    class BallsChecker : public ob::StateValidityChecker
    {
    public:
        BallsChecker(
            const ob::SpaceInformationPtr &si, std::vector<Ball> balls,
            ob::StateValidityCheckerSpecs::ClearanceComputationType type = ob::StateValidityCheckerSpecs::EXACT)
          : ob::StateValidityChecker(si), balls_(std::move(balls)), n_(si->getStateDimension())
        {
            specs_.clearanceComputationType = type;
        }

        bool isValid(const ob::State *state) const override
        {
            return clearance(state) > 0.0;
        }

        double clearance(const ob::State *state) const override
        {
            const Eigen::VectorXd p = position(state, n_);
            double c = std::numeric_limits<double>::infinity();
            for (const Ball &b : balls_)
                c = std::min(c, (p - b.center).norm() - b.radius);
            return c;
        }

    private:
        std::vector<Ball> balls_;
        unsigned int n_;
    };

    /** Distance from the segment ab to the point c, in closed form. */
    double segmentDistance(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Eigen::VectorXd &c)
    {
        const Eigen::VectorXd d = b - a;
        const double length2 = d.squaredNorm();
        const double t = length2 > 0.0 ? std::clamp((c - a).dot(d) / length2, 0.0, 1.0) : 0.0;
        return (a + t * d - c).norm();
    }

    struct World
    {
        ob::SpaceInformationPtr si;
        std::vector<Ball> balls;
    };

    /** \e count balls of radius in [0.5, 2] in the box [0, side]^n, R^n with OMPL's Euclidean distance. */
    World ballsWorld(unsigned int n, int count, double side, ompl::RNG &rng)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(n);
        space->setBounds(0.0, side);
        World w;
        w.si = std::make_shared<ob::SpaceInformation>(space);
        for (int i = 0; i < count; ++i)
        {
            Eigen::VectorXd c(n);
            for (unsigned int k = 0; k < n; ++k)
                c[k] = rng.uniformReal(0.0, side);
            w.balls.push_back({c, rng.uniformReal(0.5, 2.0)});
        }
        w.si->setStateValidityChecker(std::make_shared<BallsChecker>(w.si, w.balls));
        w.si->setup();
        return w;
    }

    struct Counts
    {
        int accepted{0}, colliding{0}, wronglyAccepted{0}, clearButRejected{0};
    };

    /** Motions whose segment passes within ±0.05 of a ball's surface, with random lengths in [0.01, 3]. A motion is
        "clear" if the exact distance from its segment to every ball exceeds margin/2 and its end has clearance
        >= margin; the validator must certify every clear one (δ > 0) and none that collides. */
    Counts nearContactMotions(const World &w, double margin, int motions, ompl::RNG &rng)
    {
        const unsigned int n = w.si->getStateDimension();
        oc::ClearanceMotionValidator validator(w.si, 1.0, margin);
        ob::ScopedState<> a(w.si->getStateSpace()), b(w.si->getStateSpace());
        Counts counts;
        for (int i = 0; i < motions; ++i)
        {
            const Ball &ball = w.balls[rng.uniformInt(0, static_cast<int>(w.balls.size()) - 1)];
            Eigen::VectorXd normal(n), along(n);
            for (unsigned int k = 0; k < n; ++k)
            {
                normal[k] = rng.gaussian01();
                along[k] = rng.gaussian01();
            }
            normal.normalize();
            along -= along.dot(normal) * normal;  // a chord direction: the motion passes the ball sideways
            along.normalize();
            const Eigen::VectorXd closest = ball.center + (ball.radius + rng.uniformReal(-0.05, 0.05)) * normal;
            const double length = rng.uniformReal(0.01, 3.0), split = rng.uniformReal(0.0, 1.0);
            const Eigen::VectorXd p = closest - split * length * along, q = closest + (1.0 - split) * length * along;
            for (unsigned int k = 0; k < n; ++k)
            {
                a[k] = p[k];
                b[k] = q[k];
            }
            double segmentClearance = std::numeric_limits<double>::infinity(), endClearance = segmentClearance,
                   startClearance = segmentClearance;
            for (const Ball &o : w.balls)
            {
                segmentClearance = std::min(segmentClearance, segmentDistance(p, q, o.center) - o.radius);
                endClearance = std::min(endClearance, (q - o.center).norm() - o.radius);
                startClearance = std::min(startClearance, (p - o.center).norm() - o.radius);
            }
            if (!(startClearance >= margin && startClearance > 0.0))
                continue;  // an optimiser only checks motions from valid states
            const bool accepted = validator.checkMotion(a.get(), b.get());
            counts.accepted += accepted;
            counts.colliding += segmentClearance <= 0.0;
            counts.wronglyAccepted += accepted && segmentClearance <= 0.0;
            counts.clearButRejected +=
                !accepted && segmentClearance > 0.5 * margin + 1e-12 && endClearance >= margin + 1e-12 && margin > 0.0;
        }
        return counts;
    }
}  // namespace

TEST(ClearanceMotionValidator, NeverAcceptsACollidingMotionNearContact)
{
    ompl::RNG rng(20261221);
    const int motions = ompl_ext::test::scaledForSanitizers(25000);
    for (const auto &[n, count, side] : {std::tuple<unsigned int, int, double>{2, 70, 64.0},
                                         {3, 40, 20.0},
                                         std::tuple<unsigned int, int, double>{7, 30, 6.0}})
        for (double margin : {0.0, 0.01})
        {
            SCOPED_TRACE("R^" + std::to_string(n) + ", δ = " + std::to_string(margin));
            const World w = ballsWorld(n, count, side, rng);
            const Counts c = nearContactMotions(w, margin, motions, rng);
            EXPECT_EQ(c.wronglyAccepted, 0) << "of " << c.colliding << " colliding motions";
            EXPECT_GT(c.colliding, motions / 20) << "the draws must include colliding motions";
            EXPECT_GT(c.accepted, motions / 20) << "the draws must include free motions";
            EXPECT_EQ(c.clearButRejected, 0) << "every motion clear by δ/2 is certified";
        }
}

TEST(ClearanceMotionValidator, BadInputIsNamed)
{
    ompl::RNG rng(3);
    const World w = ballsWorld(2, 5, 10.0, rng);
    auto expectError = [](const std::function<void()> &make, const std::string &contains) {
        try
        {
            make();
            ADD_FAILURE() << "no error; expected one containing '" << contains << "'";
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_NE(std::string(e.what()).find(contains), std::string::npos) << e.what();
        }
    };
    expectError([&] { oc::ClearanceMotionValidator(w.si, -1.0); }, "sweep bound per unit of distance");
    expectError([&] { oc::ClearanceMotionValidator(w.si, 0.0); }, "sweep bound per unit of distance");
    expectError([&] { oc::ClearanceMotionValidator(w.si, std::nan("")); }, "sweep bound per unit of distance");
    expectError([&] { oc::ClearanceMotionValidator(w.si, 1.0, -0.1); }, "margin");

    auto lambda = std::make_shared<ob::SpaceInformation>(w.si->getStateSpace());
    lambda->setStateValidityChecker([](const ob::State *) { return true; });  // a boolean checker: no clearance
    expectError([&] { oc::ClearanceMotionValidator(lambda, 1.0); }, "this one's is NONE");
    auto approximate = std::make_shared<ob::SpaceInformation>(w.si->getStateSpace());
    approximate->setStateValidityChecker(
        std::make_shared<BallsChecker>(approximate, w.balls, ob::StateValidityCheckerSpecs::APPROXIMATE));
    expectError([&] { oc::ClearanceMotionValidator(approximate, 1.0); }, "this one's is APPROXIMATE");
}

// At δ > 0 the end state must be δ clear, as with the project's own margin checkers.
TEST(ClearanceMotionValidator, TheMarginAppliesToTheEndState)
{
    World w;
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-10.0, 10.0);
    w.si = std::make_shared<ob::SpaceInformation>(space);
    w.balls = {{Eigen::Vector2d(0.0, 0.0), 1.0}};
    w.si->setStateValidityChecker(std::make_shared<BallsChecker>(w.si, w.balls));
    w.si->setup();
    oc::ClearanceMotionValidator validator(w.si, 1.0, 0.1);
    ob::ScopedState<> a(space), b(space);
    a = std::vector<double>{-5.0, 0.0};
    b = std::vector<double>{-1.05, 0.0};  // 0.05 from the ball: valid for the user, not at δ = 0.1
    EXPECT_TRUE(w.si->isValid(b.get()));
    EXPECT_FALSE(validator.checkMotion(a.get(), b.get()));
    b = std::vector<double>{-1.2, 0.0};
    EXPECT_TRUE(validator.checkMotion(a.get(), b.get()));
    b = std::vector<double>{5.0, 0.0};  // through the ball
    EXPECT_FALSE(validator.checkMotion(a.get(), b.get()));
    a = std::vector<double>{-5.0, 1.02};  // past it, 0.02 clear at the closest point: under δ/2, rejected
    b = std::vector<double>{5.0, 1.02};
    EXPECT_FALSE(validator.checkMotion(a.get(), b.get()));
    a = std::vector<double>{-5.0, 1.2};
    b = std::vector<double>{5.0, 1.2};
    EXPECT_TRUE(validator.checkMotion(a.get(), b.get()));
}
