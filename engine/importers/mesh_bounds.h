#pragma once

// The axis-aligned bounds of a mesh file in its own frame (internal to
// engine/importers): what an object's AOI box is when only its scanned mesh
// is known (HOT3D's object_library/<uid>.glb). Read with assimp, every node
// transform applied (aiProcess_PreTransformVertices).

#include <filesystem>

#include <Eigen/Core>

namespace intentscope::importers {

struct MeshBounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< in the mesh file's units (HOT3D: m)
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Vector3d Centre() const { return 0.5 * (min + max); }
  Eigen::Vector3d Size() const { return max - min; }
};

/// Throws InputError naming the file when it cannot be read or has no vertices.
MeshBounds ReadMeshBounds(const std::filesystem::path& file);

}  // namespace intentscope::importers
