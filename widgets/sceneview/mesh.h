#pragma once

// A triangle mesh in CPU memory: plain data, no OpenGL context needed, so it
// can be loaded on any thread and tested without a display. GpuMesh uploads it.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <QVector3D>

namespace intentscope::widgets {

/// Raised when a mesh file cannot be read; the message names the file and
/// what assimp (or our check) found wrong.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Interleaved-ready triangle soup: positions and per-vertex normals (same
/// length), and indices (three per triangle) into them. Units are whatever
/// the source used (see fitToBox).
struct Mesh {
  std::vector<QVector3D> positions;
  std::vector<QVector3D> normals;
  std::vector<std::uint32_t> indices;

  std::size_t triangleCount() const { return indices.size() / 3; }
  bool empty() const { return indices.empty(); }
  /// Axis-aligned bounds of the positions; both zero for an empty mesh.
  QVector3D boundsMin() const;
  QVector3D boundsMax() const;

  /// Uniformly scales and translates the mesh so that its bounding box is
  /// centred on the origin and its largest extent equals `largestExtent`
  /// (metres). Real gripper files come in millimetres or metres with no
  /// reliable unit tag, so the viewer fits them into the gripper's box.
  void fitToBox(float largestExtent);
};

/// Loads every mesh of a file with assimp (OBJ, STL, COLLADA, glTF, …), with
/// node transforms applied (pre-transformed vertices), triangulated, with
/// smooth normals generated where the file has none. Throws MeshError naming
/// the file if it is missing, unreadable, or holds no triangles.
Mesh loadMesh(const std::filesystem::path& file);
/// The same from bytes in memory; `formatHint` is the file extension
/// ("obj", "stl", …) and `name` names the source in error messages.
Mesh loadMeshFromData(const std::string& bytes, const std::string& formatHint, const std::string& name);
/// The project's own gripper (resources/meshes/gripper.obj, compiled into the
/// program): a palm and two fingers in the gripper frame, metres.
Mesh builtinGripperMesh();

/// Closed primitives centred at the origin (metres), used for the scene's
/// cylinders, discs, boxes and the gaze ray.
Mesh makeCylinder(float radius, float height, int segments = 48);
Mesh makeBox(const QVector3D& size);
Mesh makeSphere(float radius, int rings = 12, int segments = 24);

}  // namespace intentscope::widgets
