#include "ompl_ext/collision/MeshLoader.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <memory>
#include <stdexcept>

namespace ompl_ext::collision
{
    namespace
    {
        void collect(const aiScene *scene, const aiNode *node, const aiMatrix4x4 &parent, TriangleMesh &out)
        {
            const aiMatrix4x4 transform = parent * node->mTransformation;
            for (unsigned int m = 0; m < node->mNumMeshes; ++m)
            {
                const aiMesh *mesh = scene->mMeshes[node->mMeshes[m]];
                const int offset = static_cast<int>(out.vertices.size());
                for (unsigned int v = 0; v < mesh->mNumVertices; ++v)
                {
                    const aiVector3D p = transform * mesh->mVertices[v];
                    out.vertices.emplace_back(p.x, p.y, p.z);
                }
                for (unsigned int f = 0; f < mesh->mNumFaces; ++f)
                    if (mesh->mFaces[f].mNumIndices == 3)
                    {
                        const unsigned int *i = mesh->mFaces[f].mIndices;
                        out.triangles.push_back({offset + static_cast<int>(i[0]), offset + static_cast<int>(i[1]),
                                                 offset + static_cast<int>(i[2])});
                    }
            }
            for (unsigned int c = 0; c < node->mNumChildren; ++c)
                collect(scene, node->mChildren[c], transform, out);
        }
    }  // namespace

    TriangleMesh loadMesh(const std::string &file)
    {
        Assimp::Importer importer;
        // OMPL.app's import (RigidBodyGeometry): these post-processing steps and Assimp's default properties, so
        // Collada's up axis is honoured (OMPL.app's SketchUp exports are Z_UP) and node transforms are kept.
        const aiScene *scene =
            importer.ReadFile(file, aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                        aiProcess_SortByPType | aiProcess_OptimizeGraph);
        if (scene == nullptr || scene->mRootNode == nullptr)
            throw std::runtime_error("cannot read mesh '" + file + "': " + importer.GetErrorString());
        TriangleMesh mesh;
        mesh.source = file;
        collect(scene, scene->mRootNode, aiMatrix4x4(), mesh);
        if (mesh.triangles.empty())
            throw std::runtime_error("mesh '" + file + "' has no triangles");
        return mesh;
    }

    void saveMesh(const TriangleMesh &mesh, const std::string &file, const std::string &formatId)
    {
        aiScene scene;
        scene.mRootNode = new aiNode();
        scene.mMaterials = new aiMaterial *[1] { new aiMaterial() };
        scene.mNumMaterials = 1;
        auto *out = new aiMesh();
        scene.mMeshes = new aiMesh *[1] { out };
        scene.mNumMeshes = 1;
        scene.mRootNode->mMeshes = new unsigned int[1]{0};
        scene.mRootNode->mNumMeshes = 1;
        out->mMaterialIndex = 0;
        out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
        out->mNumVertices = static_cast<unsigned int>(mesh.vertices.size());
        out->mVertices = new aiVector3D[out->mNumVertices];
        for (unsigned int i = 0; i < out->mNumVertices; ++i)
            out->mVertices[i] =
                aiVector3D(static_cast<ai_real>(mesh.vertices[i].x()), static_cast<ai_real>(mesh.vertices[i].y()),
                           static_cast<ai_real>(mesh.vertices[i].z()));
        out->mNumFaces = static_cast<unsigned int>(mesh.triangles.size());
        out->mFaces = new aiFace[out->mNumFaces];
        for (unsigned int f = 0; f < out->mNumFaces; ++f)
        {
            out->mFaces[f].mNumIndices = 3;
            out->mFaces[f].mIndices = new unsigned int[3];
            for (int k = 0; k < 3; ++k)
                out->mFaces[f].mIndices[k] = static_cast<unsigned int>(mesh.triangles[f][k]);
        }
        Assimp::Exporter exporter;
        if (exporter.Export(&scene, formatId, file) != AI_SUCCESS)
            throw std::runtime_error("cannot write mesh '" + file + "': " + exporter.GetErrorString());
    }
}  // namespace ompl_ext::collision
