#ifndef OMPL_EXT_COLLISION_MESH_LOADER_
#define OMPL_EXT_COLLISION_MESH_LOADER_

#include "ompl_ext/collision/Shapes.h"

#include <string>

namespace ompl_ext::collision
{
    /** \brief Load every mesh of a model file (any format Assimp reads: .dae, .obj, .stl, ...) as one triangle
        mesh, imported as OMPL.app does: its Assimp post-processing flags (normals, triangulation, joined
        vertices, sorted primitive types, optimised graph), the file's up axis honoured and every node transform
        applied. Throws std::runtime_error naming the
        file if it cannot be read or has no triangles. */
    TriangleMesh loadMesh(const std::string &file);

    /** \brief Write \e mesh to \e file in the format Assimp names \e formatId ("collada", "obj", "stl", ...). */
    void saveMesh(const TriangleMesh &mesh, const std::string &file, const std::string &formatId = "collada");
}  // namespace ompl_ext::collision

#endif
