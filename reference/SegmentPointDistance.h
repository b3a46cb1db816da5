#ifndef OMPL_EXT_REFERENCE_SEGMENT_POINT_DISTANCE_
#define OMPL_EXT_REFERENCE_SEGMENT_POINT_DISTANCE_

#include <Eigen/Core>

#include <algorithm>

namespace ompl_ext::reference
{
    /** Distance from the segment a-b to \e c, in any dimension (closed form). */
    inline double segmentPointDistance(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Eigen::VectorXd &c)
    {
        const Eigen::VectorXd ab = b - a;
        const double t = ab.squaredNorm() > 0.0 ? std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        return (a + t * ab - c).norm();
    }
}  // namespace ompl_ext::reference

#endif
