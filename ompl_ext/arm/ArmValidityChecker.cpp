#include "ompl_ext/arm/ArmValidityChecker.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <limits>
#include <stdexcept>

namespace ompl_ext::arm
{
    namespace ob = ompl::base;

    ArmValidityChecker::ArmValidityChecker(const ob::SpaceInformationPtr &si, std::shared_ptr<const SphereArm> arm,
                                           std::shared_ptr<const ArmScene> scene, double margin)
      : MarginValidityChecker(si, margin), arm_(std::move(arm)), scene_(std::move(scene))
    {
        if (!arm_ || !scene_)
            throw std::invalid_argument("ArmValidityChecker: the arm and the scene must not be null");
        if (dynamic_cast<const ob::RealVectorStateSpace *>(si->getStateSpace().get()) == nullptr ||
            si->getStateDimension() != arm_->dimension())
            throw std::invalid_argument("ArmValidityChecker: the state space must be a RealVectorStateSpace of " +
                                        std::to_string(arm_->dimension()) + " joint angles");
        specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
    }

    double ArmValidityChecker::clearance(const double *q, double stop) const
    {
        struct Scratch
        {
            std::vector<Eigen::Isometry3d> poses;
            SphereCenters spheres, links;
        };
        thread_local Scratch scratch;
        const SphereCenters &c = scratch.spheres;
        const SphereCenters &l = scratch.links;
        arm_->linkPoses(q, scratch.poses);
        arm_->sphereCenters(scratch.poses, scratch.spheres, scratch.links);
        const std::vector<SphereArm::LinkSpheres> &groups = arm_->linkSpheres();
        const Eigen::ArrayXd &radii = arm_->radii();

        // A link whose enclosing sphere is no nearer than the best clearance found so far (or than \e stop, when
        // only that is asked) cannot lower it: only the others' spheres are computed exactly.
        const bool exact = !(stop > 0.0) || !std::isfinite(stop);
        double best = std::numeric_limits<double>::infinity();
        const auto needed = [&](double lower) { return lower < best && (exact || lower < stop); };
        const auto done = [&] { return best <= 0.0 || (!exact && best < stop); };

        for (std::size_t i = 0; i < scene_->primitives().size() && !done(); ++i)
        {
            const Eigen::Vector3d center = scene_->boundCenter(i);
            const double bound = scene_->boundRadius(i);
            for (std::size_t g = 0; g < groups.size(); ++g)
            {
                const SphereArm::LinkSpheres &group = groups[g];
                const auto k = static_cast<Eigen::Index>(g);
                const double dx = l.x(k) - center.x(), dy = l.y(k) - center.y(), dz = l.z(k) - center.z();
                if (!needed(std::sqrt(dx * dx + dy * dy + dz * dz) - bound - group.radius) ||
                    !needed(scene_->signedDistance(i, l.x(k), l.y(k), l.z(k)) - group.radius))
                    continue;
                for (int s = group.first; s < group.first + group.count; ++s)
                    best = std::min(best, scene_->signedDistance(i, c.x(s), c.y(s), c.z(s)) - radii(s));
                if (done())
                    return best;
            }
        }

        // Self-collision, halved (two spheres approach each other by at most the sum of their sweeps).
        for (const auto &[a, b] : arm_->selfCollisionLinkPairs())
        {
            if (done())
                break;
            const SphereArm::LinkSpheres &ga = groups[static_cast<std::size_t>(a)];
            const SphereArm::LinkSpheres &gb = groups[static_cast<std::size_t>(b)];
            const double dx = l.x(a) - l.x(b), dy = l.y(a) - l.y(b), dz = l.z(a) - l.z(b);
            if (!needed(0.5 * (std::sqrt(dx * dx + dy * dy + dz * dz) - ga.radius - gb.radius)))
                continue;
            for (int s = ga.first; s < ga.first + ga.count; ++s)
                for (int t = gb.first; t < gb.first + gb.count; ++t)
                {
                    const double ex = c.x(s) - c.x(t), ey = c.y(s) - c.y(t), ez = c.z(s) - c.z(t);
                    best = std::min(best, 0.5 * (std::sqrt(ex * ex + ey * ey + ez * ez) - radii(s) - radii(t)));
                }
        }
        return best;
    }

    double ArmValidityChecker::sphereClearance(const double *q) const
    {
        return clearance(q, -std::numeric_limits<double>::infinity());
    }

    double ArmValidityChecker::contactDistance(const ob::State *state) const
    {
        if (!si_->satisfiesBounds(state))
            return 0.0;
        return std::max(0.0, clearance(state->as<ob::RealVectorStateSpace::StateType>()->values, 0.0));
    }

    bool ArmValidityChecker::isValid(const ob::State *state) const
    {
        if (!si_->satisfiesBounds(state))
            return false;
        const double contact = clearance(state->as<ob::RealVectorStateSpace::StateType>()->values,
                                         std::max(margin(), std::numeric_limits<double>::min()));
        return contact > 0.0 && contact >= margin();
    }
}  // namespace ompl_ext::arm
