#include "GridGeodesic.h"

#include "ompl_ext/terrain/Geodesic.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>

namespace ompl_ext::reference
{
    using namespace terrain;

    GridGeodesic gridGeodesic(const HeightField &surface, const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                              double cell)
    {
        const auto inside = [&](const Eigen::Vector2d &p) {
            return p.allFinite() && (p.array() >= surface.low().array()).all() &&
                   (p.array() <= surface.high().array()).all();
        };
        if (!(cell > 0.0) || !std::isfinite(cell))
            throw std::invalid_argument("gridGeodesic: cell must be finite and > 0");
        if (!inside(a) || !inside(b))
            throw std::invalid_argument("gridGeodesic: a and b must lie in the surface's rectangle");
        const Eigen::Vector2d extent = surface.high() - surface.low();
        const int cols = static_cast<int>(std::ceil(extent.x() / cell)) + 1;
        const int rows = static_cast<int>(std::ceil(extent.y() / cell)) + 1;
        const auto position = [&](int index) -> Eigen::Vector2d {
            if (index == rows * cols)
                return a;
            if (index == rows * cols + 1)
                return b;
            return (surface.low() + Eigen::Vector2d(index % cols, index / cols) * cell).cwiseMin(surface.high());
        };
        const int source = rows * cols, target = rows * cols + 1;
        // a and b join the grid through the nodes within two cells of them.
        const auto nearby = [&](const Eigen::Vector2d &p) {
            std::vector<int> nodes;
            const int ci = static_cast<int>(std::round((p.x() - surface.low().x()) / cell));
            const int ri = static_cast<int>(std::round((p.y() - surface.low().y()) / cell));
            for (int r = std::max(ri - 2, 0); r <= std::min(ri + 2, rows - 1); ++r)
                for (int c = std::max(ci - 2, 0); c <= std::min(ci + 2, cols - 1); ++c)
                    nodes.push_back(r * cols + c);
            return nodes;
        };
        const std::vector<int> targetNeighbours = nearby(b);
        std::vector<double> cost(static_cast<std::size_t>(rows * cols + 2), std::numeric_limits<double>::infinity());
        std::vector<int> parent(cost.size(), -1);
        using Entry = std::pair<double, int>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        cost[static_cast<std::size_t>(source)] = 0.0;
        open.emplace(0.0, source);
        const int offsets[16][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},  {1, 1}, {1, -1}, {-1, 1}, {-1, -1},
                                    {1, 2}, {1, -2}, {-1, 2}, {-1, -2}, {2, 1}, {2, -1}, {-2, 1}, {-2, -1}};
        const auto relax = [&](int from, int to) {
            const double c = cost[static_cast<std::size_t>(from)] + surface.segmentLength(position(from), position(to));
            if (c < cost[static_cast<std::size_t>(to)])
            {
                cost[static_cast<std::size_t>(to)] = c;
                parent[static_cast<std::size_t>(to)] = from;
                open.emplace(c, to);
            }
        };
        while (!open.empty())
        {
            const auto [c, node] = open.top();
            open.pop();
            if (c > cost[static_cast<std::size_t>(node)])
                continue;
            if (node == target)
                break;
            if (node == source)
            {
                for (int next : nearby(a))
                    relax(node, next);
                continue;
            }
            const int r = node / cols, col = node % cols;
            for (const auto &o : offsets)
            {
                const int nr = r + o[1], nc = col + o[0];
                if (nr >= 0 && nr < rows && nc >= 0 && nc < cols)
                    relax(node, nr * cols + nc);
            }
            if (std::find(targetNeighbours.begin(), targetNeighbours.end(), node) != targetNeighbours.end())
                relax(node, target);
        }
        GridGeodesic result;
        result.gridLength = cost[static_cast<std::size_t>(target)];
        std::vector<Eigen::Vector2d> grid;
        for (int node = target; node != -1; node = parent[static_cast<std::size_t>(node)])
            grid.push_back(position(node));
        std::reverse(grid.begin(), grid.end());

        // Resample by chart arc length into pieces of about cell / 2, then relax.
        std::vector<double> along(grid.size(), 0.0);
        for (std::size_t i = 1; i < grid.size(); ++i)
            along[i] = along[i - 1] + (grid[i] - grid[i - 1]).norm();
        const auto pieces = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(2.0 * along.back() / cell)));
        result.nodes.resize(pieces + 1);
        for (std::size_t k = 0, i = 1; k <= pieces; ++k)
        {
            const double s = along.back() * static_cast<double>(k) / static_cast<double>(pieces);
            while (i + 1 < grid.size() && along[i] < s)
                ++i;
            const double span = along[i] - along[i - 1];
            const double u = span > 0.0 ? std::clamp((s - along[i - 1]) / span, 0.0, 1.0) : 0.0;
            result.nodes[k] = grid[i - 1] + u * (grid[i] - grid[i - 1]);
        }
        result.nodes.front() = a;
        result.nodes.back() = b;
        GeodesicOptions options;
        options.maxIterations = 200;
        result.length = relaxGeodesic(surface, result.nodes, options);
        return result;
    }
}  // namespace ompl_ext::reference
