#ifndef OMPL_EXT_REFERENCE_VISIBILITY_GRAPH_
#define OMPL_EXT_REFERENCE_VISIBILITY_GRAPH_

#include "ompl_ext/collision/Shapes.h"

#include <utility>
#include <vector>

namespace ompl_ext::reference
{
    /** \brief Shortest path of a point robot in a rectangle among box and polygon obstacles, by Dijkstra on the
        visibility graph of the obstacle corners. Each corner is pushed \e inflation outward along its bisector
        and an edge is kept only if it is strictly clear of every obstacle (the exact segment test), so the path
        is valid under ExactPlanarMotionValidator and its length exceeds the true optimum (which touches the
        corners) by O(inflation). The optimum is the limit as inflation → 0. */
    class VisibilityGraph
    {
    public:
        /** \brief Throws std::invalid_argument for circle or mesh obstacles, a non-positive inflation or a negative
            margin. With a clearance \e margin δ > 0 each obstacle is first replaced by inflatedOutline(outline, δ):
            the path then keeps δ from the obstacles, and its length is an upper bound on the shortest such path
            within δ·(1/cos(π/64) − 1) per corner passed. */
        VisibilityGraph(std::vector<collision::PlanarObstacle> obstacles, Eigen::Vector2d low, Eigen::Vector2d high,
                        double inflation = 1e-7, double margin = 0.0);

        /** \brief The shortest path's vertices from \e start to \e goal; empty if none exists. */
        std::vector<Eigen::Vector2d> shortestPath(const Eigen::Vector2d &start, const Eigen::Vector2d &goal) const;

        /** \brief Length of a polyline. */
        static double length(const std::vector<Eigen::Vector2d> &path);

    private:
        bool visible(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const;

        std::vector<collision::PlanarObstacle> obstacles_;
        std::vector<std::vector<Eigen::Vector2d>> outlines_;              ///< counter-clockwise, of each obstacle
        std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> boxes_;  ///< bounding box of each obstacle
        Eigen::Vector2d low_, high_;
        std::vector<Eigen::Vector2d> corners_;
    };
}  // namespace ompl_ext::reference

#endif
