#ifndef OMPL_EXT_COLLISION_PLANAR_WORLD_
#define OMPL_EXT_COLLISION_PLANAR_WORLD_

#include "ompl_ext/collision/Shapes.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/collision_geometry.h>
#include <fcl/narrowphase/collision_object.h>
#include <ompl/util/ClassForward.h>

#include <memory>
#include <vector>

namespace ompl_ext::collision
{
    OMPL_CLASS_FORWARD(PlanarWorld);

    /** \brief Obstacles in the plane, checked with FCL in 3D: boxes and circles become FCL boxes and cylinders,
        polygons are triangulated into convex prisms, meshes become `fcl::BVHModel<fcl::OBBRSSd>`. All live in a
        `fcl::DynamicAABBTreeCollisionManagerd`. The robot is placed at (x, y, 0) rotated by yaw about z.
        Queries are const and use no shared mutable state, so one world can serve several threads. */
    class PlanarWorld
    {
    public:
        PlanarWorld();
        ~PlanarWorld();
        PlanarWorld(const PlanarWorld &) = delete;
        PlanarWorld &operator=(const PlanarWorld &) = delete;

        /** \brief Add an obstacle. Throws std::invalid_argument on a degenerate shape. */
        void add(const PlanarObstacle &obstacle);

        /** \brief The obstacles, in the order added. */
        const std::vector<PlanarObstacle> &obstacles() const
        {
            return obstacles_;
        }

        /** \brief True if every obstacle is a box, circle or polygon (the exact motion tests need that). */
        bool hasOnlyPrimitiveObstacles() const;

        /** \brief The FCL geometry of \e robot (a radius-0 sphere for a point). */
        static std::shared_ptr<fcl::CollisionGeometryd> robotGeometry(const PlanarRobot &robot);

        /** \brief True if \e robot (its geometry from robotGeometry()) at pose (x, y, yaw) touches an obstacle. */
        bool collides(const std::shared_ptr<fcl::CollisionGeometryd> &robot, double x, double y, double yaw) const;

        /** \brief Distance from the robot at (x, y, yaw) to the nearest obstacle (FCL, within its distance
            tolerance); 0 or less in contact; +infinity without obstacles. */
        double clearance(const std::shared_ptr<fcl::CollisionGeometryd> &robot, double x, double y,
                         double yaw) const;

    private:
        std::vector<PlanarObstacle> obstacles_;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
        std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager_;
    };
}  // namespace ompl_ext::collision

#endif
