// A private header of the collision component: an FCL collision object for one query over a shared robot geometry.
#ifndef OMPL_EXT_COLLISION_PLACED_GEOMETRY_
#define OMPL_EXT_COLLISION_PLACED_GEOMETRY_

#include <fcl/narrowphase/collision_object.h>

#include <memory>

namespace ompl_ext::collision::detail
{
    /** \brief \e geometry placed at \e pose for one query. FCL's own CollisionObject constructors recompute the
        geometry's local AABB, a write into the geometry that every thread placing the same robot shares (a data race,
        and O(vertices) per query for a mesh); this one only reads it, so the geometry's local AABB must have been
        computed when it was made (computeLocalAABB(), as the worlds' body() does). */
    class PlacedGeometry : public fcl::CollisionObjectd
    {
    public:
        PlacedGeometry(const std::shared_ptr<fcl::CollisionGeometryd> &geometry, const fcl::Transform3d &pose)
          : fcl::CollisionObjectd(std::shared_ptr<fcl::CollisionGeometryd>())  // null: nothing recomputed
        {
            cgeom = geometry;
            cgeom_const = geometry;
            setTransform(pose);
            computeAABB();
        }
    };
}  // namespace ompl_ext::collision::detail

#endif
