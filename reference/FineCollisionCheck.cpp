#include "FineCollisionCheck.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_ext/spaces/SphereStateSpace.h"

#include <cmath>

namespace ompl_ext::reference
{
    namespace
    {
        namespace ob = ompl::base;
        namespace og = ompl::geometric;
        namespace oc = ompl_ext::collision;

        fcl::Transform3d planar(double x, double y, double yaw)
        {
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.translation() = fcl::Vector3d(x, y, 0.0);
            tf.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            return tf;
        }

        std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh(const oc::TriangleMesh &mesh)
        {
            auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            std::vector<fcl::Triangle> triangles;
            for (const auto &t : mesh.triangles)
                triangles.emplace_back(t[0], t[1], t[2]);
            model->beginModel();
            model->addSubModel(mesh.vertices, triangles);
            model->endModel();
            return model;
        }

        /** A triangle extruded to z in [-1, 1] as a convex solid (counter-clockwise a, b, c). */
        std::shared_ptr<fcl::Convexd> prism(const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                                            const Eigen::Vector2d &c)
        {
            auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(std::vector<fcl::Vector3d>{{a.x(), a.y(), -1},
                                                                                                    {b.x(), b.y(), -1},
                                                                                                    {c.x(), c.y(), -1},
                                                                                                    {a.x(), a.y(), 1},
                                                                                                    {b.x(), b.y(), 1},
                                                                                                    {c.x(), c.y(), 1}});
            auto faces = std::make_shared<std::vector<int>>(
                std::vector<int>{3, 0, 2, 1, 3, 3, 4, 5, 4, 0, 1, 4, 3, 4, 1, 2, 5, 4, 4, 2, 0, 3, 5});
            return std::make_shared<fcl::Convexd>(vertices, 5, faces);
        }
    }  // namespace

    FineCollisionCheck::FineCollisionCheck(const environment::Environment &env, ob::SpaceInformationPtr si,
                                           unsigned int samplesPerSegment)
      : env_(env), si_(std::move(si)), samplesPerSegment_(samplesPerSegment)
    {
        if (env_.spaceType == environment::SpaceType::S2)
            return;
        if (env_.spaceType == environment::SpaceType::SE3)
        {
            addSpatialGeometry();
            return;
        }
        for (const oc::PlanarObstacle &o : env_.obstacles)
        {
            if (const auto *box = std::get_if<oc::Box>(&o))
                obstacles_.push_back(std::make_unique<fcl::CollisionObjectd>(
                    std::make_shared<fcl::Boxd>(box->size.x(), box->size.y(), 2.0),
                    planar(box->center.x(), box->center.y(), box->yaw)));
            else if (const auto *circle = std::get_if<oc::Circle>(&o))
                obstacles_.push_back(
                    std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Cylinderd>(circle->radius, 2.0),
                                                            planar(circle->center.x(), circle->center.y(), 0)));
            else if (const auto *polygon = std::get_if<oc::Polygon>(&o))
            {
                const auto v = oc::counterClockwise(*polygon);
                for (const auto &t : oc::triangulate(*polygon))
                    obstacles_.push_back(std::make_unique<fcl::CollisionObjectd>(prism(v[t[0]], v[t[1]], v[t[2]]),
                                                                                 fcl::Transform3d::Identity()));
            }
            else
                obstacles_.push_back(std::make_unique<fcl::CollisionObjectd>(bvh(std::get<oc::TriangleMesh>(o)),
                                                                             fcl::Transform3d::Identity()));
        }
        switch (env_.robot.type)
        {
            case oc::PlanarRobot::Type::POINT:
                robot_ = std::make_shared<fcl::Sphered>(1e-12);
                break;
            case oc::PlanarRobot::Type::DISC:
                robot_ = std::make_shared<fcl::Cylinderd>(env_.robot.radius, 1.0);
                break;
            case oc::PlanarRobot::Type::BOX:
                robot_ = std::make_shared<fcl::Boxd>(env_.robot.size.x(), env_.robot.size.y(), 1.0);
                break;
            case oc::PlanarRobot::Type::MESH:
                robot_ = bvh(env_.robot.mesh);
                break;
        }
    }

    void FineCollisionCheck::addSpatialGeometry()
    {
        for (const oc::SpatialObstacle &o : env_.spatial.obstacles)
        {
            if (const auto *box = std::get_if<oc::Cuboid>(&o))
            {
                fcl::Transform3d tf = fcl::Transform3d::Identity();
                tf.linear() = box->orientation.toRotationMatrix();
                tf.translation() = box->center;
                obstacles_.push_back(
                    std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(box->size), tf));
            }
            else if (const auto *sphere = std::get_if<oc::Sphere>(&o))
            {
                fcl::Transform3d tf = fcl::Transform3d::Identity();
                tf.translation() = sphere->center;
                obstacles_.push_back(
                    std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(sphere->radius), tf));
            }
            else
                obstacles_.push_back(std::make_unique<fcl::CollisionObjectd>(bvh(std::get<oc::TriangleMesh>(o)),
                                                                             fcl::Transform3d::Identity()));
        }
        const oc::SpatialRobot &robot = env_.spatial.robot;
        switch (robot.type)
        {
            case oc::SpatialRobot::Type::POINT:
                robot_ = std::make_shared<fcl::Sphered>(1e-12);
                break;
            case oc::SpatialRobot::Type::SPHERE:
                robot_ = std::make_shared<fcl::Sphered>(robot.radius);
                break;
            case oc::SpatialRobot::Type::BOX:
                robot_ = std::make_shared<fcl::Boxd>(robot.size);
                break;
            case oc::SpatialRobot::Type::MESH:
                robot_ = bvh(robot.mesh);
                break;
        }
    }

    fcl::Transform3d FineCollisionCheck::transform(const ob::State *state) const
    {
        if (env_.spaceType == environment::SpaceType::SE3)
        {
            const auto *s = state->as<ob::SE3StateSpace::StateType>();
            const auto &q = s->rotation();
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
            tf.translation() = fcl::Vector3d(s->getX(), s->getY(), s->getZ());
            return tf;
        }
        if (dynamic_cast<const ob::SE2StateSpace *>(si_->getStateSpace().get()) != nullptr)
        {
            const auto *s = state->as<ob::SE2StateSpace::StateType>();
            return planar(s->getX(), s->getY(), s->getYaw());
        }
        const auto *s = state->as<ob::RealVectorStateSpace::StateType>();
        return planar(s->values[0], s->values[1], 0.0);
    }

    bool FineCollisionCheck::inBounds(const ob::State *state) const
    {
        // Written out here, not through the library's satisfiesPoseBounds, so that the re-check shares no code.
        if (env_.spaceType == environment::SpaceType::SE3)
        {
            const auto *s = state->as<ob::SE3StateSpace::StateType>();
            const auto &q = s->rotation();
            const ob::RealVectorBounds &b = si_->getStateSpace()->as<ob::SE3StateSpace>()->getBounds();
            const double position[3] = {s->getX(), s->getY(), s->getZ()};
            for (int i = 0; i < 3; ++i)
                if (!(position[i] >= b.low[i] && position[i] <= b.high[i]))
                    return false;
            return std::abs(std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z) - 1.0) <= 1e-9;
        }
        if (const auto *se2 = dynamic_cast<const ob::SE2StateSpace *>(si_->getStateSpace().get()))
        {
            const auto *s = state->as<ob::SE2StateSpace::StateType>();
            const ob::RealVectorBounds &b = se2->getBounds();
            return s->getX() >= b.low[0] && s->getX() <= b.high[0] && s->getY() >= b.low[1] && s->getY() <= b.high[1] &&
                   std::isfinite(s->getYaw());
        }
        return si_->satisfiesBounds(state);
    }

    bool FineCollisionCheck::stateIsFree(const ob::State *state) const
    {
        if (!inBounds(state))
            return false;
        if (env_.spaceType == environment::SpaceType::S2)
        {
            const auto *s = state->as<spaces::SphereStateSpace::StateType>();
            const Eigen::Vector3d p(s->x(), s->y(), s->z());
            for (const oc::SphericalCap &cap : env_.caps)
                if (!(std::acos(std::clamp(p.normalized().dot(cap.center.normalized()), -1.0, 1.0)) >
                      cap.angularRadius + env_.bodyRadius))
                    return false;
            return true;
        }
        const fcl::CollisionObjectd robot(robot_, transform(state));
        for (const auto &obstacle : obstacles_)
        {
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            if (fcl::collide(&robot, obstacle.get(), request, result) > 0)
                return false;
        }
        return true;
    }

    unsigned int FineCollisionCheck::collidingPaths(const std::vector<og::PathGeometric> &paths) const
    {
        unsigned int colliding = 0;
        for (const og::PathGeometric &path : paths)
            colliding += pathIsFree(path) ? 0 : 1;
        return colliding;
    }

    bool FineCollisionCheck::pathIsFree(const og::PathGeometric &path) const
    {
        ob::State *x = si_->allocState();
        bool free = path.getStateCount() > 0 && stateIsFree(path.getState(0));
        for (std::size_t i = 0; free && i + 1 < path.getStateCount(); ++i)
        {
            const unsigned int samples =
                samplesPerSegment_ * si_->getStateSpace()->validSegmentCount(path.getState(i), path.getState(i + 1));
            // The end state itself, not interpolate(…, 1), which on SO(2) can return +π for -π.
            for (unsigned int k = 1; free && k < samples; ++k)
            {
                si_->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1),
                                                  static_cast<double>(k) / samples, x);
                free = stateIsFree(x);
            }
            free = free && stateIsFree(path.getState(i + 1));
        }
        si_->freeState(x);
        return free;
    }
}  // namespace ompl_ext::reference
