#include "ArmReference.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/narrowphase/collision.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace ompl_ext::reference
{
    namespace
    {
        Eigen::Isometry3d toEigen(const urdf::Pose &pose)
        {
            Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
            out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
            out.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                               .toRotationMatrix();
            return out;
        }

        Eigen::Isometry3d yamlPose(const YAML::Node &node)
        {
            const auto p = node["position"].as<std::vector<double>>();
            const auto q = node["orientation"].as<std::vector<double>>();
            Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
            out.translation() = Eigen::Vector3d(p.at(0), p.at(1), p.at(2));
            out.linear() = Eigen::Quaterniond(q.at(3), q.at(0), q.at(1), q.at(2)).normalized().toRotationMatrix();
            return out;
        }

        struct LinkFrame
        {
            std::string name;
            int parent{-1};
            Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};
            Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
            int joint{-1};  // index into the configuration, -1 for a fixed joint or the root
        };

        struct RobotSphere
        {
            int link;
            Eigen::Vector3d center;
            std::unique_ptr<fcl::CollisionObjectd> object;
        };
    }  // namespace

    struct ArmReference::Impl
    {
        std::vector<LinkFrame> links;  // parents first
        std::vector<RobotSphere> spheres;
        std::vector<std::pair<std::size_t, std::size_t>> selfPairs;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
        fcl::DynamicAABBTreeCollisionManagerd scene;
        std::size_t dimension{0};

        void place(const double *q) const
        {
            std::vector<Eigen::Isometry3d> poses(links.size(), Eigen::Isometry3d::Identity());
            for (std::size_t i = 0; i < links.size(); ++i)
            {
                if (links[i].parent < 0)
                    continue;
                poses[i] = poses[static_cast<std::size_t>(links[i].parent)] * links[i].origin;
                if (links[i].joint >= 0)
                    poses[i] = poses[i] * Eigen::AngleAxisd(q[links[i].joint], links[i].axis);
            }
            for (const RobotSphere &s : spheres)
            {
                s.object->setTransform(
                    Eigen::Isometry3d(Eigen::Translation3d(poses[static_cast<std::size_t>(s.link)] * s.center)));
                s.object->computeAABB();
            }
        }
    };

    ArmReference::ArmReference(const std::string &urdfFile, const std::string &srdfFile, const std::string &sceneFile,
                               std::vector<std::string> jointNames)
      : impl_(std::make_unique<Impl>())
    {
        const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdfFile);
        if (!model)
            throw std::runtime_error("reference: urdfdom cannot read " + urdfFile);
        impl_->dimension = jointNames.size();
        // Breadth-first from the root, so every parent comes before its children.
        std::vector<urdf::LinkConstSharedPtr> queue{model->getRoot()};
        std::map<std::string, int> index;
        for (std::size_t i = 0; i < queue.size(); ++i)
        {
            const urdf::LinkConstSharedPtr &link = queue[i];
            LinkFrame frame;
            frame.name = link->name;
            if (const urdf::JointConstSharedPtr joint = link->parent_joint)
            {
                frame.parent = index.at(joint->parent_link_name);
                frame.origin = toEigen(joint->parent_to_joint_origin_transform);
                frame.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
                if (joint->type == urdf::Joint::REVOLUTE)
                {
                    const auto it = std::find(jointNames.begin(), jointNames.end(), joint->name);
                    if (it == jointNames.end())
                        throw std::runtime_error("reference: joint " + joint->name + " has no configuration value");
                    frame.joint = static_cast<int>(it - jointNames.begin());
                }
                else if (joint->type != urdf::Joint::FIXED)
                    throw std::runtime_error("reference: joint " + joint->name + " is neither revolute nor fixed");
            }
            index[link->name] = static_cast<int>(impl_->links.size());
            impl_->links.push_back(frame);
            for (const urdf::CollisionSharedPtr &collision : link->collision_array)
            {
                if (!collision->geometry || collision->geometry->type != urdf::Geometry::SPHERE)
                    throw std::runtime_error("reference: link " + link->name + " has geometry other than spheres");
                const double radius = std::static_pointer_cast<urdf::Sphere>(collision->geometry)->radius;
                RobotSphere sphere;
                sphere.link = index[link->name];
                sphere.center = toEigen(collision->origin).translation();
                sphere.object = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(radius));
                impl_->spheres.push_back(std::move(sphere));
            }
            for (const urdf::LinkSharedPtr &child : link->child_links)
                queue.push_back(child);
        }

        std::set<std::pair<std::string, std::string>> disabled;
        tinyxml2::XMLDocument srdf;
        if (srdf.LoadFile(srdfFile.c_str()) != tinyxml2::XML_SUCCESS || srdf.RootElement() == nullptr)
            throw std::runtime_error("reference: cannot read " + srdfFile);
        for (const tinyxml2::XMLElement *e = srdf.RootElement()->FirstChildElement("disable_collisions"); e != nullptr;
             e = e->NextSiblingElement("disable_collisions"))
        {
            const std::string a = e->Attribute("link1"), b = e->Attribute("link2");
            disabled.insert({a, b});
            disabled.insert({b, a});
        }
        for (std::size_t s = 0; s < impl_->spheres.size(); ++s)
            for (std::size_t t = s + 1; t < impl_->spheres.size(); ++t)
            {
                const std::string &a = impl_->links[static_cast<std::size_t>(impl_->spheres[s].link)].name;
                const std::string &b = impl_->links[static_cast<std::size_t>(impl_->spheres[t].link)].name;
                if (a != b && disabled.count({a, b}) == 0)
                    impl_->selfPairs.emplace_back(s, t);
            }

        const YAML::Node root = YAML::LoadFile(sceneFile);
        for (const YAML::Node &object : root["world"]["collision_objects"])
        {
            const Eigen::Isometry3d base = object["pose"] ? yamlPose(object["pose"]) : Eigen::Isometry3d::Identity();
            for (std::size_t k = 0; k < object["primitives"].size(); ++k)
            {
                const YAML::Node primitive = object["primitives"][k];
                const auto type = primitive["type"].as<std::string>();
                const auto d = primitive["dimensions"].as<std::vector<double>>();
                std::shared_ptr<fcl::CollisionGeometryd> shape;
                if (type == "box")
                    shape = std::make_shared<fcl::Boxd>(d.at(0), d.at(1), d.at(2));
                else if (type == "cylinder")
                    shape = std::make_shared<fcl::Cylinderd>(d.at(1), d.at(0));  // MoveIt: height, radius
                else if (type == "sphere")
                    shape = std::make_shared<fcl::Sphered>(d.at(0));
                else
                    throw std::runtime_error("reference: primitive type " + type + " in " + sceneFile);
                auto placed =
                    std::make_unique<fcl::CollisionObjectd>(shape, base * yamlPose(object["primitive_poses"][k]));
                placed->computeAABB();
                impl_->obstacles.push_back(std::move(placed));
            }
        }
        for (const auto &o : impl_->obstacles)
            impl_->scene.registerObject(o.get());
        impl_->scene.setup();
    }

    ArmReference::~ArmReference() = default;

    bool ArmReference::collides(const double *q) const
    {
        impl_->place(q);
        for (const RobotSphere &s : impl_->spheres)
        {
            fcl::DefaultCollisionData<double> data;
            impl_->scene.collide(s.object.get(), &data, fcl::DefaultCollisionFunction<double>);
            if (data.result.isCollision())
                return true;
        }
        for (const auto &[s, t] : impl_->selfPairs)
        {
            if (!impl_->spheres[s].object->getAABB().overlap(impl_->spheres[t].object->getAABB()))
                continue;
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            if (fcl::collide(impl_->spheres[s].object.get(), impl_->spheres[t].object.get(), request, result) > 0)
                return true;
        }
        return false;
    }

    unsigned int ArmReference::collidingSamples(const std::vector<std::vector<double>> &waypoints,
                                                double samplesPerUnit) const
    {
        unsigned int colliding = 0;
        std::vector<double> q(impl_->dimension);
        for (std::size_t w = 0; w < waypoints.size(); ++w)
        {
            if (w == 0)
            {
                colliding += collides(waypoints[0].data());
                continue;
            }
            const std::vector<double> &a = waypoints[w - 1], &b = waypoints[w];
            double length = 0.0;
            for (std::size_t j = 0; j < q.size(); ++j)
                length += (b[j] - a[j]) * (b[j] - a[j]);
            const auto steps = static_cast<unsigned int>(std::ceil(std::sqrt(length) * samplesPerUnit));
            for (unsigned int s = 1; s <= std::max(1u, steps); ++s)
            {
                const double t = static_cast<double>(s) / std::max(1u, steps);
                for (std::size_t j = 0; j < q.size(); ++j)
                    q[j] = a[j] + t * (b[j] - a[j]);
                colliding += collides(q.data());
            }
        }
        return colliding;
    }
}  // namespace ompl_ext::reference
