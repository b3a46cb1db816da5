#ifndef OMPL_EXT_TERRAIN_GEODESIC_
#define OMPL_EXT_TERRAIN_GEODESIC_

#include "ompl_ext/terrain/HeightField.h"

#include <vector>

namespace ompl_ext::terrain
{
    /** \brief Settings of relaxGeodesic. */
    struct GeodesicOptions
    {
        /** \brief Gauss-Newton iterations at most. */
        int maxIterations{30};
        /** \brief Stop when no node moves more than this (chart units). */
        double tolerance{1e-10};
    };

    /** \brief Surface length of the curve through \e nodes, each piece the lifted chart segment (so the curve
        traced between nodes is chart-linear and this is its exact length up to 5-point quadrature). */
    double curveLength(const HeightField &surface, const std::vector<Eigen::Vector2d> &nodes);

    /** \brief Relax the chart polyline \e nodes (first and last fixed, at least 2) toward a discrete geodesic
        of \e surface: Levenberg-damped Gauss-Newton on the energy Σ |lift(qₖ₊₁) - lift(qₖ)|² over 4 sub-chords per
        piece (qₖ on the chart pieces, lift(p) = (p, h(p))),
        whose minimisers are length-minimising polylines with equal chords. Nodes stay in the surface's
        rectangle. Each step lowers the energy; the result is a local minimum near the input (the input's
        homotopy class). Returns curveLength of the result. */
    double relaxGeodesic(const HeightField &surface, std::vector<Eigen::Vector2d> &nodes,
                         const GeodesicOptions &options = {});
}  // namespace ompl_ext::terrain

#endif
