#pragma once

#include <QOpenGLBuffer>
#include <QOpenGLVertexArrayObject>

#include "widgets/sceneview/mesh.h"

class QOpenGLFunctions_3_3_Core;

namespace intentscope::widgets {

/// A Mesh uploaded to the current OpenGL context: a VAO with interleaved
/// position/normal (attributes 0 and 1) and an index buffer. Create and
/// destroy it with that context current (SceneView does, in initializeGL()
/// and when the context is about to be destroyed).
class GpuMesh {
 public:
  GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  /// Uploads `mesh`, replacing what was there. `dynamic` marks buffers that
  /// are refilled every frame (ribbons, the gaze ray).
  void upload(QOpenGLFunctions_3_3_Core& gl, const Mesh& mesh, bool dynamic = false);
  /// Draws the triangles (or `mode`, e.g. GL_LINES) with the bound program.
  void draw(QOpenGLFunctions_3_3_Core& gl, unsigned mode = 0x0004 /* GL_TRIANGLES */);
  void destroy();
  bool isCreated() const { return m_vao.isCreated(); }
  int indexCount() const { return m_indexCount; }

 private:
  QOpenGLVertexArrayObject m_vao;
  QOpenGLBuffer m_vertices{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer m_indices{QOpenGLBuffer::IndexBuffer};
  int m_indexCount = 0;
};

}  // namespace intentscope::widgets
