#include "widgets/sceneview/gpu_mesh.h"

#include <vector>

#include <QOpenGLFunctions_3_3_Core>

namespace intentscope::widgets {

GpuMesh::GpuMesh() = default;

void GpuMesh::upload(QOpenGLFunctions_3_3_Core& gl, const Mesh& mesh, bool dynamic) {
  if (!m_vao.isCreated()) {
    m_vao.create();
    m_vertices.create();
    m_indices.create();
    const auto usage = dynamic ? QOpenGLBuffer::DynamicDraw : QOpenGLBuffer::StaticDraw;
    m_vertices.setUsagePattern(usage);
    m_indices.setUsagePattern(usage);
  }
  std::vector<float> interleaved;
  interleaved.reserve(mesh.positions.size() * 6);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const QVector3D& p = mesh.positions[i];
    const QVector3D n = i < mesh.normals.size() ? mesh.normals[i] : QVector3D(0, 0, 1);
    interleaved.insert(interleaved.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
  m_vao.bind();
  m_vertices.bind();
  m_vertices.allocate(interleaved.data(), static_cast<int>(interleaved.size() * sizeof(float)));
  m_indices.bind();
  m_indices.allocate(mesh.indices.data(), static_cast<int>(mesh.indices.size() * sizeof(std::uint32_t)));
  const auto stride = static_cast<GLsizei>(6 * sizeof(float));
  gl.glEnableVertexAttribArray(0);
  gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  gl.glEnableVertexAttribArray(1);
  gl.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
  m_vao.release();
  m_indexCount = static_cast<int>(mesh.indices.size());
}

void GpuMesh::draw(QOpenGLFunctions_3_3_Core& gl, unsigned mode) {
  if (m_indexCount == 0) return;
  m_vao.bind();
  gl.glDrawElements(mode, m_indexCount, GL_UNSIGNED_INT, nullptr);
  m_vao.release();
}

void GpuMesh::destroy() {
  m_indices.destroy();
  m_vertices.destroy();
  m_vao.destroy();
  m_indexCount = 0;
}

}  // namespace intentscope::widgets
