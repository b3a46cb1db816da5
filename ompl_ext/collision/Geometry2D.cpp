#include "ompl_ext/collision/Geometry2D.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_ext::collision
{
    namespace
    {
        double cross(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return a.x() * b.y() - a.y() * b.x();
        }

        bool onSegment(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
                   std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
        }

        int orientation(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c)
        {
            const double v = cross(b - a, c - a);
            return (v > 0.0) - (v < 0.0);
        }

        bool segmentsIntersect(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c,
                               const Eigen::Vector2d &d)
        {
            const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a),
                      o4 = orientation(c, d, b);
            if (o1 != o2 && o3 != o4)
                return true;
            return (o1 == 0 && onSegment(c, a, b)) || (o2 == 0 && onSegment(d, a, b)) ||
                   (o3 == 0 && onSegment(a, c, d)) || (o4 == 0 && onSegment(b, c, d));
        }

        double segmentPolygonDistance(const std::vector<Eigen::Vector2d> &ccw, const Eigen::Vector2d &a,
                                      const Eigen::Vector2d &b)
        {
            if (insidePolygon(a, ccw) || insidePolygon(b, ccw))
                return 0.0;
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < ccw.size(); ++i)
                best = std::min(best, segmentSegmentDistance(a, b, ccw[i], ccw[(i + 1) % ccw.size()]));
            return best;
        }
    }  // namespace

    double pointSegmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        const Eigen::Vector2d ab = b - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        return (a + t * ab - p).norm();
    }

    double segmentSegmentDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c,
                                  const Eigen::Vector2d &d)
    {
        if (segmentsIntersect(a, b, c, d))
            return 0.0;
        return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d), pointSegmentDistance(c, a, b),
                         pointSegmentDistance(d, a, b)});
    }

    bool insidePolygon(const Eigen::Vector2d &p, const std::vector<Eigen::Vector2d> &ccw)
    {
        bool inside = false;
        for (std::size_t i = 0, j = ccw.size() - 1; i < ccw.size(); j = i++)
        {
            const Eigen::Vector2d &u = ccw[i], &v = ccw[j];
            if (orientation(u, v, p) == 0 && onSegment(p, u, v))
                return true;
            if ((u.y() > p.y()) != (v.y() > p.y()) &&
                p.x() < (v.x() - u.x()) * (p.y() - u.y()) / (v.y() - u.y()) + u.x())
                inside = !inside;
        }
        return inside;
    }

    bool segmentTouchesPolygon(const std::vector<Eigen::Vector2d> &ccw, const Eigen::Vector2d &a,
                               const Eigen::Vector2d &b)
    {
        if (insidePolygon(a, ccw))
            return true;
        for (std::size_t i = 0; i < ccw.size(); ++i)
            if (segmentsIntersect(a, b, ccw[i], ccw[(i + 1) % ccw.size()]))
                return true;
        return false;  // a is outside and no edge is crossed or touched: b is outside too
    }

    ConvexPiece ConvexPiece::transformed(double x, double y, double yaw) const
    {
        const double c = std::cos(yaw), s = std::sin(yaw);
        ConvexPiece moved{vertices, radius};
        for (Eigen::Vector2d &v : moved.vertices)
            v = Eigen::Vector2d(c * v.x() - s * v.y() + x, s * v.x() + c * v.y() + y);
        return moved;
    }

    std::pair<Eigen::Vector2d, Eigen::Vector2d> ConvexPiece::bounds() const
    {
        Eigen::Vector2d low = vertices.front(), high = vertices.front();
        for (const Eigen::Vector2d &v : vertices)
            low = low.cwiseMin(v), high = high.cwiseMax(v);
        return {low.array() - radius, high.array() + radius};
    }

    double convexPieceDistance(const ConvexPiece &a, const ConvexPiece &b)
    {
        const std::vector<Eigen::Vector2d> &u = a.vertices, &v = b.vertices;
        // Overlapping hulls (one holds a vertex of the other) are at distance 0; otherwise the distance between
        // two disjoint convex sets is attained between their boundaries, i.e. between two edges.
        if ((v.size() >= 3 && insidePolygon(u.front(), v)) || (u.size() >= 3 && insidePolygon(v.front(), u)))
            return 0.0;
        double hullDistance = std::numeric_limits<double>::infinity();
        const std::size_t edgesU = u.size() < 3 ? 1 : u.size(), edgesV = v.size() < 3 ? 1 : v.size();
        for (std::size_t i = 0; i < edgesU; ++i)
        {
            const Eigen::Vector2d &a0 = u[i], &a1 = u[(i + 1) % u.size()];
            for (std::size_t j = 0; j < edgesV; ++j)
                hullDistance = std::min(hullDistance, segmentSegmentDistance(a0, a1, v[j], v[(j + 1) % v.size()]));
        }
        return std::max(0.0, hullDistance - a.radius - b.radius);
    }

    std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points)
    {
        std::sort(points.begin(), points.end(), [](const Eigen::Vector2d &p, const Eigen::Vector2d &q) {
            return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
        });
        points.erase(std::unique(points.begin(), points.end()), points.end());
        if (points.size() < 3)
            return points;
        std::vector<Eigen::Vector2d> hull(2 * points.size());
        std::size_t k = 0;
        const auto keepTurningLeft = [&](const Eigen::Vector2d &p, std::size_t floor) {
            while (k >= floor && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0)
                --k;
            hull[k++] = p;
        };
        for (const Eigen::Vector2d &p : points)  // lower chain
            keepTurningLeft(p, 2);
        const std::size_t lowerSize = k + 1;
        for (std::size_t i = points.size() - 1; i-- > 0;)  // upper chain
            keepTurningLeft(points[i], lowerSize);
        --k;  // the first point closes the upper chain
        hull.resize(k);
        return hull;
    }

    double segmentObstacleDistance(const PlanarObstacle &obstacle, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        if (const auto *circle = std::get_if<Circle>(&obstacle))
            return std::max(0.0, pointSegmentDistance(circle->center, a, b) - circle->radius);
        if (std::holds_alternative<TriangleMesh>(obstacle))
            throw std::invalid_argument("segmentObstacleDistance: meshes have no exact segment test");
        return segmentPolygonDistance(outline(obstacle), a, b);
    }
}  // namespace ompl_ext::collision
