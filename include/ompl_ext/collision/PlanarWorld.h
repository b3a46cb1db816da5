#ifndef OMPL_EXT_COLLISION_PLANAR_WORLD_
#define OMPL_EXT_COLLISION_PLANAR_WORLD_

#include "ompl_ext/collision/Geometry2D.h"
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
    OMPL_CLASS_FORWARD(PlanarWorld);

    /** \brief A robot prepared for queries: its footprint in its own frame (point, disc, box, or the convex hull
        of a mesh's outline) and, for mesh obstacles, its FCL geometry (a radius-0 sphere for a point, a prism for
        a box or a circumscribed 32-gon prism for a disc, the mesh itself for a mesh robot). */
    struct PlanarBody
    {
        ConvexPiece footprint;                              ///< in the robot's frame
        std::shared_ptr<fcl::CollisionGeometryd> geometry;  ///< for FCL queries against mesh obstacles
    };

    /** \brief Obstacles in the plane. Boxes, circles and polygons (cut into convex pieces) are checked with exact
        2D geometry; meshes with FCL in 3D (`fcl::BVHModel<fcl::OBBRSSd>` in a
        `fcl::DynamicAABBTreeCollisionManagerd`, where mesh–mesh distances are exact triangle–triangle ones). The
        robot is placed at (x, y, 0) rotated by yaw about z. distance() is a lower bound on the true distance
        (exact for primitives up to a rounding guard of kRoundingGuard), which is what certification needs.
        Queries are const and use no shared mutable state, so one world can serve several threads. */
    class PlanarWorld
    {
    public:
        /** \brief Subtracted from every exact 2D distance, so rounding never makes it an overestimate. */
        static constexpr double kRoundingGuard = 1e-10;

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

        /** \brief \e robot prepared for collides() and distance(). */
        static PlanarBody body(const PlanarRobot &robot);

        /** \brief True if \e body at pose (x, y, yaw) touches or overlaps an obstacle. */
        bool collides(const PlanarBody &body, double x, double y, double yaw) const;

        /** \brief Lower bound on the distance from \e body at (x, y, yaw) to the nearest obstacle: 0 in contact,
            +infinity without obstacles. Obstacles whose bounding boxes are at least \e cutoff away are skipped, so
            a result of \e cutoff or more only says "at least cutoff". */
        double distance(const PlanarBody &body, double x, double y, double yaw,
                        double cutoff = std::numeric_limits<double>::infinity()) const;

    private:
        struct Piece
        {
            ConvexPiece shape;
            Eigen::Vector2d low, high;
        };

        void addPiece(ConvexPiece shape);

        double meshDistance(const PlanarBody &body, double x, double y, double yaw, double cutoff) const;

        std::vector<PlanarObstacle> obstacles_;
        std::vector<Piece> pieces_;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> meshes_;
        std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager_;
    };
}  // namespace ompl_ext::collision

#endif
