#include "ompl_ext/arm/ArmSetup.h"

#include "ompl_ext/arm/ArmValidityChecker.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_ext::arm
{
    namespace ob = ompl::base;

    collision::CertifiedMotionValidator::SweepBound armSweepBound(std::shared_ptr<const SphereArm> arm)
    {
        if (!arm)
            throw std::invalid_argument("armSweepBound: the arm must not be null");
        return [arm](const ob::State *a, const ob::State *b) {
            return collision::SweepProfile::uniform(arm->sweep(a->as<ob::RealVectorStateSpace::StateType>()->values,
                                                               b->as<ob::RealVectorStateSpace::StateType>()->values));
        };
    }

    namespace
    {
        std::shared_ptr<ob::RealVectorStateSpace> jointSpace(const SphereArm &arm)
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(arm.dimension());
            ob::RealVectorBounds bounds(arm.dimension());
            for (unsigned int j = 0; j < arm.dimension(); ++j)
            {
                bounds.setLow(j, arm.joints()[j].lower);
                bounds.setHigh(j, arm.joints()[j].upper);
                space->setDimensionName(j, arm.joints()[j].name);
            }
            space->setBounds(bounds);
            return space;
        }
    }  // namespace

    double armEndpointClearance(std::shared_ptr<const SphereArm> arm, std::shared_ptr<const ArmScene> scene,
                                const std::vector<double> &start, const std::vector<double> &goal)
    {
        if (!arm)
            throw std::invalid_argument("armEndpointClearance: the arm must not be null");
        if (start.size() != arm->dimension() || goal.size() != arm->dimension())
            throw std::invalid_argument("armEndpointClearance: the start and the goal need " +
                                        std::to_string(arm->dimension()) + " joint angles");
        const auto si = std::make_shared<ob::SpaceInformation>(jointSpace(*arm));
        const ArmValidityChecker checker(si, arm, std::move(scene), 0.0);
        return std::min(checker.sphereClearance(start.data()), checker.sphereClearance(goal.data()));
    }

    std::optional<double> armProblemMargin(std::shared_ptr<const SphereArm> arm, std::shared_ptr<const ArmScene> scene,
                                           const std::vector<double> &start, const std::vector<double> &goal,
                                           double margin)
    {
        const double closest = armEndpointClearance(std::move(arm), std::move(scene), start, goal);
        if (!(closest > 0.0))
            return std::nullopt;
        return std::min(margin, 0.5 * closest);
    }

    ob::SpaceInformationPtr makeArmSpaceInformation(std::shared_ptr<const SphereArm> arm,
                                                    std::shared_ptr<const ArmScene> scene,
                                                    const ArmSetupOptions &options)
    {
        if (!arm)
            throw std::invalid_argument("makeArmSpaceInformation: the arm must not be null");
        if (!(options.samplesPerUnit > 0.0) || !std::isfinite(options.samplesPerUnit))
            throw std::invalid_argument("makeArmSpaceInformation: samplesPerUnit must be finite and positive");
        const auto space = jointSpace(*arm);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(std::make_shared<ArmValidityChecker>(si, arm, std::move(scene), options.margin));
        if (options.motionCheck == ArmMotionCheck::CERTIFIED)
            si->setMotionValidator(std::make_shared<collision::CertifiedMotionValidator>(si, armSweepBound(arm)));
        else
        {
            si->setStateValidityCheckingResolution(1.0 / (options.samplesPerUnit * space->getMaximumExtent()));
            si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
        }
        si->setup();
        return si;
    }
}  // namespace ompl_ext::arm
