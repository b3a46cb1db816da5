#ifndef OMPL_EXT_BENCHMARKS_ROPE_SHORTCUT_
#define OMPL_EXT_BENCHMARKS_ROPE_SHORTCUT_

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_ext::benchmarks
{
    /** Rope shortcutting for OMPL 1.5, written from the description of OMPL 1.7's
        PathSimplifier::ropeShortcutPath(path, delta, equivalenceTolerance) (Petit and Desbiens, "RRT-Rope", SMC
        2021): the path is resampled at steps of at most \e delta along its motions; then the rope is pulled taut from
        the start, each anchor joined by one motion to the farthest resampled state ahead that it reaches while every
        one before it is reached too (the scan stops at the first motion checkMotion rejects), and the same from the
        goal backwards. Passes repeat while one shortens the path by more than equivalenceTolerance · delta. Each
        joint replaces a sub-path by a motion between its ends, so the path never lengthens (triangle inequality);
        where an anchor reaches nothing beyond its neighbour, the path's own motion is kept, unchecked, as
        PathSimplifier keeps its input's motions. Where this differs from OMPL 1.7's: OMPL's \e delta is absolute
        (default 1); the comparison passes 1% of the input's length, so that one pass makes about 100 checks on
        every space. Returns true if the path changed. */
    bool ropeShortcut(const ompl::base::SpaceInformationPtr &si, ompl::geometric::PathGeometric &path, double delta,
                      double equivalenceTolerance = 0.1);
}  // namespace ompl_ext::benchmarks

#endif
