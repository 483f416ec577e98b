#pragma once

// Which kind of OpenGL surface the 3D view draws into (docs/GUI.md, "3D
// view"). A QOpenGLWidget is the Qt way and costs nothing extra on a GPU,
// but Qt composes its texture with the whole main window on every frame,
// which on a software rasterizer (llvmpipe under Xvfb) costs more than the
// scene itself; there a native QOpenGLWindow in a window container, which
// presents only its own pixels, keeps the replay at 30 fps.

#include <QString>

namespace intentscope::widgets {

enum class GlHost {
  kAuto,          ///< kWidget, or kNativeWindow on a software rasterizer
  kWidget,        ///< QOpenGLWidget
  kNativeWindow,  ///< QOpenGLWindow in QWidget::createWindowContainer
  /// No GL surface: not even the probe's context could be made. The view
  /// reports the GL failure instead (a QOpenGLWindow without a context
  /// crashes inside Qt on its first expose).
  kNone,
};

/// `requested` unless it is kAuto; then INTENTSCOPE_GL_HOST (`widget` or
/// `window`) when set, else kNone if no context could be made,
/// kNativeWindow if probeGlRenderer() is a software rasterizer, else
/// kWidget. Never kAuto.
GlHost resolveGlHost(GlHost requested);

/// GL_RENDERER of a 3.3 core context made on an offscreen surface, probed
/// once per process (empty when no context could be made). GUI thread only.
QString probeGlRenderer();

/// Whether `renderer` names a software rasterizer (Mesa's llvmpipe,
/// softpipe and swrast, SwiftShader, Microsoft's GDI renderer).
bool isSoftwareRenderer(const QString& renderer);

}  // namespace intentscope::widgets
