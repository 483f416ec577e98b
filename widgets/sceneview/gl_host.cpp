#include "widgets/sceneview/gl_host.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QtGlobal>

namespace intentscope::widgets {

QString probeGlRenderer() {
  static const QString renderer = [] {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    QOffscreenSurface surface;
    surface.setFormat(format);
    surface.create();
    QOpenGLContext context;
    context.setFormat(format);
    if (!surface.isValid() || !context.create() || !context.makeCurrent(&surface)) return QString();
    const auto* name = reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER));
    QString result = name != nullptr ? QString::fromLatin1(name) : QString();
    context.doneCurrent();
    return result;
  }();
  return renderer;
}

bool isSoftwareRenderer(const QString& renderer) {
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "SwiftShader", "Software Rasterizer", "GDI Generic"})
    if (renderer.contains(QLatin1String(name), Qt::CaseInsensitive)) return true;
  return false;
}

GlHost resolveGlHost(GlHost requested) {
  if (requested != GlHost::kAuto) return requested;
  const QByteArray forced = qgetenv("INTENTSCOPE_GL_HOST");
  if (forced == "widget") return GlHost::kWidget;
  if (forced == "window") return GlHost::kNativeWindow;
  const QString renderer = probeGlRenderer();
  if (renderer.isEmpty()) return GlHost::kNone;
  return isSoftwareRenderer(renderer) ? GlHost::kNativeWindow : GlHost::kWidget;
}

}  // namespace intentscope::widgets
