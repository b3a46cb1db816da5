#ifndef OMPL_EXT_SPACES_TERRAIN_STATE_SPACE_
#define OMPL_EXT_SPACES_TERRAIN_STATE_SPACE_

#include "ompl_ext/terrain/HeightField.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <vector>

namespace ompl_ext::spaces
{
    OMPL_CLASS_FORWARD(TerrainStateSpace);

    /** \brief A height-field surface z = h(x, y) with its induced metric g = I + ∇h∇hᵀ. States are chart points
        (x, y) (a RealVectorStateSpace of dimension 2 bounded by the surface's rectangle), so every R² validity
        checker works on it unchanged.

        - distance(a, b) is the surface length of a discrete geodesic from a to b: a chart polyline of
          N = ceil(|b - a| / segmentLength) pieces (at most maxSegments), started on the chart line and relaxed
          by terrain::relaxGeodesic, measured by terrain::curveLength. It is a local geodesic (the one the chart
          line relaxes to), not always the global one. If the relaxed curve is not shorter than
          the lifted chart segment (the local solver's fallback, e.g. for a local minimum), the lifted chart
          segment is used. Either way it is the length of the curve interpolate traces, so distance is a
          consistent upper bound on the true geodesic distance, within the discretisation error of it for
          nearby points (for points farther apart than maxSegments · segmentLength the pieces get longer and
          the bound looser).
        - interpolate(a, b, t) is the point at surface arc length t · distance(a, b) along that curve.
        - distance is exactly symmetric (the curve is solved from the lexicographically smaller end), and the
          last curve solved is cached per thread, so distance followed by interpolate solves once.
        Lengths are within 8e-4 relative of the exact geodesic with the default Options (measured on h = sin 3x).
        For far points the chart line can relax to a local geodesic that is not the shortest, so the triangle
        inequality holds between nearby points up to the discretisation error but can fail for far ones by the
        gap to the global geodesic. sanityChecks() runs OMPL's checks with a tolerance of 1e-3 of the maximum
        extent, except STATESPACE_INTERPOLATION: its "continued interpolation" asks that interpolate(m, b, ½)
        with m = interpolate(a, b, ½) land on interpolate(a, b, ¾), but a discrete geodesic solved again from its
        midpoint lies near the first one, not on it (positions along a curve are first-order accurate where its
        length is second-order). The endpoints and the traced length are tested in tests/terrain instead. */
    class TerrainStateSpace : public ompl::base::RealVectorStateSpace
    {
    public:
        /** \brief Curve pieces per surface feature length when Options::segmentLength is 0. */
        static constexpr int kDefaultPiecesPerFeature = 16;

        /** \brief Discretisation of the geodesic solver. */
        struct Options
        {
            /** \brief Chart length of one curve piece; 0 (default) = surface featureLength / kDefaultPiecesPerFeature.
             */
            double segmentLength{0.0};
            /** \brief Pieces per curve at most. */
            unsigned int maxSegments{64};
            /** \brief Gauss-Newton iterations per curve at most. */
            int maxIterations{30};
        };

        /** Throws std::invalid_argument if \e surface is null or maxSegments is 0 or segmentLength < 0. */
        TerrainStateSpace(terrain::HeightFieldPtr surface, const Options &options);

        /** With default Options. */
        explicit TerrainStateSpace(terrain::HeightFieldPtr surface);

        /** \brief The surface length of the discrete geodesic from \e a to \e b (above). */
        double distance(const ompl::base::State *a, const ompl::base::State *b) const override;
        /** \brief The point at surface arc length t · distance(from, to) along that geodesic. */
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override;
        /** \brief The chart rectangle's diagonal times sqrt(1 + s²), s the surface's largest slope: no geodesic is
            longer. */
        double getMaximumExtent() const override;
        /** \brief True: the curve is solved from the lexicographically smaller end. */
        bool hasSymmetricDistance() const override
        {
            return true;
        }
        /** \brief True: interpolate(b, a, t) traces the curve of interpolate(a, b, 1 − t). */
        bool hasSymmetricInterpolate() const override
        {
            return true;
        }
        /** \brief False: the triangle inequality can fail between far points (above), so OMPL's metric-only
            passes (PathSimplifier's shortcutPath and B-spline smoothing) do not apply. */
        bool isMetricSpace() const override
        {
            return false;
        }
        /** \brief OMPL's checks at 1e-3 of the maximum extent, without STATESPACE_INTERPOLATION (above). */
        void sanityChecks() const override;

        /** \brief The chart nodes of the curve from a to b (first a, last b). */
        std::vector<Eigen::Vector2d> geodesic(const ompl::base::State *a, const ompl::base::State *b) const;

        /** \brief Surface height at a state. */
        double height(const ompl::base::State *state) const;

        /** \brief The height field. */
        const terrain::HeightFieldPtr &surface() const
        {
            return surface_;
        }
        /** \brief The solver's discretisation. */
        const Options &options() const
        {
            return options_;
        }

        /** \brief Forgets the curve this thread has cached (for every instance): a benchmark that times methods one
            after another on one space calls it so that none reuses the curve the one before it solved. */
        static void clearGeodesicCache();

    private:
        struct Curve;
        /** This thread's cached curve. */
        static Curve &threadCache();
        /** The curve from a to b in canonical direction; sets *reversed if it runs from b to a. */
        const Curve &solve(const Eigen::Vector2d &a, const Eigen::Vector2d &b, bool *reversed) const;

        terrain::HeightFieldPtr surface_;
        Options options_;
        double segmentLength_;
    };
}  // namespace ompl_ext::spaces

#endif
