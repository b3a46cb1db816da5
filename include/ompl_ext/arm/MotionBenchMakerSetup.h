#ifndef OMPL_EXT_ARM_MOTION_BENCH_MAKER_SETUP_
#define OMPL_EXT_ARM_MOTION_BENCH_MAKER_SETUP_

#include "ompl_ext/arm/ArmSetup.h"
#include "ompl_ext/arm/MotionBenchMakerProblem.h"

#include <ompl/geometric/SimpleSetup.h>

#include <optional>
#include <string>
#include <vector>

namespace ompl_ext::arm
{
    /** \brief How makeMotionBenchMakerSetup() sets a request up. */
    struct MotionBenchMakerSetupOptions
    {
        std::string urdf;  ///< the spherised arm; empty: panda_spherized.urdf in the folder above the request's
        std::string srdf;  ///< its SRDF; empty: panda.srdf there
        ArmMotionCheck motionCheck{ArmMotionCheck::CERTIFIED};  ///< certified (sound) or discrete
        std::optional<double> margin;                           ///< δ [m]; unset: armProblemMargin() of the request
    };

    /** \brief A MotionBenchMaker request read and checked, ready to be set up for planning. */
    struct MotionBenchMakerSetup
    {
        std::shared_ptr<const SphereArm> arm;                   ///< the spherised arm
        MotionBenchMakerProblem problem;                        ///< the request and its scene
        std::string name;                                       ///< scene folder and number, e.g. "box_0003"
        double margin{0.0};                                     ///< δ [m]
        ArmMotionCheck motionCheck{ArmMotionCheck::CERTIFIED};  ///< certified (sound) or discrete

        /** \brief A SimpleSetup with makeArmSpaceInformation() at the margin and check, and the start and goal.
            Nothing before it draws OMPL's random seeds (setting up a SpaceInformation does), so that a process can
            read problems, then fork children that seed OMPL's random numbers and set them up. */
        ompl::geometric::SimpleSetupPtr makeSimpleSetup() const;
    };

    /** \brief True if \e file is named like a MotionBenchMaker request (requestNNNN.yaml). */
    bool isMotionBenchMakerRequest(const std::string &file);

    /** \brief The motion check named \e name: "certified" (or "strict", "file": the strictest, the default) or
        "discrete". Throws std::invalid_argument for another name. */
    ArmMotionCheck armMotionCheckNamed(const std::string &name);

    /** \brief "certified" or "discrete". */
    const char *toString(ArmMotionCheck check);

    /** \brief One line saying that \e check is not sound (the discrete check), or empty. */
    std::string unsoundCheckWarning(ArmMotionCheck check);

    /** \brief The request's problem for the sphere-model arm, with its margin (options.margin, else
        armProblemMargin()). Throws environment::EnvironmentError for a file that cannot be used, or a
       start or goal the spheres put in collision (as VAMP leaves such problems out). */
    MotionBenchMakerSetup makeMotionBenchMakerSetup(const std::string &request,
                                                    const MotionBenchMakerSetupOptions &options = {});
}  // namespace ompl_ext::arm

#endif
