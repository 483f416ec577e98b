#include "widgets/sceneview/label_layer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QFont>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QOpenGLTextureBlitter>
#include <QPainter>

namespace intentscope::widgets {
namespace {
constexpr int kAtlasWidth = 1024;  // logical pixels; a row holds several labels
constexpr int kAtlasHeight = 256;
constexpr qreal kPointSize = 9.0;

QFont labelFont(bool bold) {
  QFont font = QGuiApplication::font();
  font.setPointSizeF(kPointSize);
  font.setBold(bold);
  return font;
}

/// The text's box relative to its baseline, with room for its plate.
QRectF textBox(const SceneLabel& label) {
  return QFontMetricsF(labelFont(label.bold)).boundingRect(label.text).adjusted(-3, -1, 3, 1);
}

// A dark, translucent plate behind every label keeps white and green text
// readable over the yellow and purple objects and over the overlays.
const QColor kPlate(24, 26, 32, 165);

qreal overlapArea(const QRectF& a, const QRectF& b) {
  const QRectF common = a.intersected(b);
  return common.isValid() ? common.width() * common.height() : 0.0;
}
}  // namespace

QRectF labelBounds(const SceneLabel& label) { return textBox(label).translated(label.baseline); }

std::vector<SceneLabel> placeLabels(const std::vector<LabelRequest>& requests, const QRectF& view) {
  std::vector<SceneLabel> placed;
  std::vector<QRectF> boxes;
  for (const LabelRequest& request : requests) {
    if (request.baselines.empty()) continue;
    const QRectF box = textBox(request.label);
    QPointF best = request.baselines.front();
    qreal bestCost = std::numeric_limits<qreal>::max();
    for (const QPointF& baseline : request.baselines) {
      const QRectF at = box.translated(baseline);
      qreal cost = 0.0;
      for (const QRectF& other : boxes) cost += overlapArea(at, other);
      // Leaving the view counts like covering a label of the same area.
      cost += at.width() * at.height() - overlapArea(at, view);
      if (cost < bestCost) {
        best = baseline;
        bestCost = cost;
      }
      if (cost <= 0.0) break;
    }
    SceneLabel label = request.label;
    label.baseline = best;
    boxes.push_back(box.translated(best));
    placed.push_back(std::move(label));
  }
  return placed;
}

LabelLayer::LabelLayer() = default;
LabelLayer::~LabelLayer() = default;

void LabelLayer::create(QOpenGLFunctions_3_3_Core& gl) {
  m_blitter = std::make_unique<QOpenGLTextureBlitter>();
  m_blitter->create();
  gl.glGenTextures(1, &m_texture);
}

void LabelLayer::destroy(QOpenGLFunctions_3_3_Core& gl) {
  if (m_blitter) m_blitter->destroy();
  m_blitter.reset();
  if (m_texture != 0) gl.glDeleteTextures(1, &m_texture);
  m_texture = 0;
  m_textureSize = {};
}

void LabelLayer::draw(QOpenGLFunctions_3_3_Core& gl, const std::vector<SceneLabel>& labels, const QSize& logical,
                      qreal dpr) {
  if (labels.empty() || !m_blitter || !m_blitter->isCreated()) return;
  const QSize texturePixels = (QSizeF(kAtlasWidth, kAtlasHeight) * dpr).toSize();
  gl.glActiveTexture(GL_TEXTURE0);
  gl.glBindTexture(GL_TEXTURE_2D, m_texture);
  if (m_textureSize != texturePixels) {
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, texturePixels.width(), texturePixels.height(), 0, GL_RGBA,
                    GL_UNSIGNED_BYTE, nullptr);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    m_textureSize = texturePixels;
  }

  // Lay the labels out in rows of the atlas.
  struct Quad {
    QRectF atlas;   ///< logical pixels in the atlas
    QRectF screen;  ///< logical pixels in the view
    QRectF box;     ///< the text's bounding box relative to its baseline
    const SceneLabel* label;
  };
  const QFont font = labelFont(false), bold = labelFont(true);
  std::vector<Quad> quads;
  qreal x = 1, y = 1, rowHeight = 0;
  for (const SceneLabel& label : labels) {
    const QRectF box = textBox(label);
    if (x + box.width() > kAtlasWidth) {
      x = 1;
      y += rowHeight + 1;
      rowHeight = 0;
    }
    if (y + box.height() > kAtlasHeight) break;
    quads.push_back({QRectF(x, y, box.width(), box.height()), box.translated(label.baseline), box, &label});
    x += box.width() + 1;
    rowHeight = std::max(rowHeight, box.height());
  }
  const int usedRows = std::min(texturePixels.height(), static_cast<int>(std::ceil((y + rowHeight + 1) * dpr)));

  // Only the used rows are painted and uploaded. GL counts texture rows from
  // the bottom, so each label is painted upside down in its slot: uploaded
  // as is, it reads upright.
  QImage atlas(texturePixels.width(), usedRows, QImage::Format_RGBA8888_Premultiplied);
  atlas.setDevicePixelRatio(dpr);
  atlas.fill(Qt::transparent);
  {
    QPainter painter(&atlas);
    painter.setRenderHint(QPainter::TextAntialiasing);
    for (const Quad& q : quads) {
      painter.setFont(q.label->bold ? bold : font);
      painter.setPen(q.label->color);
      painter.save();
      painter.translate(q.atlas.left(), q.atlas.bottom());
      painter.scale(1.0, -1.0);
      painter.fillRect(QRectF(QPointF(0, 0), q.atlas.size()), kPlate);
      painter.drawText(QPointF(-q.box.left(), -q.box.top()), q.label->text);
      painter.restore();
    }
  }
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, atlas.width(), atlas.height(), GL_RGBA, GL_UNSIGNED_BYTE,
                     atlas.constBits());

  gl.glDisable(GL_DEPTH_TEST);
  gl.glDisable(GL_CULL_FACE);
  gl.glEnable(GL_BLEND);
  // Premultiplied text over the frame; the frame's alpha stays 1.
  gl.glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  const QRect viewport(QPoint(0, 0), (QSizeF(logical) * dpr).toSize());
  m_blitter->bind();
  for (const Quad& q : quads) {
    const QRectF target(q.screen.topLeft() * dpr, q.screen.size() * dpr);
    const QRectF source(q.atlas.topLeft() * dpr, q.atlas.size() * dpr);
    m_blitter->blit(
        m_texture, QOpenGLTextureBlitter::targetTransform(target, viewport),
        QOpenGLTextureBlitter::sourceTransform(source, texturePixels, QOpenGLTextureBlitter::OriginBottomLeft));
  }
  m_blitter->release();
  gl.glEnable(GL_DEPTH_TEST);
}

}  // namespace intentscope::widgets
