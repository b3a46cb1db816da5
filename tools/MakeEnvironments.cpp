// Writes the project's own environments (docs/environments.md) into a directory: YAML problems, the car mesh,
// initial paths, and a small OMPL.app-style .cfg with its meshes for testing the loader. Every world is seeded, so
// running this again reproduces the same geometry (the Collada files also carry a time stamp). The boxes_r2
// optimum comes from the visibility graph.
#include "GridGeodesic.h"
#include "VisibilityGraph.h"

#include "ompl_ext/collision/MeshLoader.h"
#include "ompl_ext/environment/EnvironmentLoader.h"
#include "ompl_ext/spaces/SphereStateSpace.h"

#include <CLI/CLI.hpp>
#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace
{
    namespace fs = std::filesystem;
    namespace oc = ompl_ext::collision;
    namespace oe = ompl_ext::environment;
    using Eigen::Vector2d;
    using Eigen::Vector3d;

    oe::Environment planar(const std::string &name, oe::SpaceType space, Vector2d high)
    {
        oe::Environment env;
        env.name = name;
        env.spaceType = space;
        env.low = {0.0, 0.0};
        env.high = high;
        return env;
    }

    /** A car-like outline (a box with a tapered nose), 1.0 long and 0.5 wide, extruded ±0.25. */
    oc::TriangleMesh carMesh(const std::string &file)
    {
        oc::Polygon outline{{{-0.5, -0.25}, {0.3, -0.25}, {0.5, -0.1}, {0.5, 0.1}, {0.3, 0.25}, {-0.5, 0.25}}};
        oc::TriangleMesh mesh = oc::extrude(outline, -0.25, 0.25);
        mesh.source = file;
        return mesh;
    }

    oc::Box wall(Vector2d a, Vector2d b, double thickness)
    {
        const Vector2d d = b - a;
        return {0.5 * (a + b), {d.norm() + thickness, thickness}, std::atan2(d.y(), d.x())};
    }

    /** Perfect maze on a cells × cells grid by randomised depth-first search; walls are boxes. */
    std::vector<oc::PlanarObstacle> maze(int cells, double cell, double thickness, unsigned int seed)
    {
        ompl::RNG rng(seed);
        // east[x][y]: wall between (x, y) and (x+1, y); north[x][y]: between (x, y) and (x, y+1).
        std::vector<std::vector<bool>> east(cells, std::vector<bool>(cells, true)),
            north(cells, std::vector<bool>(cells, true)), seen(cells, std::vector<bool>(cells, false));
        std::vector<std::pair<int, int>> stack{{0, 0}};
        seen[0][0] = true;
        while (!stack.empty())
        {
            const auto [x, y] = stack.back();
            std::vector<std::pair<int, int>> next;
            for (const auto &[dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
                if (x + dx >= 0 && x + dx < cells && y + dy >= 0 && y + dy < cells && !seen[x + dx][y + dy])
                    next.emplace_back(x + dx, y + dy);
            if (next.empty())
            {
                stack.pop_back();
                continue;
            }
            const auto [nx, ny] = next[rng.uniformInt(0, static_cast<int>(next.size()) - 1)];
            if (nx != x)
                east[std::min(x, nx)][y] = false;
            else
                north[x][std::min(y, ny)] = false;
            seen[nx][ny] = true;
            stack.emplace_back(nx, ny);
        }
        std::vector<oc::PlanarObstacle> walls;
        for (int x = 0; x < cells; ++x)
            for (int y = 0; y < cells; ++y)
            {
                if (x + 1 < cells && east[x][y])
                    walls.emplace_back(wall({(x + 1) * cell, y * cell}, {(x + 1) * cell, (y + 1) * cell}, thickness));
                if (y + 1 < cells && north[x][y])
                    walls.emplace_back(wall({x * cell, (y + 1) * cell}, {(x + 1) * cell, (y + 1) * cell}, thickness));
            }
        return walls;
    }

    void writePath(const std::string &file, const std::vector<std::vector<double>> &rows)
    {
        std::ofstream out(file);
        out.precision(17);
        for (const auto &row : rows)
        {
            for (std::size_t i = 0; i < row.size(); ++i)
                out << (i ? " " : "") << row[i];
            out << "\n";
        }
    }

    std::vector<double> sphere(double longitude, double colatitude)
    {
        return {std::cos(longitude) * std::sin(colatitude), std::sin(longitude) * std::sin(colatitude),
                std::cos(colatitude)};
    }

    /** The bundled worlds' clearance margin δ: 5% of the robot's narrowest extent (box or mesh width, disc
        diameter), as practitioners pad obstacles by a few percent of the robot; for a point robot 0.1% of the
        larger side of the workspace (of π on S²). */
    double defaultClearance(const oe::Environment &env)
    {
        constexpr double kFraction = 0.05;
        if (env.spaceType == oe::SpaceType::SE3)
            return kFraction * env.spatial.robot.narrowestExtent();
        if (env.spaceType == oe::SpaceType::S2)
            return env.bodyRadius > 0.0 ? kFraction * 2.0 * env.bodyRadius : 1e-3 * M_PI;
        if (env.robot.type == oc::PlanarRobot::Type::POINT)
            return 1e-3 * (env.high - env.low).maxCoeff();
        return kFraction * env.robot.narrowestExtent();
    }

    void save(oe::Environment env, const fs::path &dir)
    {
        env.clearance = defaultClearance(env);
        const std::string file = (dir / (env.name + ".yaml")).string();
        oe::saveYamlEnvironment(env, file);
        oe::loadYamlEnvironment(file).makeSimpleSetup();  // round trip: start and goal valid
        std::cout << "wrote " << file << "\n";
    }

    /** paper_r2: the paper's R² experiment, with its initial path. */
    void writePaperR2(const fs::path &dir)
    {
        oe::Environment env = planar("paper_r2", oe::SpaceType::R2, {5.0, 3.0});
        env.low = {-1.0, -2.0};
        env.start = {0.0, 0.0};
        env.goal = {3.75, 0.75};
        env.optimum = std::hypot(3.75, 0.75);
        env.initialPath = (dir / "paper_r2.path").string();
        writePath(env.initialPath, {{0, 0}, {0.5, 1.2}, {1.5, 1.6}, {2.5, 0.2}, {3.2, -0.4}, {3.75, 0.75}});
        env.motionCheck = oe::MotionCheck::EXACT;
        save(env, dir);
    }

    /** paper_s2 (the paper's S² experiment, with its initial path) and s2_caps. */
    void writePaperS2AndCaps(const fs::path &dir)
    {
        const double pi = M_PI;
        oe::Environment env;
        env.name = "paper_s2";
        env.spaceType = oe::SpaceType::S2;
        env.start = {pi, pi / 2};
        env.goal = {0.55, 2.2};
        auto space = std::make_shared<ompl_ext::spaces::SphereStateSpace>();
        ompl::base::ScopedState<ompl_ext::spaces::SphereStateSpace> a(space), b(space);
        a->setLongitudeColatitude(pi, pi / 2);
        b->setLongitudeColatitude(0.55, 2.2);
        env.optimum = space->distance(a.get(), b.get());
        env.initialPath = (dir / "paper_s2.path").string();
        writePath(env.initialPath, {sphere(pi, pi / 2), sphere(4.2, 1.1), sphere(0.55, 2.2)});
        env.motionCheck = oe::MotionCheck::CERTIFIED;
        save(env, dir);
        // s2_caps: the paper's start and goal with three caps on and beside the great circle between them.
        env.name = "s2_caps";
        env.optimum.reset();
        env.initialPath.clear();
        env.bodyRadius = 0.02;
        ompl::base::ScopedState<ompl_ext::spaces::SphereStateSpace> on(space);
        for (const auto &[t, sideways, radius] : {std::tuple{0.5, 0.05, 0.35}, {0.2, -0.25, 0.2}, {0.8, 0.3, 0.25}})
        {
            space->interpolate(a.get(), b.get(), t, on.get());
            const Eigen::Vector3d p(on->x(), on->y(), on->z());
            const Eigen::Vector3d normal =
                Eigen::Vector3d(a->x(), a->y(), a->z()).cross(Eigen::Vector3d(b->x(), b->y(), b->z())).normalized();
            env.caps.push_back({(std::cos(sideways) * p + std::sin(sideways) * normal).normalized(), radius});
        }
        save(env, dir);
    }

    /** boxes_r2: 12 seeded boxes, point robot; optimum by the visibility graph. */
    void writeBoxesR2(const fs::path &dir)
    {
        oe::Environment env = planar("boxes_r2", oe::SpaceType::R2, {10.0, 10.0});
        env.start = {0.5, 0.5};
        env.goal = {9.5, 9.5};
        ompl::RNG rng(12);
        while (env.obstacles.size() < 12)
        {
            const oc::Box box{{rng.uniformReal(1.0, 9.0), rng.uniformReal(1.0, 9.0)},
                              {rng.uniformReal(0.5, 2.0), rng.uniformReal(0.5, 2.0)},
                              0.0};
            const bool clearOfEnds =
                (box.center - Vector2d(0.5, 0.5)).norm() > 1.8 && (box.center - Vector2d(9.5, 9.5)).norm() > 1.8;
            if (clearOfEnds)
                env.obstacles.emplace_back(box);
        }
        const ompl_ext::reference::VisibilityGraph graph(env.obstacles, env.low, env.high, 1e-9, defaultClearance(env));
        env.optimum = ompl_ext::reference::VisibilityGraph::length(graph.shortestPath({0.5, 0.5}, {9.5, 9.5}));
        env.motionCheck = oe::MotionCheck::EXACT;
        save(env, dir);
    }

    /** maze_se2: a 6 × 6 seeded maze of 3 m cells, a car-sized box. */
    void writeMazeSe2(const fs::path &dir, const oc::PlanarRobot &carBox)
    {
        oe::Environment env = planar("maze_se2", oe::SpaceType::SE2, {18.0, 18.0});
        env.obstacles = maze(6, 3.0, 0.3, 2026);
        env.robot = carBox;
        env.start = {1.5, 1.5, 0.0};
        env.goal = {16.5, 16.5, 0.0};
        env.motionCheck = oe::MotionCheck::DISCRETE;
        save(env, dir);
    }

    /** bugtrap_se2: a C-shaped polygon around the start, opening away from the goal (a classic bug trap); the car
        mesh. */
    void writeBugtrapSe2(const fs::path &dir, const oc::PlanarRobot &car)
    {
        const double pi = M_PI;
        oe::Environment env = planar("bugtrap_se2", oe::SpaceType::SE2, {20.0, 20.0});
        env.obstacles.emplace_back(
            oc::Polygon{{{5, 5}, {12, 5}, {12, 15}, {5, 15}, {5, 14}, {11, 14}, {11, 6}, {5, 6}}});
        env.robot = car;
        env.start = {9.0, 10.0, pi};
        env.goal = {17.0, 10.0, 0.0};
        env.motionCheck = oe::MotionCheck::DISCRETE;
        save(env, dir);
    }

    /** random_polygons_se2: 16 seeded star-shaped polygons. */
    void writeRandomPolygonsSe2(const fs::path &dir, const oc::PlanarRobot &carBox)
    {
        const double pi = M_PI;
        oe::Environment env = planar("random_polygons_se2", oe::SpaceType::SE2, {20.0, 20.0});
        ompl::RNG rng(16);
        while (env.obstacles.size() < 16)
        {
            const Vector2d c(rng.uniformReal(2.0, 18.0), rng.uniformReal(2.0, 18.0));
            if ((c - Vector2d(1.0, 1.0)).norm() < 3.5 || (c - Vector2d(19.0, 19.0)).norm() < 3.5)
                continue;
            const int n = rng.uniformInt(5, 8);
            oc::Polygon polygon;
            for (int k = 0; k < n; ++k)
            {
                const double angle = 2 * pi * (k + rng.uniformReal(0.1, 0.9)) / n, r = rng.uniformReal(0.6, 1.8);
                polygon.vertices.push_back(c + r * Vector2d(std::cos(angle), std::sin(angle)));
            }
            env.obstacles.emplace_back(polygon);
        }
        env.robot = carBox;
        env.start = {1.0, 1.0, 0.0};
        env.goal = {19.0, 19.0, pi / 2};
        env.motionCheck = oe::MotionCheck::DISCRETE;
        save(env, dir);
    }

    /** barriers_se2 and dubins_barriers: four walls with gaps at alternating heights. */
    void writeBarriers(const fs::path &dir, const oc::PlanarRobot &carBox)
    {
        oe::Environment env = planar("barriers_se2", oe::SpaceType::SE2, {20.0, 10.0});
        for (int i = 0; i < 4; ++i)
        {
            const double x = 4.0 + 4.0 * i, gap = i % 2 == 0 ? 8.0 : 2.0;
            env.obstacles.emplace_back(oc::Box{{x, 0.5 * (gap - 1.0)}, {0.4, gap - 1.0}, 0.0});
            env.obstacles.emplace_back(oc::Box{{x, 0.5 * (gap + 1.0 + 10.0)}, {0.4, 10.0 - gap - 1.0}, 0.0});
        }
        env.robot = carBox;
        env.start = {1.0, 5.0, 0.0};
        env.goal = {19.0, 5.0, 0.0};
        env.motionCheck = oe::MotionCheck::DISCRETE;
        save(env, dir);
        env.name = "dubins_barriers";
        env.spaceType = oe::SpaceType::DUBINS;
        env.motionCheck = oe::MotionCheck::CERTIFIED;
        env.turningRadius = 0.75;
        save(env, dir);
        // Reeds-Shepp has no certified check (its curves are not parametrised by arc length): discrete.
        env.name = "reedsshepp_barriers";
        env.spaceType = oe::SpaceType::REEDS_SHEPP;
        env.motionCheck = oe::MotionCheck::DISCRETE;
        save(env, dir);
    }

    /** Terrain (docs/terrain.md): each with a long wandering initial trail (the paper's exploring leader)
        and its reference length: exact on the corrugated surface (it unrolls), else the refined grid geodesic. */
    void writeTerrainWorlds(const fs::path &dir)
    {
        const auto terrainEnv = [&](const std::string &name, const oe::TerrainSurface &surface, Vector2d start,
                                    Vector2d goal) {
            oe::Environment env = planar(name, oe::SpaceType::TERRAIN, {10.0, 10.0});
            env.surface = surface;
            env.start = {start.x(), start.y()};
            env.goal = {goal.x(), goal.y()};
            const ompl_ext::terrain::HeightFieldPtr field = surface.make(env.low, env.high);
            if (const auto corrugated = std::dynamic_pointer_cast<ompl_ext::terrain::CorrugatedSurface>(field))
                env.optimum = corrugated->exactLength(start, goal);
            else
                env.bestKnown = ompl_ext::reference::gridGeodesic(*field, start, goal, 0.05).length;
            // The trail wanders across the chart line: three lateral swings of a fifth of its length.
            std::vector<std::vector<double>> rows;
            const Vector2d along = goal - start, across = Vector2d(-along.y(), along.x()).normalized();
            for (int i = 0; i <= 60; ++i)
            {
                const double s = i / 60.0;
                const Vector2d p = (start + s * along + 0.2 * along.norm() * std::sin(3.0 * M_PI * s) * across)
                                       .cwiseMax(env.low)
                                       .cwiseMin(env.high);
                rows.push_back({p.x(), p.y()});
            }
            env.initialPath = (dir / (name + ".path")).string();
            writePath(env.initialPath, rows);
            save(env, dir);
        };
        oe::TerrainSurface corrugated;
        corrugated.type = oe::SurfaceType::CORRUGATED;
        corrugated.amplitude = 1.0;
        corrugated.frequency = 3.0;
        terrainEnv("terrain_corrugated", corrugated, {1.0, 1.0}, {4.0, 9.0});
        // A pass between two hills, and a pit beside the way.
        oe::TerrainSurface hills;
        hills.type = oe::SurfaceType::GAUSSIANS;
        hills.hills = {{{4.0, 6.0}, 1.2, 2.0}, {{6.5, 3.5}, 1.2, 2.0}, {{7.5, 7.5}, 1.0, -1.5}};
        terrainEnv("terrain_hills", hills, {1.0, 1.5}, {9.0, 8.5});
        // A real-looking height map: seeded fractal noise (octaves of random Gaussian bumps) with a ridge
        // across the way, sampled 101 x 101 at 0.1 m and written as CSV.
        ompl::RNG rng(20261215);
        const int n = 101;
        std::vector<double> heights(n * n, 0.0);
        for (int octave = 0; octave < 4; ++octave)
        {
            const double sigma = 1.6 / (1 << octave), amplitude = 0.9 / (1 << octave);
            for (int bump = 0; bump < 6 * (1 << (2 * octave)) / (octave + 1); ++bump)
            {
                const Vector2d c(rng.uniformReal(0.0, 10.0), rng.uniformReal(0.0, 10.0));
                const double a = rng.uniformReal(-amplitude, amplitude);
                for (int i = 0; i < n; ++i)
                    for (int j = 0; j < n; ++j)
                        heights[i * n + j] +=
                            a * std::exp(-(Vector2d(0.1 * j, 0.1 * i) - c).squaredNorm() / (2.0 * sigma * sigma));
            }
        }
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                heights[i * n + j] += 1.5 * std::exp(-std::pow(0.1 * j + 0.1 * i - 10.0, 2) / 2.0);
        const std::string mapFile = (dir / "terrain_heightmap.csv").string();
        {
            std::ofstream map(mapFile);
            map.precision(6);
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j)
                    map << heights[i * n + j] << (j + 1 < n ? "," : "\n");
        }
        oe::TerrainSurface heightmap;
        heightmap.type = oe::SurfaceType::HEIGHTMAP;
        heightmap.file = mapFile;
        heightmap.metresPerPixel = 0.1;
        heightmap.heightScale = 1.0;
        terrainEnv("terrain_heightmap", heightmap, {1.0, 1.0}, {9.0, 9.0});
    }

    oe::Environment spatial(const std::string &name, const Vector3d &high)
    {
        oe::Environment env;
        env.name = name;
        env.spaceType = oe::SpaceType::SE3;
        env.spatial.low = Vector3d::Zero();
        env.spatial.high = high;
        env.motionCheck = oe::MotionCheck::CERTIFIED;
        return env;
    }

    /** An axis-aligned cuboid from corner \e a to corner \e b. */
    oc::Cuboid cuboid(const Vector3d &a, const Vector3d &b)
    {
        return oc::Cuboid{0.5 * (a + b), (b - a).cwiseAbs()};
    }

    /** A wall \e height high and \e thickness thick, along x at y = \e at (\e alongX) or along y at x = \e at,
        from \e from to \e to, with a door from \e doorFrom to \e doorTo along it, \e doorHeight high: two wall
        pieces and a lintel. */
    void addWallWithDoor(std::vector<oc::SpatialObstacle> &out, bool alongX, double at, double from, double to,
                         double doorFrom, double doorTo, double doorHeight, double height, double thickness)
    {
        const auto box = [&](double s0, double s1, double z0, double z1) {
            if (alongX)
                out.emplace_back(cuboid({s0, at - 0.5 * thickness, z0}, {s1, at + 0.5 * thickness, z1}));
            else
                out.emplace_back(cuboid({at - 0.5 * thickness, s0, z0}, {at + 0.5 * thickness, s1, z1}));
        };
        box(from, doorFrom, 0.0, height);
        box(doorTo, to, 0.0, height);
        box(doorFrom, doorTo, doorHeight, height);
    }

    /** SE(3) worlds (docs/environments.md): a box robot flying through an office floor, a flat plate
        rolling through the slots of a twisting passage, and a piano moved through an apartment. */
    void writeSpatialWorlds(const fs::path &dir)
    {
        {
            // office_se3: three full-height walls with doorways at alternating ends, and cubicle partitions
            // (1.5 m tall, so the robot can fly over them) in every room.
            oe::Environment env = spatial("office_se3", {20.0, 12.0, 3.0});
            const double doorY[3] = {1.0, 9.8, 1.0};
            for (int i = 0; i < 3; ++i)
                addWallWithDoor(env.spatial.obstacles, false, 5.0 * (i + 1), 0.0, 12.0, doorY[i], doorY[i] + 1.2, 2.2,
                                3.0, 0.15);
            ompl::RNG rng(20261218);
            for (int room = 0; room < 4; ++room)
                for (int k = 0; k < 3; ++k)
                {
                    const double x = 5.0 * room + rng.uniformReal(1.2, 3.8), y = rng.uniformReal(3.0, 9.0);
                    env.spatial.obstacles.emplace_back(k % 2 == 0 ?
                                                           cuboid({x - 1.0, y - 0.05, 0.0}, {x + 1.0, y + 0.05, 1.5}) :
                                                           cuboid({x - 0.05, y - 1.0, 0.0}, {x + 0.05, y + 1.0, 1.5}));
                }
            env.spatial.robot = oc::SpatialRobot::box({0.8, 0.5, 0.4});
            env.start = {1.0, 6.0, 1.0, 0.0, 0.0, 0.0, 1.0};
            env.goal = {19.0, 6.0, 1.0, 0.0, 0.0, 0.0, 1.0};
            save(env, dir);
        }
        {
            // twisting_passage_se3: four walls across the passage, each with a slot 1.6 × 0.8 at a seeded place,
            // turned horizontal and vertical in turn: the plate (1.0 wide, 0.15 thick) must roll a quarter turn
            // between walls.
            oe::Environment env = spatial("twisting_passage_se3", {10.0, 6.0, 6.0});
            ompl::RNG rng(20261219);
            for (int i = 0; i < 4; ++i)
            {
                const double x = 2.0 * (i + 1), y = rng.uniformReal(2.3, 3.7), z = rng.uniformReal(2.3, 3.7);
                const double halfY = i % 2 == 0 ? 0.8 : 0.4, halfZ = i % 2 == 0 ? 0.4 : 0.8;
                const auto slab = [&](double y0, double y1, double z0, double z1) {
                    env.spatial.obstacles.emplace_back(cuboid({x - 0.1, y0, z0}, {x + 0.1, y1, z1}));
                };
                slab(0.0, y - halfY, 0.0, 6.0);
                slab(y + halfY, 6.0, 0.0, 6.0);
                slab(y - halfY, y + halfY, 0.0, z - halfZ);
                slab(y - halfY, y + halfY, z + halfZ, 6.0);
            }
            env.spatial.robot = oc::SpatialRobot::box({0.4, 1.0, 0.15});
            env.start = {0.8, 3.0, 3.0, 0.0, 0.0, 0.0, 1.0};
            env.goal = {9.2, 3.0, 3.0, 0.0, 0.0, 0.0, 1.0};
            save(env, dir);
        }
        {
            // apartment_se3: the piano movers' problem. Three rooms off a hall, doors 1.4 wide and 2.1 high,
            // furniture (a table with a lamp above it, a sofa, a wardrobe, a sculpture mesh), a 2.6 m ceiling.
            oe::Environment env = spatial("apartment_se3", {12.0, 8.0, 2.6});
            addWallWithDoor(env.spatial.obstacles, false, 4.0, 0.0, 8.0, 1.0, 2.4, 2.1, 2.6, 0.12);
            addWallWithDoor(env.spatial.obstacles, true, 4.0, 4.0, 12.0, 9.0, 10.4, 2.1, 2.6, 0.12);
            addWallWithDoor(env.spatial.obstacles, false, 8.0, 4.0, 8.0, 6.0, 7.4, 2.1, 2.6, 0.12);
            env.spatial.obstacles.emplace_back(cuboid({5.2, 1.4, 0.0}, {6.8, 2.3, 0.75}));  // table
            env.spatial.obstacles.emplace_back(oc::Sphere{{6.0, 1.85, 2.1}, 0.3});          // lamp
            env.spatial.obstacles.emplace_back(cuboid({9.5, 0.1, 0.0}, {11.8, 1.0, 0.9}));  // sofa
            env.spatial.obstacles.emplace_back(cuboid({0.1, 3.0, 0.0}, {0.7, 5.0, 2.2}));   // wardrobe
            oc::TriangleMesh sculpture;  // an octahedron on a plinth in the hall
            const Vector3d c(7.0, 3.0, 1.0);
            for (const Vector3d &d : {Vector3d(0.5, 0, 0), Vector3d(-0.5, 0, 0), Vector3d(0, 0.5, 0),
                                      Vector3d(0, -0.5, 0), Vector3d(0, 0, 0.7), Vector3d(0, 0, -1.0)})
                sculpture.vertices.push_back(c + d);
            sculpture.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                   {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
            const std::string sculptureFile = (dir / "apartment_sculpture.dae").string();
            oc::saveMesh(sculpture, sculptureFile);
            env.spatial.obstacles.emplace_back(oc::loadMesh(sculptureFile));
            env.spatial.robot = oc::SpatialRobot::box({1.2, 0.5, 0.9});
            env.start = {2.0, 6.0, 0.6, 0.0, 0.0, 0.0, 1.0};
            env.goal = {10.2, 6.4, 0.6, 0.0, 0.0, std::sin(M_PI / 4), std::cos(M_PI / 4)};
            save(env, dir);
        }
    }

    /** Loader test fixtures in OMPL.app's format: a two-box world and a small robot, as Collada. */
    void writeLoaderFixtures(const std::string &testData)
    {
        const fs::path data(testData);
        oc::TriangleMesh world = oc::extrude(oc::Polygon{{{3, -4}, {4, -4}, {4, 4}, {3, 4}}}, -1, 1);
        const oc::TriangleMesh second = oc::extrude(oc::Polygon{{{6, -10}, {7, -10}, {7, 1}, {6, 1}}}, -1, 1);
        const int offset = static_cast<int>(world.vertices.size());
        world.vertices.insert(world.vertices.end(), second.vertices.begin(), second.vertices.end());
        for (const auto &t : second.triangles)
            world.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
        oc::saveMesh(world, (data / "tiny_world.dae").string());
        oc::saveMesh(oc::extrude(oc::Polygon{{{-0.4, -0.2}, {0.4, -0.2}, {0.4, 0.2}, {-0.4, 0.2}}}, -0.2, 0.2),
                     (data / "tiny_robot.dae").string());
        std::ofstream cfg(data / "tiny.cfg");
        cfg << "[problem]\nworld = tiny_world.dae\nrobot = tiny_robot.dae\nstart.x = 0.0\nstart.y = 0.0\n"
               "start.theta = 0.0\ngoal.x = 9.0\ngoal.y = 0.0\ngoal.theta = 0.0\nvolume.min.x = -1.0\n"
               "volume.min.y = -6.0\nvolume.max.x = 10.0\nvolume.max.y = 6.0\n\n[benchmark]\ntime_limit = 1.0\n"
               "mem_limit = 1000.0\nrun_count = 2\n\n[planner]\nrrtconnect =\n";
        std::cout << "wrote " << (data / "tiny.cfg").string() << "\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Write the bundled environments of ompl_ext"};
    std::string out = "environments", testData = "tests/data";
    app.add_option("--out", out, "directory for the environments")->capture_default_str();
    app.add_option("--test-data", testData, "directory for the loader's test fixtures")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    fs::create_directories(out);
    fs::create_directories(testData);
    const fs::path dir(out);

    // The car mesh, written with Assimp (Collada).
    const std::string carFile = (dir / "car.dae").string();
    oc::saveMesh(carMesh(carFile), carFile);
    const oc::PlanarRobot car = oc::PlanarRobot::fromMesh(oc::loadMesh(carFile));
    const oc::PlanarRobot carBox = oc::PlanarRobot::box(1.0, 0.5);

    writePaperR2(dir);
    writePaperS2AndCaps(dir);
    writeBoxesR2(dir);
    writeMazeSe2(dir, carBox);
    writeBugtrapSe2(dir, car);
    writeRandomPolygonsSe2(dir, carBox);
    writeBarriers(dir, carBox);
    writeTerrainWorlds(dir);
    writeSpatialWorlds(dir);
    writeLoaderFixtures(testData);
    return 0;
}
