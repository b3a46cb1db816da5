#ifndef OMPL_EXT_BENCHMARKS_COLD_CACHES_
#define OMPL_EXT_BENCHMARKS_COLD_CACHES_

#include "CountingMotionValidator.h"

#include "ompl_ext/collision/CertifiedMotionValidator.h"
#include "ompl_ext/spaces/CurveBoundsMotionValidator.h"
#include "ompl_ext/spaces/DubinsStateSpace.h"
#include "ompl_ext/spaces/TerrainStateSpace.h"

#include <ompl/base/SpaceInformation.h>

namespace ompl_ext::benchmarks
{
    /** Empties the caches that ompl_ext's spaces and motion validators keep (Dubins curves, terrain geodesics, the
        contact distances of motion ends), so that a timed run starts as a first call does: no method reuses what the
        one timed before it on the same space computed. */
    inline void clearCaches(const ompl::base::SpaceInformation &si)
    {
        spaces::DubinsStateSpace::clearCurveCache();
        spaces::TerrainStateSpace::clearGeodesicCache();
        const ompl::base::MotionValidator *validator = si.getMotionValidator().get();
        while (validator != nullptr)
        {
            if (const auto *counting = dynamic_cast<const CountingMotionValidator *>(validator))
                validator = counting->inner().get();
            else if (const auto *bounds = dynamic_cast<const spaces::CurveBoundsMotionValidator *>(validator))
                validator = bounds->inner().get();
            else
            {
                if (const auto *certified = dynamic_cast<const collision::CertifiedMotionValidator *>(validator))
                    certified->clearCache();
                validator = nullptr;
            }
        }
    }
}  // namespace ompl_ext::benchmarks

#endif
