#include "engine/importers/mesh_bounds.h"

#include <algorithm>
#include <limits>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope::importers {

MeshBounds ReadMeshBounds(const std::filesystem::path& file) {
  Assimp::Importer importer;
  // Only the geometry: no normals, no textures decoded beyond what the
  // reader does anyway.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TEXCOORDS | aiComponent_COLORS |
                                                          aiComponent_TEXTURES | aiComponent_MATERIALS);
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_PreTransformVertices | aiProcess_RemoveComponent);
  if (scene == nullptr || scene->mNumMeshes == 0)
    throw InputError(file.string(), 0, 0, "", fmt::format("cannot read the mesh: {}", importer.GetErrorString()));
  const double inf = std::numeric_limits<double>::infinity();
  MeshBounds b{Eigen::Vector3d::Constant(inf), Eigen::Vector3d::Constant(-inf)};
  std::size_t vertices = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Eigen::Vector3d q(p.x, p.y, p.z);
      b.min = b.min.cwiseMin(q);
      b.max = b.max.cwiseMax(q);
      ++vertices;
    }
  }
  if (vertices == 0) throw InputError(file.string(), 0, 0, "", "the mesh has no vertices");
  return b;
}

}  // namespace intentscope::importers
