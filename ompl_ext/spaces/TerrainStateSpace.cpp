#include "ompl_ext/spaces/TerrainStateSpace.h"

#include "ompl_ext/terrain/Geodesic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_ext::spaces
{
    namespace ob = ompl::base;

    struct TerrainStateSpace::Curve
    {
        const TerrainStateSpace *space{nullptr};
        Eigen::Vector2d from, to;
        std::vector<Eigen::Vector2d> nodes;
        std::vector<double> cumulative;  ///< surface length from the start to each node
    };

    namespace
    {
        Eigen::Vector2d point(const ob::State *state)
        {
            const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            return {v[0], v[1]};
        }

        bool canonical(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return a.x() < b.x() || (a.x() == b.x() && a.y() <= b.y());
        }
    }  // namespace

    TerrainStateSpace::TerrainStateSpace(terrain::HeightFieldPtr surface, const Options &options)
      : ob::RealVectorStateSpace(2), surface_(std::move(surface)), options_(options)
    {
        if (!surface_)
            throw std::invalid_argument("TerrainStateSpace: the surface is null");
        if (options_.maxSegments == 0 || !(options_.segmentLength >= 0.0) || options_.maxIterations < 0)
            throw std::invalid_argument("TerrainStateSpace: maxSegments must be >= 1, segmentLength >= 0 and "
                                        "maxIterations >= 0");
        segmentLength_ = options_.segmentLength > 0.0 ? options_.segmentLength :
                                                        surface_->featureLength() / kDefaultPiecesPerFeature;
        setName("Terrain" + getName());
        ob::RealVectorBounds bounds(2);
        for (int i = 0; i < 2; ++i)
        {
            bounds.setLow(static_cast<unsigned int>(i), surface_->low()[i]);
            bounds.setHigh(static_cast<unsigned int>(i), surface_->high()[i]);
        }
        setBounds(bounds);
    }

    TerrainStateSpace::TerrainStateSpace(terrain::HeightFieldPtr surface)
      : TerrainStateSpace(std::move(surface), Options())
    {
    }

    TerrainStateSpace::Curve &TerrainStateSpace::threadCache()
    {
        thread_local Curve cache;
        return cache;
    }

    void TerrainStateSpace::clearGeodesicCache()
    {
        threadCache().space = nullptr;  // matches no space
    }

    const TerrainStateSpace::Curve &TerrainStateSpace::solve(const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                                                             bool *reversed) const
    {
        *reversed = !canonical(a, b);
        const Eigen::Vector2d &from = *reversed ? b : a, &to = *reversed ? a : b;
        Curve &cache = threadCache();
        if (cache.space == this && cache.from == from && cache.to == to)
            return cache;
        const double chart = (to - from).norm();
        // Clamped before the conversion: a chart length beyond what a size_t holds (or NaN) must not overflow.
        const double wanted = std::ceil(chart / segmentLength_);
        const std::size_t pieces = !(wanted > 1.0) ? 1 :
                                   wanted >= static_cast<double>(options_.maxSegments) ?
                                                     options_.maxSegments :
                                                     static_cast<std::size_t>(wanted);
        std::vector<Eigen::Vector2d> line(pieces + 1);
        for (std::size_t i = 0; i <= pieces; ++i)
            line[i] = from + (to - from) * (static_cast<double>(i) / static_cast<double>(pieces));
        terrain::GeodesicOptions geodesicOptions;
        geodesicOptions.maxIterations = options_.maxIterations;
        geodesicOptions.tolerance = 1e-7 * std::max(1.0, chart);
        cache.nodes = line;
        if (terrain::relaxGeodesic(*surface_, cache.nodes, geodesicOptions) >= terrain::curveLength(*surface_, line))
            cache.nodes = line;
        cache.cumulative.assign(cache.nodes.size(), 0.0);
        for (std::size_t i = 1; i < cache.nodes.size(); ++i)
            cache.cumulative[i] = cache.cumulative[i - 1] + surface_->segmentLength(cache.nodes[i - 1], cache.nodes[i]);
        cache.space = this;
        cache.from = from;
        cache.to = to;
        return cache;
    }

    double TerrainStateSpace::distance(const ob::State *a, const ob::State *b) const
    {
        bool reversed = false;
        return solve(point(a), point(b), &reversed).cumulative.back();
    }

    void TerrainStateSpace::interpolate(const ob::State *from, const ob::State *to, double t, ob::State *state) const
    {
        double *out = state->as<StateType>()->values;
        if (t <= 0.0 || t >= 1.0)
        {
            copyState(state, t <= 0.0 ? from : to);
            return;
        }
        bool reversed = false;
        const Curve &curve = solve(point(from), point(to), &reversed);
        const double target = (reversed ? 1.0 - t : t) * curve.cumulative.back();
        const auto upper = std::upper_bound(curve.cumulative.begin(), curve.cumulative.end(), target);
        const std::size_t i =
            std::min<std::size_t>(static_cast<std::size_t>(upper - curve.cumulative.begin()), curve.nodes.size() - 1);
        const Eigen::Vector2d &p = curve.nodes[i - 1], &q = curve.nodes[i];
        const double pieceLength = curve.cumulative[i] - curve.cumulative[i - 1];
        // Arc-length parameter within the piece: Newton on segmentLength(p, p + u (q - p)) = remainder.
        const double remainder = target - curve.cumulative[i - 1];
        double u = pieceLength > 0.0 ? remainder / pieceLength : 0.0;
        const Eigen::Vector2d d = q - p;
        for (int k = 0; k < 4 && pieceLength > 0.0; ++k)
        {
            const double slope = surface_->gradient(p + u * d).dot(d);
            const double speed = std::sqrt(d.squaredNorm() + slope * slope);
            u = std::clamp(u - (surface_->segmentLength(p, p + u * d) - remainder) / speed, 0.0, 1.0);
        }
        const Eigen::Vector2d result = p + u * d;
        out[0] = result.x();
        out[1] = result.y();
    }

    double TerrainStateSpace::getMaximumExtent() const
    {
        const double slope = surface_->maxSlope();
        return (surface_->high() - surface_->low()).norm() * std::sqrt(1.0 + slope * slope);
    }

    void TerrainStateSpace::sanityChecks() const
    {
        const double zero = std::numeric_limits<double>::epsilon();
        StateSpace::sanityChecks(zero, 1e-3 * getMaximumExtent(), ~0u & ~STATESPACE_INTERPOLATION);
    }

    std::vector<Eigen::Vector2d> TerrainStateSpace::geodesic(const ob::State *a, const ob::State *b) const
    {
        bool reversed = false;
        std::vector<Eigen::Vector2d> nodes = solve(point(a), point(b), &reversed).nodes;
        if (reversed)
            std::reverse(nodes.begin(), nodes.end());
        return nodes;
    }

    double TerrainStateSpace::height(const ob::State *state) const
    {
        return surface_->height(point(state));
    }
}  // namespace ompl_ext::spaces
