#ifndef OMPL_EXT_COLLISION_SHAPES_
#define OMPL_EXT_COLLISION_SHAPES_

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <variant>
#include <vector>

namespace ompl_ext::collision
{
    /** \brief A rectangle of side lengths \e size (along its own x, y), centred at \e center, rotated by \e yaw. */
    struct Box
    {
        Eigen::Vector2d center{0.0, 0.0};  ///< centre
        Eigen::Vector2d size{1.0, 1.0};    ///< side lengths along the box's own x and y
        double yaw{0.0};                   ///< rotation [rad], counter-clockwise
    };

    /** \brief A disc (in the plane) or a vertical cylinder (for FCL), centred at \e center. */
    struct Circle
    {
        Eigen::Vector2d center{0.0, 0.0};  ///< centre
        double radius{1.0};                ///< > 0
    };

    /** \brief A simple polygon (not self-intersecting, either orientation), solid inside. */
    struct Polygon
    {
        std::vector<Eigen::Vector2d> vertices;  ///< its corners in order, at least 3
    };

    /** \brief A triangle mesh (e.g. loaded with Assimp). FCL tests meshes by their surface: a robot entirely
        inside a mesh is not in contact with it, as in OMPL.app. */
    struct TriangleMesh
    {
        std::vector<Eigen::Vector3d> vertices;      ///< points
        std::vector<std::array<int, 3>> triangles;  ///< indices into vertices
        std::string source;                         ///< file it was loaded from, for messages
    };

    /** \brief An obstacle of a planar world (extruded vertically for 3D collision checking). */
    using PlanarObstacle = std::variant<Box, Circle, Polygon, TriangleMesh>;

    /** \brief The robot's body in its own frame (x forward), at the origin of SE(2) states. */
    struct PlanarRobot
    {
        /** \brief The body's shape. */
        enum class Type
        {
            POINT,  ///< a point at the origin
            DISC,   ///< a disc of radius \e radius
            BOX,    ///< a rectangle of \e size
            MESH    ///< \e mesh, extruded
        };
        Type type{Type::POINT};          ///< which of the fields below is the body
        double radius{0.0};              ///< DISC
        Eigen::Vector2d size{0.0, 0.0};  ///< BOX: length along x, width along y, centred at the origin
        TriangleMesh mesh;               ///< MESH

        /** \brief Factories of each type. */
        ///@{
        static PlanarRobot point();
        static PlanarRobot disc(double radius);
        static PlanarRobot box(double length, double width);
        static PlanarRobot fromMesh(TriangleMesh mesh);
        ///@}

        /** \brief Largest distance of a point of the body from the body origin (bounds how far any point moves
            when the body rotates). */
        double boundingRadius() const;

        /** \brief The body's narrowest width: a box's shorter side, a disc's diameter, the smaller side of a mesh's
            bounding box in the plane; 0 for a point. */
        double narrowestExtent() const;
    };

    /** \brief A cuboid of side lengths \e size (along its own axes), centred at \e center, rotated by
        \e orientation: a solid obstacle of an SE(3) world. */
    struct Cuboid
    {
        Eigen::Vector3d center{0.0, 0.0, 0.0};                           ///< centre
        Eigen::Vector3d size{1.0, 1.0, 1.0};                             ///< side lengths along its own axes
        Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};  ///< rotation
    };

    /** \brief A solid ball: an obstacle of an SE(3) world. */
    struct Sphere
    {
        Eigen::Vector3d center{0.0, 0.0, 0.0};  ///< centre
        double radius{1.0};                     ///< > 0
    };

    /** \brief An obstacle of an SE(3) world. Cuboids and spheres are solid; meshes are tested by their surface, as
        in OMPL.app. */
    using SpatialObstacle = std::variant<Cuboid, Sphere, TriangleMesh>;

    /** \brief A rigid body in its own frame, at the origin of SE(3) states. */
    struct SpatialRobot
    {
        /** \brief The body's shape. */
        enum class Type
        {
            POINT,   ///< a point at the origin
            SPHERE,  ///< a ball of radius \e radius
            BOX,     ///< a cuboid of \e size
            MESH     ///< \e mesh
        };
        Type type{Type::POINT};               ///< which of the fields below is the body
        double radius{0.0};                   ///< SPHERE
        Eigen::Vector3d size{0.0, 0.0, 0.0};  ///< BOX: side lengths along x, y, z, centred at the origin
        TriangleMesh mesh;                    ///< MESH

        /** \brief Factories of each type. */
        ///@{
        static SpatialRobot point();
        static SpatialRobot sphere(double radius);
        static SpatialRobot box(const Eigen::Vector3d &size);
        static SpatialRobot fromMesh(TriangleMesh mesh);
        ///@}

        /** \brief Largest distance of a point of the body from its origin (bounds how far any point moves when the
            body rotates). */
        double boundingRadius() const;

        /** \brief The body's narrowest width: a box's shortest side, a sphere's diameter, the shortest side of a
            mesh's bounding box; 0 for a point. */
        double narrowestExtent() const;
    };

    /** \brief The closed triangle mesh of \e cuboid's surface (8 vertices, 12 outward-facing triangles). */
    TriangleMesh surfaceMesh(const Cuboid &cuboid);

    /** \brief The four corners of \e box, counter-clockwise. */
    std::vector<Eigen::Vector2d> corners(const Box &box);

    /** \brief \e polygon's vertices in counter-clockwise order. Throws std::invalid_argument if it has fewer
        than three vertices, zero area or non-finite coordinates. */
    std::vector<Eigen::Vector2d> counterClockwise(const Polygon &polygon);

    /** \brief Ear-clipping triangulation of a simple polygon (indices into counterClockwise(polygon)). */
    std::vector<std::array<int, 3>> triangulate(const Polygon &polygon);

    /** \brief \e polygon extruded to a closed triangle mesh between heights \e zLow and \e zHigh. */
    TriangleMesh extrude(const Polygon &polygon, double zLow, double zHigh);

    /** \brief Tangent segments per convex corner of inflatedOutline() by default. */
    inline constexpr int kInflatedArcSegments = 16;

    /** \brief A polygon containing the points within \e margin of \e outline (counter-clockwise): edges pushed out by
        the margin, each convex corner's arc replaced by \e arcSegments tangent segments (so it circumscribes the
        rounded offset, within margin·(1/cos(φ/2k) − 1) of it), reflex corners where the pushed edges meet. */
    std::vector<Eigen::Vector2d> inflatedOutline(const std::vector<Eigen::Vector2d> &outline, double margin,
                                                 int arcSegments = kInflatedArcSegments);

    /** \brief The obstacle's outline as a counter-clockwise polygon (boxes and polygons only). */
    std::vector<Eigen::Vector2d> outline(const PlanarObstacle &obstacle);
}  // namespace ompl_ext::collision

#endif
