#include "LogCatcher.h"
#include "StateSpaceInvariants.h"
#include "TestSpaces.h"

#include "ompl_ext/LocalPursuit.h"

#include <gtest/gtest.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>

using namespace ompl_ext;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using test::makeSpaceInformation;
using test::randomPath;

namespace
{

    /** Checks the optimiser's guarantees on one run and Theorem 1 on every iteration. */
    void expectGuarantees(const ob::SpaceInformationPtr &si, const og::PathGeometric &input,
                          const og::PathGeometric &output, const LocalPursuit::Summary &summary)
    {
        ASSERT_TRUE(summary.isSolutionUsable()) << summary.message;
        EXPECT_TRUE(si->equalStates(input.getState(0), output.getState(0)));
        EXPECT_TRUE(
            si->equalStates(input.getState(input.getStateCount() - 1), output.getState(output.getStateCount() - 1)));
        EXPECT_TRUE(output.check());
        EXPECT_LE(output.length(), input.length());
        EXPECT_EQ(summary.finalLength, output.length());
        // Theorem 1, not the safety net: every follower's trail is no longer than its leader's.
        double previous = summary.initialLength;
        for (const auto &it : summary.iterations)
        {
            EXPECT_LE(it.length, previous * (1.0 + 1e-12)) << "iteration " << it.iteration;
            EXPECT_TRUE(it.accepted) << "iteration " << it.iteration;
            previous = std::min(previous, it.length);
        }
    }

    class LocalPursuitSpaces : public ::testing::TestWithParam<std::tuple<std::string, std::uint_fast32_t>>
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            rng_.setLocalSeed(std::get<1>(GetParam()));
            si_ = makeSpaceInformation(std::get<0>(GetParam()));
        }

        ob::SpaceInformationPtr si_;
        ompl::RNG rng_;
    };
}  // namespace

TEST_P(LocalPursuitSpaces, SpaceSatisfiesPursuitAssumptions)
{
    // OMPL 1.5.2's Reeds-Shepp solver is not always optimal: distance(a, interpolate(a, b, t)) exceeds
    // t * distance(a, b) for some pairs (measured up to 80% on the curve-length check), so its distance is not the
    // length of its own curves and those two checks are left out there; pursuit on it relies on the rejection of
    // lengthening iterations. The metric and endpoint checks hold on every space.
    const bool curveLengths = std::get<0>(GetParam()) != "reedsshepp";
    test::expectStateSpaceInvariants(
        si_, [&](ob::State *s) { test::randomState(si_, rng_, s); }, 300, 1e-6, curveLengths);
}

TEST_P(LocalPursuitSpaces, DistanceIsTheLengthOfItsCurvesHere)
{
    // Where it is (every space but OMPL 1.5.2's Reeds-Shepp, see above), the automatic schedule may halve Δ.
    if (std::get<0>(GetParam()) == "reedsshepp")
        GTEST_SKIP() << "OMPL 1.5.2's Reeds-Shepp curves are not always the shortest";
    og::PathGeometric path = randomPath(si_, rng_, 10);
    const auto summary = LocalPursuit(si_).optimize(path);
    EXPECT_LE(summary.interpolationExcess, 1e-9);
}

TEST_P(LocalPursuitSpaces, FixedSeparationNeverLengthensAndStaysValid)
{
    const og::PathGeometric input = randomPath(si_, rng_, 8);
    LocalPursuit::Options options;
    options.separation = input.length() / 8.0;
    options.step = options.separation / 8.0;
    options.maxIterations = 12;
    og::PathGeometric path = input;
    const auto summary = LocalPursuit(si_, options).optimize(path);
    expectGuarantees(si_, input, path, summary);
    EXPECT_GE(summary.iterations.size(), 3u) << summary.fullReport();
    EXPECT_LT(path.length(), input.length());
}

TEST_P(LocalPursuitSpaces, DefaultScheduleNeverLengthensAndStaysValid)
{
    const og::PathGeometric input = randomPath(si_, rng_, 10);
    og::PathGeometric path = input;
    const auto summary = LocalPursuit(si_).optimize(path);
    expectGuarantees(si_, input, path, summary);
    EXPECT_EQ(summary.termination, LocalPursuit::Termination::CONVERGED);
}

TEST_P(LocalPursuitSpaces, IterationCallbackSeesEveryAcceptedPath)
{
    const og::PathGeometric input = randomPath(si_, rng_, 8);
    og::PathGeometric path = input;
    std::vector<double> seen;
    LocalPursuit::Options options;
    options.iterationCallback = [&](const og::PathGeometric &p) {
        seen.push_back(p.length());
        return ompl_ext::CallbackReturn::CONTINUE;
    };
    const auto summary = LocalPursuit(si_, options).optimize(path);
    std::vector<double> accepted;
    for (const auto &it : summary.iterations)
        if (it.accepted)
            accepted.push_back(it.length);
    ASSERT_EQ(seen.size(), accepted.size()) << summary.fullReport();
    for (std::size_t i = 0; i < seen.size(); ++i)
        EXPECT_NEAR(seen[i], accepted[i], 1e-9 * input.length());
    ASSERT_FALSE(seen.empty());
    EXPECT_NEAR(seen.back(), path.length(), 1e-9 * input.length());
}

// A callback that returns STOP ends the run right after that iteration, with that iteration's path.
TEST_P(LocalPursuitSpaces, IterationCallbackCanStopTheRun)
{
    og::PathGeometric path = randomPath(si_, rng_, 8);
    std::vector<double> seen;
    LocalPursuit::Options options;
    options.separation = path.length() / 20.0;  // a small fixed Δ: many improving iterations
    options.iterationCallback = [&](const og::PathGeometric &p) {
        seen.push_back(p.length());
        return seen.size() == 2 ? ompl_ext::CallbackReturn::STOP : ompl_ext::CallbackReturn::CONTINUE;
    };
    const auto summary = LocalPursuit(si_, options).optimize(path);
    ASSERT_EQ(summary.termination, LocalPursuit::Termination::CALLBACK_STOP) << summary.fullReport();
    ASSERT_EQ(seen.size(), 2u);
    EXPECT_EQ(path.length(), seen.back());
    EXPECT_TRUE(summary.iterations.back().accepted) << "the run stopped right after the accepted iteration";
    EXPECT_TRUE(path.check());
}

TEST_P(LocalPursuitSpaces, ConvergesToTheDistanceInOpenSpace)
{
    // Without obstacles the shortest path has length distance(start, goal): the exact geodesic on R², S²
    // and SE(2), the exact Dubins / Reeds-Shepp distance on those spaces.
    const og::PathGeometric input = randomPath(si_, rng_, 10);
    const double optimum = si_->distance(input.getState(0), input.getState(input.getStateCount() - 1));
    og::PathGeometric path = input;
    LocalPursuit(si_).optimize(path);
    EXPECT_NEAR(path.length(), optimum, 1e-3 * optimum);
}

TEST_P(LocalPursuitSpaces, IsDeterministic)
{
    const og::PathGeometric input = randomPath(si_, rng_, 6);
    LocalPursuit::Options options;
    options.separation = input.length() / 5.0;
    options.maxIterations = 5;
    og::PathGeometric a = input, b = input;
    LocalPursuit(si_, options).optimize(a);
    LocalPursuit(si_, options).optimize(b);
    EXPECT_TRUE(test::identicalStates(si_, a, b));
}

INSTANTIATE_TEST_SUITE_P(SpacesAndSeeds, LocalPursuitSpaces,
                         ::testing::Combine(::testing::ValuesIn(test::spaceNames()), ::testing::Values(11u, 12u, 13u)),
                         [](const auto &info) {
                             return std::get<0>(info.param) + "_seed" + std::to_string(std::get<1>(info.param));
                         });

namespace
{
    class LocalPursuitPaper : public ::testing::TestWithParam<double>
    {
    };
}  // namespace

TEST_P(LocalPursuitPaper, ShuttlingWithTheExperimentsSeparationReachesTheStraightLine)
{
    // The paper's R² experiment (§3): separation 0.5, shuttling; the step is a parameter of the test.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto si = makeSpaceInformation("r2");
    og::PathGeometric path(si);
    ob::ScopedState<> s(si->getStateSpace());
    for (auto [x, y] : {std::pair{0.0, 0.0}, {0.5, 1.2}, {1.5, 1.6}, {2.5, 0.2}, {3.2, -0.4}, {3.75, 0.75}})
    {
        s[0] = x;
        s[1] = y;
        path.append(s.get());
    }
    EXPECT_NEAR(path.length(), 6.2942, 1e-4);
    LocalPursuit::Options options;
    options.separation = 0.5;
    options.step = GetParam();
    options.alternateDirection = true;
    options.maxIterations = 400;
    options.relativeTolerance = 1e-6;  // the paper's robots shuttle until the trail stops changing
    const og::PathGeometric input = path;
    const auto summary = LocalPursuit(si, options).optimize(path);
    expectGuarantees(si, input, path, summary);
    const double optimum = std::hypot(3.75, 0.75);
    EXPECT_NEAR(path.length(), optimum, 1e-3 * optimum) << summary.fullReport();
}

INSTANTIATE_TEST_SUITE_P(Steps, LocalPursuitPaper, ::testing::Values(0.05, 0.01));

// ---- In R² with one wall (x in [4, 6], y < 8): bad input leaves the path unchanged and says why; valid input
// goes around the wall. ----

namespace
{
    class LocalPursuitWallWorld : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            si_ = makeSpaceInformation("r2");
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0.0);
            bounds.setHigh(10.0);
            si_->getStateSpace()->as<ob::RealVectorStateSpace>()->setBounds(bounds);
            // A wall x in [4, 6], y < 8.
            si_->setStateValidityChecker([this](const ob::State *s) {
                const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
                return si_->satisfiesBounds(s) && !(v[0] >= 4 && v[0] <= 6 && v[1] < 8);
            });
            si_->setup();
        }

        og::PathGeometric path(std::initializer_list<std::pair<double, double>> points) const
        {
            og::PathGeometric p(si_);
            ob::ScopedState<> s(si_->getStateSpace());
            for (auto [x, y] : points)
            {
                s[0] = x;
                s[1] = y;
                p.append(s.get());
            }
            return p;
        }

        /** The run refuses \e input: INVALID_INPUT, the reason in its Summary and in an OMPL_ERROR, and the path
            left exactly as it was (bit for bit, NaNs included). */
        void expectRejected(og::PathGeometric input, const std::string &reasonContains,
                            const LocalPursuit::Options &options = LocalPursuit::Options())
        {
            og::PathGeometric p = input;
            test::LogCatcher errors(ompl::msg::LOG_ERROR);
            const auto summary = LocalPursuit(si_, options).optimize(p);
            EXPECT_EQ(summary.termination, LocalPursuit::Termination::INVALID_INPUT);
            EXPECT_FALSE(summary.isSolutionUsable());
            EXPECT_NE(summary.message.find(reasonContains), std::string::npos) << summary.message;
            EXPECT_NE(summary.briefReport().find(reasonContains), std::string::npos);
            EXPECT_EQ(errors.text(), "LocalPursuit: " + summary.message + "; the path is left unchanged\n");
            EXPECT_TRUE(test::identicalStates(si_, p, input));
        }

        ob::SpaceInformationPtr si_;
    };
}  // namespace

TEST_F(LocalPursuitWallWorld, EmptyPath)
{
    expectRejected(og::PathGeometric(si_), "0 state");
}

TEST_F(LocalPursuitWallWorld, OneStatePath)
{
    expectRejected(path({{1, 1}}), "1 state");
}

TEST_F(LocalPursuitWallWorld, StatesOfAnotherSpace)
{
    auto other = makeSpaceInformation("r2");
    og::PathGeometric p(other);
    ob::ScopedState<> s(other->getStateSpace());
    s[0] = 1;
    s[1] = 1;
    p.append(s.get());
    s[0] = 2;
    p.append(s.get());
    expectRejected(p, "belong to space");
}

TEST_F(LocalPursuitWallWorld, NaNAndInfinity)
{
    expectRejected(path({{1, 1}, {std::numeric_limits<double>::quiet_NaN(), 2}, {3, 3}}), "state 1 has a NaN");
    expectRejected(path({{1, 1}, {2, std::numeric_limits<double>::infinity()}}), "state 1 has a NaN or infinite");
}

// This world's checker rejects states outside the bounds, so the optimiser does too; see the next test for one that
// does not.
TEST_F(LocalPursuitWallWorld, OutOfBoundsStateTheCheckerRejects)
{
    expectRejected(path({{1, 1}, {2, 12}, {3, 1}}), "state 1 is invalid");
}

// The validity checker is the judge, as in OMPL's simplifier: a path over the wall whose top states lie outside the
// space's bounds [0, 10]², which the user's checker accepts, is shortened (never below the tangent path over the
// wall's top corners (4, 8) and (6, 8)).
TEST_F(LocalPursuitWallWorld, StatesOutsideTheBoundsThatTheCheckerAcceptsAreOptimised)
{
    si_->setStateValidityChecker([](const ob::State *s) {
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return !(v[0] >= 4 && v[0] <= 6 && v[1] < 8);
    });
    si_->setup();
    for (const double top : {12.0, 15.0})
    {
        og::PathGeometric p = path({{1, 1}, {3, top}, {7, top}, {9, 1}});
        ASSERT_FALSE(si_->satisfiesBounds(p.getState(1)));
        const og::PathGeometric input = p;
        const auto summary = LocalPursuit(si_).optimize(p);
        EXPECT_TRUE(summary.isSolutionUsable()) << summary.message;
        EXPECT_NE(summary.termination, LocalPursuit::Termination::INVALID_INPUT);
        EXPECT_TRUE(p.check());
        EXPECT_TRUE(si_->equalStates(p.getState(0), input.getState(0)));
        EXPECT_TRUE(si_->equalStates(p.getState(p.getStateCount() - 1), input.getState(input.getStateCount() - 1)));
        const double optimum = 2.0 * std::hypot(3.0, 7.0) + 2.0;
        EXPECT_LT(p.length(), input.length() - 1.0) << summary.fullReport();
        EXPECT_GE(p.length(), optimum - 1e-9);
    }
}

TEST_F(LocalPursuitWallWorld, InvalidState)
{
    expectRejected(path({{1, 1}, {5, 5}, {9, 1}}), "state 1 is invalid");
}

TEST_F(LocalPursuitWallWorld, InvalidSegment)
{
    expectRejected(path({{1, 1}, {9, 1}}), "motion from state 0 to state 1 is invalid");
}

// By default the input's motions are checked only where the run relies on one; a path through the wall is still
// found out when the pursuit needs the motion that crosses it (here: to splice onto the trail behind the wall).
TEST_F(LocalPursuitWallWorld, InvalidSegmentFoundWhereThePursuitReliesOnIt)
{
    expectRejected(path({{1, 1}, {3, 1}, {7, 1}, {9, 1}}), "motion from state 1 to state 2 is invalid");
    LocalPursuit::Options all;
    all.checkAllInputMotions = true;
    expectRejected(path({{1, 1}, {3, 1}, {7, 1}, {9, 1}}), "motion from state 1 to state 2 is invalid", all);
}

// Random inputs of valid states, many with motions through the wall, on several seeds. Checking all input motions
// rejects exactly the paths with an invalid motion, naming the first. Otherwise a run either rejects the path,
// naming a motion that is invalid, and leaves it unchanged, or returns a path whose every motion is valid (the
// invalid input motions replaced), with the input's endpoints and no longer than it.
TEST_F(LocalPursuitWallWorld, InvalidInputMotionsAreRejectedOrReplacedNeverKept)
{
    LocalPursuit::Options all;
    all.checkAllInputMotions = true;
    unsigned int rejected = 0, replaced = 0;
    for (std::uint_fast32_t seed : {1u, 2u, 3u, 4u, 5u})
    {
        ompl::RNG rng(seed);
        for (int run = 0; run < 40; ++run)
        {
            og::PathGeometric input(si_);
            ob::ScopedState<> s(si_->getStateSpace());
            const int states = 2 + run % 5;
            while (static_cast<int>(input.getStateCount()) < states)
            {
                s[0] = rng.uniformReal(0.0, 10.0);
                s[1] = rng.uniformReal(0.0, 10.0);
                if (si_->isValid(s.get()))
                    input.append(s.get());
            }
            std::size_t firstInvalid = input.getStateCount();
            for (std::size_t i = input.getStateCount() - 1; i-- > 0;)
                if (!si_->checkMotion(input.getState(i), input.getState(i + 1)))
                    firstInvalid = i;
            og::PathGeometric p = input;
            const auto checkedAll = LocalPursuit(si_, all).optimize(p);
            if (firstInvalid < input.getStateCount())
            {
                ASSERT_FALSE(checkedAll.isSolutionUsable());
                EXPECT_NE(checkedAll.message.find("motion from state " + std::to_string(firstInvalid) + " to"),
                          std::string::npos)
                    << checkedAll.message;
                EXPECT_TRUE(test::identicalStates(si_, p, input));
            }
            else
                EXPECT_TRUE(checkedAll.isSolutionUsable()) << checkedAll.message;

            // The default schedule, a fixed separation (trips that walk and splice onto the trail) and shuttling
            // (reversed trips, whose trail motions are the input's taken backwards).
            LocalPursuit::Options options;
            if (run % 3 == 1)
                options.separation = 0.2 * input.length();
            options.alternateDirection = run % 3 == 2;
            p = input;
            const auto summary = LocalPursuit(si_, options).optimize(p);
            if (!summary.isSolutionUsable())
            {
                ++rejected;
                std::size_t motion = 0;
                ASSERT_EQ(std::sscanf(summary.message.c_str(), "the motion from state %zu", &motion), 1)
                    << summary.message;
                ASSERT_LT(motion + 1, input.getStateCount());
                EXPECT_FALSE(si_->checkMotion(input.getState(motion), input.getState(motion + 1)));
                EXPECT_TRUE(test::identicalStates(si_, p, input));
                continue;
            }
            replaced += firstInvalid < input.getStateCount() ? 1 : 0;
            EXPECT_TRUE(p.check()) << "seed " << seed << ", run " << run;
            EXPECT_TRUE(si_->equalStates(p.getState(0), input.getState(0)));
            EXPECT_TRUE(si_->equalStates(p.getStates().back(), input.getStates().back()));
            EXPECT_LE(p.length(), input.length());
        }
    }
    // Both outcomes occur among these inputs, so the test sees both branches.
    EXPECT_GT(rejected, 0u);
    EXPECT_GT(replaced, 0u);
}

// A path over the wall whose start sees its goal: the first trip heads straight there, and the input's motions,
// all replaced, are never checked (with checkAllInputMotions, each once more).
TEST_F(LocalPursuitWallWorld, ReplacedInputMotionsAreNotChecked)
{
    const og::PathGeometric input = path({{1, 9}, {3, 9.5}, {5, 9}, {7, 9.5}, {9, 9}});
    og::PathGeometric p = input;
    const auto summary = LocalPursuit(si_).optimize(p);
    expectGuarantees(si_, input, p, summary);
    EXPECT_EQ(p.getStateCount(), 2u);
    EXPECT_EQ(summary.motionChecks, 1u) << summary.fullReport();
    EXPECT_EQ(summary.motionChecksByStep.input, 0u);
    LocalPursuit::Options all;
    all.checkAllInputMotions = true;
    p = input;
    const auto checkedAll = LocalPursuit(si_, all).optimize(p);
    EXPECT_EQ(checkedAll.motionChecks, 1u + 4u) << checkedAll.fullReport();
    EXPECT_EQ(checkedAll.motionChecksByStep.input, 4u);
}

TEST_F(LocalPursuitWallWorld, InvalidOptions)
{
    LocalPursuit::Options options;
    options.separation = -1.0;
    EXPECT_THROW(LocalPursuit(si_, options), std::invalid_argument);
    std::string why;
    EXPECT_FALSE(options.isValid(&why));
    EXPECT_NE(why.find("separation"), std::string::npos);
    LocalPursuit lp(si_);
    EXPECT_FALSE(lp.params().setParam("max_iterations", "0"));
    EXPECT_FALSE(lp.params().setParam("relative_tolerance", "2"));
    EXPECT_EQ(lp.options().maxIterations, LocalPursuit::Options().maxIterations);
    EXPECT_TRUE(lp.params().setParam("check_all_input_motions", "1"));
    EXPECT_TRUE(lp.options().checkAllInputMotions);
    EXPECT_TRUE(lp.params().setParam("separation", "0.25"));
    EXPECT_DOUBLE_EQ(lp.options().separation, 0.25);
    for (const double resolution : {0.0, -0.5, 1.5, std::nan("")})
    {
        LocalPursuit::Options bad;
        bad.searchResolution = resolution;
        EXPECT_FALSE(bad.isValid(&why)) << resolution;
        EXPECT_NE(why.find("searchResolution"), std::string::npos) << why;
    }
    EXPECT_FALSE(lp.params().setParam("search_resolution", "0"));
    EXPECT_TRUE(lp.params().setParam("search_resolution", "0.01"));
    EXPECT_DOUBLE_EQ(lp.options().searchResolution, 0.01);
}

TEST(LocalPursuitOptions, ShuttlingNeedsASymmetricDistance)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG rng(5);
    auto si = makeSpaceInformation("dubins");
    const og::PathGeometric input = randomPath(si, rng, 4);
    og::PathGeometric p = input;
    LocalPursuit::Options options;
    options.alternateDirection = true;
    test::LogCatcher errors(ompl::msg::LOG_ERROR);
    const auto summary = LocalPursuit(si, options).optimize(p);
    EXPECT_EQ(summary.termination, LocalPursuit::Termination::INVALID_INPUT);
    EXPECT_NE(summary.message.find("symmetric"), std::string::npos);
    EXPECT_EQ(errors.text(), "LocalPursuit: " + summary.message + "; the path is left unchanged\n");
    EXPECT_TRUE(test::identicalStates(si, p, input));
}

// A termination condition that fires before the input is validated (at once, or after a few of the validation's
// polls: while its states, its motions or their refined check are checked) returns the input unchanged, and says so:
// VALIDATION_INTERRUPTED, also for an input with a motion through the wall, and no state is checked after it fired.
// One that fires after the first trip returns a valid path, shorter than the input.
TEST_F(LocalPursuitWallWorld, ATerminationConditionDuringValidationKeepsTheInputAndSaysSo)
{
    bool fired = false;
    unsigned long checkedAfter = 0;  // states checked after the condition fired
    si_->setStateValidityChecker([&fired, &checkedAfter](const ob::State *s) {
        checkedAfter += fired ? 1 : 0;
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return v[0] >= 0 && v[0] <= 10 && v[1] >= 0 && v[1] <= 10 && !(v[0] >= 4 && v[0] <= 6 && v[1] < 8);
    });
    si_->setStateValidityCheckingResolution(0.001);
    si_->setup();
    const og::PathGeometric valid = path({{1, 1}, {2, 9}, {8, 9}, {9, 1}});
    const og::PathGeometric throughTheWall = path({{1, 1}, {3, 1}, {7, 1}, {9, 1}});
    for (const og::PathGeometric *input : {&valid, &throughTheWall})
        for (const bool checkAll : {false, true})
            for (const long polls : {0L, 1L, 3L, 5L})
            {
                LocalPursuit::Options options;
                options.checkAllInputMotions = checkAll;
                og::PathGeometric p = *input;
                fired = false;
                checkedAfter = 0;
                auto left = std::make_shared<long>(polls);
                const ob::PlannerTerminationCondition ptc([left, &fired] { return fired = fired || --*left < 0; });
                const auto summary = LocalPursuit(si_, options).optimize(p, ptc);
                if (summary.termination == LocalPursuit::Termination::INVALID_INPUT)
                {
                    EXPECT_EQ(input, &throughTheWall) << summary.message;  // found before the condition fired
                    EXPECT_TRUE(test::identicalStates(si_, p, *input));
                    continue;
                }
                ASSERT_EQ(summary.termination, LocalPursuit::Termination::VALIDATION_INTERRUPTED)
                    << "polls " << polls << ": " << summary.message;
                EXPECT_TRUE(summary.isSolutionUsable());
                EXPECT_NE(summary.message.find("the input is returned unchanged"), std::string::npos)
                    << summary.message;
                EXPECT_TRUE(test::identicalStates(si_, p, *input));
                EXPECT_TRUE(std::isnan(summary.finalLength)) << "not measured past the deadline";
                EXPECT_EQ(checkedAfter, 0u) << "polls " << polls << ", check all " << checkAll;
            }
    // Fired after the validation and the first trip: a valid, shorter path.
    og::PathGeometric p = valid;
    LocalPursuit::Options options;
    unsigned int accepted = 0;
    options.iterationCallback = [&accepted](const og::PathGeometric &) {
        ++accepted;
        return ompl_ext::CallbackReturn::CONTINUE;
    };
    const auto summary =
        LocalPursuit(si_, options).optimize(p, ob::PlannerTerminationCondition([&accepted] { return accepted > 0; }));
    EXPECT_EQ(summary.termination, LocalPursuit::Termination::TERMINATION_CONDITION) << summary.message;
    EXPECT_TRUE(p.check());
    EXPECT_LT(p.length(), valid.length());
}

// A condition that becomes true in the middle of a trip, a search or the cleanup stops the run before its next
// motion check (the final recheck is not run), and the path is the last accepted one.
TEST_F(LocalPursuitWallWorld, ATerminationConditionDuringATripStopsBeforeTheNextCheck)
{
    si_->setStateValidityCheckingResolution(0.001);
    si_->setup();
    const ob::MotionValidatorPtr &validator = si_->getMotionValidator();
    const auto motionChecks = [&validator] {
        return validator->getValidMotionCount() + validator->getInvalidMotionCount();
    };
    og::PathGeometric input = path({{1, 1}, {1, 9}, {3, 9.5}, {7, 9.5}, {9, 9}, {9, 1}});
    og::PathGeometric full = input;
    const unsigned int before = motionChecks();
    LocalPursuit(si_).optimize(full);
    const unsigned int fullRun = motionChecks() - before;
    unsigned int interruptedRuns = 0;
    for (unsigned int after = 1; after < fullRun; after += std::max(1u, fullRun / 50))
    {
        og::PathGeometric p = input;
        const unsigned int start = motionChecks();
        const ob::PlannerTerminationCondition ptc([&] { return motionChecks() - start >= after; });
        const auto summary = LocalPursuit(si_).optimize(p, ptc);
        EXPECT_TRUE(summary.isSolutionUsable()) << summary.message;
        EXPECT_EQ(motionChecks() - start, after) << summary.fullReport();
        EXPECT_TRUE(p.check());
        EXPECT_LE(p.length(), input.length());
        EXPECT_TRUE(si_->equalStates(p.getState(0), input.getState(0)));
        EXPECT_TRUE(si_->equalStates(p.getStates().back(), input.getStates().back()));
        if (summary.termination == LocalPursuit::Termination::TERMINATION_CONDITION)
        {
            ++interruptedRuns;
            EXPECT_EQ(summary.finalRecheck.factor, 0u);
            EXPECT_NE(summary.message.find("the final recheck was not run"), std::string::npos) << summary.message;
        }
    }
    EXPECT_GE(interruptedRuns, 30u);
}

namespace
{
    /** Exact motion test for the wall of LocalPursuitWallWorld (closed box [4, 6] x [0, 8]): Liang-Barsky
        clipping of the segment against the box. */
    class ExactWallMotionValidator : public ob::MotionValidator
    {
    public:
        using ob::MotionValidator::MotionValidator;

        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            const double *a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
            const double *b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
            if (!si_->isValid(s2))
                return false;
            double t0 = 0.0, t1 = 1.0;
            const double d[2] = {b[0] - a[0], b[1] - a[1]};
            const double low[2] = {4.0, -1e9}, high[2] = {6.0, 8.0};
            for (int k = 0; k < 2; ++k)
            {
                if (d[k] == 0.0)
                {
                    if (a[k] < low[k] || a[k] > high[k])
                        return true;
                    continue;
                }
                double ta = (low[k] - a[k]) / d[k], tb = (high[k] - a[k]) / d[k];
                if (ta > tb)
                    std::swap(ta, tb);
                t0 = std::max(t0, ta);
                t1 = std::min(t1, tb);
                if (t0 > t1)
                    return true;
            }
            return false;
        }

        bool checkMotion(const ob::State *s1, const ob::State *s2, std::pair<ob::State *, double> &) const override
        {
            return checkMotion(s1, s2);
        }
    };
}  // namespace

TEST_F(LocalPursuitWallWorld, GoesAroundTheWallAndNeverThroughIt)
{
    si_->setMotionValidator(std::make_shared<ExactWallMotionValidator>(si_.get()));
    // Not bad input: the pursuit around an obstacle keeps every motion valid and shortens the path.
    const og::PathGeometric input = path({{1, 1}, {1, 9.5}, {9, 9.5}, {9, 1}});
    og::PathGeometric p = input;
    const auto summary = LocalPursuit(si_).optimize(p);
    expectGuarantees(si_, input, p, summary);
    // Taut path: (1,1) → (4,8) → (6,8) → (9,1).
    const double taut = 2.0 * std::hypot(3.0, 7.0) + 2.0;
    EXPECT_LT(p.length(), input.length());
    EXPECT_NEAR(p.length(), taut, 1e-3 * taut) << summary.fullReport();
}

// Behind a taut leader the follower finds each next corner by galloping from its target (the next vertex, then
// strides doubling from the search tolerance), not by bisecting the whole trail ahead: a trip costs a few checks
// per corner. Here 20 in all over the schedule's two trips (the first places no corners, so a second must show
// convergence), 2 of them checking input motions the first trip relied on; one trip by bisection took 46.
TEST_F(LocalPursuitWallWorld, ATautPathCostsFewChecksPerCorner)
{
    si_->setMotionValidator(std::make_shared<ExactWallMotionValidator>(si_.get()));
    const og::PathGeometric taut = path({{1, 1}, {3.99, 8.01}, {6.01, 8.01}, {9, 1}});  // 0.01 off the corners
    og::PathGeometric p = taut;
    const auto summary = LocalPursuit(si_).optimize(p);
    expectGuarantees(si_, taut, p, summary);
    EXPECT_GT(p.length(), taut.length() - 0.02);
    ASSERT_EQ(summary.iterations.size(), 2u) << summary.fullReport();
    EXPECT_FALSE(summary.iterations[0].placedCorners);
    EXPECT_TRUE(summary.iterations[1].placedCorners);
    EXPECT_LE(summary.motionChecks, 24u) << summary.fullReport();
}

TEST_F(LocalPursuitWallWorld, WithADiscreteMotionCheckStaysValidAndShortens)
{
    // OMPL's default discrete check lets motions graze the wall's corners: the first trip's chord passes
    // through the wall's corner, and the follower turns in the corner's shadow, which later trips do not
    // undo (the result is about 9% above the taut 17.23). The result must still be valid under that same
    // check and clearly shorter.
    const og::PathGeometric input = path({{1, 1}, {1, 9.5}, {9, 9.5}, {9, 1}});
    og::PathGeometric p = input;
    const auto summary = LocalPursuit(si_).optimize(p);
    ASSERT_TRUE(summary.isSolutionUsable());
    EXPECT_TRUE(p.check());
    EXPECT_TRUE(si_->equalStates(p.getState(0), input.getState(0)));
    EXPECT_TRUE(si_->equalStates(p.getState(p.getStateCount() - 1), input.getState(input.getStateCount() - 1)));
    EXPECT_LT(p.length(), 0.8 * input.length()) << summary.fullReport();
}

// ---- A space whose interpolation bows out: R² with the Euclidean distance, whose motion from a to b bulges to the
// left by A·sin(πt)·|b − a|. Its only valid states lie within 0.05 of the x axis, and the input is that axis
// sampled every 0.1 (each motion bulges by at most 0.02): the input is the shortest path, and a trip that steps
// part of the way toward a trail point leaves the axis, so its trail would be longer. ----

namespace
{
    class BowedPlaneStateSpace : public ob::RealVectorStateSpace
    {
    public:
        static constexpr double kBow = 0.2;

        BowedPlaneStateSpace() : ob::RealVectorStateSpace(2)
        {
            ob::RealVectorBounds bounds(2);
            bounds.setLow(-20.0);
            bounds.setHigh(20.0);
            setBounds(bounds);
        }

        void interpolate(const ob::State *from, const ob::State *to, double t, ob::State *state) const override
        {
            const double *a = from->as<StateType>()->values, *b = to->as<StateType>()->values;
            double *x = state->as<StateType>()->values;
            const double bulge = kBow * std::sin(M_PI * t);
            const double dx = b[0] - a[0], dy = b[1] - a[1];
            x[0] = a[0] + t * dx - bulge * dy;
            x[1] = a[1] + t * dy + bulge * dx;
        }
    };
}  // namespace

TEST(LocalPursuitRejection, AnIterationThatWouldLengthenThePathIsRejectedAndThePathKept)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<BowedPlaneStateSpace>());
    si->setStateValidityChecker([](const ob::State *s) {
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return std::abs(v[1]) <= 0.05 && v[0] >= -1.0 && v[0] <= 11.0;
    });
    si->setStateValidityCheckingResolution(0.001);
    si->setup();
    og::PathGeometric input(si);
    ob::ScopedState<> s(si->getStateSpace());
    for (int i = 0; i <= 100; ++i)
    {
        s[0] = 0.1 * i;
        s[1] = 0.0;
        input.append(s.get());
    }
    ASSERT_TRUE(input.check());
    unsigned int runsWithARejection = 0;
    for (const double separation : {0.0, 0.5, 2.0})  // the automatic schedule and two fixed ones
    {
        LocalPursuit::Options options;
        options.separation = separation;
        og::PathGeometric path = input;
        const auto summary = LocalPursuit(si, options).optimize(path);
        ASSERT_TRUE(summary.isSolutionUsable()) << summary.message;
        EXPECT_TRUE(path.check());
        EXPECT_LE(path.length(), input.length());
        EXPECT_TRUE(si->equalStates(path.getState(0), input.getState(0)));
        EXPECT_TRUE(si->equalStates(path.getStates().back(), input.getStates().back()));
        // The path returned is the last accepted one; each rejected iteration's trail was longer than it.
        double kept = summary.initialLength;
        bool rejected = false;
        for (const auto &it : summary.iterations)
        {
            if (it.accepted)
            {
                EXPECT_LE(it.length, kept) << "iteration " << it.iteration;
                kept = it.length;
                continue;
            }
            rejected = true;
            EXPECT_GT(it.length, kept) << "iteration " << it.iteration;
        }
        EXPECT_EQ(summary.finalLength, kept);
        EXPECT_EQ(path.length(), kept);
        if (rejected)
        {
            ++runsWithARejection;
            EXPECT_NE(summary.fullReport().find(" no "), std::string::npos) << summary.fullReport();
        }
    }
    EXPECT_EQ(runsWithARejection, 3u);
}

namespace
{
    /** A planar chain of kLinks links of length 1/kLinks, its joint angles interpolated linearly, its distance the
        summed displacement of the link ends (a workspace metric, as OMPL's KinematicChain demo measures): distance
        is not the length of interpolate's curves there. */
    class WorkspaceChainSpace : public ob::RealVectorStateSpace
    {
    public:
        static constexpr unsigned int kLinks = 4;

        WorkspaceChainSpace() : ob::RealVectorStateSpace(kLinks)
        {
            setBounds(-M_PI, M_PI);
        }

        double distance(const ob::State *a, const ob::State *b) const override
        {
            const auto ends = [](const ob::State *s) {
                std::vector<Eigen::Vector2d> points;
                Eigen::Vector2d p = Eigen::Vector2d::Zero();
                double angle = 0.0;
                for (unsigned int k = 0; k < kLinks; ++k)
                {
                    angle += s->as<StateType>()->values[k];
                    p += Eigen::Vector2d(std::cos(angle), std::sin(angle)) / double(kLinks);
                    points.push_back(p);
                }
                return points;
            };
            const auto pa = ends(a), pb = ends(b);
            double sum = 0.0;
            for (unsigned int k = 0; k < kLinks; ++k)
                sum += (pa[k] - pb[k]).norm();
            return sum;
        }
    };
}  // namespace

TEST(LocalPursuitNonGeodesic, AWorkspaceMetricKeepsTheSeparationAndNeverLengthens)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<WorkspaceChainSpace>());
    // Valid where the first joint stays in [-2, 2] and the second out of (-0.3, 0.3) unless the first is below -1:
    // random paths must detour.
    si->setStateValidityChecker([](const ob::State *s) {
        const double *q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return std::abs(q[0]) <= 2.0 && (std::abs(q[1]) >= 0.3 || q[0] < -1.0);
    });
    si->setup();
    for (std::uint_fast32_t seed = 1; seed <= 5; ++seed)
    {
        SCOPED_TRACE(seed);
        ompl::RNG rng(seed);
        og::PathGeometric input(si);
        ob::ScopedState<> s(si->getStateSpace());
        while (input.getStateCount() < 8)
        {
            for (unsigned int k = 0; k < WorkspaceChainSpace::kLinks; ++k)
                s[k] = rng.uniformReal(-M_PI, M_PI);
            if (si->isValid(s.get()) &&
                (input.getStateCount() == 0 || si->checkMotion(input.getStates().back(), s.get())))
                input.append(s.get());
        }
        og::PathGeometric path = input;
        const auto summary = LocalPursuit(si).optimize(path);
        ASSERT_TRUE(summary.isSolutionUsable()) << summary.message;
        EXPECT_GT(summary.interpolationExcess, LocalPursuit::kMaxInterpolationExcess);
        EXPECT_TRUE(path.check());
        EXPECT_LE(path.length(), input.length());
        EXPECT_TRUE(si->equalStates(path.getState(0), input.getState(0)));
        EXPECT_TRUE(si->equalStates(path.getStates().back(), input.getStates().back()));
        for (const auto &it : summary.iterations)
            EXPECT_EQ(it.separation, summary.initialLength) << "iteration " << it.iteration << "\n"
                                                            << summary.fullReport();
        EXPECT_NE(summary.briefReport().find("not the length of its curves"), std::string::npos);
    }
}
