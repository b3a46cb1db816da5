#ifndef OMPL_EXT_TESTS_STATE_SPACE_INVARIANTS_
#define OMPL_EXT_TESTS_STATE_SPACE_INVARIANTS_

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <functional>

namespace ompl_ext::test
{
    namespace ob = ompl::base;

    /** Checks, on \e samples random triples drawn by \e draw, the invariants the optimiser relies on:
        distance(a, a) = 0, symmetry (if declared), triangle inequality, interpolate(a, b, 0) = a and
        (·, 1) = b, distance(a, interpolate(a, b, t)) = t·distance(a, b), and distance equal to the
        length of the interpolated curve. \e relTol bounds the relative error of the last two, which are left out
        when \e curveLengths is false (a space whose distance is not the length of its own curves). */
    inline void expectStateSpaceInvariants(const ob::SpaceInformationPtr &si,
                                           const std::function<void(ob::State *)> &draw, unsigned int samples,
                                           double relTol, bool curveLengths = true)
    {
        const ob::StateSpacePtr &space = si->getStateSpace();
        ob::ScopedState<> a(space), b(space), c(space), x(space), y(space);
        for (unsigned int i = 0; i < samples; ++i)
        {
            draw(a.get());
            draw(b.get());
            draw(c.get());
            const double ab = space->distance(a.get(), b.get());
            EXPECT_NEAR(space->distance(a.get(), a.get()), 0.0, 1e-12);
            if (space->hasSymmetricDistance())
            {
                EXPECT_NEAR(ab, space->distance(b.get(), a.get()), 1e-12 * (1.0 + ab));
            }
            EXPECT_LE(space->distance(a.get(), c.get()), ab + space->distance(b.get(), c.get()) + 1e-9 * (1.0 + ab));

            space->interpolate(a.get(), b.get(), 0.0, x.get());
            EXPECT_NEAR(space->distance(x.get(), a.get()), 0.0, 1e-12 * (1.0 + ab));
            space->interpolate(a.get(), b.get(), 1.0, x.get());
            EXPECT_NEAR(space->distance(x.get(), b.get()), 0.0, 1e-9 * (1.0 + ab));
            if (!curveLengths)
                continue;

            const double t = 0.37;
            space->interpolate(a.get(), b.get(), t, x.get());
            EXPECT_NEAR(space->distance(a.get(), x.get()), t * ab, relTol * (1.0 + ab));

            constexpr int pieces = 64;
            double curve = 0.0;
            space->copyState(x.get(), a.get());
            for (int k = 1; k <= pieces; ++k)
            {
                space->interpolate(a.get(), b.get(), double(k) / pieces, y.get());
                curve += space->distance(x.get(), y.get());
                space->copyState(x.get(), y.get());
            }
            EXPECT_NEAR(curve, ab, relTol * (1.0 + ab));
        }
    }
}  // namespace ompl_ext::test

#endif
