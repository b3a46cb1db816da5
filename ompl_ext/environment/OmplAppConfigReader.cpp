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
    }  // namespace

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
                    throw EnvironmentError(file, line, "[" + section + "]",
                                           "unknown section (problem, benchmark, planner)");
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
        const std::set<std::string> known{
            "name",         "world",        "robot",        "start.x",    "start.y",
            "start.theta",  "goal.x",       "goal.y",       "goal.theta", "volume.min.x",
            "volume.min.y", "volume.max.x", "volume.max.y", "objective",  "objective.threshold"};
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
            const std::optional<double> value = detail::parseNumber(e.value);
            if (!value || !std::isfinite(*value))
                throw EnvironmentError(file, e.line, key, "expected a finite number, got '" + e.value + "'");
            return *value;
        };
        const auto number = [&](const std::string &key) { return parse(get(key), "problem." + key); };
        const auto mesh = [&](const std::string &key) {
            const IniEntry &e = get(key);
            try
            {
                return detail::meshNamedIn(file, e.value);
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
        env.spaceType = SpaceType::SE2;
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
            throw EnvironmentError(file, get(problem.count("volume.min.x") ? "volume.min.x" : "world").line,
                                   "problem.volume", "min must be below max");
        env.start = {number("start.x"), number("start.y"), number("start.theta")};
        env.goal = {number("goal.x"), number("goal.y"), number("goal.theta")};
        env.lines["start"] = get("start.x").line;
        env.lines["goal"] = get("goal.x").line;
        env.motionCheck = MotionCheck::DISCRETE;
        env.resolution = 0.01;  // OMPL's default, as OMPL.app plans
        return env;
    }
}  // namespace ompl_ext::environment
