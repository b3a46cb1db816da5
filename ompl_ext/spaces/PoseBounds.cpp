#include "ompl_ext/spaces/PoseBounds.h"

#include "ompl_ext/spaces/SphereStateSpace.h"
#include "ompl_ext/spaces/TerrainStateSpace.h"

#include <ompl/base/spaces/SO2StateSpace.h>

#include <cmath>

namespace ompl_ext::spaces
{
    namespace ob = ompl::base;

    bool satisfiesPoseBounds(const ob::StateSpace &space, const ob::State *state)
    {
        if (space.getType() == ob::STATE_SPACE_SO2)
            return std::isfinite(state->as<ob::SO2StateSpace::StateType>()->value);
        if (!space.isCompound())
            return space.satisfiesBounds(state);
        const auto &compound = *space.as<ob::CompoundStateSpace>();
        const auto *components = state->as<ob::CompoundState>();
        for (unsigned int i = 0; i < compound.getSubspaceCount(); ++i)
            if (!satisfiesPoseBounds(*compound.getSubspace(i), components->components[i]))
                return false;
        return true;
    }

    void wrapAngles(const ob::StateSpace &space, ob::State *state)
    {
        if (space.getType() == ob::STATE_SPACE_SO2)
            space.enforceBounds(state);
        else if (space.isCompound())
        {
            const auto &compound = *space.as<ob::CompoundStateSpace>();
            auto *components = state->as<ob::CompoundState>();
            for (unsigned int i = 0; i < compound.getSubspaceCount(); ++i)
                wrapAngles(*compound.getSubspace(i), components->components[i]);
        }
    }

    bool definedOnlyWithinBounds(const ob::StateSpace &space)
    {
        if (dynamic_cast<const TerrainStateSpace *>(&space) != nullptr ||
            dynamic_cast<const SphereStateSpace *>(&space) != nullptr)
            return true;
        if (!space.isCompound())
            return false;
        const auto &compound = *space.as<ob::CompoundStateSpace>();
        for (unsigned int i = 0; i < compound.getSubspaceCount(); ++i)
            if (definedOnlyWithinBounds(*compound.getSubspace(i)))
                return true;
        return false;
    }
}  // namespace ompl_ext::spaces
