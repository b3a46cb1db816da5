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

        /** Every key must be one OMPL.app writes for geometric planar problems; 3D and control problems are named
            as such. */
        void checkKeys(const ConfigFile &cfg)
        {
            const std::set<std::string> known{
                "name",         "world",        "robot",        "start.x",    "start.y",
                "start.theta",  "goal.x",       "goal.y",       "goal.theta", "volume.min.x",
                "volume.min.y", "volume.max.x", "volume.max.y", "objective",  "objective.threshold"};
            for (const auto &[key, entry] : cfg.problem)
            {
                const bool threeD = key == "start.z" || key == "goal.z" || key == "volume.min.z" ||
                                    key == "volume.max.z" || key.rfind("start.axis", 0) == 0 ||
                                    key.rfind("goal.axis", 0) == 0;
                if (threeD)
                    throw EnvironmentError(cfg.file, entry.line, "problem." + key,
                                           "3D problems are not supported (planar SE(2) only)");
                if (key == "control")
                    throw EnvironmentError(cfg.file, entry.line, "problem.control",
                                           "control problems ('" + entry.value +
                                               "': kinematic or dynamic cars) are not supported, only geometric ones");
                if (known.count(key) == 0)
                    throw EnvironmentError(cfg.file, entry.line, "problem." + key, "unknown key");
            }
            for (const auto &[key, entry] : cfg.benchmark)
                if (key != "time_limit" && key != "mem_limit" && key != "run_count")
                    throw EnvironmentError(cfg.file, entry.line, "benchmark." + key,
                                           "unknown key (time_limit, mem_limit, run_count)");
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

        /** `[benchmark]`: positive time and memory limits, a whole run count. */
        BenchmarkDefaults readBenchmarkDefaults(const ConfigFile &cfg)
        {
            BenchmarkDefaults defaults;
            for (const auto &[key, entry] : cfg.benchmark)
            {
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

        /** The robot and world meshes, and the bounds (`volume.*`, else the world's bounding box as in OMPL.app).
            OMPL.app shifts the robot by the mean of its vertices (in x and y only for 2D problems), so that the
            poses in the file place that point. */
        void readGeometry(const ConfigFile &cfg, Environment &env)
        {
            collision::TriangleMesh robot = cfg.mesh("robot");
            Eigen::Vector2d mean = Eigen::Vector2d::Zero();
            for (const Eigen::Vector3d &v : robot.vertices)
                mean += v.head<2>();
            mean /= static_cast<double>(robot.vertices.size());
            for (Eigen::Vector3d &v : robot.vertices)
                v.head<2>() -= mean;
            env.robot = collision::PlanarRobot::fromMesh(std::move(robot));
            const collision::TriangleMesh world = cfg.mesh("world");
            env.obstacles.emplace_back(world);
            if (cfg.has("volume.min.x"))
            {
                env.low = {cfg.number("volume.min.x"), cfg.number("volume.min.y")};
                env.high = {cfg.number("volume.max.x"), cfg.number("volume.max.y")};
            }
            else
            {
                env.low = env.high = world.vertices.front().head<2>();
                for (const Eigen::Vector3d &v : world.vertices)
                {
                    env.low = env.low.cwiseMin(v.head<2>());
                    env.high = env.high.cwiseMax(v.head<2>());
                }
            }
            if (!(env.low.array() < env.high.array()).all())
                throw EnvironmentError(cfg.file, cfg.get(cfg.has("volume.min.x") ? "volume.min.x" : "world").line,
                                       "problem.volume", "min must be below max");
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
        env.benchmark = readBenchmarkDefaults(cfg);
        env.spaceType = SpaceType::SE2;
        readGeometry(cfg, env);
        env.start = {cfg.number("start.x"), cfg.number("start.y"), cfg.number("start.theta")};
        env.goal = {cfg.number("goal.x"), cfg.number("goal.y"), cfg.number("goal.theta")};
        env.lines["start"] = cfg.get("start.x").line;
        env.lines["goal"] = cfg.get("goal.x").line;
        env.motionCheck = MotionCheck::DISCRETE;
        env.resolution = 0.01;  // OMPL's default, as OMPL.app plans
        return env;
    }
}  // namespace ompl_ext::environment
