// An independent collision check of a spherised arm among a MoveIt scene's primitives, for re-checking the arm
// experiments' outputs. It shares no code with ompl_ext::arm: the URDF is read by urdfdom, the SRDF by tinyxml2 and
// the scene by yaml-cpp here, forward kinematics is written here, and collisions are FCL's (spheres against boxes,
// cylinders and spheres in a broad-phase manager, and sphere pairs for self-collision).
#ifndef OMPL_EXT_REFERENCE_ARM_REFERENCE_
#define OMPL_EXT_REFERENCE_ARM_REFERENCE_

#include <memory>
#include <string>
#include <vector>

namespace ompl_ext::reference
{
    /** \brief The reference check of one arm in one scene. */
    class ArmReference
    {
    public:
        /** \brief Reads the arm (\e urdfFile, \e srdfFile) and the scene (a MoveIt scene YAML). The configuration is
            given as the angles of the revolute joints named \e jointNames, in that order. Throws
            std::runtime_error for a file it cannot use. */
        ArmReference(const std::string &urdfFile, const std::string &srdfFile, const std::string &sceneFile,
                     std::vector<std::string> jointNames);
        ~ArmReference();
        ArmReference(const ArmReference &) = delete;
        ArmReference &operator=(const ArmReference &) = delete;

        /** \brief True if at joint angles \e q a sphere overlaps a primitive or a sphere of a link it is checked
            against (FCL collide, contact counts as collision). */
        bool collides(const double *q) const;

        /** \brief How many of the samples of the piecewise-linear joint path \e waypoints collide, with samples at
            most 1 / \e samplesPerUnit apart in L2 joint distance along each segment (ends included). */
        unsigned int collidingSamples(const std::vector<std::vector<double>> &waypoints, double samplesPerUnit) const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_ext::reference

#endif
