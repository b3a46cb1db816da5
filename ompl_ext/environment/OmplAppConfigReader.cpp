#include "ompl_ext/environment/EnvironmentLoader.h"

#include "FileSupport.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>

// The reader of OMPL.app's problem files (.cfg), as OMPL.app reads them.
namespace ompl_ext::environment
{
    namespace
    {
        namespace fs = std::filesystem;
        using detail::trim;

        /** One `key = value` line of an INI file. */
        struct IniEntry
        {
            std::string value;
            int line;
        };

        /** A .cfg file's `[problem]` and `[benchmark]` entries (`[planner]` is read and ignored), with readers
            that report every problem at its line and key. */
        struct ConfigFile
        {
            std::string file;
            std::map<std::string, IniEntry> problem, benchmark;
            int problemLine{1};  ///< of the [problem] header: where a missing key is reported

            bool has(const std::string &key) const
            {
                return problem.count(key) != 0;
            }

            const IniEntry &get(const std::string &key) const
            {
                const auto it = problem.find(key);
                if (it == problem.end())
                    throw EnvironmentError(file, problemLine, "problem." + key, "missing");
                return it->second;
            }

            double parse(const IniEntry &entry, const std::string &key) const
            {
                const std::optional<double> value = detail::parseNumber(entry.value);
                if (!value || !std::isfinite(*value))
                    throw EnvironmentError(file, entry.line, key,
                                           "expected a finite number, got '" + entry.value + "'");
                return *value;
            }

            double number(const std::string &key) const
            {
                return parse(get(key), "problem." + key);
            }

            collision::TriangleMesh mesh(const std::string &key) const
            {
                const IniEntry &entry = get(key);
                try
                {
                    return detail::meshNamedIn(file, entry.value);
                }
                catch (const std::exception &e)
                {
                    throw EnvironmentError(file, entry.line, "problem." + key, e.what());
                }
            }
        };

        /** The sections and `key = value` lines of \e file ('#' and ';' start comments). */
        ConfigFile readIni(const std::string &file)
        {
            std::ifstream in(file);
            if (!in)
                throw EnvironmentError(file, 0, "file", "cannot open");
            ConfigFile cfg;
            cfg.file = file;
            std::string section, row;
            for (int line = 1; std::getline(in, row); ++line)
            {
                const std::string text = trim(row.substr(0, row.find_first_of("#;")));
                if (text.empty())
                    continue;
                if (text.front() == '[')
                {
                    if (text.back() != ']')
                        throw EnvironmentError(file, line, text, "malformed section header");
                    section = text.substr(1, text.size() - 2);
                    if (section != "problem" && section != "benchmark" && section != "planner")
                        throw EnvironmentError(file, line, "[" + section + "]",
                                               "unknown section (problem, benchmark, planner)");
                    if (section == "problem")
                        cfg.problemLine = line;
                    continue;
                }
                const auto eq = text.find('=');
                if (eq == std::string::npos)
                    throw EnvironmentError(file, line, text, "expected 'key = value'");
                if (section.empty())
                    throw EnvironmentError(file, line, text, "key outside a section");
                if (section == "problem")
                    cfg.problem[trim(text.substr(0, eq))] = {trim(text.substr(eq + 1)), line};
                else if (section == "benchmark")
                    cfg.benchmark[trim(text.substr(0, eq))] = {trim(text.substr(eq + 1)), line};
            }
            return cfg;
        }

        /** The keys only 3D (SE(3)) problems have; OMPL.app's benchmark reads a file as 3D when it has all of
            the start and goal ones. */
        const std::vector<std::string> &threeDimensionalPoseKeys()
        {
            static const std::vector<std::string> keys{"start.z", "start.axis.x", "start.axis.y", "start.axis.z",
                                                       "goal.z",  "goal.axis.x",  "goal.axis.y",  "goal.axis.z"};
            return keys;
        }

        /** True for a 3D problem; throws if only some of the 3D pose keys are there. */
        bool isThreeDimensional(const ConfigFile &cfg)
        {
            std::vector<std::string> present, absent;
            for (const std::string &key : threeDimensionalPoseKeys())
                (cfg.has(key) ? present : absent).push_back(key);
            if (!present.empty() && !absent.empty())
                throw EnvironmentError(cfg.file, cfg.get(present.front()).line, "problem." + absent.front(),
                                       "missing: a 3D problem needs start.z, goal.z and start.axis.*, goal.axis.*");
            return absent.empty();
        }

        /** Every key must be one OMPL.app writes for geometric problems; control problems are named as such. */
        void checkKeys(const ConfigFile &cfg)
        {
            std::set<std::string> known{"name",
                                        "world",
                                        "robot",
                                        "start.x",
                                        "start.y",
                                        "start.theta",
                                        "goal.x",
                                        "goal.y",
                                        "goal.theta",
                                        "volume.min.x",
                                        "volume.min.y",
                                        "volume.max.x",
                                        "volume.max.y",
                                        "volume.min.z",
                                        "volume.max.z",
                                        "objective",
                                        "objective.threshold",
                                        "statespace",
                                        "turningradius",
                                        "threshold",
                                        "solution_length",
                                        "sampler"};
            known.insert(threeDimensionalPoseKeys().begin(), threeDimensionalPoseKeys().end());
            for (const auto &[key, entry] : cfg.problem)
            {
                if (key == "control")
                    throw EnvironmentError(cfg.file, entry.line, "problem.control",
                                           "control problems ('" + entry.value +
                                               "': kinematic or dynamic cars) are not supported, only geometric ones");
                if (known.count(key) == 0)
                    throw EnvironmentError(cfg.file, entry.line, "problem." + key, "unknown key");
            }
            for (const auto &[key, entry] : cfg.benchmark)
                if (key != "time_limit" && key != "mem_limit" && key != "run_count" && key != "output" &&
                    key != "save_paths" && key != "simplify")
                    throw EnvironmentError(
                        cfg.file, entry.line, "benchmark." + key,
                        "unknown key (time_limit, mem_limit, run_count, output, save_paths, simplify)");
        }

        /** `sampler` must name one of OMPL.app's valid-state samplers; `threshold` (goal tolerance) and
            `solution_length` must be numbers. They are read and not used: goals here are reached exactly and planners
            sample uniformly. */
        void checkPlanningKeys(const ConfigFile &cfg)
        {
            const std::set<std::string> samplers{"uniform", "gaussian", "obstacle_based", "max_clearance",
                                                 "bridge_test"};
            if (cfg.has("sampler") && samplers.count(cfg.get("sampler").value) == 0)
                throw EnvironmentError(cfg.file, cfg.get("sampler").line, "problem.sampler",
                                       "unknown sampler '" + cfg.get("sampler").value +
                                           "' (uniform, gaussian, obstacle_based, max_clearance, bridge_test)");
            for (const std::string key : {"threshold", "solution_length"})
                if (cfg.has(key))
                    cfg.number(key);
        }

        /** The planar space: SE(2), or `statespace = dubins | reedsshepp` with `turningradius` (1 by default), as
            OMPL.app's benchmark makes it. */
        SpaceType planarSpace(const ConfigFile &cfg, Environment &env)
        {
            const std::string name = cfg.has("statespace") ? cfg.get("statespace").value : "";
            SpaceType type = SpaceType::SE2;
            if (name == "dubins")
                type = SpaceType::DUBINS;
            else if (name == "reedsshepp")
                type = SpaceType::REEDS_SHEPP;
            else if (!name.empty())
                throw EnvironmentError(cfg.file, cfg.get("statespace").line, "problem.statespace",
                                       "'" + name + "' is not supported (dubins, reedsshepp; none for SE(2))");
            if (cfg.has("turningradius"))
            {
                if (!isCar(type))
                    throw EnvironmentError(cfg.file, cfg.get("turningradius").line, "problem.turningradius",
                                           "only statespace = dubins or reedsshepp has one");
                env.turningRadius = cfg.number("turningradius");
                if (!(env.turningRadius > 0.0))
                    throw EnvironmentError(cfg.file, cfg.get("turningradius").line, "problem.turningradius",
                                           "must be positive");
            }
            return type;
        }

        /** `objective` may only be `length`; `objective.threshold` must be a number (and is not used). */
        void checkObjective(const ConfigFile &cfg)
        {
            if (cfg.has("objective") && cfg.get("objective").value != "length")
                throw EnvironmentError(cfg.file, cfg.get("objective").line, "problem.objective",
                                       "'" + cfg.get("objective").value + "' is not supported (length only)");
            if (cfg.has("objective.threshold"))
                cfg.number("objective.threshold");
        }

        /** `[benchmark]`: positive time and memory limits, a whole run count; `output`, `save_paths` and `simplify`
            are OMPL.app benchmark's own output settings, read and not used (the harness writes its own files). */
        BenchmarkDefaults readBenchmarkDefaults(const ConfigFile &cfg)
        {
            BenchmarkDefaults defaults;
            for (const auto &[key, entry] : cfg.benchmark)
            {
                if (key == "output" || key == "save_paths" || key == "simplify")
                    continue;
                const double value = cfg.parse(entry, "benchmark." + key);
                if (!(value > 0.0))
                    throw EnvironmentError(cfg.file, entry.line, "benchmark." + key, "must be positive");
                if (key == "time_limit")
                    defaults.timeLimit = value;
                else if (key == "mem_limit")
                    defaults.memoryLimit = value;
                else if (value != std::floor(value) || value > 1e9)
                    throw EnvironmentError(cfg.file, entry.line, "benchmark." + key, "must be a whole number");
                else
                    defaults.runCount = static_cast<unsigned int>(value);
            }
            return defaults;
        }

        /** A problem's meshes and bounds, in 3D whatever the problem's dimension. */
        struct MeshProblem
        {
            collision::TriangleMesh robot, world;
            Eigen::Vector3d low, high;  ///< of the robot's position; only x and y are used by planar problems
        };

        /** The robot and world meshes, and the bounds (`volume.*`, else the world's bounding box as in OMPL.app).
            OMPL.app shifts the robot by the mean of its vertices (in x and y only for 2D problems), so that the
            poses in the file place that point. */
        MeshProblem readMeshes(const ConfigFile &cfg, bool threeD)
        {
            MeshProblem problem{cfg.mesh("robot"), cfg.mesh("world"), {}, {}};
            Eigen::Vector3d mean = Eigen::Vector3d::Zero();
            for (const Eigen::Vector3d &v : problem.robot.vertices)
                mean += v;
            mean /= static_cast<double>(problem.robot.vertices.size());
            if (!threeD)
                mean.z() = 0.0;
            for (Eigen::Vector3d &v : problem.robot.vertices)
                v -= mean;
            const std::size_t dimensions = threeD ? 3 : 2;
            if (cfg.has("volume.min.x"))
            {
                const auto corner = [&](const std::string &prefix) {
                    return Eigen::Vector3d(cfg.number(prefix + "x"), cfg.number(prefix + "y"),
                                           threeD ? cfg.number(prefix + "z") : 0.0);
                };
                problem.low = corner("volume.min.");
                problem.high = corner("volume.max.");
            }
            else
            {
                problem.low = problem.high = problem.world.vertices.front();
                for (const Eigen::Vector3d &v : problem.world.vertices)
                {
                    problem.low = problem.low.cwiseMin(v);
                    problem.high = problem.high.cwiseMax(v);
                }
            }
            if (!(problem.low.head(dimensions).array() < problem.high.head(dimensions).array()).all())
                throw EnvironmentError(cfg.file, cfg.get(cfg.has("volume.min.x") ? "volume.min.x" : "world").line,
                                       "problem.volume", "min must be below max");
            return problem;
        }

        /** A planar problem's robot, world and bounds. */
        void readGeometry(const ConfigFile &cfg, Environment &env)
        {
            MeshProblem problem = readMeshes(cfg, false);
            env.robot = collision::PlanarRobot::fromMesh(std::move(problem.robot));
            env.obstacles.emplace_back(std::move(problem.world));
            env.low = problem.low.head<2>();
            env.high = problem.high.head<2>();
        }

        /** A 3D problem's robot, world and bounds. */
        void readSpatialGeometry(const ConfigFile &cfg, Environment &env)
        {
            MeshProblem problem = readMeshes(cfg, true);
            env.spatial.robot = collision::SpatialRobot::fromMesh(std::move(problem.robot));
            env.spatial.obstacles.emplace_back(std::move(problem.world));
            env.spatial.low = problem.low;
            env.spatial.high = problem.high;
        }

        /** A 3D pose [x, y, z, qx, qy, qz, qw] from `prefix.x/y/z`, `prefix.theta` and `prefix.axis.*`, as OMPL's
            SO3StateSpace::StateType::setAxisAngle makes it (the axis normalised; identity for a zero axis). */
        std::vector<double> spatialPose(const ConfigFile &cfg, const std::string &prefix)
        {
            const Eigen::Vector3d axis(cfg.number(prefix + ".axis.x"), cfg.number(prefix + ".axis.y"),
                                       cfg.number(prefix + ".axis.z"));
            const double angle = cfg.number(prefix + ".theta");
            Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
            if (axis.norm() > 1e-9)
                q = Eigen::AngleAxisd(angle, axis.normalized());
            return {cfg.number(prefix + ".x"),
                    cfg.number(prefix + ".y"),
                    cfg.number(prefix + ".z"),
                    q.x(),
                    q.y(),
                    q.z(),
                    q.w()};
        }
    }  // namespace

    Environment loadOmplAppConfig(const std::string &file)
    {
        const ConfigFile cfg = readIni(file);
        checkKeys(cfg);
        Environment env;
        env.file = file;
        env.name = cfg.has("name") ? cfg.get("name").value : fs::path(file).stem().string();
        checkObjective(cfg);
        checkPlanningKeys(cfg);
        env.benchmark = readBenchmarkDefaults(cfg);
        if (isThreeDimensional(cfg))
        {
            for (const std::string key : {"statespace", "turningradius"})
                if (cfg.has(key))
                    throw EnvironmentError(cfg.file, cfg.get(key).line, "problem." + key,
                                           "only planar problems have one");
            env.spaceType = SpaceType::SE3;
            readSpatialGeometry(cfg, env);
            env.start = spatialPose(cfg, "start");
            env.goal = spatialPose(cfg, "goal");
        }
        else
        {
            for (const std::string key : {"volume.min.z", "volume.max.z"})
                if (cfg.has(key))
                    throw EnvironmentError(cfg.file, cfg.get(key).line, "problem." + key,
                                           "a planar problem (no start.z) has no z bounds");
            env.spaceType = planarSpace(cfg, env);
            readGeometry(cfg, env);
            env.start = {cfg.number("start.x"), cfg.number("start.y"), cfg.number("start.theta")};
            env.goal = {cfg.number("goal.x"), cfg.number("goal.y"), cfg.number("goal.theta")};
        }
        env.lines["start"] = cfg.get("start.x").line;
        env.lines["goal"] = cfg.get("goal.x").line;
        // What the setup's errors name: the space is the [problem] section, the obstacles its world, and the margin
        // and motion check follow from its robot.
        env.lines["space"] = cfg.problemLine;
        env.lines["obstacles"] = cfg.get("world").line;
        env.lines["clearance"] = env.lines["motion_validation"] = cfg.get("robot").line;
        // Sound by default: the strictest check at a small margin (OMPL.app's own check is "omplapp" by name).
        env.motionCheck = strictestMotionCheck(env);
        env.clearance = omplAppDefaultMargin(env);
        env.defaultMargin = true;
        return env;
    }
}  // namespace ompl_ext::environment
