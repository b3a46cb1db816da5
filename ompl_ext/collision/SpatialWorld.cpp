#include "ompl_ext/collision/SpatialWorld.h"

#include "PlacedGeometry.h"

#include "ompl_ext/collision/BvhModel.h"

#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/sphere.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_ext::collision
{
    namespace
    {
        /** True if \e p (world frame) is inside or on the cuboid of side lengths \e size at \e pose. */
        bool insideCuboid(const Eigen::Vector3d &p, const Eigen::Isometry3d &pose, const Eigen::Vector3d &size)
        {
            const Eigen::Vector3d local = pose.inverse() * p;
            return (local.cwiseAbs().array() <= 0.5 * size.array()).all();
        }

        Eigen::Isometry3d cuboidPose(const Cuboid &cuboid)
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.linear() = cuboid.orientation.toRotationMatrix();
            pose.translation() = cuboid.center;
            return pose;
        }
    }  // namespace

    SpatialWorld::SpatialWorld() : manager_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>())
    {
    }

    SpatialWorld::~SpatialWorld() = default;

    void SpatialWorld::add(const SpatialObstacle &obstacle)
    {
        std::shared_ptr<fcl::CollisionGeometryd> geometry;
        fcl::Transform3d placement = fcl::Transform3d::Identity();
        if (const auto *cuboid = std::get_if<Cuboid>(&obstacle))
        {
            if (!(cuboid->size.array() > 0.0).all() || !cuboid->size.allFinite() || !cuboid->center.allFinite() ||
                !cuboid->orientation.coeffs().allFinite() || std::abs(cuboid->orientation.norm() - 1.0) > 1e-9)
                throw std::invalid_argument(
                    "box obstacle needs a finite centre, a positive size and a unit-quaternion orientation");
            geometry = bvhModel(surfaceMesh(*cuboid));
        }
        else if (const auto *sphere = std::get_if<Sphere>(&obstacle))
        {
            if (!(sphere->radius > 0.0) || !std::isfinite(sphere->radius) || !sphere->center.allFinite())
                throw std::invalid_argument("sphere obstacle needs a finite centre and a positive radius");
            geometry = std::make_shared<fcl::Sphered>(sphere->radius);
            placement.translation() = sphere->center;
        }
        else
            geometry = bvhModel(std::get<TriangleMesh>(obstacle));
        auto object = std::make_unique<fcl::CollisionObjectd>(geometry, placement);
        object->computeAABB();
        manager_->registerObject(object.get());
        manager_->setup();
        objects_.push_back(std::move(object));
        obstacles_.push_back(obstacle);
    }

    SpatialBody SpatialWorld::body(const SpatialRobot &robot)
    {
        SpatialBody body;
        body.type = robot.type;
        body.radius = robot.radius;
        body.size = robot.size;
        switch (robot.type)
        {
            case SpatialRobot::Type::POINT:
                body.geometry = std::make_shared<fcl::Sphered>(0.0);
                break;
            case SpatialRobot::Type::SPHERE:
                body.geometry = std::make_shared<fcl::Sphered>(robot.radius);
                break;
            case SpatialRobot::Type::BOX:
                body.geometry = bvhModel(surfaceMesh(Cuboid{Eigen::Vector3d::Zero(), robot.size}));
                break;
            case SpatialRobot::Type::MESH:
                body.geometry = bvhModel(robot.mesh);
                break;
        }
        body.geometry->computeLocalAABB();  // once: queries only read it (detail::PlacedGeometry)
        return body;
    }

    bool SpatialWorld::containmentContact(const SpatialBody &body, const Eigen::Isometry3d &pose) const
    {
        const Eigen::Vector3d origin = pose.translation();
        for (const SpatialObstacle &obstacle : obstacles_)
        {
            Eigen::Vector3d center;
            if (const auto *cuboid = std::get_if<Cuboid>(&obstacle))
            {
                if (insideCuboid(origin, cuboidPose(*cuboid), cuboid->size))
                    return true;
                center = cuboid->center;
            }
            else if (const auto *sphere = std::get_if<Sphere>(&obstacle))
            {
                if ((origin - sphere->center).norm() <= sphere->radius)
                    return true;
                center = sphere->center;
            }
            else
                continue;
            if (body.type == SpatialRobot::Type::BOX && insideCuboid(center, pose, body.size))
                return true;
            if (body.type == SpatialRobot::Type::SPHERE && (center - origin).norm() <= body.radius)
                return true;
        }
        return false;
    }

    bool SpatialWorld::collides(const SpatialBody &body, const Eigen::Isometry3d &pose) const
    {
        return distance(body, pose, 0.0) <= 0.0;
    }

    double SpatialWorld::distance(const SpatialBody &body, const Eigen::Isometry3d &pose, double cutoff) const
    {
        if (objects_.empty())
            return std::numeric_limits<double>::infinity();
        if (containmentContact(body, pose))
            return 0.0;
        detail::PlacedGeometry object(body.geometry, fcl::Transform3d(pose.matrix()));
        fcl::DefaultCollisionData<double> collision;
        manager_->collide(&object, &collision, fcl::DefaultCollisionFunction);
        if (collision.result.isCollision())
            return 0.0;
        if (!(cutoff > 0.0))
            return std::numeric_limits<double>::infinity();
        fcl::DefaultDistanceData<double> data;
        manager_->distance(&object, &data, fcl::DefaultDistanceFunction);
        return std::max(0.0, data.result.min_distance - kRoundingGuard);
    }
}  // namespace ompl_ext::collision
