// Closed-form 3D geometry for checking SpatialWorld and the SE(3) certified check, written independently of FCL.
#ifndef OMPL_EXT_TESTS_REFERENCE_GEOMETRY_3D_
#define OMPL_EXT_TESTS_REFERENCE_GEOMETRY_3D_

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ompl_ext::test
{
    /** A solid cuboid: side lengths \e size along the axes of \e pose. */
    struct ReferenceBox
    {
        Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};
        Eigen::Vector3d size{1.0, 1.0, 1.0};

        std::array<Eigen::Vector3d, 8> corners() const
        {
            std::array<Eigen::Vector3d, 8> c;
            const Eigen::Vector3d h = 0.5 * size;
            for (int i = 0; i < 8; ++i)
                c[i] = pose *
                       Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
            return c;
        }

        /** The 12 edges as corner-index pairs (corners differing in one bit). */
        static std::array<std::array<int, 2>, 12> edges()
        {
            std::array<std::array<int, 2>, 12> e{};
            int k = 0;
            for (int i = 0; i < 8; ++i)
                for (int bit : {1, 2, 4})
                    if ((i & bit) == 0)
                        e[k++] = {i, i | bit};
            return e;
        }
    };

    /** Distance from \e p to the solid box (0 inside). */
    inline double pointBoxDistance(const Eigen::Vector3d &p, const ReferenceBox &box)
    {
        const Eigen::Vector3d local = box.pose.inverse() * p;
        return (local.cwiseAbs() - 0.5 * box.size).cwiseMax(0.0).norm();
    }

    /** Distance between segments [p1, q1] and [p2, q2] (Ericson, Real-Time Collision Detection, 5.1.9). */
    inline double segmentSegmentDistance(const Eigen::Vector3d &p1, const Eigen::Vector3d &q1,
                                         const Eigen::Vector3d &p2, const Eigen::Vector3d &q2)
    {
        const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
        const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
        double s, t;
        const double c = d1.dot(r), b = d1.dot(d2), denom = a * e - b * b;
        s = denom > 1e-18 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
        t = (b * s + f) / e;
        if (t < 0.0)
        {
            t = 0.0;
            s = std::clamp(-c / a, 0.0, 1.0);
        }
        else if (t > 1.0)
        {
            t = 1.0;
            s = std::clamp((b - c) / a, 0.0, 1.0);
        }
        return ((p1 + s * d1) - (p2 + t * d2)).norm();
    }

    /** True if the solid boxes overlap or touch (separating-axis test on the 15 candidate axes). */
    inline bool boxesOverlap(const ReferenceBox &a, const ReferenceBox &b)
    {
        const Eigen::Matrix3d ra = a.pose.linear(), rb = b.pose.linear();
        std::array<Eigen::Vector3d, 15> axes;
        int n = 0;
        for (int i = 0; i < 3; ++i)
        {
            axes[n++] = ra.col(i);
            axes[n++] = rb.col(i);
        }
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                axes[n++] = ra.col(i).cross(rb.col(j));
        const Eigen::Vector3d between = b.pose.translation() - a.pose.translation();
        for (const Eigen::Vector3d &axis : axes)
        {
            if (axis.squaredNorm() < 1e-20)
                continue;
            const Eigen::Vector3d u = axis.normalized();
            const double reachA = 0.5 * (a.size.array() * (ra.transpose() * u).array().abs()).sum();
            const double reachB = 0.5 * (b.size.array() * (rb.transpose() * u).array().abs()).sum();
            if (std::abs(between.dot(u)) > reachA + reachB)
                return false;
        }
        return true;
    }

    /** Exact distance between two solid boxes (0 when they overlap): between disjoint convex polyhedra the closest
        pair is vertex–solid or edge–edge. */
    inline double boxBoxDistance(const ReferenceBox &a, const ReferenceBox &b)
    {
        if (boxesOverlap(a, b))
            return 0.0;
        const auto ca = a.corners(), cb = b.corners();
        double d = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector3d &c : ca)
            d = std::min(d, pointBoxDistance(c, b));
        for (const Eigen::Vector3d &c : cb)
            d = std::min(d, pointBoxDistance(c, a));
        for (const auto &ea : ReferenceBox::edges())
            for (const auto &eb : ReferenceBox::edges())
                d = std::min(d, segmentSegmentDistance(ca[ea[0]], ca[ea[1]], cb[eb[0]], cb[eb[1]]));
        return d;
    }
}  // namespace ompl_ext::test

#endif
