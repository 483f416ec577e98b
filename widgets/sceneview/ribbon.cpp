#include "widgets/sceneview/ribbon.h"

namespace intentscope::widgets {

void appendRibbon(Mesh& mesh, const std::vector<QVector3D>& points, float width, const QVector3D& viewer) {
  std::vector<QVector3D> path;
  for (const QVector3D& p : points)
    if (path.empty() || (p - path.back()).length() > 1e-4f) path.push_back(p);
  if (path.size() < 2) return;
  const float half = 0.5f * width;
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    const QVector3D tangent = (path[std::min(i + 1, path.size() - 1)] - path[i == 0 ? 0 : i - 1]).normalized();
    const QVector3D toViewer = (viewer - path[i]).normalized();
    QVector3D side = QVector3D::crossProduct(tangent, toViewer);
    if (side.lengthSquared() < 1e-10f) side = QVector3D::crossProduct(tangent, QVector3D(0, 0, 1));
    side.normalize();
    mesh.positions.push_back(path[i] - half * side);
    mesh.positions.push_back(path[i] + half * side);
    mesh.normals.push_back(toViewer);
    mesh.normals.push_back(toViewer);
  }
  for (std::uint32_t i = 0; i + 1 < path.size(); ++i) {
    const std::uint32_t a = base + 2 * i;
    mesh.indices.insert(mesh.indices.end(), {a, a + 1, a + 3, a, a + 3, a + 2});
  }
}

}  // namespace intentscope::widgets
