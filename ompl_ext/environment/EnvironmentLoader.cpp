#include "ompl_ext/environment/EnvironmentLoader.h"

#include "ompl_ext/collision/MeshLoader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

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

            void checkKeys(const YAML::Node &map, const std::string &context, const std::set<std::string> &allowed) const
            {
                if (!map.IsMap())
                    fail(map, context, "expected a mapping");
                for (const auto &entry : map)
                {
                    const std::string key = keyName(entry.first, context);
                    if (allowed.count(key) == 0)
                    {
                        std::string list;
                        for (const std::string &a : allowed)
                            list += (list.empty() ? "" : ", ") + a;
                        fail(entry.first, join(context, key), "unknown key (allowed: " + list + ")");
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
                try
                {
                    const double v = node.as<double>();
                    if (!std::isfinite(v))
                        fail(node, key, "must be finite");
                    return v;
                }
                catch (const YAML::BadConversion &)
                {
                    fail(node, key, "expected a number, got '" + node.Scalar() + "'");
                }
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
                    fail(node, key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(node.size()));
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

            std::string text(const YAML::Node &node, const std::string &key) const
            {
                if (!node.IsScalar())
                    fail(node, key, "expected a string");
                return node.Scalar();
            }

            /** A file named in the YAML, relative to the YAML's directory; must exist. */
            std::string path(const YAML::Node &node, const std::string &key) const
            {
                fs::path p(text(node, key));
                if (p.is_relative())
                    p = fs::path(file_).parent_path() / p;
                std::error_code error;  // e.g. a name too long for the file system
                const bool exists = fs::exists(p, error);
                if (error)
                    fail(node, key, "file '" + p.string() + "' cannot be looked up: " + error.message());
                if (!exists)
                    fail(node, key, "file '" + p.string() + "' does not exist");
                return p.string();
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

        const std::set<std::string> kSpaceTypes{"r2", "s2", "se2", "dubins", "reedsshepp", "terrain"};

        void readSurface(const YamlReader &in, const YAML::Node &node, Environment &env)
        {
            const std::string key = "space.surface";
            if (!node.IsMap())
                in.fail(node, key, "expected a mapping");
            const YAML::Node typeNode = in.require(node, key, "type");
            TerrainSurface &surface = env.surface;
            surface.type = in.text(typeNode, key + ".type");
            if (surface.type == "corrugated")
            {
                in.checkKeys(node, key, {"type", "amplitude", "frequency"});
                surface.amplitude = in.number(in.require(node, key, "amplitude"), key + ".amplitude");
                surface.frequency = in.positive(in.require(node, key, "frequency"), key + ".frequency");
            }
            else if (surface.type == "gaussians")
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
            else if (surface.type == "heightmap")
            {
                in.checkKeys(node, key, {"type", "file", "metres_per_pixel", "height_scale"});
                surface.file = in.path(in.require(node, key, "file"), key + ".file");
                surface.metresPerPixel =
                    in.positive(in.require(node, key, "metres_per_pixel"), key + ".metres_per_pixel");
                surface.heightScale = node["height_scale"] ? in.positive(node["height_scale"], key + ".height_scale") : 1.0;
            }
            else
                in.fail(typeNode, key + ".type", "unknown surface '" + surface.type + "' (corrugated, gaussians, heightmap)");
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
            env.spaceType = in.text(type, "space.type");
            if (kSpaceTypes.count(env.spaceType) == 0)
                in.fail(type, "space.type",
                        "unknown space '" + env.spaceType + "' (r2, s2, se2, dubins, reedsshepp, terrain)");
            if (env.spaceType != "s2")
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
            const bool car = env.spaceType == "dubins" || env.spaceType == "reedsshepp";
            if (car)
                env.turningRadius = in.positive(in.require(node, "space", "turning_radius"), "space.turning_radius");
            else if (node["turning_radius"])
                in.fail(node["turning_radius"], "space.turning_radius", "only dubins and reedsshepp have one");
            if (env.spaceType == "terrain")
                readSurface(in, in.require(node, "space", "surface"), env);
            else if (node["surface"])
                in.fail(node["surface"], "space.surface", "only terrain has one");
        }

        void readRobot(const YamlReader &in, const YAML::Node &node, Environment &env)
        {
            in.checkKeys(node, "robot", {"type", "radius", "size", "file"});
            const YAML::Node typeNode = in.require(node, "robot", "type");
            const std::string type = in.text(typeNode, "robot.type");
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
                if (env.spaceType == "s2")
                    env.bodyRadius = r;
                else
                    env.robot = collision::PlanarRobot::disc(r);
            }
            else if (type == "box" || type == "mesh")
            {
                if (env.spaceType == "s2")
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
                    env.robot = collision::PlanarRobot::fromMesh(in.mesh(in.require(node, "robot", "file"), "robot.file"));
                }
            }
            else
                in.fail(typeNode, "robot.type", "unknown robot '" + type + "' (point, disc, box, mesh)");
        }

        void readObstacle(const YamlReader &in, const YAML::Node &node, const std::string &key, Environment &env)
        {
            if (!node.IsMap())
                in.fail(node, key, "expected a mapping");
            const YAML::Node typeNode = in.require(node, key, "type");
            const std::string type = in.text(typeNode, key + ".type");
            const bool sphere = env.spaceType == "s2";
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
                env.obstacles.emplace_back(collision::Circle{in.point(in.require(node, key, "center"), key + ".center"),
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
                env.caps.push_back({Eigen::Vector3d(std::cos(c.x()) * std::sin(c.y()), std::sin(c.x()) * std::sin(c.y()),
                                                    std::cos(c.y())),
                                    radius});
            }
            else
                in.fail(typeNode, key + ".type", "unknown obstacle '" + type + "' (box, circle, polygon, mesh, cap)");
        }

        /** One `key = value` line of an INI file. */
        struct IniEntry
        {
            std::string value;
            int line;
        };

        std::string trim(const std::string &s)
        {
            const auto b = s.find_first_not_of(" \t\r");
            const auto e = s.find_last_not_of(" \t\r");
            return b == std::string::npos ? "" : s.substr(b, e - b + 1);
        }
    }  // namespace

    Environment loadEnvironment(const std::string &file)
    {
        const std::string ext = fs::path(file).extension().string();
        if (ext == ".yaml" || ext == ".yml")
            return loadYamlEnvironment(file);
        if (ext == ".cfg")
            return loadOmplAppConfig(file);
        throw EnvironmentError(file, 0, "file", "unknown extension '" + ext + "' (expected .yaml, .yml or .cfg)");
    }

    Environment loadYamlEnvironment(const std::string &file)
    {
        std::error_code error;
        if (!fs::exists(file, error))
            throw EnvironmentError(file, 0, "file", error ? "cannot be looked up: " + error.message() : "does not exist");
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
            in.checkKeys(root, "", {"name", "space", "robot", "obstacles", "start", "goal", "optimum", "best_known",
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
            const std::size_t dimension = env.spaceType == "r2" || env.spaceType == "s2" || env.spaceType == "terrain" ? 2 : 3;
            env.start = in.numbers(in.require(root, "", "start"), "start", dimension);
            env.goal = in.numbers(in.require(root, "", "goal"), "goal", dimension);
            if (root["optimum"])
                env.optimum = in.positive(root["optimum"], "optimum");
            if (root["best_known"])
                env.bestKnown = in.positive(root["best_known"], "best_known");
            if (root["initial_path"])
                env.initialPath = in.path(root["initial_path"], "initial_path");
            if (root["resolution"])
            {
                env.resolution = in.positive(root["resolution"], "resolution");
                if (!(env.resolution <= 1.0))
                    in.fail(root["resolution"], "resolution", "must be in (0, 1]");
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
                if (value == "discrete")
                    env.motionCheck = MotionCheck::DISCRETE;
                else if (value == "exact")
                    env.motionCheck = MotionCheck::EXACT;
                else if (value == "certified")
                    env.motionCheck = MotionCheck::CERTIFIED;
                else
                    in.fail(check, "motion_validation", "unknown value '" + value + "' (discrete, exact, certified)");
            }
            return env;
        }
        catch (const YAML::Exception &e)
        {
            throw EnvironmentError(file, e.mark.line + 1, "yaml", e.msg);
        }
    }

    void saveYamlEnvironment(const Environment &env, const std::string &file)
    {
        const auto relative = [&](const std::string &path) {
            const fs::path rel = fs::path(path).lexically_relative(fs::path(file).parent_path());
            return rel.empty() || *rel.begin() == ".." ? path : rel.string();
        };
        const auto pair = [](YAML::Emitter &out, double a, double b) {
            out << YAML::Flow << YAML::BeginSeq << a << b << YAML::EndSeq;
        };
        YAML::Emitter out;
        out.SetDoublePrecision(12);
        out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << env.name;
        out << YAML::Key << "space" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "type"
            << YAML::Value << env.spaceType;
        if (env.spaceType != "s2")
        {
            out << YAML::Key << "bounds" << YAML::Value << YAML::BeginMap << YAML::Key << "low" << YAML::Value;
            pair(out, env.low.x(), env.low.y());
            out << YAML::Key << "high" << YAML::Value;
            pair(out, env.high.x(), env.high.y());
            out << YAML::EndMap;
        }
        if (env.spaceType == "dubins" || env.spaceType == "reedsshepp")
            out << YAML::Key << "turning_radius" << YAML::Value << env.turningRadius;
        if (env.spaceType == "terrain")
        {
            const TerrainSurface &surface = env.surface;
            out << YAML::Key << "surface" << YAML::Value << YAML::BeginMap << YAML::Key << "type" << YAML::Value
                << surface.type;
            if (surface.type == "corrugated")
                out << YAML::Key << "amplitude" << YAML::Value << surface.amplitude << YAML::Key << "frequency"
                    << YAML::Value << surface.frequency;
            else if (surface.type == "gaussians")
            {
                out << YAML::Key << "hills" << YAML::Value << YAML::BeginSeq;
                for (const auto &hill : surface.hills)
                {
                    out << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value;
                    pair(out, hill.center.x(), hill.center.y());
                    out << YAML::Key << "sigma" << YAML::Value << hill.sigma << YAML::Key << "height" << YAML::Value
                        << hill.height << YAML::EndMap;
                }
                out << YAML::EndSeq;
            }
            else
                out << YAML::Key << "file" << YAML::Value << relative(surface.file) << YAML::Key
                    << "metres_per_pixel" << YAML::Value << surface.metresPerPixel << YAML::Key << "height_scale"
                    << YAML::Value << surface.heightScale;
            out << YAML::EndMap;
        }
        out << YAML::EndMap;
        out << YAML::Key << "robot" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "type";
        if (env.spaceType == "s2")
        {
            if (env.bodyRadius > 0.0)
                out << YAML::Value << "disc" << YAML::Key << "radius" << YAML::Value << env.bodyRadius;
            else
                out << YAML::Value << "point";
        }
        else
            switch (env.robot.type)
            {
                case collision::PlanarRobot::Type::POINT:
                    out << YAML::Value << "point";
                    break;
                case collision::PlanarRobot::Type::DISC:
                    out << YAML::Value << "disc" << YAML::Key << "radius" << YAML::Value << env.robot.radius;
                    break;
                case collision::PlanarRobot::Type::BOX:
                    out << YAML::Value << "box" << YAML::Key << "size" << YAML::Value;
                    pair(out, env.robot.size.x(), env.robot.size.y());
                    break;
                case collision::PlanarRobot::Type::MESH:
                    out << YAML::Value << "mesh" << YAML::Key << "file" << YAML::Value << relative(env.robot.mesh.source);
                    break;
            }
        out << YAML::EndMap;
        out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
        for (const collision::PlanarObstacle &o : env.obstacles)
        {
            out << YAML::Flow << YAML::BeginMap;
            if (const auto *box = std::get_if<collision::Box>(&o))
            {
                out << YAML::Key << "type" << YAML::Value << "box" << YAML::Key << "center" << YAML::Value;
                pair(out, box->center.x(), box->center.y());
                out << YAML::Key << "size" << YAML::Value;
                pair(out, box->size.x(), box->size.y());
                out << YAML::Key << "yaw" << YAML::Value << box->yaw;
            }
            else if (const auto *circle = std::get_if<collision::Circle>(&o))
            {
                out << YAML::Key << "type" << YAML::Value << "circle" << YAML::Key << "center" << YAML::Value;
                pair(out, circle->center.x(), circle->center.y());
                out << YAML::Key << "radius" << YAML::Value << circle->radius;
            }
            else if (const auto *polygon = std::get_if<collision::Polygon>(&o))
            {
                out << YAML::Key << "type" << YAML::Value << "polygon" << YAML::Key << "vertices" << YAML::Value
                    << YAML::BeginSeq;
                for (const Eigen::Vector2d &v : polygon->vertices)
                    pair(out, v.x(), v.y());
                out << YAML::EndSeq;
            }
            else
                out << YAML::Key << "type" << YAML::Value << "mesh" << YAML::Key << "file" << YAML::Value
                    << relative(std::get<collision::TriangleMesh>(o).source);
            out << YAML::EndMap;
        }
        for (const collision::SphericalCap &cap : env.caps)
        {
            out << YAML::Flow << YAML::BeginMap << YAML::Key << "type" << YAML::Value << "cap" << YAML::Key
                << "center" << YAML::Value;
            pair(out, std::atan2(cap.center.y(), cap.center.x()) + (cap.center.y() < 0 ? 2 * M_PI : 0.0),
                 std::acos(std::clamp(cap.center.z(), -1.0, 1.0)));
            out << YAML::Key << "radius" << YAML::Value << cap.angularRadius << YAML::EndMap;
        }
        out << YAML::EndSeq;
        out << YAML::Key << "start" << YAML::Value << YAML::Flow << env.start;
        out << YAML::Key << "goal" << YAML::Value << YAML::Flow << env.goal;
        if (env.optimum)
            out << YAML::Key << "optimum" << YAML::Value << *env.optimum;
        if (env.bestKnown)
            out << YAML::Key << "best_known" << YAML::Value << *env.bestKnown;
        if (!env.initialPath.empty())
            out << YAML::Key << "initial_path" << YAML::Value << relative(env.initialPath);
        out << YAML::Key << "motion_validation" << YAML::Value << toString(env.motionCheck);
        if (env.resolution > 0.0)
            out << YAML::Key << "resolution" << YAML::Value << env.resolution;
        if (env.clearance > 0.0)
            out << YAML::Key << "clearance" << YAML::Value << env.clearance;
        out << YAML::EndMap;
        std::ofstream stream(file);
        if (!stream)
            throw EnvironmentError(file, 0, "file", "cannot write");
        stream << out.c_str() << "\n";
    }

    Environment loadOmplAppConfig(const std::string &file)
    {
        std::ifstream in(file);
        if (!in)
            throw EnvironmentError(file, 0, "file", "cannot open");
        std::map<std::string, IniEntry> problem, benchmark;
        std::string section, row;
        int line = 0;
        int problemLine = 1;  // of the [problem] header: where a missing key is reported
        while (std::getline(in, row))
        {
            ++line;
            const std::string text = trim(row.substr(0, row.find_first_of("#;")));
            if (text.empty())
                continue;
            if (text.front() == '[')
            {
                if (text.back() != ']')
                    throw EnvironmentError(file, line, text, "malformed section header");
                section = text.substr(1, text.size() - 2);
                if (section != "problem" && section != "benchmark" && section != "planner")
                    throw EnvironmentError(file, line, "[" + section + "]", "unknown section (problem, benchmark, planner)");
                if (section == "problem")
                    problemLine = line;
                continue;
            }
            const auto eq = text.find('=');
            if (eq == std::string::npos)
                throw EnvironmentError(file, line, text, "expected 'key = value'");
            if (section.empty())
                throw EnvironmentError(file, line, text, "key outside a section");
            if (section == "problem")
                problem[trim(text.substr(0, eq))] = {trim(text.substr(eq + 1)), line};
            else if (section == "benchmark")
                benchmark[trim(text.substr(0, eq))] = {trim(text.substr(eq + 1)), line};
        }
        const std::set<std::string> known{"name",   "world",  "robot",        "start.x",      "start.y",
                                          "start.theta", "goal.x", "goal.y", "goal.theta", "volume.min.x",
                                          "volume.min.y", "volume.max.x", "volume.max.y", "objective",
                                          "objective.threshold"};
        for (const auto &[key, entry] : problem)
        {
            const bool threeD = key == "start.z" || key == "goal.z" || key == "volume.min.z" || key == "volume.max.z" ||
                                key.rfind("start.axis", 0) == 0 || key.rfind("goal.axis", 0) == 0;
            if (threeD)
                throw EnvironmentError(file, entry.line, "problem." + key,
                                       "3D problems are not supported (planar SE(2) only)");
            if (key == "control")
                throw EnvironmentError(file, entry.line, "problem.control",
                                       "control problems ('" + entry.value +
                                           "': kinematic or dynamic cars) are not supported, only geometric ones");
            if (known.count(key) == 0)
                throw EnvironmentError(file, entry.line, "problem." + key, "unknown key");
        }
        for (const auto &[key, entry] : benchmark)
            if (key != "time_limit" && key != "mem_limit" && key != "run_count")
                throw EnvironmentError(file, entry.line, "benchmark." + key,
                                       "unknown key (time_limit, mem_limit, run_count)");
        const auto get = [&](const std::string &key) -> const IniEntry & {
            const auto it = problem.find(key);
            if (it == problem.end())
                throw EnvironmentError(file, problemLine, "problem." + key, "missing");
            return it->second;
        };
        const auto parse = [&](const IniEntry &e, const std::string &key) {
            try
            {
                std::size_t used = 0;
                const double v = std::stod(e.value, &used);
                if (used != e.value.size() || !std::isfinite(v))
                    throw std::invalid_argument(e.value);
                return v;
            }
            catch (const std::exception &)
            {
                throw EnvironmentError(file, e.line, key, "expected a number, got '" + e.value + "'");
            }
        };
        const auto number = [&](const std::string &key) { return parse(get(key), "problem." + key); };
        const auto mesh = [&](const std::string &key) {
            const IniEntry &e = get(key);
            fs::path p(e.value);
            if (p.is_relative())
                p = fs::path(file).parent_path() / p;
            try
            {
                return collision::loadMesh(p.string());
            }
            catch (const std::exception &ex)
            {
                throw EnvironmentError(file, e.line, "problem." + key, ex.what());
            }
        };

        Environment env;
        env.file = file;
        env.name = problem.count("name") != 0 ? get("name").value : fs::path(file).stem().string();
        if (problem.count("objective") != 0 && get("objective").value != "length")
            throw EnvironmentError(file, get("objective").line, "problem.objective",
                                   "'" + get("objective").value + "' is not supported (length only)");
        if (problem.count("objective.threshold") != 0)
            number("objective.threshold");
        for (const auto &[key, entry] : benchmark)
        {
            const double value = parse(entry, "benchmark." + key);
            if (!(value > 0.0))
                throw EnvironmentError(file, entry.line, "benchmark." + key, "must be positive");
            if (key == "time_limit")
                env.benchmark.timeLimit = value;
            else if (key == "mem_limit")
                env.benchmark.memoryLimit = value;
            else if (value != std::floor(value) || value > 1e9)
                throw EnvironmentError(file, entry.line, "benchmark." + key, "must be a whole number");
            else
                env.benchmark.runCount = static_cast<unsigned int>(value);
        }
        env.spaceType = "se2";
        // OMPL.app shifts the robot by the mean of its vertices (in x and y only for 2D problems), so that the
        // poses in the file place that point.
        collision::TriangleMesh robot = mesh("robot");
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (const Eigen::Vector3d &v : robot.vertices)
            mean += v.head<2>();
        mean /= static_cast<double>(robot.vertices.size());
        for (Eigen::Vector3d &v : robot.vertices)
            v.head<2>() -= mean;
        env.robot = collision::PlanarRobot::fromMesh(std::move(robot));
        const collision::TriangleMesh world = mesh("world");
        env.obstacles.emplace_back(world);
        if (problem.count("volume.min.x") != 0)
        {
            env.low = {number("volume.min.x"), number("volume.min.y")};
            env.high = {number("volume.max.x"), number("volume.max.y")};
        }
        else
        {
            // OMPL.app's default: the world's bounding box.
            env.low = env.high = world.vertices.front().head<2>();
            for (const Eigen::Vector3d &v : world.vertices)
            {
                env.low = env.low.cwiseMin(v.head<2>());
                env.high = env.high.cwiseMax(v.head<2>());
            }
        }
        if (!(env.low.array() < env.high.array()).all())
            throw EnvironmentError(file, get(problem.count("volume.min.x") ? "volume.min.x" : "world").line, "problem.volume",
                                   "min must be below max");
        env.start = {number("start.x"), number("start.y"), number("start.theta")};
        env.goal = {number("goal.x"), number("goal.y"), number("goal.theta")};
        env.lines["start"] = get("start.x").line;
        env.lines["goal"] = get("goal.x").line;
        env.motionCheck = MotionCheck::DISCRETE;
        env.resolution = 0.01;  // OMPL's default, as OMPL.app plans
        return env;
    }
}  // namespace ompl_ext::environment
