#include "ompl_ext/collision/PlanarWorld.h"

#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <limits>
#include <stdexcept>

namespace ompl_ext::collision
{
    namespace
    {
        /** Height of the extruded obstacles; the robot is centred at z = 0 and thinner. */
        constexpr double kObstacleHeight = 2.0;
        constexpr double kRobotHeight = 1.0;

        fcl::Transform3d planarTransform(double x, double y, double yaw)
        {
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.translation() = fcl::Vector3d(x, y, 0.0);
            tf.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            return tf;
        }

        std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> meshModel(const TriangleMesh &mesh)
        {
            if (mesh.triangles.empty())
                throw std::invalid_argument("mesh '" + mesh.source + "' has no triangles");
            auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            std::vector<fcl::Triangle> triangles;
            for (const auto &t : mesh.triangles)
                triangles.emplace_back(t[0], t[1], t[2]);
            model->beginModel();
            model->addSubModel(mesh.vertices, triangles);
            model->endModel();
            return model;
        }

        /** A triangle extruded to z in [-h/2, h/2], as a convex solid. */
        std::shared_ptr<fcl::Convexd> prism(const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                                            const Eigen::Vector2d &c)
        {
            const double h = 0.5 * kObstacleHeight;
            auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(std::vector<fcl::Vector3d>{
                {a.x(), a.y(), -h}, {b.x(), b.y(), -h}, {c.x(), c.y(), -h},
                {a.x(), a.y(), h}, {b.x(), b.y(), h}, {c.x(), c.y(), h}});
            // Faces as (count, indices...), outward normals for a counter-clockwise triangle.
            auto faces = std::make_shared<std::vector<int>>(std::vector<int>{
                3, 0, 2, 1, 3, 3, 4, 5, 4, 0, 1, 4, 3, 4, 1, 2, 5, 4, 4, 2, 0, 3, 5});
            return std::make_shared<fcl::Convexd>(vertices, 5, faces);
        }
    }  // namespace

    PlanarWorld::PlanarWorld() : manager_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>())
    {
    }

    PlanarWorld::~PlanarWorld() = default;

    void PlanarWorld::add(const PlanarObstacle &obstacle)
    {
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> added;
        if (const auto *box = std::get_if<Box>(&obstacle))
        {
            if (!(box->size.x() > 0.0 && box->size.y() > 0.0) || !box->center.allFinite() ||
                !std::isfinite(box->yaw))
                throw std::invalid_argument("box obstacle needs a finite centre and yaw and a positive size");
            auto shape = std::make_shared<fcl::Boxd>(box->size.x(), box->size.y(), kObstacleHeight);
            added.push_back(std::make_unique<fcl::CollisionObjectd>(
                shape, planarTransform(box->center.x(), box->center.y(), box->yaw)));
        }
        else if (const auto *circle = std::get_if<Circle>(&obstacle))
        {
            if (!(circle->radius > 0.0) || !circle->center.allFinite())
                throw std::invalid_argument("circle obstacle needs a finite centre and a positive radius");
            auto shape = std::make_shared<fcl::Cylinderd>(circle->radius, kObstacleHeight);
            added.push_back(std::make_unique<fcl::CollisionObjectd>(
                shape, planarTransform(circle->center.x(), circle->center.y(), 0.0)));
        }
        else if (const auto *polygon = std::get_if<Polygon>(&obstacle))
        {
            const std::vector<Eigen::Vector2d> v = counterClockwise(*polygon);
            for (const auto &t : triangulate(*polygon))
                added.push_back(std::make_unique<fcl::CollisionObjectd>(prism(v[t[0]], v[t[1]], v[t[2]]),
                                                                        fcl::Transform3d::Identity()));
        }
        else
        {
            const auto &mesh = std::get<TriangleMesh>(obstacle);
            added.push_back(std::make_unique<fcl::CollisionObjectd>(meshModel(mesh), fcl::Transform3d::Identity()));
        }
        for (auto &object : added)
        {
            object->computeAABB();
            manager_->registerObject(object.get());
            objects_.push_back(std::move(object));
        }
        manager_->setup();
        obstacles_.push_back(obstacle);
    }

    bool PlanarWorld::hasOnlyPrimitiveObstacles() const
    {
        for (const PlanarObstacle &o : obstacles_)
            if (std::holds_alternative<TriangleMesh>(o))
                return false;
        return true;
    }

    std::shared_ptr<fcl::CollisionGeometryd> PlanarWorld::robotGeometry(const PlanarRobot &robot)
    {
        switch (robot.type)
        {
            case PlanarRobot::Type::POINT:
                return std::make_shared<fcl::Sphered>(0.0);
            case PlanarRobot::Type::DISC:
                return std::make_shared<fcl::Cylinderd>(robot.radius, kRobotHeight);
            case PlanarRobot::Type::BOX:
                return std::make_shared<fcl::Boxd>(robot.size.x(), robot.size.y(), kRobotHeight);
            case PlanarRobot::Type::MESH:
                return meshModel(robot.mesh);
        }
        throw std::invalid_argument("unknown robot type");
    }

    bool PlanarWorld::collides(const std::shared_ptr<fcl::CollisionGeometryd> &robot, double x, double y,
                               double yaw) const
    {
        if (objects_.empty())
            return false;
        fcl::CollisionObjectd object(robot, planarTransform(x, y, yaw));
        object.computeAABB();
        fcl::DefaultCollisionData<double> data;
        manager_->collide(&object, &data, fcl::DefaultCollisionFunction);
        return data.result.isCollision();
    }

    double PlanarWorld::clearance(const std::shared_ptr<fcl::CollisionGeometryd> &robot, double x, double y,
                                  double yaw) const
    {
        if (objects_.empty())
            return std::numeric_limits<double>::infinity();
        if (collides(robot, x, y, yaw))
            return 0.0;
        fcl::CollisionObjectd object(robot, planarTransform(x, y, yaw));
        object.computeAABB();
        fcl::DefaultDistanceData<double> data;
        data.request.gjk_solver_type = fcl::GST_INDEP;
        manager_->distance(&object, &data, fcl::DefaultDistanceFunction);
        return data.result.min_distance;
    }
}  // namespace ompl_ext::collision
