#ifndef OMPL_EXT_COLLISION_BVH_MODEL_
#define OMPL_EXT_COLLISION_BVH_MODEL_

#include "ompl_ext/collision/Shapes.h"

#include <fcl/geometry/bvh/BVH_model.h>

#include <memory>

namespace ompl_ext::collision
{
    /** \brief \e mesh as an FCL bounding-volume hierarchy, whose distances to other BVHs are exact triangle–triangle
        ones. Throws std::invalid_argument if the mesh has no triangles. */
    std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvhModel(const TriangleMesh &mesh);
}  // namespace ompl_ext::collision

#endif
