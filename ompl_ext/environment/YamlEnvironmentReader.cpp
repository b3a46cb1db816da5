#include "ompl_ext/environment/EnvironmentLoader.h"

#include "../detail/JoinNames.h"
#include "FileSupport.h"
#include "ompl_ext/collision/Geometry2D.h"
#include "ompl_ext/collision/MeshLoader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

// The reader of the YAML environment format (docs/environments.md).
namespace ompl_ext::environment
{
    namespace
    {
        namespace fs = std::filesystem;

        /** Reads one YAML file, turning every problem into an EnvironmentError with its line. */
        class YamlReader
        {
        public:
            explicit YamlReader(std::string file) : file_(std::move(file))
            {
            }

            /** Throws an EnvironmentError at \e node's line (1 if it has none, as an empty document), naming
                \e key ("document" for the file as a whole). */
            [[noreturn]] void fail(const YAML::Node &node, const std::string &key, const std::string &problem) const
            {
                throw EnvironmentError(file_, std::max(1, node.Mark().line + 1), key.empty() ? "document" : key,
                                       problem);
            }

            /** A mapping's key, which must be a plain string (YAML also allows lists and mappings as keys). */
            std::string keyName(const YAML::Node &key, const std::string &context) const
            {
                if (!key.IsScalar())
                    fail(key, context.empty() ? "key" : context, "a key must be a plain string, not a list or mapping");
                return key.Scalar();
            }

            void checkKeys(const YAML::Node &map, const std::string &context,
                           const std::set<std::string> &allowed) const
            {
                if (!map.IsMap())
                    fail(map, context, "expected a mapping");
                for (const auto &entry : map)
                {
                    const std::string key = keyName(entry.first, context);
                    if (allowed.count(key) == 0)
                    {
                        fail(entry.first, join(context, key),
                             "unknown key (allowed: " +
                                 ompl_ext::detail::joinNames(std::vector<std::string>(allowed.begin(), allowed.end())) +
                                 ")");
                    }
                }
            }

            YAML::Node require(const YAML::Node &map, const std::string &context, const std::string &key) const
            {
                const YAML::Node node = map[key];
                if (!node)
                    fail(map, join(context, key), "missing");
                return node;
            }

            double number(const YAML::Node &node, const std::string &key) const
            {
                if (!node.IsScalar())
                    fail(node, key, "expected a number");
                const std::optional<double> value = detail::parseNumber(node.Scalar());
                if (!value)
                    fail(node, key, "expected a number, got '" + node.Scalar() + "'");
                if (!std::isfinite(*value))
                    fail(node, key, "must be finite");
                return *value;
            }

            double positive(const YAML::Node &node, const std::string &key) const
            {
                const double v = number(node, key);
                if (!(v > 0.0))
                    fail(node, key, "must be positive");
                return v;
            }

            std::vector<double> numbers(const YAML::Node &node, const std::string &key, std::size_t size) const
            {
                if (!node.IsSequence())
                    fail(node, key, "expected a list of " + std::to_string(size) + " numbers");
                if (node.size() != size)
                    fail(node, key,
                         "expected " + std::to_string(size) + " numbers, got " + std::to_string(node.size()));
                std::vector<double> v;
                for (std::size_t i = 0; i < size; ++i)
                    v.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
                return v;
            }

            Eigen::Vector2d point(const YAML::Node &node, const std::string &key) const
            {
                const std::vector<double> v = numbers(node, key, 2);
                return {v[0], v[1]};
            }

            Eigen::Vector3d point3(const YAML::Node &node, const std::string &key) const
            {
                const std::vector<double> v = numbers(node, key, 3);
                return {v[0], v[1], v[2]};
            }

            std::string text(const YAML::Node &node, const std::string &key) const
            {
                if (!node.IsScalar())
                    fail(node, key, "expected a string");
                return node.Scalar();
            }

            /** A file named in the YAML, relative to the YAML's directory; must exist. */
            std::string path(const YAML::Node &node, const std::string &key) const
            {
                try
                {
                    return detail::existingFileNamedIn(file_, text(node, key));
                }
                catch (const std::runtime_error &e)
                {
                    fail(node, key, e.what());
                }
            }

            collision::TriangleMesh mesh(const YAML::Node &node, const std::string &key) const
            {
                const std::string file = path(node, key);
                try
                {
                    return collision::loadMesh(file);
                }
                catch (const std::exception &e)
                {
                    fail(node, key, e.what());
                }
            }

            static std::string join(const std::string &context, const std::string &key)
            {
                return context.empty() ? key : context + "." + key;
            }

        private:
            std::string file_;
        };

        void readSurface(const YamlReader &in, const YAML::Node &node, Environment &env)
        {
            const std::string key = "space.surface";
            if (!node.IsMap())
                in.fail(node, key, "expected a mapping");
            const YAML::Node typeNode = in.require(node, key, "type");
            TerrainSurface &surface = env.surface;
            const std::string type = in.text(typeNode, key + ".type");
            if (!fromString(type, &surface.type))
                in.fail(typeNode, key + ".type", "unknown surface '" + type + "' (" + allNames<SurfaceType>() + ")");
            if (surface.type == SurfaceType::CORRUGATED)
            {
                in.checkKeys(node, key, {"type", "amplitude", "frequency"});
                surface.amplitude = in.number(in.require(node, key, "amplitude"), key + ".amplitude");
                surface.frequency = in.positive(in.require(node, key, "frequency"), key + ".frequency");
            }
            else if (surface.type == SurfaceType::GAUSSIANS)
            {
                in.checkKeys(node, key, {"type", "hills"});
                const YAML::Node hills = in.require(node, key, "hills");
                if (!hills.IsSequence() || hills.size() == 0)
                    in.fail(hills, key + ".hills", "expected a non-empty list of {center, sigma, height}");
                for (std::size_t i = 0; i < hills.size(); ++i)
                {
                    const std::string hillKey = key + ".hills[" + std::to_string(i) + "]";
                    in.checkKeys(hills[i], hillKey, {"center", "sigma", "height"});
                    surface.hills.push_back({in.point(in.require(hills[i], hillKey, "center"), hillKey + ".center"),
                                             in.positive(in.require(hills[i], hillKey, "sigma"), hillKey + ".sigma"),
                                             in.number(in.require(hills[i], hillKey, "height"), hillKey + ".height")});
                }
            }
            else
            {
                in.checkKeys(node, key, {"type", "file", "metres_per_pixel", "height_scale"});
                surface.file = in.path(in.require(node, key, "file"), key + ".file");
                surface.metresPerPixel =
                    in.positive(in.require(node, key, "metres_per_pixel"), key + ".metres_per_pixel");
                surface.heightScale =
                    node["height_scale"] ? in.positive(node["height_scale"], key + ".height_scale") : 1.0;
            }
            try
            {
                surface.make(env.low, env.high);
            }
            catch (const std::exception &e)
            {
                in.fail(node, key, e.what());
            }
        }

        void readSpace(const YamlReader &in, const YAML::Node &node, Environment &env)
        {
            in.checkKeys(node, "space", {"type", "bounds", "turning_radius", "surface"});
            const YAML::Node type = in.require(node, "space", "type");
            const std::string typeName = in.text(type, "space.type");
            if (!fromString(typeName, &env.spaceType))
                in.fail(type, "space.type", "unknown space '" + typeName + "' (" + allNames<SpaceType>() + ")");
            if (env.spaceType == SpaceType::SE3)
            {
                const YAML::Node bounds = in.require(node, "space", "bounds");
                in.checkKeys(bounds, "space.bounds", {"low", "high"});
                env.spatial.low = in.point3(in.require(bounds, "space.bounds", "low"), "space.bounds.low");
                env.spatial.high = in.point3(in.require(bounds, "space.bounds", "high"), "space.bounds.high");
                if (!(env.spatial.low.array() < env.spatial.high.array()).all())
                    in.fail(bounds, "space.bounds", "low must be below high in every coordinate");
            }
            else if (env.spaceType != SpaceType::S2)
            {
                const YAML::Node bounds = in.require(node, "space", "bounds");
                in.checkKeys(bounds, "space.bounds", {"low", "high"});
                env.low = in.point(in.require(bounds, "space.bounds", "low"), "space.bounds.low");
                env.high = in.point(in.require(bounds, "space.bounds", "high"), "space.bounds.high");
                if (!(env.low.array() < env.high.array()).all())
                    in.fail(bounds, "space.bounds", "low must be below high in every coordinate");
            }
            else if (node["bounds"])
                in.fail(node["bounds"], "space.bounds", "the sphere has no bounds");
            if (isCar(env.spaceType))
                env.turningRadius = in.positive(in.require(node, "space", "turning_radius"), "space.turning_radius");
            else if (node["turning_radius"])
                in.fail(node["turning_radius"], "space.turning_radius", "only dubins and reedsshepp have one");
            if (env.spaceType == SpaceType::TERRAIN)
                readSurface(in, in.require(node, "space", "surface"), env);
            else if (node["surface"])
                in.fail(node["surface"], "space.surface", "only terrain has one");
        }

        /** An SE(3) robot: point, sphere (radius), box (size [x, y, z]) or mesh (file). */
        void readSpatialRobot(const YamlReader &in, const YAML::Node &node, const std::string &type, Environment &env)
        {
            const auto only = [&](const std::string &key) {
                for (const auto &entry : node)
                {
                    const std::string name = in.keyName(entry.first, "robot");
                    if (name != "type" && name != key)
                        in.fail(entry.first, "robot." + name, "not a parameter of a " + type + " robot");
                }
            };
            if (type == "point")
            {
                only("");
                env.spatial.robot = collision::SpatialRobot::point();
            }
            else if (type == "sphere")
            {
                only("radius");
                env.spatial.robot =
                    collision::SpatialRobot::sphere(in.positive(in.require(node, "robot", "radius"), "robot.radius"));
            }
            else if (type == "box")
            {
                only("size");
                const Eigen::Vector3d size = in.point3(in.require(node, "robot", "size"), "robot.size");
                if (!(size.array() > 0.0).all())
                    in.fail(node["size"], "robot.size", "must be positive");
                env.spatial.robot = collision::SpatialRobot::box(size);
            }
            else if (type == "mesh")
            {
                only("file");
                env.spatial.robot =
                    collision::SpatialRobot::fromMesh(in.mesh(in.require(node, "robot", "file"), "robot.file"));
            }
            else
                in.fail(node["type"], "robot.type", "unknown robot '" + type + "' on se3 (point, sphere, box, mesh)");
        }

        void readRobot(const YamlReader &in, const YAML::Node &node, Environment &env)
        {
            in.checkKeys(node, "robot", {"type", "radius", "size", "file"});
            const YAML::Node typeNode = in.require(node, "robot", "type");
            const std::string type = in.text(typeNode, "robot.type");
            if (env.spaceType == SpaceType::SE3)
                return readSpatialRobot(in, node, type, env);
            const auto only = [&](const std::set<std::string> &keys) {
                for (const auto &entry : node)
                {
                    const std::string key = in.keyName(entry.first, "robot");
                    if (key != "type" && keys.count(key) == 0)
                        in.fail(entry.first, "robot." + key, "not a parameter of a " + type + " robot");
                }
            };
            if (type == "point")
            {
                only({});
                env.robot = collision::PlanarRobot::point();
            }
            else if (type == "disc")
            {
                only({"radius"});
                const double r = in.positive(in.require(node, "robot", "radius"), "robot.radius");
                if (env.spaceType == SpaceType::S2)
                    env.bodyRadius = r;
                else
                    env.robot = collision::PlanarRobot::disc(r);
            }
            else if (type == "box" || type == "mesh")
            {
                if (env.spaceType == SpaceType::S2)
                    in.fail(typeNode, "robot.type", "on s2 the robot is a point or a disc");
                if (type == "box")
                {
                    only({"size"});
                    const Eigen::Vector2d size = in.point(in.require(node, "robot", "size"), "robot.size");
                    if (!(size.array() > 0.0).all())
                        in.fail(node["size"], "robot.size", "must be positive");
                    env.robot = collision::PlanarRobot::box(size.x(), size.y());
                }
                else
                {
                    only({"file"});
                    env.robot =
                        collision::PlanarRobot::fromMesh(in.mesh(in.require(node, "robot", "file"), "robot.file"));
                }
            }
            else
                in.fail(typeNode, "robot.type", "unknown robot '" + type + "' (point, disc, box, mesh)");
        }

        /** An SE(3) obstacle: box (center, size, optional yaw about z), sphere (center, radius) or mesh (file). */
        void readSpatialObstacle(const YamlReader &in, const YAML::Node &node, const std::string &key,
                                 const std::string &type, Environment &env)
        {
            if (type == "box")
            {
                in.checkKeys(node, key, {"type", "center", "size", "yaw"});
                collision::Cuboid box;
                box.center = in.point3(in.require(node, key, "center"), key + ".center");
                box.size = in.point3(in.require(node, key, "size"), key + ".size");
                if (!(box.size.array() > 0.0).all())
                    in.fail(node["size"], key + ".size", "must be positive");
                if (node["yaw"])
                    box.orientation = Eigen::AngleAxisd(in.number(node["yaw"], key + ".yaw"), Eigen::Vector3d::UnitZ());
                env.spatial.obstacles.emplace_back(box);
            }
            else if (type == "sphere")
            {
                in.checkKeys(node, key, {"type", "center", "radius"});
                env.spatial.obstacles.emplace_back(
                    collision::Sphere{in.point3(in.require(node, key, "center"), key + ".center"),
                                      in.positive(in.require(node, key, "radius"), key + ".radius")});
            }
            else if (type == "mesh")
            {
                in.checkKeys(node, key, {"type", "file"});
                env.spatial.obstacles.emplace_back(in.mesh(in.require(node, key, "file"), key + ".file"));
            }
            else
                in.fail(node["type"], key + ".type", "unknown obstacle '" + type + "' on se3 (box, sphere, mesh)");
        }

        void readObstacle(const YamlReader &in, const YAML::Node &node, const std::string &key, Environment &env)
        {
            if (!node.IsMap())
                in.fail(node, key, "expected a mapping");
            const YAML::Node typeNode = in.require(node, key, "type");
            const std::string type = in.text(typeNode, key + ".type");
            if (env.spaceType == SpaceType::SE3)
                return readSpatialObstacle(in, node, key, type, env);
            const bool sphere = env.spaceType == SpaceType::S2;
            if (sphere != (type == "cap"))
                in.fail(typeNode, key + ".type", sphere ? "obstacles on s2 are caps" : "caps exist only on s2");
            if (type == "box")
            {
                in.checkKeys(node, key, {"type", "center", "size", "yaw"});
                collision::Box box;
                box.center = in.point(in.require(node, key, "center"), key + ".center");
                box.size = in.point(in.require(node, key, "size"), key + ".size");
                if (!(box.size.array() > 0.0).all())
                    in.fail(node["size"], key + ".size", "must be positive");
                box.yaw = node["yaw"] ? in.number(node["yaw"], key + ".yaw") : 0.0;
                env.obstacles.emplace_back(box);
            }
            else if (type == "circle")
            {
                in.checkKeys(node, key, {"type", "center", "radius"});
                env.obstacles.emplace_back(
                    collision::Circle{in.point(in.require(node, key, "center"), key + ".center"),
                                      in.positive(in.require(node, key, "radius"), key + ".radius")});
            }
            else if (type == "polygon")
            {
                in.checkKeys(node, key, {"type", "vertices"});
                const YAML::Node vertices = in.require(node, key, "vertices");
                if (!vertices.IsSequence())
                    in.fail(vertices, key + ".vertices", "expected a list of [x, y] points");
                collision::Polygon polygon;
                for (std::size_t i = 0; i < vertices.size(); ++i)
                    polygon.vertices.push_back(in.point(vertices[i], key + ".vertices[" + std::to_string(i) + "]"));
                try
                {
                    collision::triangulate(polygon);
                }
                catch (const std::invalid_argument &e)
                {
                    in.fail(vertices, key + ".vertices", e.what());
                }
                env.obstacles.emplace_back(polygon);
            }
            else if (type == "mesh")
            {
                in.checkKeys(node, key, {"type", "file"});
                env.obstacles.emplace_back(in.mesh(in.require(node, key, "file"), key + ".file"));
            }
            else if (type == "cap")
            {
                in.checkKeys(node, key, {"type", "center", "radius"});
                const Eigen::Vector2d c = in.point(in.require(node, key, "center"), key + ".center");
                const double radius = in.positive(in.require(node, key, "radius"), key + ".radius");
                if (!(radius < M_PI))
                    in.fail(node["radius"], key + ".radius", "must be below π");
                // center: [longitude, colatitude]
                env.caps.push_back({Eigen::Vector3d(std::cos(c.x()) * std::sin(c.y()),
                                                    std::sin(c.x()) * std::sin(c.y()), std::cos(c.y())),
                                    radius});
            }
            else
                in.fail(typeNode, key + ".type", "unknown obstacle '" + type + "' (box, circle, polygon, mesh, cap)");
        }
    }  // namespace

    Environment loadYamlEnvironment(const std::string &file)
    {
        std::error_code error;
        if (!fs::exists(file, error))
            throw EnvironmentError(file, 0, "file",
                                   error ? "cannot be looked up: " + error.message() : "does not exist");
        YAML::Node root;
        try
        {
            root = YAML::LoadFile(file);
        }
        catch (const YAML::Exception &e)
        {
            throw EnvironmentError(file, e.mark.line + 1, "yaml", e.msg);
        }
        // Every yaml-cpp error left (a conversion the reader does not guard) still names the file and line.
        try
        {
            const YamlReader in(file);
            Environment env;
            env.file = file;
            in.checkKeys(root, "",
                         {"name", "space", "robot", "obstacles", "start", "goal", "optimum", "best_known",
                          "initial_path", "motion_validation", "resolution", "clearance"});
            for (const auto &entry : root)
                env.lines[in.keyName(entry.first, "")] = entry.first.Mark().line + 1;
            env.name = root["name"] ? in.text(root["name"], "name") : fs::path(file).stem().string();
            readSpace(in, in.require(root, "", "space"), env);
            if (root["robot"])
                readRobot(in, root["robot"], env);
            if (const YAML::Node obstacles = root["obstacles"])
            {
                if (!obstacles.IsSequence())
                    in.fail(obstacles, "obstacles", "expected a list");
                for (std::size_t i = 0; i < obstacles.size(); ++i)
                    readObstacle(in, obstacles[i], "obstacles[" + std::to_string(i) + "]", env);
            }
            const std::size_t dimension = poseDimension(env.spaceType);
            env.start = in.numbers(in.require(root, "", "start"), "start", dimension);
            env.goal = in.numbers(in.require(root, "", "goal"), "goal", dimension);
            if (env.spaceType == SpaceType::SE3)
                for (const std::string key : {"start", "goal"})
                {
                    const std::vector<double> &pose = key == "start" ? env.start : env.goal;
                    const double norm = Eigen::Vector4d(pose[3], pose[4], pose[5], pose[6]).norm();
                    if (!(std::abs(norm - 1.0) <= kQuaternionNormTolerance))
                        in.fail(root[key], key,
                                "[x, y, z, qx, qy, qz, qw]: the quaternion's norm is " + std::to_string(norm) +
                                    ", not 1");
                }
            if (root["optimum"])
                env.optimum = in.positive(root["optimum"], "optimum");
            if (root["best_known"])
                env.bestKnown = in.positive(root["best_known"], "best_known");
            if (root["initial_path"])
                env.initialPath = in.path(root["initial_path"], "initial_path");
            if (root["resolution"])
            {
                env.resolution = in.positive(root["resolution"], "resolution");
                if (const auto problem = detail::resolutionProblem(env.resolution))
                    in.fail(root["resolution"], "resolution", *problem);
            }
            if (root["clearance"])
            {
                env.clearance = in.number(root["clearance"], "clearance");
                if (!(env.clearance >= 0.0))
                    in.fail(root["clearance"], "clearance", "must be finite and >= 0");
            }
            env.motionCheck = strictestMotionCheck(env);
            if (const YAML::Node check = root["motion_validation"])
            {
                const std::string value = in.text(check, "motion_validation");
                if (!fromString(value, &env.motionCheck))
                    in.fail(check, "motion_validation",
                            "unknown value '" + value + "' (" + allNames<MotionCheck>() + ")");
            }
            return env;
        }
        catch (const YAML::Exception &e)
        {
            throw EnvironmentError(file, e.mark.line + 1, "yaml", e.msg);
        }
    }
}  // namespace ompl_ext::environment
