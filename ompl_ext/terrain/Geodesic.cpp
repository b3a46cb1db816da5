#include "ompl_ext/terrain/Geodesic.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>

namespace ompl_ext::terrain
{
    namespace
    {
        /** Sub-chords per piece of the energy: with one, a piece could jump across a crest (its 3D chord passes
            under it) while the chart-linear curve it stands for climbs over it. */
        constexpr int kSubChords = 4;

        Eigen::Vector3d lift(const HeightField &surface, const Eigen::Vector2d &p)
        {
            return {p.x(), p.y(), surface.height(p)};
        }

        /** Σ over pieces and sub-chords of |lift(q_{k+1}) - lift(q_k)|², q_k = p_i + (k / K)(p_{i+1} - p_i). */
        double energy(const HeightField &surface, const std::vector<Eigen::Vector2d> &nodes)
        {
            double e = 0.0;
            Eigen::Vector3d previous = lift(surface, nodes.front());
            for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
                for (int k = 1; k <= kSubChords; ++k)
                {
                    const Eigen::Vector3d next =
                        lift(surface, nodes[i] + (static_cast<double>(k) / kSubChords) * (nodes[i + 1] - nodes[i]));
                    e += (next - previous).squaredNorm();
                    previous = next;
                }
            return e;
        }
    }  // namespace

    double curveLength(const HeightField &surface, const std::vector<Eigen::Vector2d> &nodes)
    {
        double length = 0.0;
        for (std::size_t i = 1; i < nodes.size(); ++i)
            length += surface.segmentLength(nodes[i - 1], nodes[i]);
        return length;
    }

    double relaxGeodesic(const HeightField &surface, std::vector<Eigen::Vector2d> &nodes,
                         const GeodesicOptions &options)
    {
        const std::size_t n = nodes.size();
        if (n < 3)
            return curveLength(surface, nodes);
        const auto unknowns = static_cast<Eigen::Index>(2 * (n - 2));
        // Normal equations of the sub-chord residuals, by 2x2 blocks: diagonal[i], upper[i] = block (i, i+1).
        std::vector<Eigen::Matrix2d> diagonal(n), upper(n);
        std::vector<Eigen::Vector2d> descent(n);
        std::vector<Eigen::Triplet<double>> entries;
        Eigen::SparseMatrix<double> normal(unknowns, unknowns);
        Eigen::VectorXd rhs(unknowns);
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
        double damping = 1e-6, e = energy(surface, nodes);
        std::vector<Eigen::Vector2d> trial(n);
        for (int iteration = 0; iteration < options.maxIterations; ++iteration)
        {
            std::fill(diagonal.begin(), diagonal.end(), Eigen::Matrix2d::Zero());
            std::fill(upper.begin(), upper.end(), Eigen::Matrix2d::Zero());
            std::fill(descent.begin(), descent.end(), Eigen::Vector2d::Zero());
            for (std::size_t i = 0; i + 1 < n; ++i)
            {
                // Sample q(u) = (1 - u) pᵢ + u pᵢ₊₁ lifts with Jacobian J(q) = [I; ∇h(q)ᵀ] times (1 - u) and u.
                Eigen::Matrix<double, 3, 2> jPrevious = Eigen::Matrix<double, 3, 2>::Zero();
                Eigen::Matrix<double, 3, 2> jPreviousNext = Eigen::Matrix<double, 3, 2>::Zero();
                Eigen::Vector3d previous = lift(surface, nodes[i]);
                {
                    const Eigen::Vector2d g = surface.gradient(nodes[i]);
                    jPrevious << 1.0, 0.0, 0.0, 1.0, g.x(), g.y();
                }
                for (int k = 1; k <= kSubChords; ++k)
                {
                    const double u = static_cast<double>(k) / kSubChords;
                    const Eigen::Vector2d q = nodes[i] + u * (nodes[i + 1] - nodes[i]);
                    const Eigen::Vector2d g = surface.gradient(q);
                    Eigen::Matrix<double, 3, 2> j;
                    j << 1.0, 0.0, 0.0, 1.0, g.x(), g.y();
                    const Eigen::Vector3d current = lift(surface, q);
                    const Eigen::Vector3d r = current - previous;
                    // r depends on pᵢ through A and on pᵢ₊₁ through B.
                    const Eigen::Matrix<double, 3, 2> a = (1.0 - u) * j - jPrevious;
                    const Eigen::Matrix<double, 3, 2> b = u * j - jPreviousNext;
                    diagonal[i] += a.transpose() * a;
                    diagonal[i + 1] += b.transpose() * b;
                    upper[i] += a.transpose() * b;
                    descent[i] -= a.transpose() * r;
                    descent[i + 1] -= b.transpose() * r;
                    jPrevious = (1.0 - u) * j;
                    jPreviousNext = u * j;
                    previous = current;
                }
            }
            entries.clear();
            for (std::size_t k = 1; k + 1 < n; ++k)
            {
                const Eigen::Index row = static_cast<Eigen::Index>(2 * (k - 1));
                for (int a = 0; a < 2; ++a)
                    for (int b = 0; b < 2; ++b)
                    {
                        entries.emplace_back(row + a, row + b, diagonal[k](a, b) + (a == b ? damping : 0.0));
                        if (k + 2 < n)
                        {
                            entries.emplace_back(row + a, row + 2 + b, upper[k](a, b));
                            entries.emplace_back(row + 2 + b, row + a, upper[k](a, b));
                        }
                    }
                rhs.segment<2>(row) = descent[k];
            }
            normal.setFromTriplets(entries.begin(), entries.end());
            if (iteration == 0)
                solver.analyzePattern(normal);
            solver.factorize(normal);
            if (solver.info() != Eigen::Success)
                break;
            const Eigen::VectorXd step = solver.solve(rhs);
            trial = nodes;
            for (std::size_t k = 1; k + 1 < n; ++k)
            {
                trial[k] += step.segment<2>(static_cast<Eigen::Index>(2 * (k - 1)));
                trial[k] = trial[k].cwiseMax(surface.low()).cwiseMin(surface.high());
            }
            const double trialEnergy = energy(surface, trial);
            if (trialEnergy < e)
            {
                const double moved = step.cwiseAbs().maxCoeff();
                nodes.swap(trial);
                e = trialEnergy;
                damping = std::max(damping / 4.0, 1e-9);
                if (moved < options.tolerance)
                    break;
            }
            else
            {
                damping *= 8.0;
                if (damping > 1e6 || step.cwiseAbs().maxCoeff() < options.tolerance)
                    break;
            }
        }
        return curveLength(surface, nodes);
    }
}  // namespace ompl_ext::terrain
