#ifndef OMPL_EXT_ARM_ARM_SCENE_
#define OMPL_EXT_ARM_ARM_SCENE_

#include "ompl_ext/arm/SphereArm.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ompl_ext::arm
{
    /** \brief One solid primitive of a planning scene, as MoveIt's shape_msgs/SolidPrimitive: a box, a cylinder
        along its local z axis, or a sphere, at a pose in the world. */
    struct ScenePrimitive
    {
        /** \brief shape_msgs/SolidPrimitive's type. */
        enum class Shape
        {
            BOX,       ///< dimensions: x, y, z side lengths
            CYLINDER,  ///< dimensions: height, radius
            SPHERE     ///< dimensions: radius
        };
        std::string id;                                         ///< the collision object's id
        Shape shape{Shape::BOX};                                ///< which of the fields below size it
        Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  ///< in the world (object pose ∘ primitive pose)
        Eigen::Vector3d halfExtents{Eigen::Vector3d::Zero()};   ///< box: half the sides
        double radius{0.0};                                     ///< cylinder and sphere
        double halfHeight{0.0};                                 ///< cylinder: half its height

        /** \brief The exact signed distance from \e point to the primitive: positive outside, negative inside. */
        double signedDistance(const Eigen::Vector3d &point) const;
    };

    /** \brief The obstacles of an arm's world, with the exact clearance of a set of spheres among them. */
    class ArmScene
    {
    public:
        /** \brief Reads the `world.collision_objects` of a MoveIt planning scene YAML (MotionBenchMaker's
            sceneNNNN.yaml): each object's optional `pose` composed with each of its `primitives` at its
            `primitive_poses`. Throws environment::EnvironmentError naming the file, the line and the key for a file
            that cannot be read or parsed, a missing key, an unknown primitive type, wrong dimensions or a
            non-unit quaternion. */
        static std::shared_ptr<ArmScene> fromMoveItScene(const std::string &file);

        /** \brief A scene of \e primitives. */
        explicit ArmScene(std::vector<ScenePrimitive> primitives);

        /** \brief Its primitives. */
        const std::vector<ScenePrimitive> &primitives() const
        {
            return primitives_;
        }

        /** \brief For each sphere, the smallest signed distance from its centre to a primitive minus its radius: its
            exact clearance, negative where it penetrates (+infinity in an empty scene). */
        void sphereClearances(const SphereCenters &centers, const Eigen::ArrayXd &radii, Eigen::ArrayXd &out) const;

        /** \brief The exact signed distance from (x, y, z) to primitive \e index (inline, for inner loops). */
        double signedDistance(std::size_t index, double x, double y, double z) const
        {
            const Frame &f = frames_[index];
            const double lx = f.m[0] * x + f.m[1] * y + f.m[2] * z + f.m[3];
            const double ly = f.m[4] * x + f.m[5] * y + f.m[6] * z + f.m[7];
            const double lz = f.m[8] * x + f.m[9] * y + f.m[10] * z + f.m[11];
            switch (f.shape)
            {
                case ScenePrimitive::Shape::BOX:
                    return outsideInside(std::abs(lx) - f.a, std::abs(ly) - f.b, std::abs(lz) - f.c);
                case ScenePrimitive::Shape::CYLINDER:
                    return outsideInside(std::sqrt(lx * lx + ly * ly) - f.a, std::abs(lz) - f.c,
                                         -std::numeric_limits<double>::infinity());
                case ScenePrimitive::Shape::SPHERE:
                    break;
            }
            return std::sqrt(lx * lx + ly * ly + lz * lz) - f.a;
        }

        /** \brief The centre of a sphere that encloses primitive \e index. */
        Eigen::Vector3d boundCenter(std::size_t index) const
        {
            return primitives_[index].pose.translation();
        }
        /** \brief The radius of that sphere. */
        double boundRadius(std::size_t index) const
        {
            return frames_[index].bound;
        }

    private:
        /** A primitive laid out for signedDistance(): its world-to-local transform row by row, and its sizes
            (box: half extents a, b, c; cylinder: radius a, half height c; sphere: radius a). */
        struct Frame
        {
            ScenePrimitive::Shape shape;
            double m[12];
            double a, b, c;
            double bound;
        };

        /** The signed distance from a box's (or cylinder's) per-axis excesses: the norm of the positive ones
            outside, the largest (negative) one inside. */
        static double outsideInside(double dx, double dy, double dz)
        {
            const double ox = std::max(dx, 0.0), oy = std::max(dy, 0.0), oz = std::max(dz, 0.0);
            return std::sqrt(ox * ox + oy * oy + oz * oz) + std::min(std::max(dx, std::max(dy, dz)), 0.0);
        }

        std::vector<ScenePrimitive> primitives_;
        std::vector<Frame> frames_;
    };
}  // namespace ompl_ext::arm

#endif
