#include "ompl_ext/environment/EnvironmentLoader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

// The writer of the YAML environment format, the inverse of loadYamlEnvironment.
namespace ompl_ext::environment
{
    namespace
    {
        namespace fs = std::filesystem;

        /** \e path relative to \e file's directory when it lies below it, else as it is. */
        std::string relative(const std::string &file, const std::string &path)
        {
            const fs::path rel = fs::path(path).lexically_relative(fs::path(file).parent_path());
            return rel.empty() || *rel.begin() == ".." ? path : rel.string();
        }

        void pair(YAML::Emitter &out, double a, double b)
        {
            out << YAML::Flow << YAML::BeginSeq << a << b << YAML::EndSeq;
        }

        void triple(YAML::Emitter &out, const Eigen::Vector3d &v)
        {
            out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
        }

        /** `space`: type, bounds, turning radius, surface. */
        void writeSpace(YAML::Emitter &out, const Environment &env, const std::string &file)
        {
            out << YAML::Key << "space" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "type"
                << YAML::Value << toString(env.spaceType);
            if (env.spaceType == SpaceType::SE3)
            {
                out << YAML::Key << "bounds" << YAML::Value << YAML::BeginMap << YAML::Key << "low" << YAML::Value;
                triple(out, env.spatial.low);
                out << YAML::Key << "high" << YAML::Value;
                triple(out, env.spatial.high);
                out << YAML::EndMap;
            }
            else if (env.spaceType != SpaceType::S2)
            {
                out << YAML::Key << "bounds" << YAML::Value << YAML::BeginMap << YAML::Key << "low" << YAML::Value;
                pair(out, env.low.x(), env.low.y());
                out << YAML::Key << "high" << YAML::Value;
                pair(out, env.high.x(), env.high.y());
                out << YAML::EndMap;
            }
            if (isCar(env.spaceType))
                out << YAML::Key << "turning_radius" << YAML::Value << env.turningRadius;
            if (env.spaceType == SpaceType::TERRAIN)
            {
                const TerrainSurface &surface = env.surface;
                out << YAML::Key << "surface" << YAML::Value << YAML::BeginMap << YAML::Key << "type" << YAML::Value
                    << toString(surface.type);
                if (surface.type == SurfaceType::CORRUGATED)
                    out << YAML::Key << "amplitude" << YAML::Value << surface.amplitude << YAML::Key << "frequency"
                        << YAML::Value << surface.frequency;
                else if (surface.type == SurfaceType::GAUSSIANS)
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
                    out << YAML::Key << "file" << YAML::Value << relative(file, surface.file) << YAML::Key
                        << "metres_per_pixel" << YAML::Value << surface.metresPerPixel << YAML::Key << "height_scale"
                        << YAML::Value << surface.heightScale;
                out << YAML::EndMap;
            }
            out << YAML::EndMap;
        }

        /** `robot`: a point or disc on S², else the planar robot (a mesh by its source file). */
        void writeRobot(YAML::Emitter &out, const Environment &env, const std::string &file)
        {
            out << YAML::Key << "robot" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "type";
            if (env.spaceType == SpaceType::SE3)
                switch (env.spatial.robot.type)
                {
                    case collision::SpatialRobot::Type::POINT:
                        out << YAML::Value << "point";
                        break;
                    case collision::SpatialRobot::Type::SPHERE:
                        out << YAML::Value << "sphere" << YAML::Key << "radius" << YAML::Value
                            << env.spatial.robot.radius;
                        break;
                    case collision::SpatialRobot::Type::BOX:
                        out << YAML::Value << "box" << YAML::Key << "size" << YAML::Value;
                        triple(out, env.spatial.robot.size);
                        break;
                    case collision::SpatialRobot::Type::MESH:
                        out << YAML::Value << "mesh" << YAML::Key << "file" << YAML::Value
                            << relative(file, env.spatial.robot.mesh.source);
                        break;
                }
            else if (env.spaceType == SpaceType::S2)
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
                        out << YAML::Value << "mesh" << YAML::Key << "file" << YAML::Value
                            << relative(file, env.robot.mesh.source);
                        break;
                }
            out << YAML::EndMap;
        }

        /** One SE(3) obstacle; a box's orientation must be a rotation about z (the format's `yaw`). */
        void writeSpatialObstacle(YAML::Emitter &out, const collision::SpatialObstacle &o, const std::string &file)
        {
            out << YAML::Flow << YAML::BeginMap;
            if (const auto *box = std::get_if<collision::Cuboid>(&o))
            {
                const Eigen::Vector3d axis = box->orientation.vec();
                if (std::hypot(axis.x(), axis.y()) > 1e-12)
                    throw EnvironmentError(file, 0, "obstacles",
                                           "a box rotated about an axis other than z cannot be written (yaw only)");
                out << YAML::Key << "type" << YAML::Value << "box" << YAML::Key << "center" << YAML::Value;
                triple(out, box->center);
                out << YAML::Key << "size" << YAML::Value;
                triple(out, box->size);
                out << YAML::Key << "yaw" << YAML::Value << 2.0 * std::atan2(axis.z(), box->orientation.w());
            }
            else if (const auto *sphere = std::get_if<collision::Sphere>(&o))
            {
                out << YAML::Key << "type" << YAML::Value << "sphere" << YAML::Key << "center" << YAML::Value;
                triple(out, sphere->center);
                out << YAML::Key << "radius" << YAML::Value << sphere->radius;
            }
            else
                out << YAML::Key << "type" << YAML::Value << "mesh" << YAML::Key << "file" << YAML::Value
                    << relative(file, std::get<collision::TriangleMesh>(o).source);
            out << YAML::EndMap;
        }

        /** `obstacles`: planar shapes (meshes by their source files), SE(3) shapes, then S² caps. */
        void writeObstacles(YAML::Emitter &out, const Environment &env, const std::string &file)
        {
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
                        << relative(file, std::get<collision::TriangleMesh>(o).source);
                out << YAML::EndMap;
            }
            for (const collision::SpatialObstacle &o : env.spatial.obstacles)
                writeSpatialObstacle(out, o, file);
            for (const collision::SphericalCap &cap : env.caps)
            {
                out << YAML::Flow << YAML::BeginMap << YAML::Key << "type" << YAML::Value << "cap" << YAML::Key
                    << "center" << YAML::Value;
                pair(out, std::atan2(cap.center.y(), cap.center.x()) + (cap.center.y() < 0 ? 2 * M_PI : 0.0),
                     std::acos(std::clamp(cap.center.z(), -1.0, 1.0)));
                out << YAML::Key << "radius" << YAML::Value << cap.angularRadius << YAML::EndMap;
            }
            out << YAML::EndSeq;
        }

        /** Start, goal, known lengths, initial path and the checking settings. */
        void writeProblem(YAML::Emitter &out, const Environment &env, const std::string &file)
        {
            out << YAML::Key << "start" << YAML::Value << YAML::Flow << env.start;
            out << YAML::Key << "goal" << YAML::Value << YAML::Flow << env.goal;
            if (env.optimum)
                out << YAML::Key << "optimum" << YAML::Value << *env.optimum;
            if (env.bestKnown)
                out << YAML::Key << "best_known" << YAML::Value << *env.bestKnown;
            if (!env.initialPath.empty())
                out << YAML::Key << "initial_path" << YAML::Value << relative(file, env.initialPath);
            out << YAML::Key << "motion_validation" << YAML::Value << toString(env.motionCheck);
            if (env.resolution > 0.0)
                out << YAML::Key << "resolution" << YAML::Value << env.resolution;
            if (env.clearance > 0.0)
                out << YAML::Key << "clearance" << YAML::Value << env.clearance;
        }
    }  // namespace

    void saveYamlEnvironment(const Environment &env, const std::string &file)
    {
        YAML::Emitter out;
        out.SetDoublePrecision(12);
        out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << env.name;
        writeSpace(out, env, file);
        writeRobot(out, env, file);
        writeObstacles(out, env, file);
        writeProblem(out, env, file);
        out << YAML::EndMap;
        std::ofstream stream(file);
        if (!stream)
            throw EnvironmentError(file, 0, "file", "cannot write");
        stream << out.c_str() << "\n";
    }
}  // namespace ompl_ext::environment
