#ifndef OMPL_EXT_COLLISION_SPATIAL_WORLD_
#define OMPL_EXT_COLLISION_SPATIAL_WORLD_

#include "ompl_ext/collision/Shapes.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/collision_geometry.h>
#include <fcl/narrowphase/collision_object.h>
#include <ompl/util/ClassForward.h>

#include <limits>
#include <memory>
#include <vector>

namespace ompl_ext::collision
{
    OMPL_CLASS_FORWARD(SpatialWorld);

    /** \brief A robot prepared for SpatialWorld queries: its FCL geometry (a sphere for a point or sphere robot, the
        closed surface mesh of a box, the mesh itself) and the solid it encloses, for the containment test. */
    struct SpatialBody
    {
        std::shared_ptr<fcl::CollisionGeometryd> geometry;   ///< for FCL queries
        SpatialRobot::Type type{SpatialRobot::Type::POINT};  ///< the robot's shape
        double radius{0.0};                                  ///< SPHERE
        Eigen::Vector3d size{0.0, 0.0, 0.0};                 ///< BOX
    };

    /** \brief Obstacles in 3D for a rigid body on SE(3). Every surface is an FCL BVH of triangles (cuboids as their
        12 triangles) except spheres, so every distance FCL computes is a closed-form one (triangle–triangle,
        sphere–triangle, sphere–sphere), not an iterative GJK estimate: distance() is a lower bound on the true
        distance, less a rounding guard of kRoundingGuard.

        A state is in contact when the robot's surface touches an obstacle's surface, when the robot's origin is
        inside a cuboid or sphere, or when a cuboid's or sphere's centre is inside a box or sphere robot; mesh
        obstacles are tested by their surface only, as in OMPL.app. A motion along which the surfaces stay apart
        cannot change which solid contains which, so certifying the surface distance certifies the solids.
        Queries are const and use no shared mutable state, so one world can serve several threads. */
    class SpatialWorld
    {
    public:
        /** \brief Subtracted from every distance FCL reports, so rounding never makes it an overestimate. */
        static constexpr double kRoundingGuard = 1e-9;

        SpatialWorld();
        ~SpatialWorld();
        SpatialWorld(const SpatialWorld &) = delete;
        SpatialWorld &operator=(const SpatialWorld &) = delete;

        /** \brief Add an obstacle. Throws std::invalid_argument on a degenerate or non-finite shape. */
        void add(const SpatialObstacle &obstacle);

        /** \brief The obstacles, in the order added. */
        const std::vector<SpatialObstacle> &obstacles() const
        {
            return obstacles_;
        }

        /** \brief \e robot prepared for collides() and distance(). */
        static SpatialBody body(const SpatialRobot &robot);

        /** \brief True if \e body at \e pose is in contact with an obstacle. */
        bool collides(const SpatialBody &body, const Eigen::Isometry3d &pose) const;

        /** \brief Lower bound on the distance from \e body at \e pose to the nearest obstacle: 0 in contact,
            +infinity without obstacles. With \e cutoff 0 only contact is decided (+infinity when free). */
        double distance(const SpatialBody &body, const Eigen::Isometry3d &pose,
                        double cutoff = std::numeric_limits<double>::infinity()) const;

    private:
        /** True if a solid obstacle contains the robot's origin or the robot contains a solid obstacle's centre. */
        bool containmentContact(const SpatialBody &body, const Eigen::Isometry3d &pose) const;

        std::vector<SpatialObstacle> obstacles_;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
        std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager_;
    };
}  // namespace ompl_ext::collision

#endif
