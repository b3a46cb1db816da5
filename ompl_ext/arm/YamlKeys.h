// A private header of the arm component: the keys of a MoveIt YAML file, read with yaml-cpp, each error naming the
// file, the node's line and the key.
#ifndef OMPL_EXT_ARM_YAML_KEYS_
#define OMPL_EXT_ARM_YAML_KEYS_

#include "ompl_ext/environment/Environment.h"

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace ompl_ext::arm::detail
{
    /** Keys of a MoveIt YAML file, each error naming the file, the node's line and the key. */
    class YamlKeys
    {
    public:
        explicit YamlKeys(std::string file) : file_(std::move(file))
        {
        }

        /** The file's document; a file that cannot be read or parsed throws, naming the line of a parse error. */
        YAML::Node load() const
        {
            try
            {
                return YAML::LoadFile(file_);
            }
            catch (const YAML::BadFile &)
            {
                throw environment::EnvironmentError(file_, 0, "file", "cannot be read");
            }
            catch (const YAML::Exception &e)
            {
                throw environment::EnvironmentError(file_, e.mark.line + 1, "yaml", e.msg);
            }
        }

        [[noreturn]] void fail(const YAML::Node &node, const std::string &key, const std::string &problem) const
        {
            throw environment::EnvironmentError(file_, std::max(1, node.Mark().line + 1), key, problem);
        }

        YAML::Node child(const YAML::Node &parent, const std::string &name, const std::string &key) const
        {
            if (!parent.IsMap() || !parent[name])
                fail(parent, key, "missing");
            return parent[name];
        }

        YAML::Node sequence(const YAML::Node &parent, const std::string &name, const std::string &key) const
        {
            YAML::Node node = child(parent, name, key);
            if (!node.IsSequence())
                fail(node, key, "must be a list");
            return node;
        }

        double number(const YAML::Node &node, const std::string &key) const
        {
            double value = 0.0;
            if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
                fail(node, key, "must be a finite number");
            return value;
        }

        std::vector<double> numbers(const YAML::Node &node, std::size_t count, const std::string &key) const
        {
            if (!node.IsSequence() || node.size() != count)
                fail(node, key, "must be a list of " + std::to_string(count) + " numbers");
            std::vector<double> out;
            for (std::size_t i = 0; i < count; ++i)
                out.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
            return out;
        }

        /** A geometry_msgs/Pose: position [x, y, z] and orientation [x, y, z, w] (unit, within 1e-3). */
        Eigen::Isometry3d pose(const YAML::Node &node, const std::string &key) const
        {
            const std::vector<double> p = numbers(child(node, "position", key + ".position"), 3, key + ".position");
            const YAML::Node orientation = child(node, "orientation", key + ".orientation");
            const std::vector<double> q = numbers(orientation, 4, key + ".orientation");
            Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
            if (std::abs(rotation.norm() - 1.0) > 1e-3)
                fail(orientation, key + ".orientation", "must be a unit quaternion [x, y, z, w]");
            rotation.normalize();
            Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
            out.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
            out.linear() = rotation.toRotationMatrix();
            return out;
        }

    private:
        std::string file_;
    };
}  // namespace ompl_ext::arm::detail

#endif
