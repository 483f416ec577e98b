#pragma once

#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLWidget>

namespace intentscope::widgets {

/// The 3D replay view: an OpenGL 3.3 core widget. GL resources are created in
/// initializeGL() and released when the context goes away.
class SceneView : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  /// Whether initializeGL() obtained a 3.3 core context; false until the
  /// widget is first shown, and false for good when the driver refused.
  bool glReady() const { return m_glReady; }
  QString glError() const { return m_glError; }

 signals:
  /// Emitted once if no usable OpenGL 3.3 context could be created.
  void glFailed(const QString& message);

 protected:
  void initializeGL() override;
  void paintGL() override;

 private:
  bool m_glReady = false;
  QString m_glError;
};

}  // namespace intentscope::widgets
