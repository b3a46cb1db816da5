// A private header of the library: counting checked motions from several threads.
#ifndef OMPL_EXT_DETAIL_COUNT_MOTION_
#define OMPL_EXT_DETAIL_COUNT_MOTION_

namespace ompl_ext::detail
{
    /** \brief Adds one to a MotionValidator's valid_ or invalid_ count (plain `unsigned int`s in OMPL) atomically, so
        that threads sharing the validator through one SpaceInformation count every motion and do not race. */
    inline void countMotion(unsigned int &counter)
    {
        __atomic_fetch_add(&counter, 1u, __ATOMIC_RELAXED);
    }
}  // namespace ompl_ext::detail

#endif
