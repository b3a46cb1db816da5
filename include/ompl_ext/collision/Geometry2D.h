#ifndef OMPL_EXT_COLLISION_GEOMETRY_2D_
#define OMPL_EXT_COLLISION_GEOMETRY_2D_

#include "ompl_ext/collision/Shapes.h"

#include <utility>
#include <vector>

namespace ompl_ext::collision
{
    /** \brief Distance from point \e p to segment [a, b]. */
    double pointSegmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b);

    /** \brief Distance between segments [a, b] and [c, d]; 0 if they touch or cross. */
    double segmentSegmentDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c,
                                  const Eigen::Vector2d &d);

    /** \brief True if \e p is inside or on the boundary of the polygon \e ccw (counter-clockwise vertices). */
    bool insidePolygon(const Eigen::Vector2d &p, const std::vector<Eigen::Vector2d> &ccw);

    /** \brief A convex polygon dilated by a disc: the points within \e radius of the convex hull of \e vertices
        (one vertex: a disc or a point; two: a capsule). Vertices counter-clockwise when there are three or more. */
    struct ConvexPiece
    {
        std::vector<Eigen::Vector2d> vertices;  ///< of the convex polygon
        double radius{0.0};                     ///< of the dilating disc

        /** \brief The piece moved by the planar pose (x, y, yaw): rotated by yaw about the origin, then shifted. */
        ConvexPiece transformed(double x, double y, double yaw) const;

        /** \brief Axis-aligned bounding box (radius included) as (low, high). */
        std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const;
    };

    /** \brief Exact Euclidean distance between two convex pieces: 0 if they touch or overlap, else the distance
        between their nearest points (attained at a vertex of one and an edge of the other, less both radii). */
    double convexPieceDistance(const ConvexPiece &a, const ConvexPiece &b);

    /** \brief Convex hull (counter-clockwise, no collinear vertices) of \e points by Andrew's monotone chain. */
    std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

    /** \brief True if segment [a, b] touches or enters the polygon \e ccw (counter-clockwise vertices). */
    bool segmentTouchesPolygon(const std::vector<Eigen::Vector2d> &ccw, const Eigen::Vector2d &a,
                               const Eigen::Vector2d &b);

    /** \brief Distance from segment [a, b] to a box, circle or polygon obstacle (0 if the segment touches or
        enters it). Throws std::invalid_argument for a mesh. Exact up to rounding. */
    double segmentObstacleDistance(const PlanarObstacle &obstacle, const Eigen::Vector2d &a, const Eigen::Vector2d &b);
}  // namespace ompl_ext::collision

#endif
