#include "VisibilityGraph.h"

#include "ompl_ext/collision/Geometry2D.h"

#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace ompl_ext::reference
{
    using namespace collision;

    VisibilityGraph::VisibilityGraph(std::vector<PlanarObstacle> obstacles, Eigen::Vector2d low, Eigen::Vector2d high,
                                     double inflation, double margin)
      : low_(std::move(low)), high_(std::move(high))
    {
        if (!(inflation > 0.0))
            throw std::invalid_argument("VisibilityGraph: inflation must be positive");
        if (!(margin >= 0.0) || !std::isfinite(margin))
            throw std::invalid_argument("VisibilityGraph: margin must be finite and >= 0");
        for (const PlanarObstacle &o : obstacles)
        {
            if (std::holds_alternative<Circle>(o) || std::holds_alternative<TriangleMesh>(o))
                throw std::invalid_argument("VisibilityGraph: only box and polygon obstacles");
            obstacles_.push_back(margin > 0.0 ? PlanarObstacle(Polygon{inflatedOutline(outline(o), margin)}) : o);
        }
        for (const PlanarObstacle &o : obstacles_)
        {
            const std::vector<Eigen::Vector2d> v = outline(o);
            Eigen::Vector2d low = v.front(), high = v.front();
            for (const Eigen::Vector2d &p : v)
                low = low.cwiseMin(p), high = high.cwiseMax(p);
            boxes_.emplace_back(low, high);
            outlines_.push_back(v);
            for (std::size_t i = 0; i < v.size(); ++i)
            {
                const Eigen::Vector2d &prev = v[(i + v.size() - 1) % v.size()], &next = v[(i + 1) % v.size()];
                const Eigen::Vector2d in = (prev - v[i]).normalized() + (next - v[i]).normalized();
                // Reflex corners (pointing into the obstacle) are never touched by a shortest path.
                const Eigen::Vector2d e1 = v[i] - prev, e2 = next - v[i];
                if (e1.x() * e2.y() - e1.y() * e2.x() <= 0.0)
                    continue;
                const Eigen::Vector2d corner = v[i] - inflation * in.normalized();
                if ((corner.array() > low_.array()).all() && (corner.array() < high_.array()).all())
                    corners_.push_back(corner);
            }
        }
    }

    bool VisibilityGraph::visible(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const
    {
        const Eigen::Vector2d low = a.cwiseMin(b), high = a.cwiseMax(b);
        for (std::size_t i = 0; i < obstacles_.size(); ++i)
        {
            // A segment whose bounding box misses the obstacle's cannot touch it.
            if ((low.array() > boxes_[i].second.array()).any() || (high.array() < boxes_[i].first.array()).any())
                continue;
            if (segmentTouchesPolygon(outlines_[i], a, b))
                return false;
        }
        return true;
    }

    std::vector<Eigen::Vector2d> VisibilityGraph::shortestPath(const Eigen::Vector2d &start,
                                                               const Eigen::Vector2d &goal) const
    {
        std::vector<Eigen::Vector2d> nodes{start, goal};
        nodes.insert(nodes.end(), corners_.begin(), corners_.end());
        const std::size_t n = nodes.size();
        std::vector<double> cost(n, std::numeric_limits<double>::infinity());
        std::vector<std::size_t> parent(n, n);
        std::vector<bool> done(n, false);
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        cost[0] = 0.0;
        open.emplace(0.0, 0);
        while (!open.empty())
        {
            const auto [c, u] = open.top();
            open.pop();
            if (done[u])
                continue;
            done[u] = true;
            if (u == 1)
                break;
            for (std::size_t v = 1; v < n; ++v)
            {
                if (done[v])
                    continue;
                const double candidate = c + (nodes[v] - nodes[u]).norm();
                if (candidate < cost[v] && visible(nodes[u], nodes[v]))
                {
                    cost[v] = candidate;
                    parent[v] = u;
                    open.emplace(candidate, v);
                }
            }
        }
        if (!done[1])
            return {};
        std::vector<Eigen::Vector2d> path;
        for (std::size_t v = 1; v != n; v = parent[v])  // parent[0] == n ends the walk at the start
            path.insert(path.begin(), nodes[v]);
        return path;
    }

    double VisibilityGraph::length(const std::vector<Eigen::Vector2d> &path)
    {
        double total = 0.0;
        for (std::size_t i = 1; i < path.size(); ++i)
            total += (path[i] - path[i - 1]).norm();
        return total;
    }
}  // namespace ompl_ext::reference
