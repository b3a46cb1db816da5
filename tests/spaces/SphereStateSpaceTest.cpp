#include "StateSpaceInvariants.h"
#include "TestSpaces.h"

#include "ompl_ext/spaces/SphereStateSpace.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <array>
#include <cmath>
#include <vector>

using namespace ompl_ext;
namespace ob = ompl::base;
using ompl_ext::test::makeSpaceInformation;

namespace
{
    using Sphere = spaces::SphereStateSpace::StateType;

    std::array<double, 3> xyz(const ob::ScopedState<spaces::SphereStateSpace> &s)
    {
        return {s->x(), s->y(), s->z()};
    }

    class SphereStateSpaceTest : public ::testing::TestWithParam<std::uint_fast32_t>
    {
    protected:
        void SetUp() override
        {
            rng_.setLocalSeed(GetParam());
            si_ = makeSpaceInformation("s2");
            space_ = std::static_pointer_cast<spaces::SphereStateSpace>(si_->getStateSpace());
        }

        ob::SpaceInformationPtr si_;
        std::shared_ptr<spaces::SphereStateSpace> space_;
        ompl::RNG rng_;
    };
}  // namespace

TEST_P(SphereStateSpaceTest, PassesOmplSanityChecks)
{
    try
    {
        space_->sanityChecks();
    }
    catch (const ompl::Exception &e)
    {
        FAIL() << e.what();
    }
}

TEST_P(SphereStateSpaceTest, MetricAndInterpolationInvariants)
{
    auto sampler = space_->allocStateSampler();
    test::expectStateSpaceInvariants(
        si_, [&](ob::State *s) { sampler->sampleUniform(s); }, 2000, 1e-9);
}

TEST_P(SphereStateSpaceTest, MidpointLiesOnTheGreatCircle)
{
    auto sampler = space_->allocStateSampler();
    ob::ScopedState<spaces::SphereStateSpace> a(space_), b(space_), m(space_);
    for (int i = 0; i < 1000; ++i)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        space_->interpolate(a.get(), b.get(), 0.5, m.get());
        const double ab = space_->distance(a.get(), b.get());
        EXPECT_NEAR(space_->distance(a.get(), m.get()), 0.5 * ab, 1e-12);
        EXPECT_NEAR(space_->distance(m.get(), b.get()), 0.5 * ab, 1e-12);
        // In the plane of a, b and the centre: (a × b) · m = 0.
        const auto p = xyz(a), q = xyz(b), r = xyz(m);
        const double normal[3] = {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
        EXPECT_NEAR(normal[0] * r[0] + normal[1] * r[1] + normal[2] * r[2], 0.0, 1e-12);
        EXPECT_TRUE(space_->satisfiesBounds(m.get()));
    }
}

TEST_P(SphereStateSpaceTest, InterpolatesExactlyNearAndAtTheAntipode)
{
    ompl::RNG &rng = rng_;
    ob::ScopedState<spaces::SphereStateSpace> a(space_), b(space_), x(space_);
    for (double offset : {0.0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-3})
    {
        a->setLongitudeColatitude(rng.uniformReal(0, 2 * M_PI), rng.uniformReal(0, M_PI));
        b->setXYZ(-a->x() + offset, -a->y(), -a->z() + offset);
        const double ab = space_->distance(a.get(), b.get());
        EXPECT_NEAR(ab, M_PI, 2.0 * offset + 1e-12);
        for (double t : {0.0, 0.1, 0.5, 0.9, 1.0})
        {
            space_->interpolate(a.get(), b.get(), t, x.get());
            EXPECT_TRUE(space_->satisfiesBounds(x.get()));
            EXPECT_NEAR(space_->distance(a.get(), x.get()), t * ab, 1e-9) << "offset " << offset << " t " << t;
            EXPECT_NEAR(space_->distance(x.get(), b.get()), (1 - t) * ab, 1e-9) << "offset " << offset;
        }
    }
}

TEST_P(SphereStateSpaceTest, UniformSamplerPassesChiSquare)
{
    // Uniform on S² ⇔ z uniform on [-1, 1] (Archimedes) and longitude uniform on [0, 2π), independently.
    constexpr int bins = 10, samples = 100000;
    auto sampler = space_->allocStateSampler();
    ob::ScopedState<spaces::SphereStateSpace> s(space_);
    std::vector<int> zCount(bins, 0), lonCount(bins, 0);
    for (int i = 0; i < samples; ++i)
    {
        sampler->sampleUniform(s.get());
        ASSERT_TRUE(space_->satisfiesBounds(s.get()));
        zCount[std::min(bins - 1, int((s->z() + 1.0) / 2.0 * bins))]++;
        lonCount[std::min(bins - 1, int(s->longitude() / (2 * M_PI) * bins))]++;
    }
    auto chiSquare = [&](const std::vector<int> &count) {
        const double expected = double(samples) / bins;
        double chi = 0.0;
        for (int c : count)
            chi += (c - expected) * (c - expected) / expected;
        return chi;
    };
    constexpr double critical = 27.88;  // chi-square, 9 degrees of freedom, p = 0.001
    EXPECT_LT(chiSquare(zCount), critical);
    EXPECT_LT(chiSquare(lonCount), critical);
}

TEST_P(SphereStateSpaceTest, NearSamplerStaysInTheCap)
{
    auto sampler = space_->allocStateSampler();
    ob::ScopedState<spaces::SphereStateSpace> centre(space_), s(space_);
    for (int i = 0; i < 1000; ++i)
    {
        sampler->sampleUniform(centre.get());
        sampler->sampleUniformNear(s.get(), centre.get(), 0.3);
        EXPECT_LE(space_->distance(centre.get(), s.get()), 0.3 + 1e-12);
        EXPECT_TRUE(space_->satisfiesBounds(s.get()));
    }
}

TEST_P(SphereStateSpaceTest, LongitudeColatitudeRoundTrip)
{
    ompl::RNG &rng = rng_;
    ob::ScopedState<spaces::SphereStateSpace> s(space_);
    for (int i = 0; i < 1000; ++i)
    {
        const double lon = rng.uniformReal(0.0, 2 * M_PI), colat = rng.uniformReal(1e-6, M_PI - 1e-6);
        s->setLongitudeColatitude(lon, colat);
        EXPECT_NEAR(s->longitude(), lon, 1e-9);
        EXPECT_NEAR(s->colatitude(), colat, 1e-12);
    }
    // The paper's S² start (λ = π, θ = π/2) is (-1, 0, 0).
    s->setLongitudeColatitude(M_PI, M_PI / 2);
    EXPECT_NEAR(s->x(), -1.0, 1e-15);
}

TEST_P(SphereStateSpaceTest, BoundsAndSerialization)
{
    ob::ScopedState<spaces::SphereStateSpace> s(space_), t(space_);
    s->values[0] = 2.0;
    s->values[1] = 0.0;
    s->values[2] = 0.0;
    EXPECT_FALSE(space_->satisfiesBounds(s.get()));
    space_->enforceBounds(s.get());
    EXPECT_TRUE(space_->satisfiesBounds(s.get()));
    EXPECT_DOUBLE_EQ(s->x(), 1.0);

    s->setLongitudeColatitude(1.0, 2.0);
    std::vector<unsigned char> buffer(space_->getSerializationLength());
    space_->serialize(buffer.data(), s.get());
    space_->deserialize(t.get(), buffer.data());
    EXPECT_TRUE(space_->equalStates(s.get(), t.get()));
}

INSTANTIATE_TEST_SUITE_P(Seeds, SphereStateSpaceTest, ::testing::Values(1u, 2u, 3u));
