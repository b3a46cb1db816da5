#include "ompl_ext/collision/BvhModel.h"

#include <stdexcept>
#include <vector>

namespace ompl_ext::collision
{
    std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvhModel(const TriangleMesh &mesh)
    {
        if (mesh.triangles.empty())
            throw std::invalid_argument("mesh '" + mesh.source + "' has no triangles");
        auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        std::vector<fcl::Triangle> triangles;
        for (const auto &t : mesh.triangles)
            triangles.emplace_back(t[0], t[1], t[2]);
        model->beginModel();
        model->addSubModel(mesh.vertices, triangles);
        model->endModel();
        return model;
    }
}  // namespace ompl_ext::collision
