#ifndef OMPL_EXT_REFERENCE_FINE_COLLISION_CHECK_
#define OMPL_EXT_REFERENCE_FINE_COLLISION_CHECK_

// An independent re-check of optimiser and planner outputs: FCL's boolean collision of solid primitives (boxes,
// cylinders, convex prisms of the polygons' triangles, SE(3) cuboids and spheres, meshes as BVHs) against the robot
// as an FCL box, cylinder, sphere or mesh, at dense samples along every motion; closed-form angles for caps on S². It
// shares no code with PlanarWorld's 2D distances or the certified and exact validators.

#include "ompl_ext/environment/Environment.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <vector>

namespace ompl_ext::reference
{
    class FineCollisionCheck
    {
    public:
        /** \brief The comparisons' samples per valid segment. */
        static constexpr unsigned int kDefaultSamplesPerSegment = 50;

        /** \brief Samples per motion: \e samplesPerSegment for each of the space's valid segments. */
        FineCollisionCheck(const environment::Environment &env, ompl::base::SpaceInformationPtr si,
                           unsigned int samplesPerSegment = kDefaultSamplesPerSegment);

        /** \brief True if every sampled state of every motion of \e path is in bounds and out of contact. */
        bool pathIsFree(const ompl::geometric::PathGeometric &path) const;

        /** \brief How many of \e paths are not free (pathIsFree). */
        unsigned int collidingPaths(const std::vector<ompl::geometric::PathGeometric> &paths) const;

        /** \brief True if \e state is in bounds and out of contact. */
        bool stateIsFree(const ompl::base::State *state) const;

    private:
        /** Obstacles and robot of an SE(3) environment as FCL solids (cuboids as boxes, spheres) or BVHs. */
        void addSpatialGeometry();

        /** Positions in the space's bounds; an angle is a pose at any finite value (yaw +π and −π are one). */
        bool inBounds(const ompl::base::State *state) const;

        /** Where \e state places the robot. */
        fcl::Transform3d transform(const ompl::base::State *state) const;

        const environment::Environment &env_;
        ompl::base::SpaceInformationPtr si_;
        unsigned int samplesPerSegment_;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles_;
        std::shared_ptr<fcl::CollisionGeometryd> robot_;
    };
}  // namespace ompl_ext::reference

#endif
