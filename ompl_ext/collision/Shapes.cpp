#include "ompl_ext/collision/Shapes.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_ext::collision
{
    namespace
    {
        double cross(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return a.x() * b.y() - a.y() * b.x();
        }

        double signedArea(const std::vector<Eigen::Vector2d> &v)
        {
            double area = 0.0;
            for (std::size_t i = 0; i < v.size(); ++i)
                area += cross(v[i], v[(i + 1) % v.size()]);
            return 0.5 * area;
        }

        /** p strictly inside or on the triangle (a, b, c), counter-clockwise. */
        bool inTriangle(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                        const Eigen::Vector2d &c)
        {
            return cross(b - a, p - a) >= 0.0 && cross(c - b, p - b) >= 0.0 && cross(a - c, p - c) >= 0.0;
        }
    }  // namespace

    PlanarRobot PlanarRobot::point()
    {
        return {};
    }

    PlanarRobot PlanarRobot::disc(double radius)
    {
        if (!(radius > 0.0) || !std::isfinite(radius))
            throw std::invalid_argument("disc robot radius must be positive and finite");
        PlanarRobot robot;
        robot.type = Type::DISC;
        robot.radius = radius;
        return robot;
    }

    PlanarRobot PlanarRobot::box(double length, double width)
    {
        if (!(length > 0.0) || !(width > 0.0) || !std::isfinite(length) || !std::isfinite(width))
            throw std::invalid_argument("box robot size must be positive and finite");
        PlanarRobot robot;
        robot.type = Type::BOX;
        robot.size = {length, width};
        return robot;
    }

    PlanarRobot PlanarRobot::fromMesh(TriangleMesh mesh)
    {
        if (mesh.triangles.empty())
            throw std::invalid_argument("robot mesh '" + mesh.source + "' has no triangles");
        PlanarRobot robot;
        robot.type = Type::MESH;
        robot.mesh = std::move(mesh);
        return robot;
    }

    double PlanarRobot::boundingRadius() const
    {
        switch (type)
        {
            case Type::POINT:
                return 0.0;
            case Type::DISC:
                return radius;
            case Type::BOX:
                return 0.5 * size.norm();
            case Type::MESH:
            {
                double r = 0.0;
                for (const Eigen::Vector3d &v : mesh.vertices)
                    r = std::max(r, v.head<2>().norm());
                return r;
            }
        }
        return 0.0;
    }

    double PlanarRobot::narrowestExtent() const
    {
        switch (type)
        {
            case Type::POINT:
                return 0.0;
            case Type::DISC:
                return 2.0 * radius;
            case Type::BOX:
                return size.minCoeff();
            case Type::MESH:
            {
                Eigen::Vector2d low = mesh.vertices.front().head<2>(), high = low;
                for (const Eigen::Vector3d &v : mesh.vertices)
                    low = low.cwiseMin(v.head<2>()), high = high.cwiseMax(v.head<2>());
                return (high - low).minCoeff();
            }
        }
        return 0.0;
    }

    SpatialRobot SpatialRobot::point()
    {
        return {};
    }

    SpatialRobot SpatialRobot::sphere(double radius)
    {
        if (!(radius > 0.0) || !std::isfinite(radius))
            throw std::invalid_argument("sphere robot radius must be positive and finite");
        SpatialRobot robot;
        robot.type = Type::SPHERE;
        robot.radius = radius;
        return robot;
    }

    SpatialRobot SpatialRobot::box(const Eigen::Vector3d &size)
    {
        if (!(size.array() > 0.0).all() || !size.allFinite())
            throw std::invalid_argument("box robot size must be positive and finite");
        SpatialRobot robot;
        robot.type = Type::BOX;
        robot.size = size;
        return robot;
    }

    SpatialRobot SpatialRobot::fromMesh(TriangleMesh mesh)
    {
        if (mesh.triangles.empty())
            throw std::invalid_argument("robot mesh '" + mesh.source + "' has no triangles");
        SpatialRobot robot;
        robot.type = Type::MESH;
        robot.mesh = std::move(mesh);
        return robot;
    }

    double SpatialRobot::boundingRadius() const
    {
        switch (type)
        {
            case Type::POINT:
                return 0.0;
            case Type::SPHERE:
                return radius;
            case Type::BOX:
                return 0.5 * size.norm();
            case Type::MESH:
            {
                double r = 0.0;
                for (const Eigen::Vector3d &v : mesh.vertices)
                    r = std::max(r, v.norm());
                return r;
            }
        }
        return 0.0;
    }

    double SpatialRobot::narrowestExtent() const
    {
        switch (type)
        {
            case Type::POINT:
                return 0.0;
            case Type::SPHERE:
                return 2.0 * radius;
            case Type::BOX:
                return size.minCoeff();
            case Type::MESH:
            {
                Eigen::Vector3d low = mesh.vertices.front(), high = low;
                for (const Eigen::Vector3d &v : mesh.vertices)
                    low = low.cwiseMin(v), high = high.cwiseMax(v);
                return (high - low).minCoeff();
            }
        }
        return 0.0;
    }

    TriangleMesh surfaceMesh(const Cuboid &cuboid)
    {
        TriangleMesh mesh;
        mesh.source = "cuboid";
        const Eigen::Vector3d h = 0.5 * cuboid.size;
        for (int i = 0; i < 8; ++i)  // vertex i has corner signs (bit 0: x, bit 1: y, bit 2: z)
        {
            const Eigen::Vector3d corner((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
            mesh.vertices.push_back(cuboid.center + cuboid.orientation * corner);
        }
        mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
        return mesh;
    }

    std::vector<Eigen::Vector2d> corners(const Box &box)
    {
        const Eigen::Rotation2Dd rotation(box.yaw);
        const Eigen::Vector2d h = 0.5 * box.size;
        std::vector<Eigen::Vector2d> result;
        for (const Eigen::Vector2d &c : {Eigen::Vector2d(-h.x(), -h.y()), Eigen::Vector2d(h.x(), -h.y()),
                                         Eigen::Vector2d(h.x(), h.y()), Eigen::Vector2d(-h.x(), h.y())})
            result.push_back(box.center + rotation * c);
        return result;
    }

    std::vector<Eigen::Vector2d> counterClockwise(const Polygon &polygon)
    {
        if (polygon.vertices.size() < 3)
            throw std::invalid_argument("polygon needs at least 3 vertices, has " +
                                        std::to_string(polygon.vertices.size()));
        for (const Eigen::Vector2d &v : polygon.vertices)
            if (!v.allFinite())
                throw std::invalid_argument("polygon vertex is not finite");
        std::vector<Eigen::Vector2d> v = polygon.vertices;
        const double area = signedArea(v);
        if (!(std::abs(area) > 0.0))
            throw std::invalid_argument("polygon has zero area");
        if (area < 0.0)
            std::reverse(v.begin(), v.end());
        return v;
    }

    std::vector<std::array<int, 3>> triangulate(const Polygon &polygon)
    {
        const std::vector<Eigen::Vector2d> v = counterClockwise(polygon);
        std::vector<int> remaining(v.size());
        for (std::size_t i = 0; i < v.size(); ++i)
            remaining[i] = static_cast<int>(i);
        std::vector<std::array<int, 3>> triangles;
        while (remaining.size() > 3)
        {
            bool clipped = false;
            const std::size_t n = remaining.size();
            for (std::size_t i = 0; i < n && !clipped; ++i)
            {
                const int a = remaining[(i + n - 1) % n], b = remaining[i], c = remaining[(i + 1) % n];
                if (cross(v[b] - v[a], v[c] - v[b]) <= 0.0)
                    continue;  // reflex or degenerate corner
                bool empty = true;
                for (int k : remaining)
                    if (k != a && k != b && k != c && inTriangle(v[k], v[a], v[b], v[c]))
                        empty = false;
                if (!empty)
                    continue;
                triangles.push_back({a, b, c});
                remaining.erase(remaining.begin() + static_cast<long>(i));
                clipped = true;
            }
            if (!clipped)
                throw std::invalid_argument("polygon is not simple (triangulation found no ear)");
        }
        triangles.push_back({remaining[0], remaining[1], remaining[2]});
        return triangles;
    }

    TriangleMesh extrude(const Polygon &polygon, double zLow, double zHigh)
    {
        const std::vector<Eigen::Vector2d> v = counterClockwise(polygon);
        const int n = static_cast<int>(v.size());
        TriangleMesh mesh;
        for (double z : {zLow, zHigh})
            for (const Eigen::Vector2d &p : v)
                mesh.vertices.emplace_back(p.x(), p.y(), z);
        for (const auto &t : triangulate(polygon))
        {
            mesh.triangles.push_back({t[0], t[2], t[1]});              // bottom, facing down
            mesh.triangles.push_back({n + t[0], n + t[1], n + t[2]});  // top, facing up
        }
        for (int i = 0; i < n; ++i)
        {
            const int j = (i + 1) % n;
            mesh.triangles.push_back({i, j, n + j});
            mesh.triangles.push_back({i, n + j, n + i});
        }
        return mesh;
    }

    std::vector<Eigen::Vector2d> inflatedOutline(const std::vector<Eigen::Vector2d> &outline, double margin,
                                                 int arcSegments)
    {
        const std::size_t n = outline.size();
        const auto outwardNormal = [&](std::size_t i) {  // of the edge from vertex i to i + 1
            const Eigen::Vector2d e = (outline[(i + 1) % n] - outline[i]).normalized();
            return Eigen::Vector2d(e.y(), -e.x());
        };
        std::vector<Eigen::Vector2d> inflated;
        for (std::size_t i = 0; i < n; ++i)
        {
            const Eigen::Vector2d before = outwardNormal((i + n - 1) % n), after = outwardNormal(i);
            const double turn = std::atan2(cross(before, after), before.dot(after));
            if (turn <= 0.0)
            {
                // Reflex (or straight) corner: the two pushed edges meet on the bisector.
                inflated.push_back(outline[i] + margin * (before + after) / (1.0 + before.dot(after)));
                continue;
            }
            const double start = std::atan2(before.y(), before.x()), piece = turn / arcSegments;
            const double reach = margin / std::cos(0.5 * piece);  // where consecutive tangents meet
            for (int k = 0; k < arcSegments; ++k)
            {
                const double angle = start + (k + 0.5) * piece;
                inflated.push_back(outline[i] + reach * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
            }
        }
        return inflated;
    }

    std::vector<Eigen::Vector2d> outline(const PlanarObstacle &obstacle)
    {
        if (const auto *box = std::get_if<Box>(&obstacle))
            return corners(*box);
        if (const auto *polygon = std::get_if<Polygon>(&obstacle))
            return counterClockwise(*polygon);
        throw std::invalid_argument("outline: only boxes and polygons have a polygonal outline");
    }
}  // namespace ompl_ext::collision
