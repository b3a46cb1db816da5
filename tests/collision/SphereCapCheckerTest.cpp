// The S² cap checker against closed-form great-circle distances near contact, and certified great-circle motions
// through a cap so small that any slack in the certificate shows.

#include "TestScale.h"

#include "ompl_ext/collision/CertifiedMotionValidator.h"
#include "ompl_ext/collision/SphereCapValidityChecker.h"
#include "ompl_ext/spaces/SphereStateSpace.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
    namespace ob = ompl::base;
    namespace oc = ompl_ext::collision;
    using Eigen::Vector3d;
    using SphereState = ompl_ext::spaces::SphereStateSpace::StateType;

    /** The point at angle \e angle from the unit vector \e c, in the direction \e phi around it. */
    Vector3d pointAt(const Vector3d &c, double angle, double phi)
    {
        const Vector3d u = c.unitOrthogonal(), v = c.cross(u);
        return std::cos(angle) * c + std::sin(angle) * (std::cos(phi) * u + std::sin(phi) * v);
    }

    Vector3d pointOf(const ob::State *s)
    {
        const auto *p = s->as<SphereState>();
        return {p->x(), p->y(), p->z()};
    }

    ob::SpaceInformationPtr sphereInformation()
    {
        return std::make_shared<ob::SpaceInformation>(std::make_shared<ompl_ext::spaces::SphereStateSpace>());
    }
}  // namespace

// 10⁵ states near the rims of three caps (some in contact), a body of radius 0.02 and a margin of 0.01: the contact
// distance is never above the exact great-circle gap (the arccosine of the dot product, less the radii; 0 in
// contact) and is within 1e-9 of it, and a state is valid exactly when that gap is at least the margin.
TEST(SphereCapValidityChecker, NeverAboveTheExactGreatCircleGapNearContact)
{
    const std::vector<oc::SphericalCap> caps{{Vector3d(0.0, 0.0, 1.0), 0.3},
                                             {Vector3d(1.0, 1.0, 0.0).normalized(), 0.15},
                                             {Vector3d(-0.2, 0.5, -1.0).normalized(), 0.5}};
    constexpr double kBody = 0.02, kMarginHere = 0.01;
    auto si = sphereInformation();
    oc::SphereCapValidityChecker::Options options;
    options.bodyRadius = kBody;
    options.margin = kMarginHere;
    const auto checker = std::make_shared<oc::SphereCapValidityChecker>(si, caps, options);
    si->setStateValidityChecker(checker);
    si->setup();
    ob::ScopedState<> s(si->getStateSpace());
    ompl::RNG rng(41);
    unsigned int overestimates = 0, inaccurate = 0, wrongValidity = 0, insideMargin = 0;
    const int states = ompl_ext::test::scaledForSanitizers(100000);
    for (int k = 0; k < states; ++k)
    {
        const oc::SphericalCap &cap = caps[static_cast<std::size_t>(rng.uniformInt(0, 2))];
        const Vector3d p =
            pointAt(cap.center, cap.angularRadius + kBody + rng.uniformReal(-0.01, 0.03), rng.uniformReal(-M_PI, M_PI));
        s->as<SphereState>()->setXYZ(p.x(), p.y(), p.z());
        const Vector3d q = pointOf(s.get());
        double exact = std::numeric_limits<double>::infinity();
        for (const oc::SphericalCap &c : caps)
            exact = std::min(exact, std::acos(std::clamp(q.dot(c.center), -1.0, 1.0)) - c.angularRadius - kBody);
        exact = std::max(0.0, exact);  // the contact distance is 0 in contact
        const double contact = checker->contactDistance(s.get());
        overestimates += contact > exact + 1e-12 ? 1 : 0;
        inaccurate += std::abs(contact - exact) > 1e-9 ? 1 : 0;
        insideMargin += exact > 0.0 && exact < kMarginHere ? 1 : 0;
        if (std::abs(exact - kMarginHere) > 1e-9)
            wrongValidity += si->isValid(s.get()) != (exact >= kMarginHere) ? 1 : 0;
    }
    EXPECT_EQ(overestimates, 0u);
    EXPECT_EQ(inaccurate, 0u);
    EXPECT_EQ(wrongValidity, 0u);
    EXPECT_GT(insideMargin, static_cast<unsigned int>(states / 10)) << "states between contact and the margin";
}

// Great-circle motions of a point through the centre of a cap 10⁻⁴ across, from 0.02–1 rad before it to as far
// past it: the sweep bound (the great-circle angle) is exact and the gap falls and rises at the rate the point
// moves, so a contact distance too high by more than 5·10⁻⁵ at the two ends would certify the crossing. 0 may be.
TEST(SphereCapValidityChecker, CertifiedMotionsNeverCrossATinyCap)
{
    constexpr double kCapRadius = 5e-5, kMarginHere = 0.02;
    const Vector3d center = Vector3d(0.3, -0.4, 0.8).normalized();
    auto si = sphereInformation();
    oc::SphereCapValidityChecker::Options options;
    options.margin = kMarginHere;
    si->setStateValidityChecker(std::make_shared<oc::SphereCapValidityChecker>(
        si, std::vector<oc::SphericalCap>{{center, kCapRadius}}, options));
    const auto validator =
        std::make_shared<oc::CertifiedMotionValidator>(si, oc::CertifiedMotionValidator::sphereSweepBound(si));
    si->setMotionValidator(validator);
    si->setup();
    ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
    ompl::RNG rng(43);
    unsigned int certified = 0;
    const int motions = ompl_ext::test::scaledForSanitizers(3000);
    for (int k = 0; k < motions; ++k)
    {
        const double phi = rng.uniformReal(-M_PI, M_PI);
        const Vector3d p = pointAt(center, kCapRadius + rng.uniformReal(1.0001 * kMarginHere, 1.0), phi);
        const Vector3d q = pointAt(center, kCapRadius + rng.uniformReal(1.0001 * kMarginHere, 1.0), phi + M_PI);
        a->as<SphereState>()->setXYZ(p.x(), p.y(), p.z());
        b->as<SphereState>()->setXYZ(q.x(), q.y(), q.z());
        ASSERT_TRUE(si->isValid(a.get()) && si->isValid(b.get()));
        certified += validator->certify(a.get(), b.get()).certified() ? 1 : 0;
        certified += validator->certify(b.get(), a.get(), true).certified() ? 1 : 0;
    }
    EXPECT_EQ(certified, 0u) << "of " << 2 * motions << " motions through the cap";
}
