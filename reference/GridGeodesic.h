#ifndef OMPL_EXT_REFERENCE_GRID_GEODESIC_
#define OMPL_EXT_REFERENCE_GRID_GEODESIC_

#include "ompl_ext/terrain/HeightField.h"

#include <vector>

namespace ompl_ext::reference
{
    /** \brief A reference shortest path on a surface, independent of TerrainStateSpace's local solver. */
    struct GridGeodesic
    {
        double gridLength{0.0};              ///< length of the 16-neighbour Dijkstra path on the grid
        double length{0.0};                  ///< length after refinement
        std::vector<Eigen::Vector2d> nodes;  ///< the refined curve (chart points, a first, b last)
    };

    /** \brief Global shortest path from a to b: Dijkstra on a grid of spacing \e cell with 16 neighbours (the
        edges of (±1, 0), (±1, ±1), (±1, ±2) and their transposes; each edge costs its surface length), then the
        grid path is resampled into pieces of about \e cell / 2 and relaxed by relaxGeodesic, which removes the
        grid's direction bias (up to 2.7% for 16 neighbours) and leaves the local geodesic in the grid path's
        class. Throws std::invalid_argument if a or b is outside the surface's rectangle or cell <= 0. */
    GridGeodesic gridGeodesic(const terrain::HeightField &surface, const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                              double cell);
}  // namespace ompl_ext::reference

#endif
