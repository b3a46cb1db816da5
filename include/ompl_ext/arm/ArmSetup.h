#ifndef OMPL_EXT_ARM_ARM_SETUP_
#define OMPL_EXT_ARM_ARM_SETUP_

#include "ompl_ext/arm/ArmScene.h"
#include "ompl_ext/arm/SphereArm.h"
#include "ompl_ext/collision/CertifiedMotionValidator.h"

#include <ompl/base/SpaceInformation.h>

#include <memory>
#include <optional>
#include <vector>

namespace ompl_ext::arm
{
    /** \brief How an arm's motions are checked. */
    enum class ArmMotionCheck
    {
        CERTIFIED,  ///< collision::CertifiedMotionValidator with armSweepBound(): sound
        DISCRETE    ///< OMPL's DiscreteMotionValidator at ArmSetupOptions::samplesPerUnit: not sound
    };

    /** \brief Options of makeArmSpaceInformation(). */
    struct ArmSetupOptions
    {
        double margin{0.0};                                     ///< clearance margin δ [m]
        ArmMotionCheck motionCheck{ArmMotionCheck::CERTIFIED};  ///< certified (sound) or discrete
        double samplesPerUnit{32.0};  ///< discrete check: samples per unit of joint-space (L2) distance, VAMP's 32
    };

    /** \brief The default clearance margin δ of an arm problem [m], before armProblemMargin() lowers it. */
    constexpr double kDefaultArmMargin = 0.002;

    /** \brief The smaller sphere clearance (ArmValidityChecker::sphereClearance) of \e start and \e goal in \e scene,
        negative if either collides. Sets nothing up (OMPL's setup draws random seeds). Throws std::invalid_argument
        if \e start or \e goal does not have arm->dimension() angles. */
    double armEndpointClearance(std::shared_ptr<const SphereArm> arm, std::shared_ptr<const ArmScene> scene,
                                const std::vector<double> &start, const std::vector<double> &goal);

    /** \brief \e margin, lowered to half the smaller sphere clearance of \e start and \e goal (joint angles) in
        \e scene where that is smaller, so that both stay valid; nothing if either is in collision
        (armEndpointClearance()). */
    std::optional<double> armProblemMargin(std::shared_ptr<const SphereArm> arm, std::shared_ptr<const ArmScene> scene,
                                           const std::vector<double> &start, const std::vector<double> &goal,
                                           double margin = kDefaultArmMargin);

    /** \brief The sweep bound of SphereArm::sweep() for collision::CertifiedMotionValidator, uniform along the
        linear joint motion of a RealVectorStateSpace. */
    collision::CertifiedMotionValidator::SweepBound armSweepBound(std::shared_ptr<const SphereArm> arm);

    /** \brief A SpaceInformation for \e arm in \e scene: a RealVectorStateSpace with the arm's joint limits, an
        ArmValidityChecker at options.margin and the motion check options.motionCheck names, set up. */
    ompl::base::SpaceInformationPtr makeArmSpaceInformation(std::shared_ptr<const SphereArm> arm,
                                                            std::shared_ptr<const ArmScene> scene,
                                                            const ArmSetupOptions &options = {});
}  // namespace ompl_ext::arm

#endif
