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
        Eigen::Vector3d center{0.0, 0.0, 1.0};  ///< unit vector
        double angularRadius{0.1};              ///< [rad]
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
        /** \brief The body and what else it must keep out of, besides the caps. */
        struct Options
        {
            double bodyRadius{0.0};  ///< geodesic radius of the body [rad], >= 0 (0: a point)
            std::vector<std::shared_ptr<fcl::CollisionObjectd>> fclObstacles;  ///< arbitrary 3D obstacles
            double margin{0.0};  ///< clearance margin δ [rad]: valid at least this far from every obstacle
        };

        /** \brief The body of \e options among \e caps. Throws std::invalid_argument if the space is not
            spaces::SphereStateSpace, the body radius is negative or not finite, or a cap has a zero centre or an
            angular radius outside (0, π). */
        SphereCapValidityChecker(const ompl::base::SpaceInformationPtr &si, std::vector<SphericalCap> caps,
                                 Options options);

        /** \brief A point among \e caps, at no margin. */
        SphereCapValidityChecker(const ompl::base::SpaceInformationPtr &si, std::vector<SphericalCap> caps);

        /** \brief True if the state is in the bounds and its contactDistance() is positive and at least the margin. */
        bool isValid(const ompl::base::State *state) const override;

        double contactDistance(const ompl::base::State *state) const override;

        /** \brief The caps. */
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
