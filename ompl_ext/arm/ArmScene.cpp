#include "ompl_ext/arm/ArmScene.h"

#include "YamlKeys.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_ext::arm
{
    using environment::EnvironmentError;

    namespace
    {

        ScenePrimitive primitive(const detail::YamlKeys &keys, const YAML::Node &node, const std::string &key)
        {
            ScenePrimitive out;
            const YAML::Node type = keys.child(node, "type", key + ".type");
            const std::string name = type.IsScalar() ? type.Scalar() : "";
            const YAML::Node dimensions = keys.child(node, "dimensions", key + ".dimensions");
            const std::string dkey = key + ".dimensions";
            std::vector<double> d;
            if (name == "box")
            {
                out.shape = ScenePrimitive::Shape::BOX;
                d = keys.numbers(dimensions, 3, dkey);
                out.halfExtents = 0.5 * Eigen::Vector3d(d[0], d[1], d[2]);
            }
            else if (name == "cylinder")
            {
                out.shape = ScenePrimitive::Shape::CYLINDER;
                d = keys.numbers(dimensions, 2, dkey);
                out.halfHeight = 0.5 * d[0];
                out.radius = d[1];
            }
            else if (name == "sphere")
            {
                out.shape = ScenePrimitive::Shape::SPHERE;
                d = keys.numbers(dimensions, 1, dkey);
                out.radius = d[0];
            }
            else
                keys.fail(type, key + ".type", "'" + name + "' is not box, cylinder or sphere");
            for (double value : d)
                if (!(value > 0.0))
                    keys.fail(dimensions, dkey, "must be positive");
            return out;
        }
    }  // namespace

    double ScenePrimitive::signedDistance(const Eigen::Vector3d &point) const
    {
        const Eigen::Vector3d local = pose.inverse() * point;
        switch (shape)
        {
            case Shape::BOX:
            {
                const Eigen::Vector3d d = local.cwiseAbs() - halfExtents;
                return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
            }
            case Shape::CYLINDER:
            {
                const Eigen::Vector2d d(local.head<2>().norm() - radius, std::abs(local.z()) - halfHeight);
                return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
            }
            case Shape::SPHERE:
                return local.norm() - radius;
        }
        return 0.0;
    }

    ArmScene::ArmScene(std::vector<ScenePrimitive> primitives) : primitives_(std::move(primitives))
    {
        for (const ScenePrimitive &p : primitives_)
        {
            Frame f{};
            f.shape = p.shape;
            const Eigen::Matrix<double, 3, 4> m = p.pose.inverse().matrix().topRows<3>();
            for (int r = 0; r < 3; ++r)
                for (int k = 0; k < 4; ++k)
                    f.m[4 * r + k] = m(r, k);
            switch (p.shape)
            {
                case ScenePrimitive::Shape::BOX:
                    f.a = p.halfExtents.x();
                    f.b = p.halfExtents.y();
                    f.c = p.halfExtents.z();
                    f.bound = p.halfExtents.norm();
                    break;
                case ScenePrimitive::Shape::CYLINDER:
                    f.a = p.radius;
                    f.c = p.halfHeight;
                    f.bound = std::hypot(p.radius, p.halfHeight);
                    break;
                case ScenePrimitive::Shape::SPHERE:
                    f.a = p.radius;
                    f.bound = p.radius;
                    break;
            }
            frames_.push_back(f);
        }
    }

    std::shared_ptr<ArmScene> ArmScene::fromMoveItScene(const std::string &file)
    {
        const detail::YamlKeys keys(file);
        const YAML::Node root = keys.load();
        const YAML::Node objects =
            keys.sequence(keys.child(root, "world", "world"), "collision_objects", "world.collision_objects");
        std::vector<ScenePrimitive> primitives;
        for (std::size_t i = 0; i < objects.size(); ++i)
        {
            const YAML::Node object = objects[i];
            const std::string key = "world.collision_objects[" + std::to_string(i) + "]";
            const YAML::Node id = keys.child(object, "id", key + ".id");
            const Eigen::Isometry3d base =
                object["pose"] ? keys.pose(object["pose"], key + ".pose") : Eigen::Isometry3d::Identity();
            const YAML::Node shapes = keys.sequence(object, "primitives", key + ".primitives");
            const YAML::Node poses = keys.sequence(object, "primitive_poses", key + ".primitive_poses");
            if (poses.size() != shapes.size())
                keys.fail(poses, key + ".primitive_poses", "needs one pose per primitive");
            for (std::size_t k = 0; k < shapes.size(); ++k)
            {
                const std::string index = "[" + std::to_string(k) + "]";
                ScenePrimitive p = primitive(keys, shapes[k], key + ".primitives" + index);
                p.id = id.IsScalar() ? id.Scalar() : key;
                p.pose = base * keys.pose(poses[k], key + ".primitive_poses" + index);
                primitives.push_back(p);
            }
        }
        return std::make_shared<ArmScene>(std::move(primitives));
    }

    void ArmScene::sphereClearances(const SphereCenters &c, const Eigen::ArrayXd &radii, Eigen::ArrayXd &out) const
    {
        out.setConstant(c.x.size(), std::numeric_limits<double>::infinity());
        for (std::size_t i = 0; i < primitives_.size(); ++i)
            for (Eigen::Index s = 0; s < c.x.size(); ++s)
                out(s) = std::min(out(s), signedDistance(i, c.x(s), c.y(s), c.z(s)) - radii(s));
    }
}  // namespace ompl_ext::arm
