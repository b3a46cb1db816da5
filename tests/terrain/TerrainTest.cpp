#include "GridGeodesic.h"

#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/spaces/TerrainStateSpace.h"
#include "ompl_ext/terrain/GridHeightMap.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

using namespace ompl_ext;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    const Eigen::Vector2d kLow(0.0, 0.0), kHigh(10.0, 10.0);

    // h = sin(3x): slopes up to 3, so geodesics bend visibly in the chart.
    std::shared_ptr<terrain::CorrugatedSurface> corrugated()
    {
        return std::make_shared<terrain::CorrugatedSurface>(1.0, 3.0, kLow, kHigh);
    }

    // Two hills with a pass between them, and a pit.
    std::shared_ptr<terrain::GaussianSurface> hills()
    {
        return std::make_shared<terrain::GaussianSurface>(
            std::vector<terrain::GaussianSurface::Hill>{
                {{4.0, 6.0}, 1.2, 2.0}, {{6.5, 3.5}, 1.2, 2.0}, {{7.5, 7.5}, 1.0, -1.5}},
            kLow, kHigh);
    }

    ob::SpaceInformationPtr openTerrain(const terrain::HeightFieldPtr &surface)
    {
        auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<spaces::TerrainStateSpace>(surface));
        si->setStateValidityChecker([si_ = si.get()](const ob::State *s) { return si_->satisfiesBounds(s); });
        si->setup();
        return si;
    }

    Eigen::Vector2d point(const ob::State *s)
    {
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return {v[0], v[1]};
    }

    void set(ob::State *s, const Eigen::Vector2d &p)
    {
        double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        v[0] = p.x();
        v[1] = p.y();
    }

    Eigen::Vector2d randomPoint(ompl::RNG &rng)
    {
        return {rng.uniformReal(kLow.x(), kHigh.x()), rng.uniformReal(kLow.y(), kHigh.y())};
    }

    /** The chart-straight path from a to b with n pieces (the "odometry" path, not a geodesic). */
    og::PathGeometric chartLine(const ob::SpaceInformationPtr &si, const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                                int n)
    {
        og::PathGeometric path(si);
        ob::State *s = si->allocState();
        for (int i = 0; i <= n; ++i)
        {
            set(s, a + (b - a) * (static_cast<double>(i) / n));
            path.append(s);
        }
        si->freeState(s);
        return path;
    }

    class TerrainSeeds : public ::testing::TestWithParam<std::uint_fast32_t>
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            rng_.setLocalSeed(GetParam());
        }
        ompl::RNG rng_;
    };
}  // namespace

TEST_P(TerrainSeeds, CorrugatedDistanceMatchesTheUnrolledLength)
{
    const auto surface = corrugated();
    const ob::SpaceInformationPtr si = openTerrain(surface);
    ob::ScopedState<> a(si), b(si);
    double worst = 0.0;
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::Vector2d p = randomPoint(rng_), q = randomPoint(rng_);
        set(a.get(), p);
        set(b.get(), q);
        const double exact = surface->exactLength(p, q);
        const double d = si->distance(a.get(), b.get());
        EXPECT_GE(d, exact * (1.0 - 1e-9)) << "a length below the exact geodesic is impossible for a real curve";
        worst = std::max(worst, std::abs(d - exact) / exact);
    }
    EXPECT_LT(worst, 1e-3);
}

TEST_P(TerrainSeeds, GridReferenceMatchesTheExactCorrugatedLength)
{
    const auto surface = corrugated();
    for (int i = 0; i < 3; ++i)
    {
        const Eigen::Vector2d p = randomPoint(rng_), q = randomPoint(rng_);
        const ompl_ext::reference::GridGeodesic reference = ompl_ext::reference::gridGeodesic(*surface, p, q, 0.1);
        const double exact = surface->exactLength(p, q);
        EXPECT_NEAR(reference.length, exact, 1e-4 * exact);
        EXPECT_GT(reference.gridLength, reference.length - 1e-9) << "refinement never lengthens";
    }
}

TEST_P(TerrainSeeds, InterpolateTracesACurveOfLengthDistance)
{
    for (const terrain::HeightFieldPtr &surface :
         {terrain::HeightFieldPtr(corrugated()), terrain::HeightFieldPtr(hills())})
    {
        const ob::SpaceInformationPtr si = openTerrain(surface);
        ob::ScopedState<> a(si), b(si), previous(si), next(si);
        for (int i = 0; i < 20; ++i)
        {
            set(a.get(), randomPoint(rng_));
            set(b.get(), randomPoint(rng_));
            const double d = si->distance(a.get(), b.get());
            double traced = 0.0;
            previous = a;
            const int samples = 2000;
            for (int k = 1; k <= samples; ++k)
            {
                si->getStateSpace()->interpolate(a.get(), b.get(), static_cast<double>(k) / samples, next.get());
                traced += surface->segmentLength(point(previous.get()), point(next.get()));
                previous = next;
            }
            EXPECT_NEAR(traced, d, 1e-4 * d);
            si->getStateSpace()->interpolate(a.get(), b.get(), 0.3, next.get());
            EXPECT_NEAR(si->distance(a.get(), next.get()), 0.3 * d, 1e-3 * d);
            si->getStateSpace()->interpolate(a.get(), b.get(), 0.0, next.get());
            EXPECT_EQ(point(next.get()), point(a.get()));
            si->getStateSpace()->interpolate(a.get(), b.get(), 1.0, next.get());
            EXPECT_EQ(point(next.get()), point(b.get()));
        }
    }
}

// The space remembers the last curve it solved (per thread); forgetting it (clearGeodesicCache(), as the benchmarks
// do before each timed run) and solving again gives the same curve, to the last bit.
TEST_P(TerrainSeeds, ForgettingTheRememberedCurveChangesNoValue)
{
    const ob::SpaceInformationPtr si = openTerrain(terrain::HeightFieldPtr(hills()));
    ob::ScopedState<> a(si), b(si), remembered(si), fresh(si);
    for (int i = 0; i < 20; ++i)
    {
        set(a.get(), randomPoint(rng_));
        set(b.get(), randomPoint(rng_));
        const double d = si->distance(a.get(), b.get());
        si->getStateSpace()->interpolate(a.get(), b.get(), 0.4, remembered.get());
        spaces::TerrainStateSpace::clearGeodesicCache();
        si->getStateSpace()->interpolate(a.get(), b.get(), 0.4, fresh.get());
        EXPECT_EQ(point(fresh.get()), point(remembered.get()));
        spaces::TerrainStateSpace::clearGeodesicCache();
        EXPECT_EQ(si->distance(b.get(), a.get()), d);
    }
}

TEST_P(TerrainSeeds, SymmetricAndTriangleInequalityOnRandomTriples)
{
    // Symmetry and the distance bound for any pair; the triangle inequality for triples within two feature
    // lengths, where the local solver is the geodesic (far apart, it is a local geodesic; see the class docs).
    for (const terrain::HeightFieldPtr &surface :
         {terrain::HeightFieldPtr(corrugated()), terrain::HeightFieldPtr(hills())})
    {
        const ob::SpaceInformationPtr si = openTerrain(surface);
        ob::ScopedState<> a(si), b(si), c(si);
        const double radius = 2.0 * surface->featureLength();
        const auto near = [&](const Eigen::Vector2d &p) {
            const double x = std::clamp(p.x() + rng_.uniformReal(-radius, radius), kLow.x(), kHigh.x());
            const double y = std::clamp(p.y() + rng_.uniformReal(-radius, radius), kLow.y(), kHigh.y());
            return Eigen::Vector2d(x, y);
        };
        for (int i = 0; i < 100; ++i)
        {
            const Eigen::Vector2d p = randomPoint(rng_);
            set(a.get(), p);
            set(b.get(), near(p));
            set(c.get(), near(p));
            const double ab = si->distance(a.get(), b.get()), bc = si->distance(b.get(), c.get());
            EXPECT_EQ(ab, si->distance(b.get(), a.get()));
            EXPECT_LE(si->distance(a.get(), c.get()), (ab + bc) * (1.0 + 1e-3));
            set(b.get(), randomPoint(rng_));
            EXPECT_EQ(si->distance(a.get(), b.get()), si->distance(b.get(), a.get()));
            EXPECT_LE(si->distance(a.get(), b.get()), si->getStateSpace()->getMaximumExtent());
        }
    }
}

TEST_P(TerrainSeeds, PursuitFromTheChartLineConvergesToTheExactCorrugatedGeodesic)
{
    // The paper's setting: a fixed separation, each follower heading for its leader along local geodesics only.
    const auto surface = corrugated();
    const ob::SpaceInformationPtr si = openTerrain(surface);
    const Eigen::Vector2d a(rng_.uniformReal(0.5, 1.5), 1.0), b(rng_.uniformReal(3.5, 4.5), 9.0);
    og::PathGeometric path = chartLine(si, a, b, 40);
    const double exact = surface->exactLength(a, b);
    ASSERT_GT(path.length(), 1.005 * exact) << "the chart line should not be a geodesic here";
    LocalPursuit::Options options;
    options.separation = 0.1 * path.length();
    options.step = options.separation / 10.0;
    const auto summary = LocalPursuit(si, options).optimize(path);
    EXPECT_LT(path.length(), 1.005 * exact) << summary.fullReport();
    // It bends away from the chart line: some state is well off it.
    const Eigen::Vector2d direction = (b - a).normalized();
    double offLine = 0.0;
    for (const ob::State *s : path.getStates())
    {
        const Eigen::Vector2d r = point(s) - a;
        offLine = std::max(offLine, std::abs(r.x() * direction.y() - r.y() * direction.x()));
    }
    EXPECT_GT(offLine, 0.05);
}

TEST_P(TerrainSeeds, PursuitOverHillsReachesTheGridReferenceAndNeverLengthens)
{
    const auto surface = hills();
    const ob::SpaceInformationPtr si = openTerrain(surface);
    const Eigen::Vector2d a(rng_.uniformReal(0.5, 1.5), rng_.uniformReal(1.0, 2.0));
    const Eigen::Vector2d b(rng_.uniformReal(8.5, 9.5), rng_.uniformReal(8.0, 9.0));
    og::PathGeometric path = chartLine(si, a, b, 40);
    const double initial = path.length();
    LocalPursuit::Options options;
    options.separation = 0.1 * initial;
    options.step = options.separation / 10.0;
    const auto summary = LocalPursuit(si, options).optimize(path);
    double previous = initial;
    for (const auto &it : summary.iterations)
        if (it.accepted)
        {
            EXPECT_LE(it.length, previous + 1e-12);
            previous = it.length;
        }
    const double reference = ompl_ext::reference::gridGeodesic(*surface, a, b, 0.05).length;
    EXPECT_LT(path.length(), 1.01 * reference) << summary.fullReport();
    EXPECT_GT(path.length(), reference * (1.0 - 1e-3)) << "shorter than the global reference is impossible";
}

INSTANTIATE_TEST_SUITE_P(Seeds, TerrainSeeds, ::testing::Values(1u, 2u, 3u));

TEST(TerrainStateSpace, SanityChecksPass)
{
    std::vector<double> heights(30 * 40);
    for (int i = 0; i < 30; ++i)
        for (int j = 0; j < 40; ++j)
            heights[static_cast<std::size_t>(i * 40 + j)] = std::sin(0.3 * j) * std::cos(0.2 * i);
    const auto grid = std::make_shared<terrain::GridHeightMap>(heights, 30, 40, 0.25);
    for (const terrain::HeightFieldPtr &surface :
         {terrain::HeightFieldPtr(corrugated()), terrain::HeightFieldPtr(hills()), terrain::HeightFieldPtr(grid)})
    {
        auto space = std::make_shared<spaces::TerrainStateSpace>(surface);
        space->setup();
        EXPECT_NO_THROW(space->sanityChecks()) << "surface with feature length " << surface->featureLength();
    }
}

// Found by fuzzing: a corrugation of frequency 10^113 asks for more chart pieces than a size_t holds; the count is
// clamped to maxSegments before conversion (undefined behaviour before, which the sanitizer build reports).
TEST(TerrainStateSpace, AbsurdlyFineSurfacesStayDefined)
{
    auto space = std::make_shared<spaces::TerrainStateSpace>(
        std::make_shared<terrain::CorrugatedSurface>(1.0, 1e113, kLow, kHigh));
    space->setup();
    ob::ScopedState<> a(space), b(space);
    a[0] = 1.0;
    a[1] = 1.0;
    b[0] = 4.0;
    b[1] = 9.0;
    EXPECT_GE(space->distance(a.get(), b.get()), (Eigen::Vector2d(4.0, 9.0) - Eigen::Vector2d(1.0, 1.0)).norm());
}

TEST(TerrainStateSpace, GridHeightMapIsSmoothAndMatchesItsSamples)
{
    // A bicubic map of a smooth function: heights at the samples exact, gradient close to the function's.
    const int rows = 41, cols = 41;
    const double cell = 0.25;
    std::vector<double> heights(rows * cols);
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j)
            heights[static_cast<std::size_t>(i * cols + j)] = std::sin(0.5 * j * cell) + 0.5 * std::cos(0.4 * i * cell);
    const terrain::GridHeightMap map(heights, rows, cols, cell);
    EXPECT_NEAR(map.height({5.0, 2.5}), heights[10 * cols + 20], 1e-12);
    const Eigen::Vector2d p(3.3, 6.1);
    EXPECT_NEAR(map.gradient(p).x(), 0.5 * std::cos(0.5 * p.x()), 2e-3);
    EXPECT_NEAR(map.gradient(p).y(), -0.2 * std::sin(0.4 * p.y()), 2e-3);
    const double h = 1e-6;
    EXPECT_NEAR(map.gradient(p).x(), (map.height({p.x() + h, p.y()}) - map.height({p.x() - h, p.y()})) / (2 * h), 1e-6);
}

namespace
{
    std::string writeFile(const std::string &name, const std::string &content)
    {
        const std::string path = ::testing::TempDir() + name;
        std::ofstream(path, std::ios::binary) << content;
        return path;
    }

    void expectLoadError(const std::string &file, const std::string &needle)
    {
        try
        {
            terrain::GridHeightMap::load(file, 1.0, 1.0);
            ADD_FAILURE() << "loading " << file << " should fail with '" << needle << "'";
        }
        catch (const std::runtime_error &e)
        {
            EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    }
}  // namespace

TEST(TerrainStateSpace, BadHeightMapsGiveClearErrors)
{
    expectLoadError(::testing::TempDir() + "no_such_map.csv", "cannot be opened");
    std::string rows;
    for (int i = 0; i < 5; ++i)
        rows += "1,2,3,4,5\n";
    expectLoadError(writeFile("ragged.csv", rows + "1,2,3\n"), "line 6 has 3 values, the first row has 5");
    expectLoadError(writeFile("nan.csv", rows + "1,2,nan,4,5\n"), "line 6: value 3 is not finite");
    expectLoadError(writeFile("word.csv", rows + "1,2,x,4,5\n"), "'x' is not a number");
    expectLoadError(writeFile("small.csv", "1,2,3\n4,5,6\n7,8,9\n"), "at least 4 x 4");
    expectLoadError(writeFile("short.pgm", "P5\n8 8\n65535\n" + std::string(20, '\x01')), "8 x 8 pixels do not fit");
    expectLoadError(writeFile("text.pgm", "P7\n"), "not a PGM file");
    // Found by fuzzing: a header promising more pixels than the file holds was allocated first (13 GB).
    expectLoadError(writeFile("huge.pgm", "P5\n100000 100000\n255\n" + std::string(64, '\x01')), "do not fit");
    expectLoadError(writeFile("huge_ascii.pgm", "P2\n60000 60000\n255\n1 2 3\n"), "do not fit");
    expectLoadError(writeFile("map.png", "x"), "unknown format");
    // A well-formed 16-bit PGM loads, big-endian, scaled.
    std::string pixels;
    for (int i = 0; i < 16; ++i)
        pixels += std::string{'\x01', '\x00'};  // 256
    const auto map =
        terrain::GridHeightMap::load(writeFile("ok.pgm", "P5\n# a comment\n4 4\n65535\n" + pixels), 0.5, 0.01);
    EXPECT_EQ(map->rows(), 4);
    EXPECT_NEAR(map->height({0.5, 0.5}), 2.56, 1e-12);
    EXPECT_THROW(spaces::TerrainStateSpace(nullptr), std::invalid_argument);
}

// The height field is charted only over the space's bounds: a state outside them is refused whatever the validity
// checker says, and the path is returned unchanged.
TEST(TerrainBounds, StatesOutsideTheChartAreRefusedEvenIfTheCheckerAcceptsThem)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<spaces::TerrainStateSpace>(corrugated()));
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    og::PathGeometric path(si);
    ob::ScopedState<> s(si->getStateSpace());
    for (const Eigen::Vector2d &p : {Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(5.0, 11.0), Eigen::Vector2d(9.0, 1.0)})
    {
        set(s.get(), p);
        path.append(s.get());
    }
    const og::PathGeometric input = path;
    const LocalPursuit::Summary summary = LocalPursuit(si).optimize(path);
    EXPECT_EQ(summary.termination, LocalPursuit::Termination::INVALID_INPUT);
    EXPECT_NE(summary.message.find("state 1 is out of the bounds of space"), std::string::npos) << summary.message;
    EXPECT_NE(summary.message.find("defined only within them"), std::string::npos) << summary.message;
    ASSERT_EQ(path.getStateCount(), input.getStateCount());
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        EXPECT_EQ(point(path.getState(i)), point(input.getState(i)));
}
