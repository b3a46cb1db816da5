#ifndef OMPL_EXT_TESTS_REFERENCE_GEOMETRY_
#define OMPL_EXT_TESTS_REFERENCE_GEOMETRY_

// Independent closed-form geometry for checking the FCL-based checkers: written from first principles here,
// sharing no code with ompl_ext::collision.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace ompl_ext::test
{
    /** Signed distance from p to an axis-aligned box of half sizes h centred at the origin (< 0 inside). */
    inline double signedBoxDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &h)
    {
        const Eigen::Vector2d q = p.cwiseAbs() - h;
        return q.cwiseMax(0.0).norm() + std::min(std::max(q.x(), q.y()), 0.0);
    }

    /** Signed distance from p to a rotated box. */
    inline double signedBoxDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &center,
                                    const Eigen::Vector2d &size, double yaw)
    {
        return signedBoxDistance(Eigen::Rotation2Dd(-yaw) * (p - center), 0.5 * size);
    }

    /** Winding number of the closed polygon around p (non-zero inside). */
    inline int windingNumber(const Eigen::Vector2d &p, const std::vector<Eigen::Vector2d> &v)
    {
        int winding = 0;
        for (std::size_t i = 0; i < v.size(); ++i)
        {
            const Eigen::Vector2d &a = v[i], &b = v[(i + 1) % v.size()];
            const double side = (b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y());
            if (a.y() <= p.y() && b.y() > p.y() && side > 0)
                ++winding;
            else if (a.y() > p.y() && b.y() <= p.y() && side < 0)
                --winding;
        }
        return winding;
    }

    inline double segmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        return (a + t * (b - a) - p).norm();
    }

    /** Signed distance from p to a simple polygon (< 0 inside). */
    inline double signedPolygonDistance(const Eigen::Vector2d &p, const std::vector<Eigen::Vector2d> &v)
    {
        double d = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < v.size(); ++i)
            d = std::min(d, segmentDistance(p, v[i], v[(i + 1) % v.size()]));
        return windingNumber(p, v) != 0 ? -d : d;
    }

    /** Separating-axis gap between two convex polygons: > 0 separated (a lower bound on their distance), < 0
        overlapping (minus the smallest penetration along the tested axes). */
    inline double separatingAxisGap(const std::vector<Eigen::Vector2d> &a, const std::vector<Eigen::Vector2d> &b)
    {
        double gap = -std::numeric_limits<double>::infinity();
        for (const auto *poly : {&a, &b})
            for (std::size_t i = 0; i < poly->size(); ++i)
            {
                const Eigen::Vector2d e = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
                const Eigen::Vector2d n = Eigen::Vector2d(-e.y(), e.x()).normalized();
                double aMin = 1e300, aMax = -1e300, bMin = 1e300, bMax = -1e300;
                for (const auto &p : a)
                    aMin = std::min(aMin, n.dot(p)), aMax = std::max(aMax, n.dot(p));
                for (const auto &p : b)
                    bMin = std::min(bMin, n.dot(p)), bMax = std::max(bMax, n.dot(p));
                gap = std::max(gap, std::max(bMin - aMax, aMin - bMax));
            }
        return gap;
    }

    /** Exact distance between two convex polygons: 0 if the separating-axis test finds no separating edge
        normal (they overlap or touch), else the smallest vertex-to-edge distance, taken both ways. */
    inline double convexPolygonDistance(const std::vector<Eigen::Vector2d> &a, const std::vector<Eigen::Vector2d> &b)
    {
        if (separatingAxisGap(a, b) <= 0.0)
            return 0.0;
        double d = std::numeric_limits<double>::infinity();
        for (const auto &[from, to] : {std::pair{&a, &b}, std::pair{&b, &a}})
            for (const Eigen::Vector2d &p : *from)
                for (std::size_t i = 0; i < to->size(); ++i)
                    d = std::min(d, segmentDistance(p, (*to)[i], (*to)[(i + 1) % to->size()]));
        return d;
    }

    /** Corners of a rotated rectangle. */
    inline std::vector<Eigen::Vector2d> rectangle(const Eigen::Vector2d &center, const Eigen::Vector2d &size,
                                                  double yaw)
    {
        std::vector<Eigen::Vector2d> c;
        for (const auto &[sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
            c.push_back(center + Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(0.5 * sx * size.x(), 0.5 * sy * size.y()));
        return c;
    }
}  // namespace ompl_ext::test

#endif
