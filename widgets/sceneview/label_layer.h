#pragma once

#include <memory>
#include <vector>

#include <QColor>
#include <QSize>
#include <QOpenGLFunctions_3_3_Core>
#include <QPointF>
#include <QRectF>
#include <QString>

class QOpenGLTextureBlitter;

namespace intentscope::widgets {

/// One text label over the 3D view.
struct SceneLabel {
  QString text;
  QPointF baseline;  ///< left end of the baseline, view coordinates (logical pixels)
  QColor color;
  bool bold = false;
};

/// The box LabelLayer paints `label` into (text and plate), view coordinates
/// (logical pixels).
QRectF labelBounds(const SceneLabel& label);

/// A label that may go in one of several places, best first.
struct LabelRequest {
  SceneLabel label;                ///< baseline unused
  std::vector<QPointF> baselines;  ///< candidate baselines, best first; at least one
};

/// Places `requests` in order, each at the first candidate baseline whose
/// box (labelBounds) lies inside `view` and overlaps no box placed before
/// it; where every candidate collides, at the one overlapping the least
/// area. Earlier requests therefore keep their place and later ones give way.
std::vector<SceneLabel> placeLabels(const std::vector<LabelRequest>& requests, const QRectF& view);

/// Draws text labels, each on a dark translucent plate, over a GL frame
/// without Qt's OpenGL paint engine: the labels are painted by the raster engine into the rows of an atlas that
/// they need, uploaded into one texture and blitted as one quad per label
/// (QOpenGLTextureBlitter, so no shader of our own). QPainter on the GL surface itself would give the
/// application's shared font engines GL glyph caches that outlive the
/// context and crash the program at exit. Create, draw and destroy with the
/// context current.
class LabelLayer {
 public:
  LabelLayer();
  ~LabelLayer();

  void create(QOpenGLFunctions_3_3_Core& gl);
  void destroy(QOpenGLFunctions_3_3_Core& gl);
  /// Blends `labels` over the bound framebuffer, whose viewport covers a view
  /// of `logical` size at `dpr` device pixels per logical pixel. Labels that
  /// do not fit the atlas are dropped.
  void draw(QOpenGLFunctions_3_3_Core& gl, const std::vector<SceneLabel>& labels, const QSize& logical, qreal dpr);

 private:
  GLuint m_texture = 0;
  QSize m_textureSize;  ///< device pixels; allocated once
  std::unique_ptr<QOpenGLTextureBlitter> m_blitter;
};

}  // namespace intentscope::widgets
