#ifndef OMPL_EXT_SPACES_POSE_BOUNDS_
#define OMPL_EXT_SPACES_POSE_BOUNDS_

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>

namespace ompl_ext::spaces
{
    /** \brief Whether \e state names a pose within \e space's bounds: what StateSpace::satisfiesBounds tells,
        except that an angle (an SO(2) component, at any depth of a compound space) only needs to be finite.
        Rotation is periodic, so every finite angle is the pose it names: yaw = +π and yaw = −π are one pose and
        get one answer here. OMPL 1.5's SO2StateSpace::satisfiesBounds accepts only [−π, π), yet OMPL writes +π
        (printAsMatrix, OMPL.app's .path files) and OMPL.app's checkers accept it. Positions keep their bounds,
        and an SO(3) quaternion must still be of unit norm (q and −q both are). */
    bool satisfiesPoseBounds(const ompl::base::StateSpace &space, const ompl::base::State *state);

    /** \brief Writes every angle (SO(2) component) of \e state in [−π, π), the same pose: what OMPL 1.5's SO(2)
        distance and interpolation require (they assert it), so a state read from a file with yaw +π becomes −π
        before it meets them. Positions are left as they are. */
    void wrapAngles(const ompl::base::StateSpace &space, ompl::base::State *state);

    /** \brief Whether \e space (or a subspace of it) has no geometry outside its bounds: a TerrainStateSpace, whose
        height field is charted only over its bounds, or a SphereStateSpace, whose states off the unit sphere are no
        points of S². Elsewhere a state outside the bounds is still a state, and a user's validity checker may accept
        it, as OMPL's path simplifier does. */
    bool definedOnlyWithinBounds(const ompl::base::StateSpace &space);
}  // namespace ompl_ext::spaces

#endif
