#include "ompl_ext/collision/PlanarWorld.h"

#include "PlacedGeometry.h"

#include "ompl_ext/collision/BvhModel.h"

#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/sphere.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_ext::collision
{
    namespace
    {
        /** Height of the robot prisms for mesh obstacles, centred at z = 0. */
        constexpr double kRobotHeight = 1.0;

        fcl::Transform3d planarTransform(double x, double y, double yaw)
        {
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.translation() = fcl::Vector3d(x, y, 0.0);
            tf.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            return tf;
        }

        /** \e outline (counter-clockwise) extruded to z in [-h/2, h/2] as a closed triangle mesh. */
        std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> prismModel(const std::vector<Eigen::Vector2d> &outline, double h)
        {
            return bvhModel(extrude(Polygon{outline}, -0.5 * h, 0.5 * h));
        }
    }  // namespace

    PlanarWorld::PlanarWorld() : manager_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>())
    {
    }

    PlanarWorld::~PlanarWorld() = default;

    void PlanarWorld::add(const PlanarObstacle &obstacle)
    {
        if (const auto *box = std::get_if<Box>(&obstacle))
        {
            if (!(box->size.x() > 0.0 && box->size.y() > 0.0) || !box->center.allFinite() || !std::isfinite(box->yaw) ||
                !box->size.allFinite())
                throw std::invalid_argument("box obstacle needs a finite centre and yaw and a positive size");
            addPiece({corners(*box), 0.0});
        }
        else if (const auto *circle = std::get_if<Circle>(&obstacle))
        {
            if (!(circle->radius > 0.0) || !std::isfinite(circle->radius) || !circle->center.allFinite())
                throw std::invalid_argument("circle obstacle needs a finite centre and a positive radius");
            addPiece({{circle->center}, circle->radius});
        }
        else if (const auto *polygon = std::get_if<Polygon>(&obstacle))
        {
            const std::vector<Eigen::Vector2d> v = counterClockwise(*polygon);
            for (const auto &t : triangulate(*polygon))
                addPiece({{v[t[0]], v[t[1]], v[t[2]]}, 0.0});
        }
        else
        {
            auto object = std::make_unique<fcl::CollisionObjectd>(bvhModel(std::get<TriangleMesh>(obstacle)),
                                                                  fcl::Transform3d::Identity());
            object->computeAABB();
            manager_->registerObject(object.get());
            meshes_.push_back(std::move(object));
            manager_->setup();
        }
        obstacles_.push_back(obstacle);
    }

    void PlanarWorld::addPiece(ConvexPiece shape)
    {
        const auto [low, high] = shape.bounds();
        pieces_.push_back({std::move(shape), low, high});
    }

    bool PlanarWorld::hasOnlyPrimitiveObstacles() const
    {
        return meshes_.empty();
    }

    namespace
    {
        /** The footprint and FCL geometry of \e robot. */
        PlanarBody shapedBody(const PlanarRobot &robot)
        {
            switch (robot.type)
            {
                case PlanarRobot::Type::POINT:
                    return {{{Eigen::Vector2d::Zero()}, 0.0}, std::make_shared<fcl::Sphered>(0.0)};
                case PlanarRobot::Type::DISC:
                {
                    // For meshes, a 32-gon circumscribing the disc: a superset, so distances stay lower bounds.
                    constexpr int kSides = 32;
                    const double circumradius = robot.radius / std::cos(M_PI / kSides);
                    std::vector<Eigen::Vector2d> gon;
                    for (int i = 0; i < kSides; ++i)
                        gon.emplace_back(circumradius * std::cos(2.0 * M_PI * i / kSides),
                                         circumradius * std::sin(2.0 * M_PI * i / kSides));
                    return {{{Eigen::Vector2d::Zero()}, robot.radius}, prismModel(gon, kRobotHeight)};
                }
                case PlanarRobot::Type::BOX:
                {
                    const std::vector<Eigen::Vector2d> outline = corners(Box{Eigen::Vector2d::Zero(), robot.size, 0.0});
                    return {{outline, 0.0}, prismModel(outline, kRobotHeight)};
                }
                case PlanarRobot::Type::MESH:
                {
                    std::vector<Eigen::Vector2d> points;
                    for (const Eigen::Vector3d &v : robot.mesh.vertices)
                        points.push_back(v.head<2>());
                    return {{convexHull(points), 0.0}, bvhModel(robot.mesh)};
                }
            }
            throw std::invalid_argument("unknown robot type");
        }
    }  // namespace

    PlanarBody PlanarWorld::body(const PlanarRobot &robot)
    {
        PlanarBody placed = shapedBody(robot);
        placed.geometry->computeLocalAABB();  // once: queries only read it (detail::PlacedGeometry)
        return placed;
    }

    bool PlanarWorld::collides(const PlanarBody &body, double x, double y, double yaw) const
    {
        return distance(body, x, y, yaw, 0.0) <= 0.0;
    }

    double PlanarWorld::distance(const PlanarBody &body, double x, double y, double yaw, double cutoff) const
    {
        const ConvexPiece robot = body.footprint.transformed(x, y, yaw);
        const auto [low, high] = robot.bounds();
        double best = std::numeric_limits<double>::infinity();
        for (const Piece &piece : pieces_)
        {
            // The bounding-box gap is a lower bound on the distance: skip pieces that cannot be nearer.
            const double gap = (piece.low - high).cwiseMax(low - piece.high).cwiseMax(0.0).norm();
            if (gap >= std::min(best, cutoff) && gap > 0.0)
                continue;
            best = std::min(best, std::max(0.0, convexPieceDistance(robot, piece.shape) - kRoundingGuard));
            if (best <= 0.0)
                return 0.0;
        }
        if (!meshes_.empty())
            best = std::min(best, meshDistance(body, x, y, yaw, cutoff));
        return best;
    }

    double PlanarWorld::meshDistance(const PlanarBody &body, double x, double y, double yaw, double cutoff) const
    {
        detail::PlacedGeometry object(body.geometry, planarTransform(x, y, yaw));
        fcl::DefaultCollisionData<double> collision;
        manager_->collide(&object, &collision, fcl::DefaultCollisionFunction);
        if (collision.result.isCollision())
            return 0.0;
        if (!(cutoff > 0.0))
            return std::numeric_limits<double>::infinity();  // only contact was asked about
        fcl::DefaultDistanceData<double> data;
        manager_->distance(&object, &data, fcl::DefaultDistanceFunction);
        return std::max(0.0, data.result.min_distance);
    }
}  // namespace ompl_ext::collision
