#include "widgets/sceneview/scene_view.h"

#include <QOpenGLContext>
#include <QSurfaceFormat>

namespace intentscope::widgets {

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent) {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setSamples(4);
  setFormat(format);
  setMinimumSize(320, 240);
}

SceneView::~SceneView() = default;

void SceneView::initializeGL() {
  const QSurfaceFormat actual = context()->format();
  const bool core33 = actual.version() >= qMakePair(3, 3) && initializeOpenGLFunctions();
  if (!core33) {
    m_glError = tr("OpenGL 3.3 core is not available (got %1.%2)")
                    .arg(actual.majorVersion())
                    .arg(actual.minorVersion());
    emit glFailed(m_glError);
    return;
  }
  m_glReady = true;
  glEnable(GL_DEPTH_TEST);
}

void SceneView::paintGL() {
  if (!m_glReady) return;
  glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

}  // namespace intentscope::widgets
