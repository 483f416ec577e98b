#include "widgets/sceneview/mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <QFile>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace intentscope::widgets {

QVector3D Mesh::boundsMin() const {
  if (positions.empty()) return {};
  QVector3D lo = positions.front();
  for (const QVector3D& p : positions)
    lo = QVector3D(std::min(lo.x(), p.x()), std::min(lo.y(), p.y()), std::min(lo.z(), p.z()));
  return lo;
}

QVector3D Mesh::boundsMax() const {
  if (positions.empty()) return {};
  QVector3D hi = positions.front();
  for (const QVector3D& p : positions)
    hi = QVector3D(std::max(hi.x(), p.x()), std::max(hi.y(), p.y()), std::max(hi.z(), p.z()));
  return hi;
}

void Mesh::fitToBox(float largestExtent) {
  if (positions.empty()) return;
  const QVector3D lo = boundsMin();
  const QVector3D hi = boundsMax();
  const QVector3D extent = hi - lo;
  const float largest = std::max({extent.x(), extent.y(), extent.z()});
  if (largest <= 0.0f) return;
  const float scale = largestExtent / largest;
  const QVector3D centre = 0.5f * (lo + hi);
  for (QVector3D& p : positions) p = (p - centre) * scale;
}

namespace {

constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_GenSmoothNormals |
                                  aiProcess_JoinIdenticalVertices | aiProcess_SortByPType;

Mesh collect(const aiScene* scene, const Assimp::Importer& importer, const std::string& name) {
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw MeshError("cannot read mesh " + name + ": " + importer.GetErrorString());

  Mesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if ((part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      mesh.positions.emplace_back(p.x, p.y, p.z);
      const aiVector3D n = part->HasNormals() ? part->mNormals[v] : aiVector3D(0, 0, 1);
      mesh.normals.emplace_back(n.x, n.y, n.z);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
    }
  }
  if (mesh.empty()) throw MeshError("mesh " + name + " contains no triangles");
  return mesh;
}

}  // namespace

Mesh loadMesh(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw MeshError("mesh file " + name + " does not exist or is not a regular file");
  Assimp::Importer importer;
  return collect(importer.ReadFile(name, kImportFlags), importer, name);
}

Mesh loadMeshFromData(const std::string& bytes, const std::string& formatHint, const std::string& name) {
  Assimp::Importer importer;
  return collect(importer.ReadFileFromMemory(bytes.data(), bytes.size(), kImportFlags, formatHint.c_str()), importer,
                 name);
}

Mesh builtinGripperMesh() {
  QFile file(QStringLiteral(":/meshes/gripper.obj"));
  if (!file.open(QIODevice::ReadOnly))
    throw MeshError("the built-in gripper mesh :/meshes/gripper.obj is missing from the program");
  return loadMeshFromData(file.readAll().toStdString(), "obj", "built-in gripper.obj");
}

namespace {

void addQuad(Mesh& mesh, const QVector3D& a, const QVector3D& b, const QVector3D& c, const QVector3D& d,
             const QVector3D& normal) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  for (const QVector3D& p : {a, b, c, d}) {
    mesh.positions.push_back(p);
    mesh.normals.push_back(normal);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
}

}  // namespace

Mesh makeCylinder(float radius, float height, int segments) {
  Mesh mesh;
  const float h = 0.5f * height;
  const float step = 2.0f * std::numbers::pi_v<float> / static_cast<float>(segments);
  for (int i = 0; i < segments; ++i) {
    const float a0 = step * static_cast<float>(i);
    const float a1 = step * static_cast<float>(i + 1);
    const QVector3D r0(std::cos(a0), std::sin(a0), 0.0f);
    const QVector3D r1(std::cos(a1), std::sin(a1), 0.0f);
    // Side: two triangles with smooth normals.
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), {radius * r0 + QVector3D(0, 0, -h), radius * r1 + QVector3D(0, 0, -h),
                                                 radius * r1 + QVector3D(0, 0, h), radius * r0 + QVector3D(0, 0, h)});
    mesh.normals.insert(mesh.normals.end(), {r0, r1, r1, r0});
    for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + k);
    // Caps: fan triangles.
    for (float sign : {1.0f, -1.0f}) {
      const auto c = static_cast<std::uint32_t>(mesh.positions.size());
      const QVector3D n(0, 0, sign);
      mesh.positions.insert(mesh.positions.end(), {QVector3D(0, 0, sign * h), radius * r0 + QVector3D(0, 0, sign * h),
                                                   radius * r1 + QVector3D(0, 0, sign * h)});
      mesh.normals.insert(mesh.normals.end(), {n, n, n});
      if (sign > 0)
        mesh.indices.insert(mesh.indices.end(), {c, c + 1, c + 2});
      else
        mesh.indices.insert(mesh.indices.end(), {c, c + 2, c + 1});
    }
  }
  return mesh;
}

Mesh makeBox(const QVector3D& size) {
  Mesh mesh;
  const QVector3D h = 0.5f * size;
  const float x = h.x(), y = h.y(), z = h.z();
  addQuad(mesh, {x, -y, -z}, {x, y, -z}, {x, y, z}, {x, -y, z}, {1, 0, 0});
  addQuad(mesh, {-x, y, -z}, {-x, -y, -z}, {-x, -y, z}, {-x, y, z}, {-1, 0, 0});
  addQuad(mesh, {x, y, -z}, {-x, y, -z}, {-x, y, z}, {x, y, z}, {0, 1, 0});
  addQuad(mesh, {-x, -y, -z}, {x, -y, -z}, {x, -y, z}, {-x, -y, z}, {0, -1, 0});
  addQuad(mesh, {-x, -y, z}, {x, -y, z}, {x, y, z}, {-x, y, z}, {0, 0, 1});
  addQuad(mesh, {-x, y, -z}, {x, y, -z}, {x, -y, -z}, {-x, -y, -z}, {0, 0, -1});
  return mesh;
}

Mesh makeSphere(float radius, int rings, int segments) {
  Mesh mesh;
  const float pi = std::numbers::pi_v<float>;
  for (int r = 0; r <= rings; ++r) {
    const float theta = pi * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * pi * static_cast<float>(s) / static_cast<float>(segments);
      const QVector3D n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      mesh.positions.push_back(radius * n);
      mesh.normals.push_back(n);
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rings); ++r)
    for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s) {
      const std::uint32_t a = r * row + s, b = a + row;
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return mesh;
}

}  // namespace intentscope::widgets
