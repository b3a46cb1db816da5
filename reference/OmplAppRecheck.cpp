// ompl_ext_omplapp_recheck PROBLEM.cfg PATH [--step S]: an independent re-check of a path in an OMPL.app problem. It
// reads the .cfg's world and robot itself, imports the meshes with Assimp as OMPL.app does (its import flags, node
// transforms applied, the robot shifted by the mean of its vertices, in x and y only for planar problems), builds
// FCL BVHs and tests the robot against the world at dense samples of every motion, interpolated here (positions
// linearly, the yaw along the shorter arc, quaternions by slerp). It shares no code with the library's loader,
// checkers or validators. Exit 0: no sample collides; 1: some do; 2: bad input.
#include <CLI/CLI.hpp>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/geometry/bvh/BVH_model.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
    namespace fs = std::filesystem;
    using Model = fcl::BVHModel<fcl::OBBRSSd>;

    /** The [problem] section's `key = value` entries (the only keys this check needs: world, robot, start.z). */
    std::map<std::string, std::string> readProblem(const std::string &file)
    {
        std::ifstream in(file);
        if (!in)
            throw std::runtime_error(file + ": cannot be read");
        std::map<std::string, std::string> keys;
        std::string line, section;
        auto trim = [](std::string s) {
            s.erase(0, s.find_first_not_of(" \t\r"));
            s.erase(s.find_last_not_of(" \t\r") + 1);
            return s;
        };
        while (std::getline(in, line))
        {
            line = trim(line);
            if (line.empty() || line[0] == '#' || line[0] == ';')
                continue;
            if (line.front() == '[')
                section = line;
            else if (section == "[problem]" && line.find('=') != std::string::npos)
                keys[trim(line.substr(0, line.find('=')))] = trim(line.substr(line.find('=') + 1));
        }
        return keys;
    }

    /** A scene as OMPL.app extracts it: every triangle's corners and the mean of its vertices (each vertex once, as
        its sceneCenter counts them), node transforms applied. */
    struct Scene
    {
        std::vector<Eigen::Vector3d> corners;
        Eigen::Vector3d vertexMean{Eigen::Vector3d::Zero()};
    };

    Scene importScene(const std::string &file)
    {
        Assimp::Importer importer;
        const aiScene *scene =
            importer.ReadFile(file, aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                        aiProcess_SortByPType | aiProcess_OptimizeGraph);
        if (scene == nullptr || !scene->HasMeshes())
            throw std::runtime_error(file + ": no meshes (" + importer.GetErrorString() + ")");
        Scene out;
        std::size_t vertices = 0;
        std::vector<std::pair<const aiNode *, aiMatrix4x4>> nodes{{scene->mRootNode, aiMatrix4x4()}};
        while (!nodes.empty())
        {
            auto [node, parent] = nodes.back();
            nodes.pop_back();
            const aiMatrix4x4 transform = parent * node->mTransformation;
            for (unsigned int m = 0; m < node->mNumMeshes; ++m)
            {
                const aiMesh *mesh = scene->mMeshes[node->mMeshes[m]];
                for (unsigned int v = 0; v < mesh->mNumVertices; ++v)
                {
                    const aiVector3D p = transform * mesh->mVertices[v];
                    out.vertexMean += Eigen::Vector3d(p.x, p.y, p.z);
                    ++vertices;
                }
                for (unsigned int f = 0; f < mesh->mNumFaces; ++f)
                    if (mesh->mFaces[f].mNumIndices == 3)
                        for (unsigned int k = 0; k < 3; ++k)
                        {
                            const aiVector3D v = transform * mesh->mVertices[mesh->mFaces[f].mIndices[k]];
                            out.corners.emplace_back(v.x, v.y, v.z);
                        }
            }
            for (unsigned int c = 0; c < node->mNumChildren; ++c)
                nodes.emplace_back(node->mChildren[c], transform);
        }
        out.vertexMean /= double(vertices);
        return out;
    }

    std::shared_ptr<Model> model(const std::vector<Eigen::Vector3d> &corners, const Eigen::Vector3d &shift)
    {
        auto bvh = std::make_shared<Model>();
        bvh->beginModel();
        for (std::size_t i = 0; i + 2 < corners.size(); i += 3)
            bvh->addTriangle(corners[i] - shift, corners[i + 1] - shift, corners[i + 2] - shift);
        bvh->endModel();
        return bvh;
    }

    /** A pose: position and orientation. */
    struct Pose
    {
        Eigen::Vector3d position;
        Eigen::Quaterniond rotation;
    };

    /** Rows of OMPL's printAsMatrix: x y yaw (planar) or x y z qx qy qz qw (3D). */
    std::vector<Pose> readPath(const std::string &file, bool threeD)
    {
        std::ifstream in(file);
        if (!in)
            throw std::runtime_error(file + ": cannot be read");
        std::vector<Pose> poses;
        std::string line;
        int row = 0;
        while (std::getline(in, line))
        {
            ++row;
            std::istringstream numbers(line);
            std::vector<double> v;
            for (double x; numbers >> x;)
                v.push_back(x);
            if (v.empty())
                continue;
            if (v.size() != (threeD ? 7u : 3u))
                throw std::runtime_error(file + ":" + std::to_string(row) + ": expected " + (threeD ? "7" : "3") +
                                         " numbers, got " + std::to_string(v.size()));
            if (threeD)
                poses.push_back({{v[0], v[1], v[2]}, Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized()});
            else
                poses.push_back(
                    {{v[0], v[1], 0.0}, Eigen::Quaterniond(Eigen::AngleAxisd(v[2], Eigen::Vector3d::UnitZ()))});
        }
        if (poses.size() < 2)
            throw std::runtime_error(file + ": a path needs at least two rows");
        return poses;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Independent re-check of a path in an OMPL.app problem: FCL meshes loaded here, dense samples"};
    std::string cfg, pathFile;
    double stepFraction = 1e-3;
    app.add_option("problem", cfg, "OMPL.app problem (.cfg)")->required();
    app.add_option("path", pathFile, "path (printAsMatrix rows)")->required();
    app.add_option("--step", stepFraction,
                   "largest displacement of any robot point between samples, as a fraction of the robot's narrowest "
                   "extent")
        ->check(CLI::PositiveNumber);
    CLI11_PARSE(app, argc, argv);
    try
    {
        const auto keys = readProblem(cfg);
        for (const char *key : {"world", "robot"})
            if (keys.count(key) == 0)
                throw std::runtime_error(cfg + ": no problem." + key);
        const fs::path dir = fs::path(cfg).parent_path();
        const bool threeD = keys.count("start.z") != 0;
        const Scene robotScene = importScene((dir / keys.at("robot")).string());
        const std::vector<Eigen::Vector3d> &robotCorners = robotScene.corners;
        Eigen::Vector3d shift = robotScene.vertexMean;
        if (!threeD)
            shift.z() = 0.0;
        const auto robot = model(robotCorners, shift);
        const auto world = model(importScene((dir / keys.at("world")).string()).corners, Eigen::Vector3d::Zero());

        Eigen::Vector3d low = robotCorners.front() - shift, high = low;
        double radius = 0.0;
        for (const Eigen::Vector3d &c : robotCorners)
        {
            low = low.cwiseMin(c - shift), high = high.cwiseMax(c - shift);
            radius = std::max(radius, (c - shift).norm());
        }
        const double narrowest = threeD ? (high - low).minCoeff() : (high - low).head<2>().minCoeff();
        const double step = stepFraction * narrowest;

        const std::vector<Pose> poses = readPath(pathFile, threeD);
        fcl::CollisionObjectd worldObject(world, fcl::Transform3d::Identity());
        unsigned long samples = 0, colliding = 0, collidingMotions = 0;
        for (std::size_t i = 0; i + 1 < poses.size(); ++i)
        {
            const Pose &a = poses[i], &b = poses[i + 1];
            const double sweep = (b.position - a.position).norm() + radius * a.rotation.angularDistance(b.rotation);
            const auto n = static_cast<unsigned long>(std::ceil(sweep / step)) + 1;
            bool hit = false;
            for (unsigned long k = 0; k <= n; ++k)
            {
                const double t = double(k) / double(n);
                fcl::Transform3d tf = fcl::Transform3d::Identity();
                tf.translation() = a.position + t * (b.position - a.position);
                tf.linear() = a.rotation.slerp(t, b.rotation).toRotationMatrix();
                fcl::CollisionObjectd robotObject(robot, tf);
                fcl::CollisionRequestd request;
                fcl::CollisionResultd result;
                fcl::collide(&robotObject, &worldObject, request, result);
                ++samples;
                if (result.isCollision())
                {
                    ++colliding;
                    hit = true;
                }
            }
            collidingMotions += hit;
        }
        std::cout << pathFile << ": " << samples << " samples (at most " << step << " apart in robot sweep), "
                  << colliding << " in collision, on " << collidingMotions << " of " << poses.size() - 1
                  << " motions\n";
        return colliding == 0 ? 0 : 1;
    }
    catch (const std::exception &e)
    {
        std::cerr << "ompl_ext_omplapp_recheck: " << e.what() << "\n";
        return 2;
    }
}
