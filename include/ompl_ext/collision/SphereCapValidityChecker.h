#ifndef OMPL_EXT_COLLISION_SPHERE_CAP_VALIDITY_CHECKER_
#define OMPL_EXT_COLLISION_SPHERE_CAP_VALIDITY_CHECKER_

#include "ompl_ext/collision/MarginValidityChecker.h"

#include <Eigen/Core>
#include <fcl/narrowphase/collision_object.h>
#include <ompl/util/ClassForward.h>

#include <memory>
#include <vector>

namespace ompl_ext::collision
{
    /** \brief The points of the unit sphere within angle \e angularRadius of the unit vector \e center. */
    struct SphericalCap
    {
        Eigen::Vector3d center{0.0, 0.0, 1.0};
        double angularRadius{0.1};
    };

    OMPL_CLASS_FORWARD(SphereCapValidityChecker);

    /** \brief Validity on ompl_ext::spaces::SphereStateSpace: a small spherical body of geodesic radius \e bodyRadius
        centred at the surface point must stay out of every spherical cap (exact, in closed form), and, if given,
        out of arbitrary 3D FCL objects (the body is then an `fcl::Sphered` of chord radius 2 sin(r/2)).
        A state is valid iff its contactDistance() is at least the margin δ (and positive). contactDistance() is
        the geodesic gap in radians to the nearest cap (and, for FCL objects, the FCL distance, which is a lower
        bound on the geodesic one), so CertifiedMotionValidator with sphereSweepBound works. */
    class SphereCapValidityChecker : public MarginValidityChecker
    {
    public:
        SphereCapValidityChecker(const ompl::base::SpaceInformationPtr &si, std::vector<SphericalCap> caps,
                                 double bodyRadius = 0.0,
                                 std::vector<std::shared_ptr<fcl::CollisionObjectd>> fclObstacles = {},
                                 double margin = 0.0);

        bool isValid(const ompl::base::State *state) const override;

        double contactDistance(const ompl::base::State *state) const override;

        const std::vector<SphericalCap> &caps() const
        {
            return caps_;
        }

    private:
        std::vector<SphericalCap> caps_;
        double bodyRadius_;
        std::vector<std::shared_ptr<fcl::CollisionObjectd>> fclObstacles_;
    };
}  // namespace ompl_ext::collision

#endif
