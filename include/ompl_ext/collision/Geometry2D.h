#ifndef OMPL_EXT_COLLISION_GEOMETRY_2D_
#define OMPL_EXT_COLLISION_GEOMETRY_2D_

#include "ompl_ext/collision/Shapes.h"

namespace ompl_ext::collision
{
    /** \brief Distance from point \e p to segment [a, b]. */
    double pointSegmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b);

    /** \brief Distance between segments [a, b] and [c, d]; 0 if they touch or cross. */
    double segmentSegmentDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c,
                                  const Eigen::Vector2d &d);

    /** \brief True if \e p is inside or on the boundary of the polygon \e ccw (counter-clockwise vertices). */
    bool insidePolygon(const Eigen::Vector2d &p, const std::vector<Eigen::Vector2d> &ccw);

    /** \brief Distance from segment [a, b] to a box, circle or polygon obstacle (0 if the segment touches or
        enters it). Throws std::invalid_argument for a mesh. Exact up to rounding. */
    double segmentObstacleDistance(const PlanarObstacle &obstacle, const Eigen::Vector2d &a,
                                   const Eigen::Vector2d &b);
}  // namespace ompl_ext::collision

#endif
