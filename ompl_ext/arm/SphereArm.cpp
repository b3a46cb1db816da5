#include "ompl_ext/arm/SphereArm.h"

#include "../environment/FileSupport.h"
#include "ompl_ext/environment/Environment.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace ompl_ext::arm
{
    using environment::EnvironmentError;

    namespace
    {
        /** The elements of one XML file, each error naming the file and the element's line. */
        class XmlFile
        {
        public:
            explicit XmlFile(std::string file) : file_(std::move(file))
            {
                const tinyxml2::XMLError status = document_.LoadFile(file_.c_str());
                if (status == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
                    status == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
                    status == tinyxml2::XML_ERROR_FILE_READ_ERROR)
                    throw EnvironmentError(file_, 0, "file", "cannot be read");
                if (status != tinyxml2::XML_SUCCESS)
                    throw EnvironmentError(file_, std::max(1, document_.ErrorLineNum()), "xml",
                                           document_.ErrorStr() != nullptr ? document_.ErrorStr() : "malformed XML");
            }

            const tinyxml2::XMLElement &robot() const
            {
                const tinyxml2::XMLElement *root = document_.RootElement();
                if (root == nullptr || std::string(root->Name()) != "robot")
                    throw EnvironmentError(file_, root != nullptr ? root->GetLineNum() : 1, "robot",
                                           "the root element must be <robot>");
                return *root;
            }

            [[noreturn]] void fail(const tinyxml2::XMLElement &element, const std::string &key,
                                   const std::string &problem) const
            {
                throw EnvironmentError(file_, element.GetLineNum(), key, problem);
            }

            std::string attribute(const tinyxml2::XMLElement &element, const char *name) const
            {
                const char *value = element.Attribute(name);
                if (value == nullptr)
                    fail(element, std::string(element.Name()) + "." + name, "missing");
                return value;
            }

            /** The \e count numbers of attribute \e name, or \e fallback where the attribute is absent. */
            std::vector<double> numbers(const tinyxml2::XMLElement &element, const char *name, std::size_t count,
                                        std::vector<double> fallback) const
            {
                const char *value = element.Attribute(name);
                if (value == nullptr)
                    return fallback;
                std::istringstream words(value);
                std::vector<double> out;
                for (std::string word; words >> word;)
                {
                    const std::optional<double> number = environment::detail::parseNumber(word);
                    if (!number || !std::isfinite(*number))
                        fail(element, std::string(element.Name()) + "." + name,
                             "'" + word + "' is not a finite number");
                    out.push_back(*number);
                }
                if (out.size() != count)
                    fail(element, std::string(element.Name()) + "." + name,
                         "needs " + std::to_string(count) + " numbers, has " + std::to_string(out.size()));
                return out;
            }

            /** The pose of an `<origin xyz rpy>` child of \e parent (identity if there is none). URDF's rpy are
                fixed-axis rotations about x, then y, then z. */
            Eigen::Isometry3d origin(const tinyxml2::XMLElement &parent) const
            {
                Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
                const tinyxml2::XMLElement *origin = parent.FirstChildElement("origin");
                if (origin == nullptr)
                    return pose;
                const std::vector<double> xyz = numbers(*origin, "xyz", 3, {0.0, 0.0, 0.0});
                const std::vector<double> rpy = numbers(*origin, "rpy", 3, {0.0, 0.0, 0.0});
                pose.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
                pose.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
                return pose;
            }

        private:
            std::string file_;
            tinyxml2::XMLDocument document_;
        };

        struct UrdfJoint
        {
            std::string parent, child;
            Eigen::Isometry3d origin;
            Eigen::Vector3d axis;
            int joint{-1};
        };
    }  // namespace

    std::shared_ptr<SphereArm> SphereArm::fromUrdf(const std::string &urdfFile, const std::string &srdfFile)
    {
        auto arm = std::make_shared<SphereArm>();
        const XmlFile urdf(urdfFile);
        const tinyxml2::XMLElement &robot = urdf.robot();

        // Links and their spheres, in file order.
        std::map<std::string, int> linkIndex;
        std::vector<std::string> names;
        std::vector<std::vector<std::pair<Eigen::Vector3d, double>>> spheres;
        for (const tinyxml2::XMLElement *link = robot.FirstChildElement("link"); link != nullptr;
             link = link->NextSiblingElement("link"))
        {
            const std::string name = urdf.attribute(*link, "name");
            if (!linkIndex.emplace(name, static_cast<int>(names.size())).second)
                urdf.fail(*link, "link.name", "link '" + name + "' is defined twice");
            names.push_back(name);
            spheres.emplace_back();
            for (const tinyxml2::XMLElement *collision = link->FirstChildElement("collision"); collision != nullptr;
                 collision = collision->NextSiblingElement("collision"))
            {
                const tinyxml2::XMLElement *geometry = collision->FirstChildElement("geometry");
                const tinyxml2::XMLElement *sphere =
                    geometry != nullptr ? geometry->FirstChildElement("sphere") : nullptr;
                if (sphere == nullptr)
                    urdf.fail(*collision, "collision.geometry",
                              "link '" + name + "': only <sphere> collision geometry is supported");
                const double radius = urdf.numbers(*sphere, "radius", 1, {})[0];
                if (!(radius > 0.0))
                    urdf.fail(*sphere, "sphere.radius", "must be positive");
                spheres.back().emplace_back(urdf.origin(*collision).translation(), radius);
            }
        }
        if (names.empty())
            urdf.fail(robot, "link", "the robot has no link");

        // Joints: each names its parent and child link.
        std::map<std::string, UrdfJoint> jointOfChild;
        for (const tinyxml2::XMLElement *joint = robot.FirstChildElement("joint"); joint != nullptr;
             joint = joint->NextSiblingElement("joint"))
        {
            const std::string name = urdf.attribute(*joint, "name");
            const std::string type = urdf.attribute(*joint, "type");
            if (type != "revolute" && type != "fixed")
                urdf.fail(*joint, "joint.type",
                          "joint '" + name + "' is '" + type + "'; only revolute and fixed joints are supported");
            const tinyxml2::XMLElement *parent = joint->FirstChildElement("parent");
            const tinyxml2::XMLElement *child = joint->FirstChildElement("child");
            if (parent == nullptr || child == nullptr)
                urdf.fail(*joint, parent == nullptr ? "joint.parent" : "joint.child", "joint '" + name + "' needs one");
            UrdfJoint parsed;
            parsed.parent = urdf.attribute(*parent, "link");
            parsed.child = urdf.attribute(*child, "link");
            for (const std::string *link : {&parsed.parent, &parsed.child})
                if (linkIndex.count(*link) == 0)
                    urdf.fail(*joint, "joint", "joint '" + name + "' names link '" + *link + "', which is not defined");
            parsed.origin = urdf.origin(*joint);
            if (type == "revolute")
            {
                const tinyxml2::XMLElement *axis = joint->FirstChildElement("axis");
                const std::vector<double> xyz = axis != nullptr ? urdf.numbers(*axis, "xyz", 3, {1.0, 0.0, 0.0}) :
                                                                  std::vector<double>{1.0, 0.0, 0.0};
                parsed.axis = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
                if (!(parsed.axis.norm() > 0.0))
                    urdf.fail(axis != nullptr ? *axis : *joint, "axis.xyz", "joint '" + name + "' has a zero axis");
                parsed.axis.normalize();
                const tinyxml2::XMLElement *limit = joint->FirstChildElement("limit");
                if (limit == nullptr)
                    urdf.fail(*joint, "joint.limit", "revolute joint '" + name + "' needs <limit lower upper>");
                Joint revolute{name, urdf.numbers(*limit, "lower", 1, {0.0})[0],
                               urdf.numbers(*limit, "upper", 1, {0.0})[0]};
                if (!(revolute.lower < revolute.upper))
                    urdf.fail(*limit, "limit", "joint '" + name + "': lower must be below upper");
                parsed.joint = static_cast<int>(arm->joints_.size());
                arm->joints_.push_back(revolute);
            }
            if (!jointOfChild.emplace(parsed.child, parsed).second)
                urdf.fail(*joint, "joint.child", "link '" + parsed.child + "' has two parent joints");
        }

        // Order the links root first, every parent before its children.
        std::vector<std::string> roots;
        for (const std::string &name : names)
            if (jointOfChild.count(name) == 0)
                roots.push_back(name);
        if (roots.size() != 1)
            urdf.fail(robot, "joint", "the links must form one tree; roots: " + std::to_string(roots.size()));
        std::vector<std::string> order{roots.front()};
        for (std::size_t i = 0; i < order.size(); ++i)
            for (const std::string &name : names)
            {
                const auto joint = jointOfChild.find(name);
                if (joint != jointOfChild.end() && joint->second.parent == order[i])
                    order.push_back(name);
            }
        if (order.size() != names.size())
            urdf.fail(robot, "joint", "the joints form a loop");
        std::map<std::string, int> ordered;
        for (const std::string &name : order)
        {
            const int index = static_cast<int>(arm->links_.size());
            ordered[name] = index;
            Link link;
            const auto joint = jointOfChild.find(name);
            if (joint != jointOfChild.end())
            {
                link.parent = ordered.at(joint->second.parent);
                link.origin = joint->second.origin;
                link.axis = joint->second.axis;
                link.joint = joint->second.joint;
            }
            arm->links_.push_back(link);
            arm->linkNames_.push_back(name);
            for (const auto &sphere : spheres[static_cast<std::size_t>(linkIndex.at(name))])
            {
                arm->sphereLink_.push_back(index);
                arm->localCenters_.conservativeResize(3, arm->localCenters_.cols() + 1);
                arm->localCenters_.col(arm->localCenters_.cols() - 1) = sphere.first;
                arm->radii_.conservativeResize(arm->radii_.size() + 1);
                arm->radii_(arm->radii_.size() - 1) = sphere.second;
            }
        }
        if (arm->sphereLink_.empty())
            urdf.fail(robot, "collision", "the robot has no collision sphere");

        // Self-collision: every pair of different links that the SRDF does not disable.
        std::set<std::pair<std::string, std::string>> disabled;
        if (!srdfFile.empty())
        {
            const XmlFile srdf(srdfFile);
            for (const tinyxml2::XMLElement *pair = srdf.robot().FirstChildElement("disable_collisions");
                 pair != nullptr; pair = pair->NextSiblingElement("disable_collisions"))
            {
                const std::string a = srdf.attribute(*pair, "link1");
                const std::string b = srdf.attribute(*pair, "link2");
                for (const std::string *link : {&a, &b})
                    if (ordered.count(*link) == 0)
                        srdf.fail(*pair, "disable_collisions", "link '" + *link + "' is not in " + urdfFile);
                disabled.emplace(std::min(a, b), std::max(a, b));
            }
        }
        const int count = static_cast<int>(arm->sphereLink_.size());
        for (int s = 0; s < count;)
        {
            LinkSpheres group;
            group.link = arm->sphereLink_[static_cast<std::size_t>(s)];
            group.first = s;
            while (s < count && arm->sphereLink_[static_cast<std::size_t>(s)] == group.link)
                ++s;
            group.count = s - group.first;
            group.center = arm->localCenters_.middleCols(group.first, group.count).rowwise().mean();
            for (int t = group.first; t < s; ++t)
                group.radius =
                    std::max(group.radius, (arm->localCenters_.col(t) - group.center).norm() + arm->radii_(t));
            arm->linkSpheres_.push_back(group);
        }
        for (std::size_t a = 0; a < arm->linkSpheres_.size(); ++a)
            for (std::size_t b = a + 1; b < arm->linkSpheres_.size(); ++b)
            {
                const std::string &first = arm->linkNames_[static_cast<std::size_t>(arm->linkSpheres_[a].link)];
                const std::string &second = arm->linkNames_[static_cast<std::size_t>(arm->linkSpheres_[b].link)];
                if (disabled.count({std::min(first, second), std::max(first, second)}) != 0)
                    continue;
                arm->selfLinkPairs_.emplace_back(static_cast<int>(a), static_cast<int>(b));
                const LinkSpheres &ga = arm->linkSpheres_[a], &gb = arm->linkSpheres_[b];
                for (int s = ga.first; s < ga.first + ga.count; ++s)
                    for (int t = gb.first; t < gb.first + gb.count; ++t)
                        arm->selfPairs_.emplace_back(s, t);
            }

        // r_js: walk from each sphere's link up to the root. Below joint j's own link, the sphere is at most the
        // summed offsets of the joints in between plus its offset in its link away from joint j's origin, which lies
        // on the axis; on joint j's own link its distance from the axis is exact.
        arm->sweepRadii_ = Eigen::MatrixXd::Zero(arm->dimension(), count);
        for (int s = 0; s < count; ++s)
        {
            const Eigen::Vector3d center = arm->localCenters_.col(s);
            double reach = center.norm();
            for (int link = arm->sphereLink_[s]; link >= 0; link = arm->links_[static_cast<std::size_t>(link)].parent)
            {
                const Link &l = arm->links_[static_cast<std::size_t>(link)];
                if (l.joint >= 0)
                {
                    const double radius =
                        link == arm->sphereLink_[s] ? (center - center.dot(l.axis) * l.axis).norm() : reach;
                    arm->sweepRadii_(l.joint, s) = radius;
                }
                reach += l.origin.translation().norm();
            }
        }
        return arm;
    }

    int SphereArm::jointIndex(const std::string &name) const
    {
        for (std::size_t j = 0; j < joints_.size(); ++j)
            if (joints_[j].name == name)
                return static_cast<int>(j);
        return -1;
    }

    std::vector<Eigen::Isometry3d> SphereArm::linkPoses(const double *q) const
    {
        std::vector<Eigen::Isometry3d> poses;
        linkPoses(q, poses);
        return poses;
    }

    void SphereArm::linkPoses(const double *q, std::vector<Eigen::Isometry3d> &poses) const
    {
        poses.resize(links_.size());
        for (std::size_t i = 0; i < links_.size(); ++i)
        {
            const Link &link = links_[i];
            if (link.parent < 0)
            {
                poses[i].setIdentity();
                continue;
            }
            poses[i] = poses[static_cast<std::size_t>(link.parent)] * link.origin;
            if (link.joint >= 0)
                poses[i].linear() = poses[i].linear() * Eigen::AngleAxisd(q[link.joint], link.axis).toRotationMatrix();
        }
    }

    void SphereArm::sphereCenters(const double *q, SphereCenters &out) const
    {
        SphereCenters links;
        sphereCenters(linkPoses(q), out, links);
    }

    void SphereArm::sphereCenters(const std::vector<Eigen::Isometry3d> &poses, SphereCenters &out,
                                  SphereCenters &linkCenters) const
    {
        const Eigen::Index count = localCenters_.cols();
        out.x.resize(count);
        out.y.resize(count);
        out.z.resize(count);
        const auto groups = static_cast<Eigen::Index>(linkSpheres_.size());
        linkCenters.x.resize(groups);
        linkCenters.y.resize(groups);
        linkCenters.z.resize(groups);
        for (Eigen::Index g = 0; g < groups; ++g)
        {
            const LinkSpheres &group = linkSpheres_[static_cast<std::size_t>(g)];
            const Eigen::Isometry3d &pose = poses[static_cast<std::size_t>(group.link)];
            for (int s = group.first; s < group.first + group.count; ++s)
            {
                const Eigen::Vector3d p = pose * Eigen::Vector3d(localCenters_.col(s));
                out.x(s) = p.x();
                out.y(s) = p.y();
                out.z(s) = p.z();
            }
            const Eigen::Vector3d center = pose * group.center;
            linkCenters.x(g) = center.x();
            linkCenters.y(g) = center.y();
            linkCenters.z(g) = center.z();
        }
    }

    double SphereArm::sweep(const double *qa, const double *qb) const
    {
        Eigen::VectorXd delta(dimension());
        for (unsigned int j = 0; j < dimension(); ++j)
            delta(j) = std::abs(qb[j] - qa[j]);
        return (delta.transpose() * sweepRadii_).maxCoeff();
    }
}  // namespace ompl_ext::arm
